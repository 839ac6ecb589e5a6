#include "irme/report/svg_plot.hpp"

#include <charconv>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "irme/core/utf8.hpp"

namespace irme::report {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

// XML text: markup characters escaped, bytes that are not UTF-8 replaced by U+FFFD and control
// characters XML 1.0 forbids dropped, so that the SVG is always well-formed.
std::string esc(const std::string& raw) {
  const std::string s = to_valid_utf8(raw);
  std::string out;
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') continue;
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// printf's "%.2f" (std::to_chars formats as printf does, faster; snprintf for the rare value too
// long for the buffer).
std::string num(double v) {
  char buf[48];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
  if (r.ec == std::errc()) return std::string(buf, r.ptr);
  std::vector<char> big(400);
  std::snprintf(big.data(), big.size(), "%.2f", v);
  return big.data();
}

// Tick label: compact, no trailing zeros.
std::string tick_label(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 1e5 || a < 1e-3) {
    std::snprintf(buf, sizeof buf, "%.2e", v);
    // "1e+05" -> "1e5", "2e-04" -> "2e-4"
    std::string s = buf;
    auto e = s.find('e');
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    while (mant.find('.') != std::string::npos && (mant.back() == '0' || mant.back() == '.')) {
      const bool dot = mant.back() == '.';
      mant.pop_back();
      if (dot) break;
    }
    bool neg = ex[0] == '-';
    ex = ex.substr(1);
    while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
    return mant + "e" + (neg ? "-" : "") + ex;
  }
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Axis {
  bool log = false;
  double lo = 0, hi = 1;  // in transformed units (log10 if log)
  double t(double v) const { return log ? std::log10(v) : v; }
};

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

// Chooses a range and ticks for an axis from data values (already filtered).
Axis make_axis(std::vector<double> values, bool log, double fixed_min, double fixed_max,
               std::vector<double>& ticks) {
  Axis a;
  a.log = log;
  double lo = std::isfinite(fixed_min) ? a.t(fixed_min) : 0, hi = std::isfinite(fixed_max) ? a.t(fixed_max) : 1;
  if (!values.empty()) {
    auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    if (!std::isfinite(fixed_min)) lo = a.t(*mn);
    if (!std::isfinite(fixed_max)) hi = a.t(*mx);
  }
  // A range below the resolution of its values (1e300 and the next double) would make a tick
  // step smaller than one ulp, and the tick loop would never end: treat it as a single value.
  if (!(hi > lo) || (!log && hi - lo <= 1e-12 * std::max(std::fabs(lo), std::fabs(hi)))) {
    const double pad = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
    lo -= log ? 0.5 : pad;
    hi += log ? 0.5 : pad;
  }
  ticks.clear();
  if (log) {
    if (!std::isfinite(fixed_min)) lo = std::floor(lo + 1e-9);
    if (!std::isfinite(fixed_max)) hi = std::ceil(hi - 1e-9);
    if (hi - lo < 1) hi = lo + 1;
    const double span = hi - lo;
    const int step = span > 12 ? 2 : 1;
    for (int d = static_cast<int>(std::ceil(lo)); d <= static_cast<int>(std::floor(hi)); d += step) ticks.push_back(d);
    if (span <= 2) {  // add 2 and 5 subdivisions on short log axes
      for (int d = static_cast<int>(std::floor(lo)); d <= static_cast<int>(std::ceil(hi)); ++d) {
        for (double m : {2.0, 5.0}) {
          double v = d + std::log10(m);
          if (v > lo && v < hi) ticks.push_back(v);
        }
      }
      std::sort(ticks.begin(), ticks.end());
    }
  } else {
    const double raw = hi / 6.0 - lo / 6.0;  // no overflow for a range as wide as the doubles
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      if (m * mag >= raw) {
        step = m * mag;
        break;
      }
    }
    if (const double l = std::floor(lo / step) * step; !std::isfinite(fixed_min) && std::isfinite(l)) lo = l;
    if (const double h = std::ceil(hi / step) * step; !std::isfinite(fixed_max) && std::isfinite(h)) hi = h;
    int n = 0;
    for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9 && n < 100; v += step, ++n) {
      if (std::isfinite(v)) ticks.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
    }
  }
  a.lo = lo;
  a.hi = hi;
  return a;
}

