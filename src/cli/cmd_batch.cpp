// irme batch — many design runs from a manifest, resumable, on threads or MPI ranks (docs/batch.md).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "command_registry.hpp"
#include "irme/reliability/batch.hpp"
#ifdef IRME_HAVE_MPI
#include "irme/batch_mpi/batch_mpi.hpp"
#endif

namespace {

struct BatchCommandOptions {
  std::string manifest;
  std::string output;
  unsigned threads = 1;
  bool resume = false;
  bool quiet = false;
};

void run_batch_command(const BatchCommandOptions& o) {
  using namespace irme::reliability;
  const Manifest m = read_manifest(o.manifest);
  BatchOptions bo;
  bo.outdir = o.output;
  bo.threads = o.threads;
  bo.resume = o.resume;
  if (!o.quiet) bo.log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
#ifdef IRME_HAVE_MPI
  if (irme::batch_mpi::launched_by_mpi()) {
    if (!o.quiet) bo.log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
    const auto r = irme::batch_mpi::run_batch_mpi(m, bo, run_design_row);
    if (r.summary && !o.quiet) {
      const auto& s = *r.summary;
      fmt::print(stderr, "batch: {} rows ({} ok, {} input-error, {} failed; {} done before); wrote {}/results.csv\n", s.rows,
                 s.ok, s.input_errors, s.failed, s.resumed, o.output);
    }
    return;
  }
#endif
  const BatchSummary s = run_batch(m, bo, run_design_row);
  if (!o.quiet)
    fmt::print(stderr, "batch: {} rows ({} ok, {} input-error, {} failed; {} done before); wrote {}/results.csv\n", s.rows, s.ok,
               s.input_errors, s.failed, s.resumed, o.output);
}

const irme::cli::CommandRegistrar registrar(57, [](CLI::App& app) {
  auto opts = std::make_shared<BatchCommandOptions>();
  auto* cmd = app.add_subcommand("batch", "Run many design projects from a manifest (resumable; threads or MPI ranks).");
  cmd->footer(
      "MANIFEST.csv columns: id,project[,set][,realisations] (docs/batch.md). Each row runs `irme design`\n"
      "on its project (relative to the manifest) with its set items (\"/ptr=value;/ptr=value\") and\n"
      "realisations (0 = deterministic, N = Monte Carlo, empty = the project's setting) and writes\n"
      "OUTDIR/<id>/ (the design outputs). OUTDIR/results.csv: id,status,life_cracking_years,\n"
      "life_rutting_years,final_pwc_percent,final_rut_mm,reliability_at_design_life,message with status\n"
      "ok, input-error or failed; a bad row never stops the others.\n\n"
      "Crash-safe: a row's folder appears whole and the row is recorded as done only then; after an\n"
      "interruption (even kill -9) --resume runs only the rows not done, and results.csv is the same\n"
      "bytes as an uninterrupted run's. Under mpirun (or srun) the rows are shared among the ranks\n"
      "(rank 0 hands them out and gathers the results). Exit 0 when the batch is complete (the rows'\n"
      "statuses are in results.csv), 2 for a bad manifest or command line.\n\n"
      "Example:\n"
      "  irme batch examples/design-grid/manifest.csv -o out/grid --threads 2\n"
      "  irme batch examples/design-grid/manifest.csv -o out/grid --resume\n"
      "  mpirun -n 4 irme batch examples/design-grid/manifest.csv -o out/grid");
  cmd->add_option("manifest", opts->manifest, "Manifest (CSV: id,project[,set][,realisations])")->required();
  cmd->add_option("-o,--output", opts->output, "Output folder (created if missing)")->required()->check(irme::cli::kOutputPath);
  cmd->add_option("--threads", opts->threads, "Rows run at once (default 1; 0 = all cores); results do not depend on it");
  cmd->add_flag("--resume", opts->resume, "Finish an interrupted batch in OUTDIR (same manifest): only the rows not done");
  cmd->add_flag("-q,--quiet", opts->quiet, "No messages on stderr");
  cmd->callback([opts] { run_batch_command(*opts); });
});

}  // namespace
