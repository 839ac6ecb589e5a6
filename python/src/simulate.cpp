// python/src/simulate.cpp — HVS simulation and calibration from a project (irme/simulate), through
// the run_project / calibrate_project facade, and the design life (irme/design).
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "common.hpp"
#include "irme/core/error.hpp"
#include "irme/design/design.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/reliability/monte_carlo.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"
#include "irme/simulate/run_project.hpp"

namespace irme::python {
namespace {

namespace sim = irme::simulate;
namespace fs = std::filesystem;

fs::path as_path(py::handle h) {
  return fs::path(py::module_::import("os").attr("fspath")(h).cast<std::string>());
}

// The project document and its folder: a path (read as `irme simulate` reads it) or a dict
// (relative file names against `directory`, default the current folder); then the overrides.
std::pair<nlohmann::json, fs::path> project_document(py::object project, const std::vector<std::string>& sets,
                                                     py::object directory) {
  nlohmann::json doc;
  fs::path dir;
  if (py::isinstance<py::dict>(project)) {
    doc = to_json(project, "");
    dir = directory.is_none() ? fs::path(".") : fs::path(py::str(directory).cast<std::string>());
  } else {
    const fs::path path = as_path(project);
    doc = io::read_json_file(path);
    dir = directory.is_none() ? path.parent_path() : fs::path(py::str(directory).cast<std::string>());
    if (dir.empty()) dir = ".";
  }
  sim::apply_overrides(doc, sets);
  return {doc, dir};
}

py::dict files_dict(const std::vector<io::OutputFile>& files) {
  py::dict d;
  for (const auto& f : files) d[py::str(f.name.string())] = py::str(f.content);
  return d;
}

// A CSV file the library wrote (distress.csv, periods.csv) as a table: a column whose cells are
// all numbers (an empty cell is NaN) is numeric, any other is text.
sim::Table csv_table(const std::string& text, const std::string& name) {
  const io::CsvTable csv = io::parse_csv(text, name);
  sim::Table t;
  for (std::size_t c = 0; c < csv.header.size(); ++c) {
    sim::Table::Column col;
    col.name = csv.header[c];
    for (std::size_t r = 0; r < csv.rows.size() && !col.is_text; ++r) {
      const std::string& cell = csv.cell(r, c);
      char* end = nullptr;
      const double v = cell.empty() ? std::nan("") : std::strtod(cell.c_str(), &end);
      if (!cell.empty() && (end == cell.c_str() || *end != '\0')) col.is_text = true;
      else col.numbers.push_back(v);
    }
    if (col.is_text) {
      col.numbers.clear();
      for (std::size_t r = 0; r < csv.rows.size(); ++r) col.text.push_back(csv.cell(r, c));
    }
    t.columns.push_back(std::move(col));
  }
  return t;
}

// Measured rows given as a table (a dict or DataFrame whose cells the package turned into the
// text a CSV file would hold): read by the CLI's own reader of the measured file
// (simulate::read_deflections, on that text), so that a dict meets exactly the rules of a file
// (a NaN or inf deflection, a negative depth, a missing column, ...). Errors and the rows'
// locations name `source`: row i is "<source>:<i + 2>", its line in the CSV file.
std::vector<sim::DeflectionRow> measured_rows(const std::string& source, const std::vector<std::string>& header,
                                              const std::vector<std::vector<std::string>>& rows,
                                              std::vector<std::string>& locations) {
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].size() != header.size())
      throw InputError(source + ":" + std::to_string(i + 2), "expected " + std::to_string(header.size()) +
                                                                 " cells, got " + std::to_string(rows[i].size()));
  std::string text = io::csv_line(header);
  for (const auto& r : rows) text += io::csv_line(r);
  return sim::read_deflections(io::parse_csv(text, source), &locations);
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def("_simulate",
        [](py::object project, const std::vector<std::string>& sets, py::object directory) {
          auto [doc, dir] = project_document(project, sets, directory);
          sim::ProjectRun run;
          {
            py::gil_scoped_release release;
            run = sim::run_project(doc, dir);
          }
          py::dict d;
          d["usable"] = run.usable;
          d["message"] = run.message;
          d["hours"] = run.hours_done;
          d["summary"] = from_json(run.summary);
          d["history"] = table_to_dict(run.history);
          d["deflections"] = table_to_dict(run.deflections);
          d["inputs"] = from_json(run.inputs);
          d["files"] = files_dict(run.files);
          return d;
        },
        py::arg("project"), py::arg("set"), py::arg("directory"));
  m.def("_calibrate",
        [](py::object project, py::object measured, const std::vector<std::string>& parameters,
           const std::vector<std::string>& sets, int max_iterations, py::object directory) {
          auto [doc, dir] = project_document(project, sets, directory);
          std::vector<std::string> locations;
          std::vector<sim::DeflectionRow> rows;
          if (py::isinstance<py::tuple>(measured)) {
            // (source, header, rows of cells): a dict or DataFrame, through the file reader's rules.
            const auto t = measured.cast<py::tuple>();
            rows = measured_rows(t[0].cast<std::string>(), t[1].cast<std::vector<std::string>>(),
                                 t[2].cast<std::vector<std::vector<std::string>>>(), locations);
          } else {
            rows = sim::read_deflections_csv(as_path(measured), &locations);
          }
          if (!(max_iterations >= 1 && max_iterations <= 1000))
            throw InputError("--max-iterations", "expected 1 to 1000, got " + std::to_string(max_iterations));
          sim::CalibrationOptions co;
          if (!parameters.empty()) co.parameters = parameters;
          co.max_iterations = max_iterations;
          co.measured_locations = locations;
          sim::CalibrationRun run;
          {
            py::gil_scoped_release release;
            run = sim::calibrate_project(doc, dir, rows, co);
          }
          const auto& s = run.summary;
          py::dict d;
          d["usable"] = s.usable;
          d["message"] = s.message;
          py::dict params;
          for (const auto& p : s.parameters) {
            py::dict e;
            e["value"] = p.value;
            e["standard_error"] = p.standard_error;
            e["initial"] = p.initial;
            e["log_transformed"] = p.log_transformed;
            params[py::str(p.pointer)] = e;
          }
          d["parameters"] = params;
          d["rmse_log10"] = s.rmse_log10;
          d["n"] = s.n;
          d["skipped"] = s.skipped;
          d["iterations"] = s.iterations;
          d["simulations"] = s.simulations;
          d["termination"] = s.termination;
          d["statistics"] = statistics(s.statistics);  // the shared fitting layer's, in log10 of the deflection
          d["calculated"] = table_to_dict(run.calculated);
          d["curves"] = table_to_dict(run.curves);
          d["summary"] = from_json(run.json);
          d["inputs"] = from_json(run.inputs);
          d["files"] = files_dict(run.files);
          return d;
        },
        py::arg("project"), py::arg("measured"), py::arg("parameters"), py::arg("set"), py::arg("max_iterations"),
        py::arg("directory"));
  m.def("_design",
        [](py::object project, const std::vector<std::string>& sets, py::object directory, bool exact, unsigned threads) {
          auto [doc, dir] = project_document(project, sets, directory);
          const design::DesignProject p = design::parse_design_project(doc, dir);
          design::DesignRunOptions ro;
          ro.exact = exact;
          ro.threads = threads;
          design::DesignResult r;
          std::vector<io::OutputFile> files;
          {
            py::gil_scoped_release release;
            r = design::run_design(p, ro);
            files = design::design_outputs(p, r);
          }
          py::dict d;
          d["usable"] = r.usable;
          d["message"] = r.message;
          d["increments"] = r.increments.size();
          py::dict failures;
          for (const auto& f : r.failures) {
            py::dict e;
            e["limit"] = f.limit;
            e["age_years"] = f.age_years ? py::object(py::float_(*f.age_years)) : py::object(py::none());
            failures[py::str(f.criterion)] = e;
          }
          d["failures"] = failures;
          for (const auto& f : files) {
            const std::string name = f.name.string();
            if (name == "distress.csv") d["distress"] = table_to_dict(csv_table(f.content, name));
            if (name == "periods.csv") d["periods"] = table_to_dict(csv_table(f.content, name));
            if (name == "summary.json") d["summary"] = from_json(nlohmann::json::parse(f.content));
          }
          d["files"] = files_dict(files);
          return d;
        },
        py::arg("project"), py::arg("set"), py::arg("directory"), py::arg("exact"), py::arg("threads"));
  // Monte Carlo (as `irme design --realisations N --seed S`): realisations < 0 and seed < 0 take
  // the project's variability block's.
  m.def("_reliability",
        [](py::object project, const std::vector<std::string>& sets, py::object directory, int realisations,
           long long seed, unsigned threads) {
          auto [doc, dir] = project_document(project, sets, directory);
          const reliability::ReliabilityProject rp = reliability::reliability_project_from(std::move(doc), dir);
          if (!rp.variability)
            throw InputError("/variability", "a Monte Carlo run needs the project's \"variability\" block (nothing would vary; docs/reliability.md)");
          reliability::MonteCarloOptions mo;
          // The block's range (0 .. 10^7), as for --realisations (reliability::read_realisations).
          mo.realisations =
              realisations >= 0 ? reliability::read_realisations(realisations, "realisations") : rp.variability->realisations;
          mo.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : rp.variability->seed;
          mo.threads = threads;
          reliability::MonteCarloResult r;
          std::vector<io::OutputFile> files;
          {
            py::gil_scoped_release release;
            r = reliability::run_monte_carlo(rp.design, *rp.variability, mo);
            files = reliability::monte_carlo_outputs(rp.design, r);
          }
          py::dict d;
          d["usable"] = r.usable;
          d["message"] = r.message;
          d["realisations"] = mo.realisations;
          d["seed"] = mo.seed;
          for (const auto& f : files) {
            const std::string name = f.name.string();
            if (name == "reliability.csv") d["reliability"] = table_to_dict(csv_table(f.content, name));
            if (name == "realisations.csv") d["samples"] = table_to_dict(csv_table(f.content, name));
            if (name == "distress.csv") d["distress"] = table_to_dict(csv_table(f.content, name));
            if (name == "summary.json") d["summary"] = from_json(nlohmann::json::parse(f.content));
          }
          d["files"] = files_dict(files);
          return d;
        },
        py::arg("project"), py::arg("set"), py::arg("directory"), py::arg("realisations"), py::arg("seed"),
        py::arg("threads"));
}

}  // namespace irme::python
