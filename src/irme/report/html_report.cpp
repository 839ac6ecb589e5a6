// The one-file HTML report of an output folder; see irme/report/html_report.hpp.
#include "irme/report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/text_file.hpp"
#include "irme/report/provenance.hpp"

namespace irme::report {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

std::string esc(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// Keys as headings: "final_modulus_MPa" -> "final modulus MPa".
std::string label(std::string_view key) {
  std::string s(key);
  std::replace(s.begin(), s.end(), '_', ' ');
  return esc(s);
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : (v > 0 ? "inf" : "-inf");
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{:.6g}", v);
}

std::string scalar(const ojson& v) {
  if (v.is_null()) return "<span class=\"na\">n/a</span>";
  if (v.is_boolean()) return v.get<bool>() ? "yes" : "<strong class=\"bad\">no</strong>";
  if (v.is_number_integer()) return fmt::format("{}", v.get<long long>());
  if (v.is_number_unsigned()) return fmt::format("{}", v.get<unsigned long long>());
  if (v.is_number()) return number(v.get<double>());
  if (v.is_string()) return esc(v.get<std::string>());
  return esc(v.dump());
}

bool all_scalars(const ojson& a) {
  return std::all_of(a.begin(), a.end(), [](const ojson& e) { return e.is_primitive(); });
}
bool all_objects(const ojson& a) {
  return !a.empty() && std::all_of(a.begin(), a.end(), [](const ojson& e) { return e.is_object(); });
}

std::string value_html(const ojson& v, int depth);

// Rows are objects: one column per key (in order of first appearance); `name_column` (if not
// empty) is a first column holding each row's name.
std::string object_table(const std::vector<std::pair<std::string, const ojson*>>& rows, const std::string& name_column,
                         int depth) {
  std::vector<std::string> keys;
  for (const auto& [name, row] : rows)
    for (auto it = row->begin(); it != row->end(); ++it)
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
  std::string h = "<div class=\"table-wrap\"><table><thead><tr>";
  if (!name_column.empty()) h += "<th>" + esc(name_column) + "</th>";
  for (const auto& k : keys) h += "<th>" + label(k) + "</th>";
  h += "</tr></thead><tbody>";
  for (const auto& [name, row] : rows) {
    h += "<tr>";
    if (!name_column.empty()) h += "<th scope=\"row\">" + esc(name) + "</th>";
    for (const auto& k : keys) {
      const auto it = row->find(k);
      const bool numeric = it != row->end() && it->is_number();
      h += numeric ? "<td class=\"num\">" : "<td>";
      h += it == row->end() ? "" : value_html(*it, depth + 1);
      h += "</td>";
    }
    h += "</tr>";
  }
  return h + "</tbody></table></div>";
}

std::string key_value_table(const ojson& obj, int depth) {
  std::string h = "<div class=\"table-wrap\"><table class=\"kv\"><tbody>";
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    h += "<tr><th scope=\"row\">" + label(it.key()) + "</th><td" + (it->is_number() ? " class=\"num\"" : "") + ">" +
         value_html(*it, depth + 1) + "</td></tr>";
  }
  return h + "</tbody></table></div>";
}

std::string value_html(const ojson& v, int depth) {
  if (v.is_primitive()) return scalar(v);
  if (v.is_array()) {
    if (v.empty()) return "<span class=\"na\">none</span>";
    if (all_scalars(v)) {
      std::string s;
      for (const auto& e : v) s += (s.empty() ? "" : ", ") + scalar(e);
      return s;
    }
    if (all_objects(v)) {
      std::vector<std::pair<std::string, const ojson*>> rows;
      for (const auto& e : v) rows.emplace_back("", &e);
      return object_table(rows, "", depth);
    }
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : "; ") + value_html(e, depth + 1);
    return s;
  }
  // An object whose values are all objects (e.g. calibrated parameters by pointer) is a table
  // with one row per key.
  bool nested = !v.empty();
  for (auto it = v.begin(); it != v.end(); ++it) nested = nested && it->is_object();
  if (nested) {
    std::vector<std::pair<std::string, const ojson*>> rows;
    for (auto it = v.begin(); it != v.end(); ++it) rows.emplace_back(it.key(), &it.value());
    return object_table(rows, "name", depth);
  }
  return key_value_table(v, depth);
}

