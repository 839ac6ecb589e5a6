// python/src/identify.cpp — master-curve and fatigue fits (irme/identify) for Python.
#include <cmath>
#include <limits>

#include "common.hpp"
#include "irme/core/error.hpp"
#include "irme/identify/fatigue_fit.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/identify/master_curve_fit.hpp"
#include "irme/io/csv.hpp"

namespace irme::python {
namespace {

namespace id = irme::identify;
namespace mat = irme::materials;

// A lab table from Python: header and rows of cells (text, as in a CSV file; the package turns
// numbers into their shortest round-trip repr so nothing is lost). Row i is "line" i + 2.
io::CsvTable make_table(const std::string& source, const std::vector<std::string>& header,
                        const std::vector<std::vector<std::string>>& rows) {
  io::CsvTable t;
  t.source = source;
  t.header = header;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != header.size())
      throw InputError(source + ":" + std::to_string(i + 2),
                       "expected " + std::to_string(header.size()) + " cells, got " + std::to_string(rows[i].size()));
    t.rows.push_back(rows[i]);
    t.line_numbers.push_back(i + 2);
  }
  return t;
}

id::LabCsvOptions lab_options(const std::map<std::string, std::string>& columns,
                              const std::vector<std::pair<std::string, std::string>>& where) {
  id::LabCsvOptions o;
  o.columns = columns;
  o.where = where;
  return o;
}

}  // namespace

py::dict statistics(const id::FitStatistics& s) {
  py::dict d;
  py::dict values, errors;
  py::list names;
  for (const auto& p : s.parameters) {
    names.append(p.name);
    values[py::str(p.name)] = p.value;
    errors[py::str(p.name)] = p.standard_error;
  }
  const auto p = static_cast<py::ssize_t>(s.parameters.size());
  py::array_t<double> cov({p, p});
  double* c = cov.mutable_data();
  for (py::ssize_t i = 0; i < p; ++i)
    for (py::ssize_t j = 0; j < p; ++j)
      c[i * p + j] = s.covariance_available ? s.covariance[std::size_t(i)][std::size_t(j)]
                                            : std::numeric_limits<double>::quiet_NaN();
  py::list at_bounds;
  for (const auto& q : s.parameters)
    if (q.at_bound) at_bounds.append(q.name);
  d["parameter_names"] = names;
  d["parameters"] = values;
  d["standard_errors"] = errors;
  d["covariance"] = cov;
  d["covariance_available"] = s.covariance_available;
  d["parameters_at_bounds"] = at_bounds;
  d["n"] = s.n;
  d["p"] = s.p;
  d["ssr"] = s.ssr;
  d["rmse"] = s.rmse;
  d["residual_standard_error"] = s.residual_standard_error;
  d["r2"] = s.r2;
  return d;
}

