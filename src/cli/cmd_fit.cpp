// irme fit — identify material parameters from 4PB laboratory tests:
//   irme fit master-curve SWEEP.csv  -o MATERIAL.json   (delta, alpha, beta, gamma, aT)
//   irme fit fatigue FATIGUE.csv --material MATERIAL.json -o OUT.json   (A, beta, alpha0, ...)
// The library does the work (irme/identify); this file parses options and writes outputs.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/identify/fatigue_fit.hpp"
#include "irme/identify/fit_plots.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/identify/master_curve_fit.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_output.hpp"
#include "irme/materials/material_file.hpp"
#include "irme/report/svg_plot.hpp"

namespace {

// A converged fit can still be unusable (the data do not determine the parameters).
std::string failure(const std::string& termination) {
  return termination == "CONVERGENCE" ? "is not usable" : "did not converge";
}

// R² is undefined (NaN in the statistics, null in the JSON) when the data have no spread.
std::string r2_text(double r2) {
  return std::isfinite(r2) ? fmt::format("{:.6f}", r2) : std::string("undefined (the data have no spread)");
}

namespace fs = std::filesystem;
using irme::InputError;

struct CommonOptions {
  std::string input;
  std::string output;
  std::string plot;
  std::vector<std::string> columns;
  std::vector<std::string> where;
  int max_iterations = 200;
};

struct MasterCurveCliOptions : CommonOptions {
  double A = 9.6307;
  double VTS = -3.5047;
  double reference_temperature_C = 20.0;
  std::string loading_time = "1/(2*pi*f)";
  std::string name;
};

struct FatigueCliOptions : CommonOptions {
  std::string material;
  double cutoff = 0.3;
  double initial_cycle = 50;
  std::string free;
};

irme::identify::LabCsvOptions lab_options(const CommonOptions& o) {
  irme::identify::LabCsvOptions lab;
  for (const auto& c : o.columns) {
    auto [name, header] = irme::io::parse_assignment(c, "--column");
    if (lab.columns.count(name)) throw InputError("--column", "column '" + name + "' mapped twice");
    lab.columns[name] = header;
  }
  for (const auto& w : o.where) lab.where.push_back(irme::io::parse_assignment(w, "--where"));
  return lab;
}

void check_outputs(const CommonOptions& o, const std::vector<fs::path>& inputs) {
  // Before the fit: a directory cannot be replaced by a file (found only after the work was done,
  // and after the plot had been written).
  for (const auto& [option, file] : {std::pair<const char*, const std::string*>{"-o", &o.output}, {"--plot", &o.plot}}) {
    std::error_code ec;
    if (!file->empty() && fs::is_directory(*file, ec)) {
      throw InputError(option, "'" + *file + "' is a directory; give a file name");
    }
  }
  irme::io::ensure_not_input(o.output, inputs);
  if (o.output != "-") irme::io::check_output_target(o.output);
  if (!o.plot.empty()) {
    if (o.plot == "-") throw InputError("--plot", "give a file name (\"-\", standard output, is only for -o)");
    irme::io::ensure_not_input(o.plot, inputs);
    irme::io::check_output_target(o.plot);
    if (fs::weakly_canonical(o.plot) == fs::weakly_canonical(o.output)) {
      throw InputError("--plot", "the plot and the material file (-o) are the same file: " + o.plot);
    }
  }
}

std::string format_se(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("n/a"); }

void print_parameters(FILE* report, const irme::identify::FitStatistics& st) {
  for (const auto& p : st.parameters) {
    fmt::print(report, "  {:<7} = {:>12.6g}  (standard error {}){}\n", p.name, p.value, format_se(p.standard_error),
               p.at_bound ? "  AT BOUND" : "");
  }
}

// The material file and the plot: both or neither. With -o - the plot file is written first,
// then the material file to standard output.
void write_results(const std::vector<irme::io::OutputFile>& files) {
  if (files.front().name == "-") {
    if (files.size() > 1) irme::io::write_files_atomically("", {files.begin() + 1, files.end()});
    irme::io::write_stdout(files.front().content);
  } else {
    irme::io::write_files_atomically("", files);
  }
}

void run_master_curve(const MasterCurveCliOptions& o) {
  irme::identify::MasterCurveFitOptions fo;
  fo.A = o.A;
  fo.VTS = o.VTS;
  fo.reference_temperature_C = o.reference_temperature_C;
  if (o.loading_time == "1/(2*pi*f)") {
    fo.loading_time = irme::materials::LoadingTimeConvention::inverse_angular_frequency;
  } else if (o.loading_time == "1/f") {
    fo.loading_time = irme::materials::LoadingTimeConvention::inverse_frequency;
  } else {
    throw InputError("--loading-time", "expected \"1/(2*pi*f)\" or \"1/f\", got \"" + o.loading_time + "\"");
  }
  fo.max_iterations = o.max_iterations;
  fo.validate();
  check_outputs(o, {o.input});
  const auto sweep = irme::identify::read_frequency_sweep(o.input, lab_options(o));
  const auto fit = irme::identify::fit_master_curve(sweep, fo);

  const auto& st = fit.statistics;
  // With -o - the material file is standard output; the report goes to standard error.
  FILE* report = o.output == "-" ? stderr : stdout;
  fmt::print(report, "master curve fit of {} ({} points, loading time {}, A = {:g}, VTS = {:g}, reference {:g} °C)\n",
             o.input, st.n, o.loading_time, fo.A, fo.VTS, fo.reference_temperature_C);
  fmt::print(report, "  termination {} after {} iterations ({} of {} starts converged)\n", fit.termination, fit.iterations,
             fit.starts_converged, fit.starts);
  print_parameters(report, st);
  fmt::print(report, "  rmse(log10 E) = {:.4g}, R² = {}, s = {:.4g}\n", st.rmse, r2_text(st.r2), st.residual_standard_error);
  if (!fit.usable) {
    fmt::print(stderr, "error: the master-curve fit {}: {}; no output written\n", failure(fit.termination), fit.message);
    irme::cli::set_exit_code(3);
    return;
  }
  irme::materials::AsphaltMaterial m;
  m.name = o.name.empty() ? fs::path(o.output == "-" ? o.input : o.output).stem().string() : o.name;
  m.master_curve = fit.curve;
  m.fit = fit.to_json();
  m.fit["source"] = o.input;
  std::vector<irme::io::OutputFile> files{{o.output, irme::io::json_text(irme::materials::material_to_json(m))}};
  if (!o.plot.empty()) {
    const auto plot = irme::identify::master_curve_plot(fit.curve, sweep, "Master curve: " + m.name);
    files.push_back({o.plot, irme::report::render_svg(plot)});
  }
  write_results(files);
  fmt::print(report, "wrote {}{}\n", o.output == "-" ? std::string("standard output") : o.output, o.plot.empty() ? "" : " and " + o.plot);
}

void run_fatigue(const FatigueCliOptions& o) {
  irme::identify::FatigueFitOptions fo;
  fo.stiffness_ratio_cutoff = o.cutoff;
  fo.initial_cycle = o.initial_cycle;
  fo.max_iterations = o.max_iterations;
  if (!o.free.empty()) irme::identify::parse_free_parameters(o.free, fo);
  fo.validate();
  check_outputs(o, {o.input, o.material});
  auto material = irme::materials::read_material_file(o.material);
  const auto data = irme::identify::read_fatigue_data(o.input, lab_options(o));
  const auto fit = irme::identify::fit_fatigue(data, material.master_curve, fo);

  const auto& st = fit.statistics;
  // With -o - the material file is standard output; the report goes to standard error.
  FILE* report = o.output == "-" ? stderr : stdout;
  fmt::print(report, "fatigue fit of {} ({} beams, {} points with E/Ei >= {:g}; master curve of '{}')\n", o.input,
             fit.beams.size(), st.n, fo.stiffness_ratio_cutoff, material.name);
  fmt::print(report, "  termination {} after {} iterations ({} of {} starts converged)\n", fit.termination, fit.iterations,
             fit.starts_converged, fit.starts);
  print_parameters(report, st);
  fmt::print(report, "  rmse(E/Ei) = {:.4g}, R² = {}\n", st.rmse, r2_text(st.r2));
  fmt::print(report, "  {:<10} {:>7} {:>8} {:>8} {:>6} {:>14} {:>14}\n", "specimen", "T (°C)", "f (Hz)", "µε", "points",
             "Nf50 measured", "Nf50 fitted");
  for (const auto& b : fit.beams) {
    fmt::print(report, "  {:<10} {:>7g} {:>8g} {:>8g} {:>6} {:>14} {:>14.6g}\n", b.specimen, b.temperature_C,
               b.frequency_Hz, b.strain_microstrain, b.points_used,
               b.measured_cycles_to_half_stiffness ? fmt::format("{:.6g}", *b.measured_cycles_to_half_stiffness)
                                                   : std::string("not reached"),
               b.fitted_cycles_to_half_stiffness);
  }
  for (const auto& w : fit.warnings) fmt::print(stderr, "warning: {}\n", w);
  if (!fit.usable) {
    fmt::print(stderr, "error: the fatigue fit {}: {}; no output written\n", failure(fit.termination), fit.message);
    irme::cli::set_exit_code(3);
    return;
  }
  nlohmann::json fit_json = fit.to_json();
  fit_json["source"] = o.input;
  fit_json["material"] = o.material;
  if (!material.fit.is_null()) fit_json["master_curve"] = material.fit;
  material.fatigue = fit.fatigue;
  material.fit = fit_json;
  std::vector<irme::io::OutputFile> files{{o.output, irme::io::json_text(irme::materials::material_to_json(material))}};
  if (!o.plot.empty()) {
    const auto plot = irme::identify::fatigue_plot(fit, "4PB fatigue: " + material.name);
    files.push_back({o.plot, irme::report::render_svg(plot)});
  }
  write_results(files);
  fmt::print(report, "wrote {}{}\n", o.output == "-" ? std::string("standard output") : o.output, o.plot.empty() ? "" : " and " + o.plot);
}

void add_common(CLI::App* cmd, CommonOptions& o, const std::string& input_help) {
  cmd->add_option("input", o.input, input_help)->required();
  cmd->add_option("-o,--output", o.output, "Material file to write (JSON, docs/materials.md; \"-\": standard output)")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--plot", o.plot, "Also write the fit plot (SVG) to this file")->check(irme::cli::kOutputPath);
  cmd->add_option("--column", o.columns,
                  "NAME=HEADER: read canonical column NAME (e.g. modulus_Pa, frequency_Hz) from header HEADER; "
                  "repeatable")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--where", o.where, "HEADER=VALUE: use only rows whose HEADER cell equals VALUE; repeatable")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--max-iterations", o.max_iterations, "Levenberg-Marquardt iterations per start (default 200)");
}

