// irme temperatures — hourly pavement temperatures from weather (docs/climate.md).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "irme/climate/climate.hpp"
#include "irme/core/error.hpp"
#include "irme/core/units.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/report/svg_plot.hpp"
#include "irme/simulate/project.hpp"

namespace {

namespace climate = irme::climate;

struct TemperaturesOptions {
  std::string project;
  std::string output;
  std::string depths;
  int years = 1;
  std::vector<std::string> sets;
  std::string plot;
  bool quiet = false;
};

std::vector<double> parse_depths(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const double z = irme::parse_quantity(item, irme::Dimension::length_m, "--depths");
    if (!(z >= 0.0)) throw irme::InputError("--depths", "a depth must be >= 0, got \"" + item + "\"");
    if (std::find(out.begin(), out.end(), z) != out.end())
      throw irme::InputError("--depths", "the depth \"" + item + "\" is given twice");
    out.push_back(z);
    start = comma + 1;
  }
  return out;
}

std::string depth_label(double z) { return fmt::format("{:g} mm", z * 1e3); }

// Monthly minimum / mean / maximum at each depth, and the hottest week (by mean surface
// temperature over 7 days starting at a midnight) hour by hour.
std::string temperature_plot(const climate::TemperatureHistory& h, const std::string& title) {
  namespace report = irme::report;
  const std::size_t nd = h.depths_m().size();
  std::vector<std::vector<double>> lo(nd, std::vector<double>(12, std::numeric_limits<double>::infinity())),
      hi(nd, std::vector<double>(12, -std::numeric_limits<double>::infinity())), sum(nd, std::vector<double>(12, 0.0));
  std::vector<double> count(12, 0.0);
  for (std::size_t t = 0; t < h.hours(); ++t) {
    const int m = h.calendar(t).month - 1;
    count[m] += 1.0;
    for (std::size_t d = 0; d < nd; ++d) {
      const double T = h.at(t, d);
      lo[d][m] = std::min(lo[d][m], T);
      hi[d][m] = std::max(hi[d][m], T);
      sum[d][m] += T;
    }
  }
  report::Plot monthly;
  monthly.title = "Monthly minimum, mean and maximum";
  monthly.x_label = "month";
  monthly.y_label = "temperature (C)";
  monthly.x_min = 0.5;
  monthly.x_max = 12.5;
  std::vector<double> months;
  for (int m = 1; m <= 12; ++m) months.push_back(m);
  for (std::size_t d = 0; d < nd; ++d) {
    std::vector<double> mean(12);
    for (int m = 0; m < 12; ++m) mean[m] = count[m] > 0 ? sum[d][m] / count[m] : std::nan("");
    const int c = static_cast<int>(d);
    monthly.series.emplace_back(depth_label(h.depths_m()[d]), months, mean, report::SeriesStyle::line_and_markers, c);
    monthly.series.emplace_back("", months, lo[d], report::SeriesStyle::dashed_line, c);
    monthly.series.emplace_back("", months, hi[d], report::SeriesStyle::dashed_line, c);
  }
  // Hottest week.
  std::size_t best = 0;
  double best_sum = -std::numeric_limits<double>::infinity();
  const std::size_t week = 7 * 24;
  if (h.hours() >= week) {
    double s = 0.0;
    for (std::size_t t = 0; t < week; ++t) s += h.at(t, 0);
    for (std::size_t start = 0;; start += 24) {
      if (s > best_sum) {
        best_sum = s;
        best = start;
      }
      if (start + 24 + week > h.hours()) break;
      for (std::size_t t = start; t < start + 24; ++t) s += h.at(t + week, 0) - h.at(t, 0);
    }
  }
  const std::size_t len = std::min(week, h.hours());
  const auto first = h.calendar(best);
  report::Plot hot;
  hot.title = fmt::format("Hottest week from {:02d}-{:02d} (hour {})", first.month, first.day, best);
  hot.x_label = "day of the week";
  hot.y_label = "temperature (C)";
  for (std::size_t d = 0; d < nd; ++d) {
    std::vector<double> x, y;
    for (std::size_t t = 0; t < len; ++t) {
      x.push_back(double(t + 1) / 24.0);
      y.push_back(h.at(best + t, d));
    }
    hot.series.emplace_back(depth_label(h.depths_m()[d]), x, y, report::SeriesStyle::line, static_cast<int>(d));
  }
  return report::render_svg_panels({monthly, hot}, 2, title);
}