// Renders one panel as an SVG group translated to (ox, oy); clip_id is unique in the document.
void render_panel(std::ostringstream& out, const Plot& p, double ox, double oy, int clip_id) {
  const double W = p.width_px, H = p.height_px;
  const double left = 78, right = 16, top = p.title.empty() ? 16 : 36, bottom = 56;
  const double pw = W - left - right, ph = H - top - bottom;

  std::vector<double> xs, ys;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (usable(s.x[i], p.log_x) && usable(s.y[i], p.log_y)) {
        xs.push_back(s.x[i]);
        ys.push_back(s.y[i]);
      }
    }
  }
  std::vector<double> xticks, yticks;
  Axis ax = make_axis(xs, p.log_x, p.x_min, p.x_max, xticks);
  Axis ay = make_axis(ys, p.log_y, p.y_min, p.y_max, yticks);
  // Fractions of the axis computed on halves, so that a range as wide as the doubles (hi − lo
  // overflows) still maps into the panel.
  const auto frac = [](double t, const Axis& a) { return (t / 2 - a.lo / 2) / (a.hi / 2 - a.lo / 2); };
  auto X = [&](double v) { return left + frac(ax.t(v), ax) * pw; };
  auto Y = [&](double v) { return top + ph - frac(ay.t(v), ay) * ph; };
  auto XT = [&](double t) { return left + frac(t, ax) * pw; };
  auto YT = [&](double t) { return top + ph - frac(t, ay) * ph; };

  out << "<g transform=\"translate(" << num(ox) << "," << num(oy) << ")\">\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n";
  if (!p.title.empty()) {
    out << "<text x=\"" << num(left + pw / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"bold\">"
        << esc(p.title) << "</text>\n";
  }
  // Grid and ticks.
  for (double t : xticks) {
    const double x = XT(t);
    out << "<line x1=\"" << num(x) << "\" y1=\"" << num(top) << "\" x2=\"" << num(x) << "\" y2=\"" << num(top + ph)
        << "\" stroke=\"#e0e0e0\"/>\n";
    out << "<text x=\"" << num(x) << "\" y=\"" << num(top + ph + 18) << "\" text-anchor=\"middle\" font-size=\"12\">"
        << esc(tick_label(ax.log ? std::pow(10.0, t) : t)) << "</text>\n";
  }
  for (double t : yticks) {
    const double y = YT(t);
    out << "<line x1=\"" << num(left) << "\" y1=\"" << num(y) << "\" x2=\"" << num(left + pw) << "\" y2=\"" << num(y)
        << "\" stroke=\"#e0e0e0\"/>\n";
    out << "<text x=\"" << num(left - 6) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\" font-size=\"12\">"
        << esc(tick_label(ay.log ? std::pow(10.0, t) : t)) << "</text>\n";
  }
  out << "<rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\"" << num(pw) << "\" height=\"" << num(ph)
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
  out << "<text x=\"" << num(left + pw / 2) << "\" y=\"" << num(H - 12) << "\" text-anchor=\"middle\" font-size=\"14\">"
      << esc(p.x_label) << "</text>\n";
  out << "<text transform=\"translate(18," << num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"14\">"
      << esc(p.y_label) << "</text>\n";

  // Series, clipped to the plot area.
  out << "<clipPath id=\"c" << clip_id << "\"><rect x=\"" << num(left) << "\" y=\"" << num(top) << "\" width=\""
      << num(pw) << "\" height=\"" << num(ph) << "\"/></clipPath>\n<g clip-path=\"url(#c" << clip_id << ")\">\n";
  int next_color = 0;
  std::vector<std::pair<const Series*, std::string>> legend;
  for (const auto& s : p.series) {
    std::string color = s.color;
    if (color.empty()) color = kPalette[(s.color_index >= 0 ? s.color_index : next_color++) % kPaletteSize];
    const bool line = s.style != SeriesStyle::markers;
    const bool markers = s.style == SeriesStyle::markers || s.style == SeriesStyle::line_and_markers;
    if (line) {
      std::string d;
      bool pen_down = false;
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        if (!usable(s.x[i], p.log_x) || !usable(s.y[i], p.log_y)) {
          pen_down = false;
          continue;
        }
        d += (pen_down ? "L" : "M") + num(X(s.x[i])) + "," + num(Y(s.y[i]));
        pen_down = true;
      }
      if (!d.empty()) {
        out << "<path d=\"" << d << "\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\""
            << (s.style == SeriesStyle::dashed_line ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
      }
    }
    if (markers) {
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        if (!usable(s.x[i], p.log_x) || !usable(s.y[i], p.log_y)) continue;
        out << "<circle cx=\"" << num(X(s.x[i])) << "\" cy=\"" << num(Y(s.y[i])) << "\" r=\"3\" fill=\"none\" stroke=\""
            << color << "\" stroke-width=\"1.5\"/>\n";
      }
    }
    if (!s.label.empty()) legend.emplace_back(&s, color);
  }
  out << "</g>\n";

  // Legend, top-right inside the plot area, in columns if long.
  if (!legend.empty()) {
    const double row_h = 17;
    const int per_col = std::max(1, static_cast<int>((ph - 10) / row_h));
    const int cols = (static_cast<int>(legend.size()) + per_col - 1) / per_col;
    std::size_t longest = 0;
    for (auto& [s, c] : legend) longest = std::max(longest, s->label.size());
    const double col_w = 34 + 7.0 * static_cast<double>(longest);
    const int rows = std::min(per_col, static_cast<int>(legend.size()));
    const double lw = cols * col_w + 8, lh = rows * row_h + 8;
    const double lx = left + pw - lw - 6, ly = top + 6;
    out << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly) << "\" width=\"" << num(lw) << "\" height=\"" << num(lh)
        << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"/>\n";
    for (std::size_t k = 0; k < legend.size(); ++k) {
      const auto& [s, color] = legend[k];
      const double cx = lx + 6 + static_cast<double>(static_cast<int>(k) / per_col) * col_w;
      const double cy = ly + 4 + (static_cast<double>(static_cast<int>(k) % per_col) + 0.5) * row_h;
      if (s->style != SeriesStyle::markers) {
        out << "<line x1=\"" << num(cx) << "\" y1=\"" << num(cy) << "\" x2=\"" << num(cx + 22) << "\" y2=\"" << num(cy)
            << "\" stroke=\"" << color << "\" stroke-width=\"2\""
            << (s->style == SeriesStyle::dashed_line ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
      }
      if (s->style == SeriesStyle::markers || s->style == SeriesStyle::line_and_markers) {
        out << "<circle cx=\"" << num(cx + 11) << "\" cy=\"" << num(cy) << "\" r=\"3\" fill=\"none\" stroke=\"" << color
            << "\" stroke-width=\"1.5\"/>\n";
      }
      out << "<text x=\"" << num(cx + 28) << "\" y=\"" << num(cy + 4) << "\" font-size=\"12\">" << esc(s->label)
          << "</text>\n";
    }
  }
  out << "</g>\n";
}

}  // namespace