// A result document: its scalars in one table, then each structured member under a heading.
std::string document_html(const ojson& doc) {
  if (!doc.is_object()) return value_html(doc, 0);
  ojson scalars = ojson::object();
  std::string first, rest;
  // Fitted or calibrated parameters (with their standard errors) are the result: first.
  if (doc.contains("parameters") && !doc["parameters"].is_primitive())
    first = "<h4>parameters</h4>" + value_html(doc["parameters"], 1);
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() == "parameters" && !it->is_primitive()) continue;
    if (it->is_primitive() || (it->is_array() && all_scalars(*it))) {
      scalars[it.key()] = *it;
    } else {
      rest += "<h4>" + label(it.key()) + "</h4>" + value_html(*it, 1);
    }
  }
  return first + (scalars.empty() ? std::string() : key_value_table(scalars, 0)) + rest;
}

// What keeps an SVG document out of the page, or "" when it may be inlined: only the elements and
// attributes of plain drawings (those irme's plots use, and their kin) pass, so that no script,
// event handler, style sheet, foreign object or outside resource reaches the self-contained page
// from a file someone put in the folder. Anything the scan does not understand fails it.
std::string svg_problem(std::string_view svg) {
  static const std::set<std::string, std::less<>> elements = {"svg", "g", "defs", "clipPath", "rect", "line", "polyline",
                                                              "polygon", "path", "circle", "ellipse", "text", "tspan", "title", "desc", "use"};
  static const std::set<std::string, std::less<>> attributes = {
      "xmlns", "xmlns:xlink", "href", "xlink:href", "version", "viewBox", "preserveAspectRatio", "width", "height", "x", "y", "x1", "y1", "x2", "y2", "dx", "dy", "cx", "cy",
      "r", "rx", "ry", "d", "points", "transform", "id", "class", "clip-path", "clipPathUnits", "fill", "fill-opacity", "fill-rule",
      "stroke", "stroke-width", "stroke-opacity", "stroke-dasharray", "stroke-linecap", "stroke-linejoin", "opacity", "font-family",
      "font-size", "font-weight", "font-style", "text-anchor", "dominant-baseline"};
  const auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == ':' || c == '_'; };
  std::size_t i = 0;
  if (svg.rfind("<?xml", 0) == 0) {
    i = svg.find("?>");
    if (i == std::string_view::npos) return "an unterminated XML declaration";
    i += 2;
  }
  bool root = false;
  while ((i = svg.find('<', i)) != std::string_view::npos) {
    if (svg.substr(i, 4) == "<!--") {
      const auto end = svg.find("-->", i + 4);
      if (end == std::string_view::npos) return "an unterminated comment";
      i = end + 3;
      continue;
    }
    std::size_t j = i + 1;
    if (j < svg.size() && svg[j] == '/') ++j;
    const std::size_t name0 = j;
    while (j < svg.size() && name_char(svg[j])) ++j;
    const std::string_view name = svg.substr(name0, j - name0);
    if (name.empty()) return fmt::format("markup \"{}\"", svg.substr(i, std::min<std::size_t>(12, svg.size() - i)));
    if (!elements.count(name)) return fmt::format("the element <{}>", name);
    if (!root && name != "svg") return "no <svg> root element";
    root = true;
    for (;;) {  // attributes up to > or />
      while (j < svg.size() && std::isspace(static_cast<unsigned char>(svg[j]))) ++j;
      if (j >= svg.size()) return "an unterminated tag";
      if (svg[j] == '>' || svg.substr(j, 2) == "/>") break;
      const std::size_t a0 = j;
      while (j < svg.size() && name_char(svg[j])) ++j;
      const std::string_view attr = svg.substr(a0, j - a0);
      if (attr.empty() || j + 1 >= svg.size() || svg[j] != '=' || (svg[j + 1] != '"' && svg[j + 1] != '\''))
        return fmt::format("a malformed attribute in <{}>", name);
      const char quote = svg[j + 1];
      const auto end = svg.find(quote, j + 2);
      if (end == std::string_view::npos) return "an unterminated attribute value";
      const std::string_view value = svg.substr(j + 2, end - j - 2);
      j = end + 1;
      if (!attributes.count(attr)) return fmt::format("the attribute {}= of <{}>", attr, name);
      const bool fine = attr == "xmlns"         ? value == "http://www.w3.org/2000/svg"
                        : attr == "xmlns:xlink" ? value == "http://www.w3.org/1999/xlink"
                        : attr == "href" || attr == "xlink:href"
                            ? value.rfind('#', 0) == 0 && value.find_first_of(":<(") == std::string_view::npos  // within the drawing
                            : value.find_first_of(":<") == std::string_view::npos;
      if (!fine) return fmt::format("the value of {}= of <{}>", attr, name);
      for (std::size_t u = 0; (u = value.find("url(", u)) != std::string_view::npos; u += 4)
        if (value.substr(u, 5) != "url(#") return fmt::format("an outside url() in {}= of <{}>", attr, name);
    }
    i = j;
  }
  return root ? std::string() : "no <svg> root element";
}