void run_temperatures(const TemperaturesOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  irme::io::json doc = irme::io::read_json_file(o.project);
  irme::simulate::apply_overrides(doc, o.sets);
  irme::io::require_object(doc, "");
  std::filesystem::path dir = std::filesystem::path(o.project).parent_path();
  if (dir.empty()) dir = ".";
  if (!doc.contains("layers")) throw irme::InputError("/layers", "missing required field");
  const auto layers = climate::read_thermal_layers(doc["layers"], "/layers");
  if (!doc.contains("climate")) throw irme::InputError("/climate", "missing required field");
  const auto spec = climate::read_climate(doc["climate"], dir, "/climate");

  std::vector<double> depths;
  if (!o.depths.empty()) {
    depths = parse_depths(o.depths);
  } else {
    std::vector<std::size_t> asphalt;
    for (std::size_t i = 0; i < layers.size(); ++i)
      if (layers[i].material == climate::LayerMaterial::asphalt) asphalt.push_back(i);
    depths = climate::default_depths(layers, asphalt, spec.deep_depth_m);
  }
  std::vector<std::filesystem::path> inputs{o.project};
  inputs.insert(inputs.end(), spec.input_files.begin(), spec.input_files.end());
  irme::io::ensure_not_input(o.output, inputs);
  if (!o.plot.empty()) irme::io::ensure_not_input(o.plot, inputs);
  if (!o.plot.empty() && std::filesystem::absolute(o.plot) == std::filesystem::absolute(o.output))
    throw irme::InputError("--plot", "the plot and the table must be different files");

  const auto history = climate::compute_temperatures(layers, spec, o.years, depths);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string csv = "hour,month,day,hour_ending,depth_m,temperature_C\n";
  const std::size_t nd = history.depths_m().size();
  csv.reserve(csv.size() + history.hours() * nd * 40);
  std::vector<std::string> zs;
  for (double z : history.depths_m()) zs.push_back(irme::io::format_number(z));
  char buf[96];
  for (std::size_t t = 0; t < history.hours(); ++t) {
    const auto c = history.calendar(t);
    for (std::size_t d = 0; d < nd; ++d) {
      const int n = std::snprintf(buf, sizeof buf, "%zu,%d,%d,%d,%s,%.10g\n", t, c.month, c.day, c.hour_ending,
                                  zs[d].c_str(), history.at(t, d));
      csv.append(buf, static_cast<std::size_t>(n));
    }
  }
  irme::io::write_file_atomically(o.output, csv);
  if (!o.plot.empty()) {
    const std::string name =
        doc.contains("name") && doc["name"].is_string() ? doc["name"].get<std::string>() : o.project;
    irme::io::write_file_atomically(o.plot, temperature_plot(history, "Pavement temperatures: " + name));
  }
  if (!o.quiet)
    fmt::print(stderr, "temperatures: {} year(s), {} hours x {} depths in {:.2f} s; wrote {}{}\n", o.years,
               history.hours(), nd, seconds, o.output, o.plot.empty() ? "" : " and " + o.plot);
}

const irme::cli::CommandRegistrar registrar(60, [](CLI::App& app) {
  auto opts = std::make_shared<TemperaturesOptions>();
  auto* cmd =
      app.add_subcommand("temperatures", "Hourly pavement temperatures from weather (energy balance + conduction).");
  cmd->footer(
      "Reads the project's layers (name, thickness, type, thermal) and its \"climate\" object: an hourly\n"
      "weather file (TMY3 columns) through the surface energy balance\n"
      "  q = a*G + eps*(L_down - sigma*Ts^4) + h_c*(Ta - Ts),  h_c = 5.6 + 4.0*U\n"
      "into 1-D conduction through the layers down to deep_depth (default 4 m, held at the mean air\n"
      "temperature), after spin_up_years (default 1) of spin-up; or surface temperatures, or a table of\n"
      "temperatures at depth used as is. Model, numerics, convergence and file keys: docs/climate.md.\n\n"
      "Writes TEMPS.csv with columns hour,month,day,hour_ending,depth_m,temperature_C (long format, 10\n"
      "significant digits); hour counts from 0 at the first reported hour (the weather file's first\n"
      "row) and the value is the temperature at the END of that hour. --plot writes an SVG with the\n"
      "monthly minimum/mean/maximum at each depth and the hottest week hour by hour.\n"
      "Exit 2 for bad input (nothing written), 3 if the surface energy balance fails.\n\n"
      "Example:\n"
      "  irme temperatures examples/climate-sacramento/project.json -o temps.csv --plot temps.svg\n"
      "  irme temperatures project.json -o t.csv --depths \"0,21 mm,0.105\" --years 3 --set /climate/absorptivity=0.9");
  cmd->add_option("project", opts->project, "Project file (JSON with layers and climate; docs/climate.md)")->required();
  cmd->add_option("-o,--output", opts->output, "Output CSV file")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--depths", opts->depths,
                  "Comma-separated depths, lengths with optional units (\"0,21 mm,0.05\"); default: the surface, one "
                  "third of each asphalt layer and every layer boundary");
  cmd->add_option("--years", opts->years, "Reported years (default 1), after the spin-up");
  cmd->add_option("--set", opts->sets,
                  "Override a project value: /json/pointer=value (value parsed as JSON, else a string); repeatable")
      ->expected(1)
      ->take_all();
  cmd->add_option("--plot", opts->plot, "Also write an SVG plot")->check(irme::cli::kOutputPath);
  cmd->add_flag("-q,--quiet", opts->quiet, "No summary line on stderr");
  cmd->callback([opts] {
    try {
      run_temperatures(*opts);
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const irme::InputError*>(&e)) throw;
      fmt::print(stderr, "error: {}\n", e.what());
      irme::cli::set_exit_code(3);
    }
  });
});

}  // namespace
