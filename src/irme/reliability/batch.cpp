// Resumable batches of design runs; see irme/reliability/batch.hpp.
#include "irme/reliability/batch.hpp"

#include <charconv>
#include <mutex>
#include <system_error>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/text_file.hpp"
#include "irme/reliability/monte_carlo.hpp"
#include "irme/reliability/parallel.hpp"

namespace irme::reliability {

namespace fs = std::filesystem;

namespace {

fs::path state_dir(const BatchOptions& o) { return o.outdir / ".irme-batch"; }
fs::path record_path(const BatchOptions& o, std::size_t i) { return state_dir(o) / "done" / fmt::format("row-{}.csv", i); }

std::string id_problem(const std::string& id) {
  if (id.empty()) return "empty id";
  if (id == "results.csv") return "the id \"results.csv\" is the name of the batch's results file";
  if (id[0] == '.') return fmt::format("id \"{}\" starts with '.'", id);
  for (char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!ok) return fmt::format("id \"{}\" has a character other than letters, digits, '.', '_', '-' (it names the folder OUTDIR/<id>)", id);
  }
  if (id.size() > 200) return "id longer than 200 characters";
  return "";
}

std::string opt(const std::optional<double>& v) { return v ? io::format_number(*v) : ""; }

}  // namespace

Manifest read_manifest(const fs::path& path) {
  Manifest m;
  m.path = path;
  m.directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  m.text = io::read_text_file(path);
  const io::CsvTable t = io::parse_csv(m.text, path.string());
  for (const auto& h : t.header) {
    if (h != "id" && h != "project" && h != "set" && h != "realisations")
      throw InputError(path.string(), fmt::format("unknown column '{}'; the columns are id, project and optionally set, realisations", h));
  }
  const std::size_t cid = t.require_column("id"), cproj = t.require_column("project");
  const auto cset = t.find_column("set"), creal = t.find_column("realisations");
  if (t.rows.empty()) throw InputError(path.string(), "no rows");
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    ManifestRow row;
    row.line = t.line_numbers[r];
    row.id = t.cell(r, cid);
    row.project = t.cell(r, cproj);
    if (cset) row.set = t.cell(r, *cset);
    if (creal) row.realisations = t.cell(r, *creal);
    m.rows.push_back(row);
  }
  return m;
}

std::vector<std::string> split_set(const std::string& set) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= set.size()) {
    const auto end = std::min(set.find(';', start), set.size());
    std::string item = set.substr(start, end - start);
    const auto a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
    start = end + 1;
  }
  return out;
}

RowResult run_design_row(const Manifest& manifest, const ManifestRow& row) {
  std::optional<int> realisations;  // the variability block's rule (0 .. 10^7), as for irme design --realisations
  if (!row.realisations.empty()) realisations = realisations_from_text(row.realisations, "realisations");
  if (row.project.empty()) throw InputError("project", "empty project file name");
  fs::path project = row.project;
  if (project.is_relative()) project = manifest.directory / project;
  const auto rp = read_reliability_project(project, split_set(row.set));
  const int n = realisations ? *realisations : rp.variability ? rp.variability->realisations : 0;
  if (n > 0 && !rp.variability)
    throw InputError("realisations", fmt::format("{} realisations, but the project has no \"variability\" block", n));
  RowResult r;
  const design::DesignResult* det = nullptr;
  MonteCarloResult mc;
  design::DesignResult plain;
  if (n > 0) {
    MonteCarloOptions mo;
    mo.realisations = n;
    mo.seed = rp.variability->seed;
    mo.threads = 1;
    mc = run_monte_carlo(rp.design, *rp.variability, mo);
    det = &mc.deterministic;
    r.files = monte_carlo_outputs(rp.design, mc);
    if (!mc.usable) {
      r.status = "failed";
      r.message = mc.message;
    }
    r.reliability_at_design_life = mc.report.statistics.either.reliability_at_design_life;
  } else {
    plain = design::run_design(rp.design);
    det = &plain;
    r.files = design::design_outputs(rp.design, plain);
    if (!plain.usable) {
      r.status = "failed";
      r.message = plain.message;
    }
  }
  for (const auto& f : det->failures) {
    if (f.criterion == "cracking") r.life_cracking_years = f.age_years;
    else if (f.criterion == "rutting") r.life_rutting_years = f.age_years;
  }
  if (!det->increments.empty()) {
    r.final_pwc_percent = det->increments.back().pwc_percent;
    r.final_rut_mm = 1e3 * det->increments.back().rut_total_m;
  }
  return r;
}

std::string results_header() {
  return io::csv_line({"id", "status", "life_cracking_years", "life_rutting_years", "final_pwc_percent", "final_rut_mm",
                       "reliability_at_design_life", "message"});
}

std::string results_line(const std::string& id, const RowResult& r) {
  return io::csv_line({id, r.status, opt(r.life_cracking_years), opt(r.life_rutting_years), opt(r.final_pwc_percent),
                       opt(r.final_rut_mm), opt(r.reliability_at_design_life), r.message});
}