// An SVG document made inline: no XML declaration, ids unique in the page.
std::string inline_svg(std::string svg, const std::string& prefix) {
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find("?>") + 2);
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t pos = 0; (pos = svg.find(from, pos)) != std::string::npos; pos += to.size())
      svg.replace(pos, from.size(), to);
  };
  replace_all("id=\"", "id=\"" + prefix);
  replace_all("url(#", "url(#" + prefix);
  replace_all("href=\"#", "href=\"#" + prefix);
  const auto start = svg.find("<svg");
  if (start != std::string::npos) svg.insert(start + 4, " role=\"img\"");
  return svg.substr(svg.find_first_not_of(" \r\n\t") == std::string::npos ? 0 : svg.find_first_not_of(" \r\n\t"));
}

// The width or height attribute (px) of an SVG document's root element, or 0.
double svg_size(const std::string& svg, const std::string& attribute) {
  const auto root = svg.find("<svg");
  if (root == std::string::npos) return 0.0;
  const auto end = svg.find('>', root);
  const auto at = svg.find(" " + attribute + "=\"", root);
  if (at == std::string::npos || at > end) return 0.0;
  try {
    return std::stod(svg.substr(at + attribute.size() + 3, 16));
  } catch (const std::exception&) {
    return 0.0;
  }
}

std::string csv_number(const io::CsvTable& t, std::size_t row, std::size_t col) {
  const std::string& c = t.cell(row, col);
  try {
    std::size_t used = 0;
    const double v = std::stod(c, &used);
    if (used == c.size()) return number(v);
  } catch (const std::exception&) {
  }
  return esc(c);
}

// history.csv: one row per column with its first and last value.
std::string history_html(const io::CsvTable& t) {
  if (t.rows.empty()) return "<p>No hours recorded.</p>";
  std::string h = fmt::format("<p>{} hours recorded; first and last row of each column.</p>", t.rows.size());
  h += "<div class=\"table-wrap\"><table><thead><tr><th>column</th><th>first hour</th><th>last hour</th></tr></thead><tbody>";
  for (std::size_t c = 0; c < t.header.size(); ++c)
    h += "<tr><th scope=\"row\">" + esc(t.header[c]) + "</th><td class=\"num\">" + csv_number(t, 0, c) +
         "</td><td class=\"num\">" + csv_number(t, t.rows.size() - 1, c) + "</td></tr>";
  return h + "</tbody></table></div>";
}

// deflections.csv: the rows of the last record (largest repetitions).
std::string deflections_html(const io::CsvTable& t) {
  const auto reps = t.find_column("repetitions");
  if (!reps || t.rows.empty()) return "<p>No rows.</p>";
  double last = -INFINITY;
  for (std::size_t r = 0; r < t.rows.size(); ++r) last = std::max(last, t.number(r, *reps));
  std::string h = fmt::format("<p>{} rows; those at the last record ({} repetitions):</p>", t.rows.size(), number(last));
  h += "<div class=\"table-wrap\"><table><thead><tr>";
  for (const auto& c : t.header) h += "<th>" + label(c) + "</th>";
  h += "</tr></thead><tbody>";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.number(r, *reps) != last) continue;
    h += "<tr>";
    for (std::size_t c = 0; c < t.header.size(); ++c) h += "<td class=\"num\">" + csv_number(t, r, c) + "</td>";
    h += "</tr>";
  }
  return h + "</tbody></table></div>";
}

