// irme calibrate — fit the shift factor φ (or other project values) to measured MDD deflections.
#include <cmath>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/json_input.hpp"
#include "irme/io/json_output.hpp"
#include "irme/simulate/calibration.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"
#include "irme/simulate/run_project.hpp"
#include "run_outputs.hpp"

namespace {

struct CalibrateOptions {
  std::string project;
  std::string measured;
  std::string output;
  std::vector<std::string> parameters;
  std::vector<std::string> sets;
  int max_iterations = 50;
  std::string report;
};

void run_calibrate(const CalibrateOptions& o) {
  using namespace irme::simulate;
  const auto t0 = std::chrono::steady_clock::now();
  auto doc = irme::io::read_json_file(o.project);
  apply_overrides(doc, o.sets);
  auto dir = std::filesystem::path(o.project).parent_path();
  if (dir.empty()) dir = ".";
  std::vector<std::string> measured_locations;
  const auto measured = read_deflections_csv(o.measured, &measured_locations);
  {
    const Project p = parse_project(doc, dir);  // validates, and lists the inputs
    auto inputs = p.input_files;
    inputs.push_back(o.project);
    inputs.push_back(o.measured);
    const std::vector<std::string> names = {"calibration.json", "deflections.csv", "calibration.svg", "provenance.json"};
    irme::cli::check_output_folder(o.output, names, inputs, "calibrate");  // before the fit, not after
    irme::cli::check_report_option(o.report, inputs, o.output, names);
  }
  CalibrationOptions co;
  if (!o.parameters.empty()) co.parameters = o.parameters;
  co.max_iterations = o.max_iterations;
  co.measured_locations = measured_locations;
  // The header line waits for the first simulation, after calibrate() has checked the input, so
  // that a bad input prints nothing but its "error: ..." line.
  co.progress = [t0, n_parameters = co.parameters.size(), n_rows = measured.size()](int n, double rmse) {
    if (n == 1) fmt::print(stderr, "calibrate: fitting {} parameter(s) to {} measured rows\n", n_parameters, n_rows);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print(stderr, "calibrate: simulation {}, rmse(log10) {:.5g}, {:.1f} s\n", n, rmse, sec);
  };
  const auto s = calibrate(doc, dir, measured, co);
  const Project p = parse_project(doc, dir);
  std::vector<irme::io::OutputFile> files;
  auto j = calibration_json(s);
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  files.push_back({"calibration.json", irme::io::json_text(j)});
  files.push_back({"deflections.csv", deflections_csv(s.calculated)});
  files.push_back({"calibration.svg", deflection_plot(p, s.curves, measured)});
  {
    auto inputs = p.input_files;
    inputs.insert(inputs.begin(), o.project);
    inputs.push_back(o.measured);
    files.push_back(irme::cli::provenance_output(inputs, project_inputs_json(p)));
  }
  irme::io::write_files_atomically(o.output, files);
  irme::cli::write_report_option(o.report, o.output);
  for (const auto& cp : s.parameters)
    fmt::print(stderr, "calibrate: {} = {:.6g} (standard error {}; start {:.6g})\n", cp.pointer, cp.value,
               std::isfinite(cp.standard_error) ? fmt::format("{:.3g}", cp.standard_error) : std::string("n/a"),
               cp.initial);
  fmt::print(stderr, "calibrate: rmse(log10) = {:.4g} over {} residuals, {} simulations; wrote {}/\n", s.rmse_log10, s.n,
             s.simulations, o.output);
  if (!s.usable) {
    fmt::print(stderr, "calibrate: fit not usable: {}\n", s.message);
    irme::cli::set_exit_code(3);
  }
}

const irme::cli::CommandRegistrar registrar(60, [](CLI::App& app) {
  auto opts = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand("calibrate", "Fit the shift factor (or other project values) to measured MDD deflections.");
  cmd->footer(
      "Minimises the sum of squared log10(calculated/measured) deflections over the measured rows\n"
      "(Ceres Levenberg-Marquardt, numeric derivatives; each evaluation is one full simulation).\n"
      "Positive parameters are fitted as their logarithm. The project is parsed once; each trial\n"
      "sets the values in the parsed project, with the project file's checks for those fields.\n"
      "Calculated values are at each row's\n"
      "repetitions (interpolated between hour boundaries), load and depth, at the measurement speed,\n"
      "relative to the anchor. Method: docs/calibration.md.\n\n"
      "MEASURED.csv columns: repetitions,load_kN,station,depth_m,deflection_m (positive down; rows\n"
      "with deflection <= 0 are skipped). Writes OUTDIR/calibration.json\n"
      "({\"parameters\": {\"/shift_factor\": {\"value\", \"standard_error\"}}, \"rmse_log10\", \"n\"}),\n"
      "deflections.csv (calculated at the measured rows), calibration.svg (measured markers,\n"
      "calculated lines per depth) and provenance.json (docs/report.md). Exit 2 for bad input, 3 if the fit is not usable.\n\n"
      "Example:\n"
      "  irme calibrate examples/hvs-section/project.json --measured mdd.csv -o out/cal\n"
      "  irme calibrate project.json --measured mdd.csv -o out/cal2 --parameter /shift_factor \\\n"
      "       --parameter /layers/4/E0 --set /layers/4/E0=70e6");
  cmd->add_option("project", opts->project, "Project file (JSON, docs/project-file.md)")->required();
  cmd->add_option("--measured", opts->measured, "Measured deflections (CSV)")->required();
  cmd->add_option("-o,--output", opts->output, "Output directory (created if missing)")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--parameter", opts->parameters,
                  "JSON pointer of a real-valued project value to fit (repeatable; default /shift_factor; "
                  "docs/calibration.md lists the values that can be fitted)")
      ->expected(1)
      ->take_all();
  cmd->add_option("--set", opts->sets, "Override a project value first: /json/pointer=value (repeatable)")
      ->expected(1)
      ->take_all();
  cmd->add_option("--max-iterations", opts->max_iterations, "Levenberg-Marquardt iterations (default 50)")
      ->check(CLI::Range(1, 1000));
  irme::cli::add_report_option(cmd, opts->report);
  cmd->callback([opts] { run_calibrate(*opts); });
});

}  // namespace