std::vector<std::size_t> prepare_batch(const Manifest& m, const BatchOptions& o) {
  const fs::path state = state_dir(o);
  if (fs::exists(o.outdir) && !fs::is_directory(o.outdir))
    throw InputError(o.outdir.string(), "the output folder is a file");
  io::ensure_not_input(o.outdir / "results.csv", {m.path});
  if (!o.resume) {
    if (fs::exists(state))
      throw InputError(o.outdir.string(), "already holds a batch (.irme-batch); give --resume to finish it, or another output folder");
    fs::create_directories(state / "done");
    fs::create_directories(state / "tmp");
    io::write_file_atomically(state / "manifest.csv", m.text);
  } else {
    if (!fs::exists(state / "manifest.csv"))
      throw InputError("--resume", fmt::format("no batch to resume in {} (no .irme-batch/manifest.csv)", o.outdir.string()));
    if (io::read_text_file(state / "manifest.csv") != m.text)
      throw InputError("--resume", fmt::format("{} differs from the manifest the batch in {} was started with", m.path.string(),
                                               o.outdir.string()));
    fs::remove_all(state / "tmp");  // half-written outputs of rows that were running
    fs::create_directories(state / "tmp");
    fs::create_directories(state / "done");
  }
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < m.rows.size(); ++i)
    if (!fs::exists(record_path(o, i))) pending.push_back(i);
  return pending;
}

namespace {

RowResult execute_row(const Manifest& m, std::size_t i, const RowRunner& runner) {
  const ManifestRow& row = m.rows[i];
  RowResult bad;
  bad.status = "input-error";
  if (const auto why = id_problem(row.id); !why.empty()) {
    bad.message = fmt::format("{}:{}: {}", m.path.string(), row.line, why);
    return bad;
  }
  for (std::size_t j = 0; j < i; ++j) {
    if (m.rows[j].id == row.id) {
      bad.message = fmt::format("{}:{}: duplicate id \"{}\" (first at line {})", m.path.string(), row.line, row.id, m.rows[j].line);
      return bad;
    }
  }
  try {
    return runner(m, row);
  } catch (const InputError& e) {
    bad.message = e.what();
    return bad;
  } catch (const std::exception& e) {
    RowResult f;
    f.status = "failed";
    f.message = e.what();
    return f;
  }
}

void store_row_outputs(const Manifest& m, std::size_t i, const RowResult& r, const BatchOptions& o) {
  if (r.files.empty()) return;
  const fs::path tmp = state_dir(o) / "tmp" / fmt::format("row-{}", i);
  fs::remove_all(tmp);
  io::write_files_atomically(tmp, r.files);
  const fs::path final_dir = o.outdir / m.rows[i].id;
  fs::remove_all(final_dir);  // left by an attempt that was killed before its record
  fs::rename(tmp, final_dir);
}

}  // namespace

RowResult run_row(const Manifest& m, std::size_t i, const RowRunner& runner, const BatchOptions& o) {
  RowResult r = execute_row(m, i, runner);
  try {
    store_row_outputs(m, i, r, o);
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = std::string("writing the outputs: ") + e.what();
  }
  return r;
}

void record_row(std::size_t i, const std::string& line, const BatchOptions& o) {
  io::write_file_atomically(record_path(o, i), line);
}

BatchSummary finish_batch(const Manifest& m, const BatchOptions& o, std::size_t resumed) {
  BatchSummary s;
  s.rows = m.rows.size();
  s.resumed = resumed;
  std::string out = results_header();
  for (std::size_t i = 0; i < m.rows.size(); ++i) {
    const std::string line = io::read_text_file(record_path(o, i));
    out += line;
    const auto t = io::parse_csv(results_header() + line, "record");
    const std::string& status = t.rows.at(0).at(1);
    if (status == "ok") ++s.ok;
    else if (status == "input-error") ++s.input_errors;
    else ++s.failed;
  }
  io::write_file_atomically(o.outdir / "results.csv", out);
  return s;
}

BatchSummary run_batch(const Manifest& m, const BatchOptions& o, const RowRunner& runner) {
  const auto pending = prepare_batch(m, o);
  std::mutex log_mutex;
  std::size_t finished = m.rows.size() - pending.size();
  parallel_map(pending.size(), o.threads, [&](std::size_t k) {
    const std::size_t i = pending[k];
    const RowResult r = run_row(m, i, runner, o);
    record_row(i, results_line(m.rows[i].id, r), o);
    if (o.log) {
      const std::lock_guard<std::mutex> lock(log_mutex);
      ++finished;
      o.log(fmt::format("batch: {}/{} {} {}{}", finished, m.rows.size(), m.rows[i].id, r.status,
                        r.message.empty() ? "" : ": " + r.message));
    }
    return 0;
  });
  return finish_batch(m, o, m.rows.size() - pending.size());
}

}  // namespace irme::reliability
