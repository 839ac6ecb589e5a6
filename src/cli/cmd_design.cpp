// irme design — a pavement's whole life under mixed traffic and climate (docs/design-simulation.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "run_outputs.hpp"
#include "irme/core/error.hpp"
#include "irme/design/design.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/reliability/monte_carlo.hpp"
#include "irme/reliability/outputs.hpp"

namespace {

struct DesignOptions {
  std::string project;
  std::string output;
  std::vector<std::string> sets;
  bool quiet = false;
  bool progress = false;
  bool exact = false;
  std::string report;
  // --realisations and --seed as given, read by the variability block's rules (one rule:
  // reliability::realisations_from_text, seed_from_text) into the two below.
  std::optional<std::string> realisations_text, seed_text;
  std::optional<int> realisations;  // Monte Carlo (docs/reliability.md)
  std::optional<std::uint64_t> seed;
  unsigned threads = 0;
};

// What provenance.json records of the inputs.
nlohmann::ordered_json design_inputs(const DesignOptions& o, const irme::design::DesignProject& project) {
  nlohmann::ordered_json inputs;
  inputs["name"] = project.name;
  inputs["start_date"] = irme::design::format_date(project.time.start);
  inputs["design_life_years"] = project.time.design_life_years;
  inputs["increment_days"] = project.time.increment_days;
  inputs["shift_factor"] = project.shift_factor;
  inputs["exact"] = o.exact || project.numerics.exact;
  return inputs;
}

// The files a run writes into OUTDIR: the design's, a Monte Carlo run's reliability files, and
// provenance.json.
std::vector<std::string> output_names(bool monte_carlo) {
  std::vector<std::string> names = irme::design::kDesignOutputFiles;
  if (monte_carlo)
    names.insert(names.end(), irme::reliability::kReliabilityOutputFiles.begin(), irme::reliability::kReliabilityOutputFiles.end());
  names.push_back("provenance.json");
  return names;
}

// The other mode's files that a run of this mode does not write: removed from OUTDIR with the
// write (unless inputs), so that a deterministic run into the folder of a Monte Carlo run leaves
// no reliability.csv of the old run for `irme report` to show.
std::vector<std::filesystem::path> other_mode_files(const DesignOptions& o, bool monte_carlo,
                                                    const std::vector<std::filesystem::path>& inputs) {
  const auto mine = output_names(monte_carlo);
  std::vector<std::string> other;
  for (const auto& name : output_names(!monte_carlo))
    if (std::find(mine.begin(), mine.end(), name) == mine.end()) other.push_back(name);
  return irme::cli::obsolete_outputs(o.output, other, inputs);
}

// Monte Carlo: N realisations of the project's variability block (docs/reliability.md).
void run_monte_carlo_command(const DesignOptions& o, const irme::reliability::ReliabilityProject& rp, int n) {
  using namespace irme::reliability;
  const auto t0 = std::chrono::steady_clock::now();
  const auto& project = rp.design;
  const auto names = output_names(true);
  irme::cli::check_output_folder(o.output, names, project.input_files, "design");
  irme::cli::check_report_option(o.report, project.input_files, o.output, names);
  MonteCarloOptions mo;
  mo.realisations = n;
  mo.seed = o.seed.value_or(rp.variability->seed);
  mo.threads = o.threads;
  std::mutex print;
  if (o.progress && !o.quiet) {
    const std::size_t step = n >= 20 ? static_cast<std::size_t>(n) / 20 : 1;
    mo.progress = [&, step](std::size_t done, std::size_t total) {
      if (done % step == 0 || done == total) {
        const std::lock_guard<std::mutex> lock(print);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fmt::print(stderr, "design: realisation {}/{}, {:.2f} s\n", done, total, s);
      }
    };
  }
  const MonteCarloResult r = run_monte_carlo(project, *rp.variability, mo);
  auto files = monte_carlo_outputs(project, r);
  files.push_back(irme::cli::provenance_output(project.input_files, design_inputs(o, project)));
  irme::io::write_files_atomically(o.output, files, other_mode_files(o, true, project.input_files));
  irme::cli::write_report_option(o.report, o.output, o.quiet);
  if (!r.usable) {
    fmt::print(stderr, "design: {}\n", r.message);
    irme::cli::set_exit_code(3);
    return;
  }
  if (!o.quiet) {
    const auto& e = r.report.statistics.either;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print(stderr, "design: {} realisations (seed {}): reliability at {} years {:.1f} %, life at 95 % reliability {}; "
                       "{:.2f} s; wrote {}/\n",
               n, mo.seed, project.time.design_life_years, 100.0 * e.reliability_at_design_life,
               e.life_at_95_years ? fmt::format("{:.1f} years", *e.life_at_95_years) : std::string("beyond the design life"), s,
               o.output);
  }
}

void run_design_command(DesignOptions o) {
  using namespace irme::design;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.realisations_text) o.realisations = irme::reliability::realisations_from_text(*o.realisations_text, "--realisations");
  if (o.seed_text) o.seed = irme::reliability::seed_from_text(*o.seed_text, "--seed");
  const auto rp = irme::reliability::read_reliability_project(o.project, o.sets);
  const int n = o.realisations ? *o.realisations : rp.variability ? rp.variability->realisations : 0;
  if (n > 0) {
    if (!rp.variability)
      throw irme::InputError("--realisations", fmt::format("{} realisations asked for, but the project has no \"variability\" "
                                                           "block (nothing would vary; docs/reliability.md)", n));
    run_monte_carlo_command(o, rp, n);
    return;
  }
  const DesignProject& project = rp.design;
  const auto names = output_names(false);
  irme::cli::check_output_folder(o.output, names, project.input_files, "design");
  irme::cli::check_report_option(o.report, project.input_files, o.output, names);
  DesignRunOptions ro;
  ro.exact = o.exact;
  ro.threads = o.threads;
  if (o.progress && !o.quiet) {
    const std::size_t total = project.increments();
    const std::size_t step = total >= 20 ? total / 20 : 1;
    ro.progress = [&, step](std::size_t done, std::size_t n) {
      if (done % step == 0 || done == n) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fmt::print(stderr, "design: increment {}/{} ({:.0f}%), {:.2f} s\n", done, n, 100.0 * double(done) / double(n), s);
      }
    };
  }
  const DesignResult result = run_design(project, ro);
  auto files = design_outputs(project, result);
  files.push_back(irme::cli::provenance_output(project.input_files, design_inputs(o, project)));
  irme::io::write_files_atomically(o.output, files, other_mode_files(o, false, project.input_files));
  irme::cli::write_report_option(o.report, o.output, o.quiet);
  if (!result.usable) {
    fmt::print(stderr, "design: stopped: {}\n", result.message);
    irme::cli::set_exit_code(3);
    return;
  }
  if (!o.quiet) {
    for (const auto& w : result.warnings) fmt::print(stderr, "design: warning: {}\n", w);
    const auto& x = result.increments.back();
    const auto age = [](const std::optional<double>& a) { return a ? fmt::format("{:.1f} years", *a) : std::string("not reached"); };
    fmt::print(stderr, "design: {} increments to {} ({:.1f} years): PWC {:.2f} %, rut {:.2f} mm, {:.3g} ESAL; "
                       "cracking limit {}, rutting limit {}; {} solves in {:.2f} s; wrote {}/\n",
               result.increments.size(), format_date(x.date), x.age_years, x.pwc_percent, x.rut_total_m * 1e3, x.cumulative_esal,
               age(result.failures[0].age_years), age(result.failures[1].age_years), result.solves, result.seconds, o.output);
  }
}