std::string render_svg_panels(const std::vector<Plot>& panels, int columns, const std::string& title) {
  columns = std::max(1, columns);
  const int n = static_cast<int>(panels.size());
  const int rows = std::max(1, (n + columns - 1) / columns);
  int cell_w = 0, cell_h = 0;
  for (const auto& p : panels) {
    cell_w = std::max(cell_w, p.width_px);
    cell_h = std::max(cell_h, p.height_px);
  }
  if (n == 0) {
    cell_w = 640;
    cell_h = 420;
  }
  const int head = title.empty() ? 0 : 40;
  const int W = cell_w * std::min(columns, std::max(n, 1)), H = cell_h * rows + head;
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << " " << H << "\" font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!title.empty()) {
    out << "<text x=\"" << W / 2 << "\" y=\"28\" text-anchor=\"middle\" font-size=\"18\" font-weight=\"bold\">" << esc(title)
        << "</text>\n";
  }
  for (int i = 0; i < n; ++i) {
    render_panel(out, panels[i], static_cast<double>((i % columns) * cell_w),
                 static_cast<double>(head + (i / columns) * cell_h), i + 1);
  }
  out << "</svg>\n";
  return out.str();
}

std::string render_svg(const Plot& plot) { return render_svg_panels({plot}, 1); }

}  // namespace irme::report