ojson read_ordered_json(const fs::path& p) {
  const std::string text = io::read_text_file(p);
  try {
    return ojson::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(p.string(), std::string("not valid JSON: ") + e.what());
  }
}

constexpr const char* kStyle = R"CSS(
:root{--fg:#1b1f24;--muted:#5a6470;--line:#d5dae0;--band:#f4f6f8;--accent:#1f5fa8;--bad:#b3261e}
*{box-sizing:border-box}
html{-webkit-text-size-adjust:100%;text-size-adjust:100%}
body{margin:0;font-family:system-ui,-apple-system,"Segoe UI",Roboto,"Helvetica Neue",Arial,sans-serif;
  color:var(--fg);line-height:1.45;font-size:16px;background:#fff}
header,main,footer{max-width:1100px;margin:0 auto;padding:0 16px}
header{padding-top:20px;border-bottom:2px solid var(--accent)}
h1{font-size:1.6rem;margin:.2em 0}
h2{font-size:1.25rem;margin:1.6em 0 .5em;padding-bottom:.2em;border-bottom:1px solid var(--line)}
h3{font-size:1.05rem;margin:1.2em 0 .4em}
h4{font-size:.95rem;margin:1em 0 .3em;color:var(--muted)}
.meta{color:var(--muted);margin:.2em 0 1em}
nav ul{list-style:none;padding:0;margin:.6em 0 1em;display:flex;flex-wrap:wrap;gap:.4em 1em}
a{color:var(--accent)}
.table-wrap{overflow-x:auto;margin:.4em 0 1em;max-width:100%}
table{border-collapse:collapse;font-size:.9rem;min-width:50%}
th,td{border:1px solid var(--line);padding:.3em .55em;text-align:left;vertical-align:top}
thead th{background:var(--band)}
tbody th{font-weight:600;background:#fafbfc;overflow-wrap:anywhere;min-width:7em}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
table.kv td{min-width:8em}
.na{color:var(--muted)}
.bad{color:var(--bad)}
.status{display:inline-block;padding:.15em .6em;border-radius:1em;font-weight:600;background:#e6f4ea;color:#1e6b34}
.status.bad{background:#fce8e6;color:var(--bad)}
.plots{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(100%,460px),1fr));gap:16px}
figure.plot{margin:0;border:1px solid var(--line);border-radius:6px;padding:8px;background:#fff}
figure.plot.wide{grid-column:1/-1}
figure.plot svg{display:block;width:100%;height:auto;max-width:100%}
figcaption{color:var(--muted);font-size:.85rem;margin-top:4px}
code,.hash{font-family:ui-monospace,SFMono-Regular,Menlo,Consolas,monospace;font-size:.85em;word-break:break-all}
footer{color:var(--muted);font-size:.85rem;margin-top:2em;padding-bottom:2em;border-top:1px solid var(--line)}
@media (max-width:600px){body{font-size:15px}h1{font-size:1.3rem}th,td{padding:.25em .4em}table{font-size:.82rem}}
@media print{
  @page{size:A4;margin:14mm 12mm}
  body{font-size:10pt}
  header,main,footer{max-width:none;padding:0}
  nav{display:none}
  a{color:inherit;text-decoration:none}
  .plots{display:block}
  figure.plot{break-inside:avoid;page-break-inside:avoid;margin:0 0 8mm;border:none;padding:0}
  figure.plot svg{max-height:120mm;width:auto;max-width:100%;margin:0 auto}
  table{break-inside:auto}tr{break-inside:avoid}
  h2,h3,h4{break-after:avoid;page-break-after:avoid}
  .table-wrap{overflow:visible}
}
)CSS";

}  // namespace

std::string html_report(const fs::path& outdir) {
  std::error_code ec;
  if (!fs::is_directory(outdir, ec)) throw InputError(outdir.string(), "not a directory (give an output folder of irme simulate, calibrate or design)");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(outdir, ec))
    if (e.is_regular_file(ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<fs::path> jsons, svgs, csvs;
  fs::path provenance;
  for (const auto& f : files) {
    const auto ext = f.extension().string();
    if (f.filename() == "provenance.json") {
      provenance = f;
    } else if (ext == ".json") {
      jsons.push_back(f);
    } else if (ext == ".svg") {
      svgs.push_back(f);
    } else if (ext == ".csv") {
      csvs.push_back(f);
    }
  }
  // summary.json first, then the other results in name order.
  std::stable_partition(jsons.begin(), jsons.end(), [](const fs::path& p) { return p.filename() == "summary.json"; });
  if (jsons.empty() && svgs.empty())
    throw InputError(outdir.string(), "holds no result (no .json or .svg file): not an output folder of irme");

  ojson prov = provenance.empty() ? ojson() : read_ordered_json(provenance);
  std::vector<std::pair<fs::path, ojson>> results;
  for (const auto& j : jsons) results.emplace_back(j, read_ordered_json(j));

  const ojson inputs = prov.is_object() && prov.contains("inputs") ? prov["inputs"] : ojson();
  std::string project;
  if (inputs.is_object() && inputs.contains("project") && inputs["project"].is_string()) project = inputs["project"];
  for (const auto& [p, j] : results)
    if (project.empty() && j.is_object() && j.contains("project") && j["project"].is_string()) project = j["project"];
  std::string command;
  if (prov.is_object() && prov.contains("arguments") && prov["arguments"].is_array() && prov["arguments"].size() > 1)
    command = prov["arguments"][1].get<std::string>();
  const std::string title = (project.empty() ? outdir.filename().string() : project) +
                            (command.empty() ? std::string() : " — irme " + command);

  // Status: the results' "usable" flags.
  bool any_status = false, usable = true;
  std::string message;
  for (const auto& [p, j] : results)
    if (j.is_object() && j.contains("usable") && j["usable"].is_boolean()) {
      any_status = true;
      usable = usable && j["usable"].get<bool>();
      if (j.contains("message") && j["message"].is_string()) message = j["message"];
    }

  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<meta name=\"generator\" content=\"irme " + esc(irme_version()) + "\">\n";
  h += "<title>" + esc(title) + "</title>\n<style>" + std::string(kStyle) + "</style>\n</head>\n<body>\n";
  h += "<header><h1>" + esc(title) + "</h1><p class=\"meta\">";
  if (any_status)
    h += std::string("<span class=\"status") + (usable ? "" : " bad") + "\">" + (usable ? "usable" : "not usable") +
         "</span> " + esc(message) + " · ";
  h += "output folder <code>" + esc(outdir.generic_string()) + "</code>";
  if (prov.is_object() && prov.contains("date_utc")) h += " · " + scalar(prov["date_utc"]);
  h += "</p><nav><ul>";
  if (inputs.is_object()) h += "<li><a href=\"#inputs\">Inputs</a></li>";
  h += "<li><a href=\"#results\">Results</a></li>";
  if (!svgs.empty()) h += "<li><a href=\"#plots\">Plots</a></li>";
  if (!csvs.empty()) h += "<li><a href=\"#tables\">Tables</a></li>";
  h += "<li><a href=\"#provenance\">Provenance</a></li></ul></nav></header>\n<main>\n";

  if (inputs.is_object()) {
    h += "<section id=\"inputs\"><h2>Inputs</h2>";
    ojson scalars = ojson::object();
    for (auto it = inputs.begin(); it != inputs.end(); ++it)
      if (it->is_primitive()) scalars[it.key()] = *it;
    if (!scalars.empty()) h += key_value_table(scalars, 0);
    for (auto it = inputs.begin(); it != inputs.end(); ++it)
      if (!it->is_primitive()) h += "<h3>" + label(it.key()) + "</h3>" + value_html(*it, 0);
    h += "</section>\n";
  }

  h += "<section id=\"results\"><h2>Results</h2>";
  for (const auto& [p, j] : results) h += "<h3>" + esc(p.filename().string()) + "</h3>" + document_html(j);
  if (results.empty()) h += "<p>No result summary in this folder.</p>";
  h += "</section>\n";

  if (!svgs.empty()) {
    h += "<section id=\"plots\"><h2>Plots</h2><div class=\"plots\">";
    int k = 0;
    for (const auto& s : svgs) {
      const std::string svg = io::read_text_file(s);
      if (const std::string why = svg_problem(svg); !why.empty()) {
        h += "<figure class=\"plot\" id=\"plot-" + esc(s.stem().string()) + "\"><p class=\"note\">Not shown: it holds " + esc(why) +
             ", which is not part of a plain drawing (this page carries no scripts or outside resources).</p><figcaption>" +
             esc(s.filename().string()) + "</figcaption></figure>\n";
        continue;
      }
      // A plot much wider than high (several panels side by side) takes the whole row.
      const double w = svg_size(svg, "width"), ht = svg_size(svg, "height");
      const bool wide = w > 0 && ht > 0 && w > 1.6 * ht;
      h += std::string("<figure class=\"plot") + (wide ? " wide" : "") + "\" id=\"plot-" + esc(s.stem().string()) + "\">" +
           inline_svg(svg, fmt::format("p{}-", k++)) + "<figcaption>" + esc(s.filename().string()) +
           "</figcaption></figure>\n";
    }
    h += "</div></section>\n";
  }

  if (!csvs.empty()) {
    h += "<section id=\"tables\"><h2>Tables</h2>";
    for (const auto& c : csvs) {
      const auto name = c.filename().string();
      const auto t = io::read_csv(c);
      h += "<h3>" + esc(name) + "</h3>";
      if (name == "history.csv") {
        h += history_html(t);
      } else if (t.find_column("repetitions") && t.find_column("deflection_m")) {
        h += deflections_html(t);
      } else {
        h += fmt::format("<p>{} rows, columns: {}.</p>", t.rows.size(), esc([&] {
                           std::string s;
                           for (const auto& x : t.header) s += (s.empty() ? "" : ", ") + x;
                           return s;
                         }()));
      }
    }
    h += "</section>\n";
  }

  h += "<section id=\"provenance\"><h2>Provenance</h2>";
  if (prov.is_object()) {
    ojson top = ojson::object();
    for (const char* k : {"irme_version", "command", "date_utc", "working_directory"})
      if (prov.contains(k)) top[k] = prov[k];
    h += key_value_table(top, 0);
    if (prov.contains("input_files") && prov["input_files"].is_array()) {
      h += "<h3>Input files</h3><div class=\"table-wrap\"><table><thead><tr><th>file</th><th>bytes</th><th>SHA-256</th>"
           "</tr></thead><tbody>";
      for (const auto& f : prov["input_files"])
        h += "<tr><td><code>" + scalar(f.value("path", ojson())) + "</code></td><td class=\"num\">" +
             scalar(f.value("bytes", ojson())) + "</td><td class=\"hash\">" + scalar(f.value("sha256", ojson())) +
             "</td></tr>";
      h += "</tbody></table></div>";
    }
  } else {
    h += "<p>This folder has no provenance.json (written by irme 0.1 and later for simulate, calibrate and design).</p>";
  }
  h += "<h3>Files in the folder</h3><div class=\"table-wrap\"><table><thead><tr><th>file</th><th>bytes</th></tr></thead><tbody>";
  for (const auto& f : files) {
    if (f.extension() == ".html") continue;  // reports of the folder (this one included) are not results
    h += "<tr><td><code>" + esc(f.filename().string()) + "</code></td><td class=\"num\">" +
         fmt::format("{}", fs::file_size(f, ec)) + "</td></tr>";
  }
  h += "</tbody></table></div></section>\n</main>\n";
  h += "<footer><p>Report written by irme " + esc(irme_version()) +
       " (irme report). Self-contained: no scripts, fonts or network resources.</p></footer>\n</body>\n</html>\n";
  return h;
}

bool report_reads(const fs::path& file) {
  const auto ext = file.extension().string();
  return ext == ".json" || ext == ".svg" || ext == ".csv";
}

void write_html_report(const fs::path& outdir, const fs::path& html_path) {
  std::error_code ec;
  if (fs::is_directory(html_path, ec)) throw InputError(html_path.string(), "is a directory; give a file name for the report");
  std::vector<fs::path> read;
  for (const auto& e : fs::directory_iterator(outdir, ec))
    if (report_reads(e.path())) read.push_back(e.path());
  io::ensure_not_input(html_path, read);
  const std::string html = html_report(outdir);
  io::write_file_atomically(html_path, html);
}

}  // namespace irme::report
