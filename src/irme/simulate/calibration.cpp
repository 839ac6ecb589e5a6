#include "irme/simulate/calibration.hpp"

#include "irme/identify/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include <ceres/ceres.h>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/simulate/calibration_parameters.hpp"

namespace irme::simulate {
namespace {

using Key = std::tuple<double, double, double>;  // repetitions, load, depth

}  // namespace

namespace {

// project_for_measurements on a parsed project.
void use_measured_rows(Project& p, const std::vector<DeflectionRow>& measured, const std::vector<std::string>& locations) {
  auto& m = p.measurements;
  const std::vector<double> loads = m.loads_N, depths = m.depths_m;
  const std::vector<std::string> stations = m.stations;
  m.depths_m.clear();
  m.loads_N.clear();
  m.stations.clear();
  m.at_repetitions.clear();
  for (const auto& r : measured) {
    if (std::find(m.depths_m.begin(), m.depths_m.end(), r.depth_m) == m.depths_m.end()) m.depths_m.push_back(r.depth_m);
    if (std::find(m.loads_N.begin(), m.loads_N.end(), r.load_N) == m.loads_N.end()) m.loads_N.push_back(r.load_N);
    if (std::find(m.stations.begin(), m.stations.end(), r.station) == m.stations.end()) m.stations.push_back(r.station);
  }
  double total = 0.0;
  for (const auto& h : p.traffic.hours) total += double(h.repetitions);
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const std::string where = i < locations.size() ? locations[i] : "measured row " + std::to_string(i + 1);
    if (measured[i].repetitions > total)
      throw InputError(where, "column 'repetitions': " + io::format_number(measured[i].repetitions) +
                                  " is beyond the end of the test (" + io::format_number(total) + " repetitions)");
    if (measured[i].depth_m >= m.anchor_depth_m)
      throw InputError(where, "column 'depth_m': " + io::format_number(measured[i].depth_m) +
                                  " m is not above the anchor depth " + io::format_number(m.anchor_depth_m) + " m");
  }
  // Every measured row must be one the project measures: a load among its measurement loads, a
  // depth among its MDD depths, a station among its stations. A row at 40 000 kN among 110 good
  // ones moved phi from 3 to 32.9 "usable", and one at 1e12 kN made each simulation 90x slower.
  const auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b)); };
  const auto listed = [&](const std::vector<double>& v, double x) {
    return std::any_of(v.begin(), v.end(), [&](double y) { return same(x, y); });
  };
  const auto list = [](const std::vector<double>& v, double scale) {
    std::string out;
    for (double x : v) out += (out.empty() ? "" : ", ") + io::format_number(x * scale);
    return out;
  };
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const std::string where = i < locations.size() ? locations[i] : "measured row " + std::to_string(i + 1);
    const auto& r = measured[i];
    if (!listed(loads, r.load_N))
      throw InputError(where, "column 'load_kN': " + io::format_number(r.load_N * 1e-3) +
                                  " kN is not one of the project's measurement loads (/measurements/loads: " +
                                  list(loads, 1e-3) + " kN)");
    if (!listed(depths, r.depth_m))
      throw InputError(where, "column 'depth_m': " + io::format_number(r.depth_m) +
                                  " m is not one of the project's MDD depths (/measurements/depths: " + list(depths, 1.0) +
                                  " m)");
    if (std::find(stations.begin(), stations.end(), r.station) == stations.end()) {
      std::string names;
      for (const auto& st : stations) names += (names.empty() ? "\"" : ", \"") + st + "\"";
      throw InputError(where, "column 'station': \"" + r.station + "\" is not one of the project's stations "
                              "(/measurements/stations: " + names + ")");
    }
  }
}

}  // namespace

Project project_for_measurements(const nlohmann::json& document, const std::filesystem::path& directory,
                                 const std::vector<DeflectionRow>& measured, const std::vector<std::string>& locations) {
  Project p = parse_project(document, directory);
  use_measured_rows(p, measured, locations);
  return p;
}