namespace {

void outcome(py::dict& d, const id::FitOutcome& o) {
  d["usable"] = o.usable;
  d["termination"] = o.termination;
  d["message"] = o.message;
  d["iterations"] = o.iterations;
  d["starts"] = o.starts;
  d["starts_converged"] = o.starts_converged;
}

py::dict master_curve_result(const id::FrequencySweep& sweep, const id::MasterCurveFitOptions& o) {
  o.validate();
  id::MasterCurveFitSummary fit;
  {
    py::gil_scoped_release release;
    fit = id::fit_master_curve(sweep, o);
  }
  py::dict d = statistics(fit.statistics);
  outcome(d, fit);
  d["curve"] = fit.curve;
  d["residuals_log10"] = to_array(fit.residuals_log10);
  d["summary"] = from_json(fit.to_json());
  d["points"] = sweep.size();
  return d;
}

py::dict fatigue_result(const id::FatigueData& data, const mat::MasterCurve& mc, const id::FatigueFitOptions& o) {
  o.validate();
  id::FatigueFitSummary fit;
  {
    py::gil_scoped_release release;
    fit = id::fit_fatigue(data, mc, o);
  }
  py::dict d = statistics(fit.statistics);
  outcome(d, fit);
  d["fatigue"] = fit.fatigue;
  py::list beams;
  for (const auto& b : fit.beams) {
    py::dict e;
    e["specimen"] = b.specimen;
    e["temperature_C"] = b.temperature_C;
    e["frequency_Hz"] = b.frequency_Hz;
    e["strain_microstrain"] = b.strain_microstrain;
    e["initial_stiffness_MPa"] = b.initial_stiffness_MPa;
    e["model_initial_modulus_MPa"] = b.model_initial_modulus_MPa;
    e["points_used"] = b.points_used;
    e["rmse"] = b.rmse;
    e["measured_cycles_to_half_stiffness"] =
        b.measured_cycles_to_half_stiffness ? py::object(py::float_(*b.measured_cycles_to_half_stiffness)) : py::none();
    e["fitted_cycles_to_half_stiffness"] = b.fitted_cycles_to_half_stiffness;
    e["cycles"] = to_array(b.cycles);
    e["measured_ratio"] = to_array(b.measured_ratio);
    e["curve_cycles"] = to_array(b.curve_cycles);
    e["curve_ratio"] = to_array(b.curve_ratio);
    beams.append(e);
  }
  d["beams"] = beams;
  d["warnings"] = py::cast(fit.warnings);
  d["summary"] = from_json(fit.to_json());
  return d;
}

id::MasterCurveFitOptions mc_options(double A, double VTS, double Tref, const std::string& loading_time, int max_it) {
  id::MasterCurveFitOptions o;
  o.A = A;
  o.VTS = VTS;
  o.reference_temperature_C = Tref;
  if (loading_time == "1/(2*pi*f)") {
    o.loading_time = mat::LoadingTimeConvention::inverse_angular_frequency;
  } else if (loading_time == "1/f") {
    o.loading_time = mat::LoadingTimeConvention::inverse_frequency;
  } else {
    throw InputError("--loading-time", "expected \"1/(2*pi*f)\" or \"1/f\", got \"" + loading_time + "\"");
  }
  o.max_iterations = max_it;
  return o;
}

id::FatigueFitOptions fat_options(double cutoff, double initial_cycle, const std::string& free, int max_it) {
  id::FatigueFitOptions o;
  o.stiffness_ratio_cutoff = cutoff;
  o.initial_cycle = initial_cycle;
  o.max_iterations = max_it;
  if (!free.empty()) id::parse_free_parameters(free, o);
  return o;
}

}  // namespace

void bind_identify(py::module_& m) {
  // Low-level entry points; the package's fit_master_curve / fit_fatigue accept paths, arrays,
  // dicts and DataFrames and call these.
  m.def("_fit_master_curve_file",
        [](const std::string& path, const std::map<std::string, std::string>& columns,
           const std::vector<std::pair<std::string, std::string>>& where, double A, double VTS, double Tref,
           const std::string& loading_time, int max_iterations) {
          const auto o = mc_options(A, VTS, Tref, loading_time, max_iterations);
          o.validate();
          return master_curve_result(id::read_frequency_sweep(path, lab_options(columns, where)), o);
        });
  m.def("_fit_master_curve_table",
        [](const std::string& source, const std::vector<std::string>& header,
           const std::vector<std::vector<std::string>>& rows, const std::map<std::string, std::string>& columns,
           const std::vector<std::pair<std::string, std::string>>& where, double A, double VTS, double Tref,
           const std::string& loading_time, int max_iterations) {
          const auto o = mc_options(A, VTS, Tref, loading_time, max_iterations);
          o.validate();
          auto t = make_table(source, header, rows);
          id::prepare_table(t, lab_options(columns, where));
          return master_curve_result(id::frequency_sweep_from_table(t), o);
        });
  m.def("_fit_fatigue_file",
        [](const std::string& path, const mat::MasterCurve& mc, const std::map<std::string, std::string>& columns,
           const std::vector<std::pair<std::string, std::string>>& where, double cutoff, double initial_cycle,
           const std::string& free, int max_iterations) {
          const auto o = fat_options(cutoff, initial_cycle, free, max_iterations);
          o.validate();
          return fatigue_result(id::read_fatigue_data(path, lab_options(columns, where)), mc, o);
        });
  m.def("_fit_fatigue_table",
        [](const std::string& source, const std::vector<std::string>& header,
           const std::vector<std::vector<std::string>>& rows, const mat::MasterCurve& mc,
           const std::map<std::string, std::string>& columns,
           const std::vector<std::pair<std::string, std::string>>& where, double cutoff, double initial_cycle,
           const std::string& free, int max_iterations) {
          const auto o = fat_options(cutoff, initial_cycle, free, max_iterations);
          o.validate();
          auto t = make_table(source, header, rows);
          id::prepare_table(t, lab_options(columns, where));
          return fatigue_result(id::fatigue_data_from_table(t), mc, o);
        });
}

}  // namespace irme::python