const irme::cli::CommandRegistrar registrar(40, [](CLI::App& app) {
  auto* fit = app.add_subcommand("fit", "Identify material parameters from 4PB laboratory tests (docs/identification.md).");
  fit->require_subcommand(1);
  fit->footer(
      "First the master curve (seed paper Eqs 1-3) from a frequency sweep, then the fatigue model\n"
      "(Eqs 4-6) from constant-strain beam tests with that master curve.\n"
      "Exit status: 0 success, 2 bad input, 3 fit did not converge or the data do not determine the\n"
      "parameters (nothing written).");

  auto mo = std::make_shared<MasterCurveCliOptions>();
  auto* mc = fit->add_subcommand("master-curve", "Fit delta, alpha, beta, gamma, aT to a frequency sweep.");
  add_common(mc, *mo,
             "Frequency sweep CSV: temperature_C, frequency_Hz, modulus_MPa [, specimen] (docs/lab-csv.md; "
             "also temperature_F, angular_frequency_rad_s, modulus in _Pa/_kPa/_GPa/_psi/_ksi)");
  mc->add_option("--A", mo->A, "Binder A-VTS intercept, T in kelvin (default 9.6307, seed paper Table 2)");
  mc->add_option("--VTS", mo->VTS, "Binder A-VTS slope, T in kelvin (default -3.5047)");
  mc->add_option("--reference-temperature", mo->reference_temperature_C,
                 "Reference temperature of the reduced time, degrees C (default 20)");
  mc->add_option("--loading-time", mo->loading_time,
                 "Frequency to loading time: \"1/(2*pi*f)\" (default) or \"1/f\"");
  mc->add_option("--name", mo->name, "Material name (default: the output file's stem)");
  mc->footer(
      "Bounded nonlinear least squares on log10 E (E in MPa), multi-start Levenberg-Marquardt (Ceres):\n"
      "  log10 E = delta + alpha/(1 + exp(beta + gamma*log10 tr)),\n"
      "  log10 tr = log10 lt - aT*(log10 eta(T) - log10 eta(Tref)),  log10 log10 eta(cP) = A + VTS*log10 T(K).\n"
      "A, VTS and Tref are fixed. The output holds the master curve and a \"fit\" block (n, rmse_log10, r2,\n"
      "standard errors, covariance). Sweeps at two or more temperatures and at least 6 points are needed.\n\n"
      "Examples:\n"
      "  irme fit master-curve tests/data/lab/top-lift/frequency_sweep.csv -o top.json --plot top.svg\n"
      "  irme fit master-curve binder.csv --column modulus_Pa=G_star_Pa --where lane=\"Lane 1\" -o b.json");
  mc->callback([mo] { run_master_curve(*mo); });

  auto fo = std::make_shared<FatigueCliOptions>();
  auto* fa = fit->add_subcommand("fatigue", "Fit the fatigue damage model (A, beta, alpha0, ...) to 4PB beam tests.");
  add_common(fa, *fo,
             "Beam fatigue CSV: temperature_C, frequency_Hz, strain_microstrain, cycles, stiffness_MPa "
             "[, specimen] (docs/lab-csv.md)");
  fa->add_option("--material", fo->material,
                 "Material file with the mix's master curve (e.g. from irme fit master-curve)")
      ->required();
  fa->add_option("--stiffness-ratio-cutoff", fo->cutoff,
                 "Ignore points with measured E/Ei below this (default 0.3)");
  fa->add_option("--initial-cycle", fo->initial_cycle,
                 "Measured initial stiffness = median of the stiffnesses logged up to this cycle (default 50)");
  fa->add_option("--free", fo->free,
                 "Also fit these, comma-separated: gamma (else beta/2), delta (else 0), alpha1 (else 0; needs "
                 "beams at two or more temperatures)");
  fa->footer(
      "Each beam (grouped by `specimen`) is simulated with continuous time hardening at its temperature,\n"
      "frequency and strain (phi = 1); the fit compares stiffness ratios E/Ei (model: damaged over intact\n"
      "master-curve modulus; measured: over the beam's initial stiffness). The output is the --material\n"
      "file with a fatigue block and a \"fit\" block (n, rmse, r2, standard errors, covariance, and per\n"
      "beam the measured and fitted cycles to half stiffness). -o may not be the --material file.\n\n"
      "Example:\n"
      "  irme fit fatigue tests/data/lab/top-lift/fatigue.csv --material top.json -o top-fatigue.json");
  fa->callback([fo] { run_fatigue(*fo); });
});

}  // namespace
