// irme/reliability/batch.hpp — resumable batches of design runs (docs/batch.md).
//
// A manifest (CSV) has the columns id, project and optionally set and realisations:
//   id            the row's name: OUTDIR/<id>/ holds its outputs ([A-Za-z0-9._-], not "." or "..")
//   project       design project file, relative to the manifest's folder
//   set           "/ptr=value;/ptr=value" applied as `irme design --set` (';' separates items)
//   realisations  0 = deterministic, N > 0 = Monte Carlo with N realisations, empty = the project's
//                 setting (its variability block's "realisations", else deterministic)
// Each row is run on its own: a bad row (missing project, duplicate id, bad set, negative N or CoV,
// any input error) gets status "input-error" and a message, a run that stops gets "failed", and
// neither stops the other rows. OUTDIR/results.csv has one line per row in manifest order:
//   id,status,life_cracking_years,life_rutting_years,final_pwc_percent,final_rut_mm,
//   reliability_at_design_life,message
// Crash safety: a row's outputs are written into OUTDIR/.irme-batch/tmp/ and renamed to
// OUTDIR/<id>/ whole; only then is its results line recorded (OUTDIR/.irme-batch/done/<row>.csv,
// written atomically). `resume` reruns exactly the rows without a record, so that after a kill -9
// the final results.csv is byte-identical to an uninterrupted run's. results.csv is assembled from
// the records when every row is done.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "irme/io/atomic_file.hpp"

namespace irme::reliability {

struct ManifestRow {
  std::size_t line = 0;  // 1-based line in the manifest
  std::string id, project, set, realisations;
};

struct Manifest {
  std::filesystem::path path;
  std::filesystem::path directory;  // project paths are relative to it
  std::string text;                 // the manifest's bytes (a resumed batch must have the same)
  std::vector<ManifestRow> rows;
};

// Reads the manifest. Throws InputError for what concerns the whole file: it cannot be read or
// parsed, a column other than id, project, set, realisations, a missing id or project column, no
// rows. Row problems are the rows' status, not an exception.
Manifest read_manifest(const std::filesystem::path& path);

// The outcome of one row.
struct RowResult {
  std::string status = "ok";  // "ok", "input-error" or "failed"
  std::string message;
  std::optional<double> life_cracking_years, life_rutting_years, final_pwc_percent, final_rut_mm,
      reliability_at_design_life;
  std::vector<io::OutputFile> files;  // OUTDIR/<id>/ (may be empty for an input error)
};

// What runs one valid row (id already checked): the design runner below, or a stand-in in tests.
using RowRunner = std::function<RowResult(const Manifest&, const ManifestRow&)>;

// The row runner of `irme batch`: reads the project with the row's set items, runs the
// deterministic design or the Monte Carlo (realisations with one thread; the batch runs rows in
// parallel), and returns the design (and reliability) outputs. Lives and final values come from
// the deterministic run of the project, reliability_at_design_life from the Monte Carlo (empty
// for a deterministic row).
RowResult run_design_row(const Manifest& manifest, const ManifestRow& row);

// "/a=1;/b=2" -> {"/a=1", "/b=2"} (empty items dropped).
std::vector<std::string> split_set(const std::string& set);

// The results.csv header and a row's line (both end in '\n').
std::string results_header();
std::string results_line(const std::string& id, const RowResult& r);

struct BatchOptions {
  std::filesystem::path outdir;
  unsigned threads = 1;  // rows run at once (0 = all cores)
  bool resume = false;
  std::function<void(const std::string&)> log;  // one line per finished row (stderr)
};

struct BatchSummary {
  std::size_t rows = 0, ok = 0, input_errors = 0, failed = 0, resumed = 0;
};

// --- the pieces (shared by the serial and the MPI drivers) -----------------------------------

// Checks the output folder and the batch state: a new batch needs no state in OUTDIR (else
// InputError: use --resume), a resumed one the state of the same manifest. Creates the state.
// Returns the rows (indices) still to do.
std::vector<std::size_t> prepare_batch(const Manifest& m, const BatchOptions& o);

// Runs row i and puts its files in place (OUTDIR/<id>/, whole) — the worker's part. The row's id
// is checked first (and against the rows before it for duplicates), then the runner runs; an
// InputError becomes "input-error", any other exception, or a failure to write the files,
// "failed" with the message.
RowResult run_row(const Manifest& m, std::size_t i, const RowRunner& runner, const BatchOptions& o);

// Records row i as done with its results line — the coordinator's part.
void record_row(std::size_t i, const std::string& line, const BatchOptions& o);

// Assembles OUTDIR/results.csv from the records (all rows must be done) and counts the statuses.
BatchSummary finish_batch(const Manifest& m, const BatchOptions& o, std::size_t resumed);

// The serial / multi-threaded driver.
BatchSummary run_batch(const Manifest& m, const BatchOptions& o, const RowRunner& runner);

}  // namespace irme::reliability