namespace {

std::vector<double> measured_repetitions(const std::vector<DeflectionRow>& measured) {
  std::vector<double> reps;
  for (const auto& r : measured) reps.push_back(r.repetitions);
  std::sort(reps.begin(), reps.end());
  reps.erase(std::unique(reps.begin(), reps.end()), reps.end());
  return reps;
}

// Runs one simulation; returns calculated rows at the measured rows (same order).
std::vector<DeflectionRow> run_at_measured(const Project& p, const std::vector<DeflectionRow>& measured, bool* usable,
                                           std::vector<DeflectionRow>* curves) {
  const HvsSimulation sim(p);
  MemoryRecorder rec;
  RunOptions ro;
  ro.regular_records = curves != nullptr;
  ro.extra_repetitions = measured_repetitions(measured);
  const auto summary = sim.run({&rec}, ro);
  if (usable) *usable = summary.usable;
  const auto rows = deflection_rows(sim, rec.deflections, ro.extra_repetitions, false, p.measurements.loads_N);
  std::map<Key, double> calc;
  for (const auto& r : rows) calc[{r.repetitions, r.load_N, r.depth_m}] = r.deflection_m;
  std::vector<DeflectionRow> out;
  for (const auto& m : measured) {
    DeflectionRow c = m;
    auto it = calc.find({m.repetitions, m.load_N, m.depth_m});
    c.deflection_m = it == calc.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
    out.push_back(c);
  }
  if (curves) {
    *curves = deflection_rows(sim, rec.deflections, {}, true, p.measurements.loads_N);
    // one station is enough for the curves (all stations are calculated alike)
    std::vector<DeflectionRow> first;
    for (const auto& r : *curves)
      if (r.station == p.measurements.stations.front()) first.push_back(r);
    *curves = std::move(first);
  }
  return out;
}

// The residuals of one trial parameter vector: the typed project with the values applied, one
// simulation.
struct Evaluator {
  const ProjectParameters* parameters = nullptr;
  const std::vector<DeflectionRow>* measured = nullptr;
  std::vector<std::size_t> used;  // measured rows with positive deflection
  std::vector<bool> log_param;
  mutable int simulations = 0;
  std::function<void(int, double)> progress;

  std::vector<double> start_internal, start_value;  // the start, fitted and as given

  // The values (SI) of a point in the fitted parameterisation.
  std::vector<double> values(const double* x) const {
    std::vector<double> v(log_param.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      // At the start the value as given: exp(log(150000)) is 149999.99999999994, which the
      // project refuses where a whole number is required.
      v[i] = x[i] == start_internal[i] ? start_value[i] : log_param[i] ? std::exp(x[i]) : x[i];
    }
    return v;
  }

  bool residuals(const double* x, double* r) const {
    ++simulations;
    const bool ok = evaluate(x, r);
    if (progress) {
      double ssr = 0.0;
      for (std::size_t i = 0; i < used.size() && ok; ++i) ssr += r[i] * r[i];
      progress(simulations, ok ? std::sqrt(ssr / double(used.size())) : std::numeric_limits<double>::quiet_NaN());
    }
    return ok;
  }

  bool evaluate(const double* x, double* r) const {
    try {
      const Project p = parameters->apply(values(x));
      bool ok = true;
      const auto calc = run_at_measured(p, *measured, &ok, nullptr);
      if (!ok) return false;
      for (std::size_t i = 0; i < used.size(); ++i) {
        const double c = calc[used[i]].deflection_m;
        if (!(c > 0.0) || !std::isfinite(c)) return false;
        r[i] = std::log10(c) - std::log10((*measured)[used[i]].deflection_m);
      }
      return true;
    } catch (const InputError&) {
      return false;  // a trial value the project rejects (e.g. a negative modulus) is infeasible
    }
  }
};

struct CostFunctor {
  const Evaluator* e;
  bool operator()(double const* const* parameters, double* residuals) const { return e->residuals(parameters[0], residuals); }
};

}  // namespace

