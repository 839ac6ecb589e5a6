// irme simulate — incremental-recursive simulation of an HVS test (docs/simulation.md).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/simulate/hvs_simulation.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"
#include "irme/simulate/run_project.hpp"
#include "run_outputs.hpp"

namespace {

struct SimulateOptions {
  std::string project;
  std::string output;
  std::vector<std::string> sets;
  bool quiet = false;
  std::string report;
};

void run_simulate(const SimulateOptions& o) {
  using namespace irme::simulate;
  const auto t0 = std::chrono::steady_clock::now();
  const Project project = load_project(o.project, o.sets);
  const std::vector<std::string> names = {"history.csv", "deflections.csv", "summary.json", "deflections.svg",
                                          "moduli.svg",  "damage.svg",      "provenance.json"};
  irme::cli::check_output_folder(o.output, names, project.input_files, "simulate");  // before the run, not after
  irme::cli::check_report_option(o.report, project.input_files, o.output, names);
  const HvsSimulation sim(project);
  MemoryRecorder rec;
  RunOptions ro;
  const auto total = static_cast<long long>(project.hours());
  const long long step = total >= 20 ? total / 20 : 1;
  if (!o.quiet)
    ro.progress = [&](std::int64_t done, std::int64_t n) {
      if (done % step == 0 || done == n) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fmt::print(stderr, "simulate: hour {}/{} ({:.0f}%), {:.1f} s\n", done, n, 100.0 * double(done) / double(n), s);
      }
    };
  const auto summary = sim.run({&rec}, ro);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto files = simulation_outputs(sim, summary, rec, seconds);
  files.push_back(irme::cli::provenance_output(project.input_files, project_inputs_json(project)));
  irme::io::write_files_atomically(o.output, files);
  irme::cli::write_report_option(o.report, o.output, o.quiet);
  if (!summary.usable) {
    fmt::print(stderr, "simulate: stopped: {}\n", summary.message);
    irme::cli::set_exit_code(3);
    return;
  }
  if (!o.quiet) {
    const auto& s = summary.final_state;
    fmt::print(stderr, "simulate: {} hours, {:.0f} repetitions, {:.4g} ESAL in {:.2f} s; wrote {}/\n", summary.hours_done,
               s.repetitions, s.esal, seconds, o.output);
  }
}

const irme::cli::CommandRegistrar registrar(50, [](CLI::App& app) {
  auto opts = std::make_shared<SimulateOptions>();
  auto* cmd = app.add_subcommand("simulate", "Simulate an HVS test hour by hour (incremental-recursive ME).");
  cmd->footer(
      "Each hour: temperatures -> intact and damaged asphalt moduli (master curve at one third of the\n"
      "layer depth, loading time (0.2 m + z)/v) -> interface k from cumulative ESAL -> unbound moduli from\n"
      "the bending stiffness above and the load level -> strains at the bottom of the bonded asphalt for\n"
      "each wander position -> time-hardening damage. Method: docs/simulation.md; schema:\n"
      "docs/project-file.md.\n\n"
      "Writes OUTDIR/history.csv (one row per hour), deflections.csv (repetitions,load_kN,station,\n"
      "depth_m,deflection_m at the measurement loads and speed, relative to the anchor, positive down),\n"
      "summary.json, deflections.svg, moduli.svg, damage.svg and provenance.json (docs/report.md). Exit 2 for bad input, 3 if the run\n"
      "stopped on a numerical failure (the outputs up to that hour are still written).\n\n"
      "Example:\n"
      "  irme simulate examples/hvs-section/project.json -o out/hvs\n"
      "  irme simulate examples/hvs-section/project.json -o out/phi2 --set /shift_factor=2");
  cmd->add_option("project", opts->project, "Project file (JSON, docs/project-file.md)")->required();
  cmd->add_option("-o,--output", opts->output, "Output directory (created if missing)")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--set", opts->sets,
                  "Override a project value: /json/pointer=value (value parsed as JSON, else a string); repeatable")
      ->expected(1)
      ->take_all();
  cmd->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
  irme::cli::add_report_option(cmd, opts->report);
  cmd->callback([opts] { run_simulate(*opts); });
});

}  // namespace