const irme::cli::CommandRegistrar registrar(70, [](CLI::App& app) {
  auto opts = std::make_shared<DesignOptions>();
  auto* cmd = app.add_subcommand("design", "Simulate a pavement's design life under mixed traffic and climate (incremental-recursive ME).");
  cmd->footer(
      "The life runs in increments (30 days by default), each represented by its middle day split into\n"
      "daily periods (5 periods of 4, 4, 5, 5, 6 h from 13:00); time.period_temperatures may instead take\n"
      "each period's mean over every day of the increment, or {\"classes\": C} classes of its days ranked\n"
      "by temperature, run in turn (docs/design-simulation.md \"Time\"). Per period, from the committed state:\n"
      "temperatures -> asphalt moduli (master curve at one third of the layer, loading time (0.2 m + z)/v,\n"
      "damage, aging) -> interface k from cumulative ESAL -> unbound moduli (confinement, load level,\n"
      "seasonal factor) -> strains under every axle group, load bracket and wander position -> fatigue\n"
      "damage (time hardening, shift factor phi), asphalt rutting (MEPDG) and unbound rutting\n"
      "(Tseng-Lytton) by strain hardening -> checks -> commit. Cracking (PWC) from the top layer's damage.\n"
      "Method: docs/design-simulation.md; schema: docs/design-project.md.\n\n"
      "Writes OUTDIR/distress.csv (one row per increment), periods.csv (one row per increment and period),\n"
      "summary.json (inputs, final values, age at each failure criterion or null), distress.svg,\n"
      "moduli.svg, damage.svg, temperatures.svg and provenance.json (docs/report.md). Exit 2 for bad input (nothing written), 3 if the run\n"
      "stopped on a non-finite value (the message says where; the increments before are written).\n\n"
      "Example:\n"
      "  irme design examples/design-sacramento/project.json -o out/sacramento\n"
      "  irme design examples/design-sacramento/project.json -o out/phi2 --set /shift_factor=2\n\n"
      "Monte Carlo (docs/reliability.md): with a \"variability\" block (or --realisations N > 0) the\n"
      "command runs N realisations with random layer thicknesses (normal, truncated to 1 mm .. 100 m) and moduli\n"
      "(lognormal) and writes, besides the outputs of the mean project, reliability.csv (failure\n"
      "probability and 10/50/90 % of PWC and rut per increment), realisations.csv, reliability.svg,\n"
      "bands.svg and summary.json's \"reliability\" object. Same seed, same bytes for any --threads.\n"
      "A deterministic run into a Monte Carlo run's OUTDIR removes those four files of the old run.\n"
      "  irme design project.json -o out/mc --realisations 60 --seed 7 --threads 2");
  cmd->add_option("project", opts->project, "Design project file (JSON, docs/design-project.md)")->required();
  cmd->add_option("-o,--output", opts->output, "Output directory (created if missing)")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--set", opts->sets,
                  "Override a project value: /json/pointer=value (value parsed as JSON, else a string); repeatable")
      ->expected(1)
      ->take_all();
  cmd->add_flag("-q,--quiet", opts->quiet, "No messages on stderr");
  cmd->add_flag("--progress", opts->progress, "Progress on stderr");
  cmd->add_flag("--exact", opts->exact, "Brute force: one layered solve per distinct tyre load and period (no interpolation)");
  irme::cli::add_report_option(cmd, opts->report);
  cmd->add_option("--realisations", opts->realisations_text,
                  "Monte Carlo realisations of the project's variability block, 0 .. 10000000 (default: its \"realisations\", 60; "
                  "0 = the deterministic run)");
  cmd->add_option("--seed", opts->seed_text, "Seed of the random streams, 0 .. 2^64 - 1 (default: the block's \"seed\", 1)");
  cmd->add_option("--threads", opts->threads, "Threads (default 0 = all cores): the realisations of a Monte Carlo run, or a deterministic run's reference solves and axle groups; outputs do not depend on it");
  cmd->callback([opts] { run_design_command(*opts); });
});

}  // namespace