std::vector<DeflectionRow> calculate_at_measured(const nlohmann::json& document, const std::filesystem::path& directory,
                                                 const std::vector<DeflectionRow>& measured, bool* usable) {
  return run_at_measured(project_for_measurements(document, directory, measured), measured, usable, nullptr);
}

CalibrationSummary calibrate(const nlohmann::json& document, const std::filesystem::path& directory,
                             const std::vector<DeflectionRow>& measured, const CalibrationOptions& options) {
  if (options.parameters.empty()) throw InputError("--parameter", "no parameters to fit");
  Evaluator ev;
  ev.measured = &measured;
  ev.progress = options.progress;
  CalibrationSummary s;
  std::vector<double> x;
  std::vector<std::string> pointers;
  for (const auto& ptr : options.parameters) {
    nlohmann::json::json_pointer jp;
    try {
      jp = nlohmann::json::json_pointer(ptr);
    } catch (const nlohmann::json::exception& e) {
      throw InputError("--parameter", "malformed JSON pointer \"" + ptr + "\": " + e.what());
    }
    double v = 0.0;
    if (ptr == "/shift_factor" && !document.contains("shift_factor")) {
      v = 1.0;  // the default
    } else {
      if (!document.contains(jp) || !document.at(jp).is_number())
        throw InputError("--parameter", "\"" + ptr + "\" does not name a number in the project (use plain numbers for fitted values)");
      v = document.at(jp).get<double>();
    }
    if (std::find(pointers.begin(), pointers.end(), ptr) != pointers.end())
      throw InputError("--parameter", "\"" + ptr + "\" given twice");
    const bool lg = v > 0.0;
    pointers.push_back(ptr);
    ev.log_param.push_back(lg);
    x.push_back(lg ? std::log(v) : v);
    ev.start_internal.push_back(x.back());
    ev.start_value.push_back(v);
    s.parameters.push_back({ptr, v, v, 0.0, lg});
  }
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (measured[i].deflection_m > 0.0) ev.used.push_back(i);
    else ++s.skipped;
  }
  s.n = ev.used.size();
  const std::size_t p = x.size();
  if (s.n <= p) throw InputError("--measured", "need more positive measured deflections (" + std::to_string(s.n) +
                                                   ") than parameters (" + std::to_string(p) + ")");
  // The project, parsed once (bad input is an InputError, not a failed fit). The document itself,
  // not the start through exp(log()): exp(log(150000)) = 149999.99999999994 made a valid
  // whole-number start "must be a whole number".
  Project base = parse_project(document, directory);
  const std::vector<double> document_depths = base.measurements.depths_m;
  use_measured_rows(base, measured, options.measured_locations);
  // The typed mapping of the parameters. Where it refuses one, a parameter the project takes
  // only as an integer is named with the project's own error: the start written as the fit
  // writes it (a double) is parsed. "/measurements/record_every_hours" ran simulations before
  // failing with "expected an integer, got 5.0"; now it is refused before the first one.
  std::optional<ProjectParameters> typed;
  try {
    typed.emplace(document, std::move(base), document_depths, measured, pointers);
  } catch (const InputError&) {
    for (std::size_t i = 0; i < p; ++i) {
      nlohmann::json d = document;
      d[nlohmann::json::json_pointer(pointers[i])] = ev.start_value[i];
      try {
        (void)project_for_measurements(d, directory, measured, options.measured_locations);
      } catch (const InputError& e) {
        throw InputError("--parameter", "\"" + pointers[i] + "\" cannot be calibrated: the project refuses a real "
                                        "number there (" + e.what() + ")");
      }
    }
    throw;
  }
  const ProjectParameters& parameters = *typed;
  ev.parameters = &parameters;

  // The fit, through the shared fitting layer: one start, no bounds, numeric central differences
  // (relative step 1e-4), the covariance from the Jacobian at the optimum (one more evaluation
  // is one more simulation, so not ceres::Covariance's own).
  identify::LeastSquaresProblem problem;
  problem.names = pointers;
  problem.log_parameter = ev.log_param;
  problem.max_iterations = options.max_iterations;
  problem.function_tolerance = options.function_tolerance;
  problem.parameter_tolerance = options.parameter_tolerance;
  problem.gradient_tolerance = 1e-12;
  problem.covariance = identify::CovarianceMethod::normal_equations;
  const int n_residuals = static_cast<int>(s.n);
  problem.add_residuals = [&ev, p, n_residuals](ceres::Problem& pb, double* parameters_block) {
    ceres::NumericDiffOptions nd;
    nd.relative_step_size = 1e-4;
    auto* cost = new ceres::DynamicNumericDiffCostFunction<CostFunctor, ceres::CENTRAL>(new CostFunctor{&ev},
                                                                                          ceres::TAKE_OWNERSHIP, nd);
    cost->AddParameterBlock(static_cast<int>(p));
    cost->SetNumResiduals(n_residuals);
    pb.AddResidualBlock(cost, nullptr, parameters_block);
  };
  const identify::LeastSquaresResult fit = identify::solve_multistart(problem, {x});
  x = fit.internal;
  static_cast<identify::FitOutcome&>(s) = fit;
  s.statistics = fit.statistics;
  // A converged fit is usable if the Jacobian at the optimum could be evaluated and JᵀJ inverted.
  s.usable = fit.starts_converged > 0;
  s.message = fit.report;
  if (!fit.evaluated) {
    // No Jacobian (a neighbouring trial was infeasible): no standard errors, and the rmse comes
    // from the final run below. Both used to be reported as 0.
    s.usable = false;
    s.message += "; the model could not be evaluated at the optimum";
    s.rmse_log10 = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < p; ++i) {
      auto& cp = s.parameters[i];
      cp.value = x[i] == ev.start_internal[i] ? ev.start_value[i] : fit.parameters[i];
      cp.standard_error = std::numeric_limits<double>::quiet_NaN();
    }
  } else {
    s.rmse_log10 = fit.statistics.rmse;
    if (!fit.statistics.covariance_available) {
      s.usable = false;
      s.message += "; JᵀJ is singular (parameters not identifiable from these measurements)";
    }
    for (std::size_t i = 0; i < p; ++i) {
      auto& cp = s.parameters[i];
      cp.value = fit.parameters[i];
      // A singular JᵀJ reports standard errors of 0, as calibrate always has (not null).
      cp.standard_error = fit.statistics.covariance_available ? fit.statistics.parameters[i].standard_error : 0.0;
    }
  }
  // Final run with the fitted values: calculated rows and curves for the plot.
  bool ok = true;
  const Project fp = parameters.apply(ev.values(x.data()));
  s.calculated = run_at_measured(fp, measured, &ok, &s.curves);
  s.simulations = ev.simulations + 1;
  if (!ok) s.usable = false;
  if (!fit.evaluated && ok) {
    double ssr = 0.0;
    for (std::size_t i : ev.used) {
      const double r = std::log10(s.calculated[i].deflection_m) - std::log10(measured[i].deflection_m);
      ssr += r * r;
    }
    s.rmse_log10 = std::sqrt(ssr / double(ev.used.size()));
  }
  return s;
}

nlohmann::json calibration_json(const CalibrationSummary& s) {
  nlohmann::json j;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& p : s.parameters)
    params[p.pointer] = {{"value", p.value},
                         // undefined (no covariance): null, explicitly; a non-finite value is never written
                         {"standard_error", std::isfinite(p.standard_error) ? nlohmann::json(p.standard_error) : nlohmann::json()},
                         {"initial", p.initial},
                         {"fitted_as", p.log_transformed ? "ln(value)" : "value"}};
  j["parameters"] = params;
  j["rmse_log10"] = s.rmse_log10;
  j["n"] = s.n;
  j["skipped_nonpositive"] = s.skipped;
  j["usable"] = s.usable;
  j["iterations"] = s.iterations;
  j["simulations"] = s.simulations;
  j["message"] = s.message;
  return j;
}

}  // namespace irme::simulate
