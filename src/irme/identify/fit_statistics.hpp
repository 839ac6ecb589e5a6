// irme/identify/fit_statistics.hpp — what every identification reports about its fit.
//
// Least-squares statistics in the units of the residuals (log10 MPa for a master curve,
// stiffness ratio for fatigue). Standard errors and the covariance are the usual asymptotic
// ones, s²·(JᵀJ)⁻¹ at the optimum, with s² = SSR/(n − p) and J the Jacobian of the residuals
// (computed by ceres::Covariance). They describe the parameters as reported (for fatigue, A
// itself; internally log A is fitted and the delta method converts).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace irme::identify {

// How a multi-start fit ended; shared by the solver's result and every fit summary.
struct FitOutcome {
  bool usable = false;      // the best start converged to a finite optimum with a usable Jacobian
  std::string termination;  // Ceres termination type of the best start ("CONVERGENCE", ...)
  std::string message;      // Ceres message, or why the fit is not usable
  int iterations = 0;       // of the best start
  int starts = 0;           // starts tried
  int starts_converged = 0;
};

// JSON of the outcome: termination, usable, message, iterations, starts, starts_converged.
nlohmann::json outcome_to_json(const FitOutcome& o);

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  double standard_error = 0.0;  // NaN if the covariance is not available
  double lower_bound = 0.0;
  double upper_bound = 0.0;
  bool at_bound = false;        // within 1e-6 (relative to the bound range) of a bound
};

struct FitStatistics {
  std::size_t n = 0;            // residuals used
  std::size_t p = 0;            // parameters fitted
  double ssr = 0.0;             // sum of squared residuals
  double rmse = 0.0;            // sqrt(SSR/n)
  double residual_standard_error = 0.0;  // s = sqrt(SSR/(n − p))
  double r2 = 0.0;              // 1 − SSR/SST (SST about the mean of the measured values)
  bool covariance_available = false;
  std::vector<ParameterEstimate> parameters;
  std::vector<std::vector<double>> covariance;  // p × p, order of `parameters`; empty if unavailable
};

// JSON of the statistics: n, p, rmse<suffix>, residual_standard_error<suffix>, r2,
// standard_errors {name: value}, covariance {parameters: [...], matrix: [[...]]} (null if not
// available), parameters_at_bounds [...].
nlohmann::json statistics_to_json(const FitStatistics& s, const std::string& residual_suffix);

}  // namespace irme::identify
