#include "irme/identify/fit_plots.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/core.h>

namespace irme::identify {

report::Plot master_curve_plot(const materials::MasterCurve& curve, const FrequencySweep& sweep,
                               const std::string& title) {
  report::Plot p;
  p.title = title;
  p.x_label = "reduced time tr (s)";
  p.y_label = "modulus E (MPa)";
  p.log_x = true;
  p.log_y = true;
  std::map<double, report::Series> by_temperature;
  double xmin = 1e300, xmax = -1e300;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const double T = sweep.temperature_C[i];
    const double x = curve.log10_reduced_time(T, curve.loading_time_at_frequency_s(sweep.frequency_Hz[i]));
    auto& s = by_temperature[T];
    s.x.push_back(std::pow(10.0, x));
    s.y.push_back(sweep.modulus_MPa[i]);
    xmin = std::min(xmin, x);
    xmax = std::max(xmax, x);
  }
  report::Series line;
  line.label = fmt::format("fitted master curve (aT = {:.4g})", curve.aT);
  line.style = report::SeriesStyle::line;
  line.color = "#000000";
  const double pad = 0.5;
  for (int k = 0; k <= 200; ++k) {
    const double x = xmin - pad + (xmax - xmin + 2 * pad) * k / 200.0;
    line.x.push_back(std::pow(10.0, x));
    line.y.push_back(std::pow(10.0, materials::log10_modulus_MPa(curve.delta, curve.alpha, curve.beta, curve.gamma,
                                                                 x, 0.0)));
  }
  p.series.push_back(line);
  int color = 0;
  for (auto& [T, s] : by_temperature) {
    s.label = fmt::format("{:g} °C", T);
    s.style = report::SeriesStyle::markers;
    s.color_index = color++;
    p.series.push_back(std::move(s));
  }
  return p;
}

report::Plot fatigue_plot(const FatigueFitSummary& fit, const std::string& title) {
  report::Plot p;
  p.title = title;
  p.x_label = "load cycles N";
  p.y_label = "stiffness ratio E/Ei";
  p.log_x = true;
  p.y_min = 0.0;
  // Head room above the data for the legend (top right): one row per beam plus the cutoff.
  p.y_max = 1.15 + 0.08 * static_cast<double>(fit.beams.size() + 1);
  p.height_px = 480;
  int color = 0;
  double nmin = 1e300, nmax = 0;
  for (const auto& b : fit.beams) {
    report::Series m;
    m.label = fmt::format("{} ({:g} °C, {:g} Hz, {:g} µε)", b.specimen, b.temperature_C, b.frequency_Hz,
                          b.strain_microstrain);
    m.x = b.cycles;
    m.y = b.measured_ratio;
    m.style = report::SeriesStyle::markers;
    m.color_index = color;
    report::Series l;
    l.x = b.curve_cycles;
    l.y = b.curve_ratio;
    l.style = report::SeriesStyle::line;
    l.color_index = color;
    ++color;
    nmin = std::min(nmin, b.cycles.front());
    nmax = std::max(nmax, b.curve_cycles.back());
    p.series.push_back(std::move(m));
    p.series.push_back(std::move(l));
  }
  if (!fit.beams.empty()) {
    report::Series cut;
    cut.label = fmt::format("cutoff {:g} (points below ignored); lines: fit", fit.options.stiffness_ratio_cutoff);
    cut.x = {nmin, nmax};
    cut.y = {fit.options.stiffness_ratio_cutoff, fit.options.stiffness_ratio_cutoff};
    cut.style = report::SeriesStyle::dashed_line;
    cut.color = "#808080";
    p.series.push_back(std::move(cut));
  }
  return p;
}

}  // namespace irme::identify
