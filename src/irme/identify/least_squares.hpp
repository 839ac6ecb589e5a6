// irme/identify/least_squares.hpp — internal: bounded multi-start least squares on Ceres.
//
// Shared by the master-curve and fatigue fits. A problem is a parameter vector with box bounds
// and a callback that adds the residual blocks (all on the one parameter block) to a
// ceres::Problem. solve_multistart() runs Levenberg–Marquardt from each start, keeps the start
// with the lowest cost among the converged ones (any start if none converged), and computes at
// that optimum the residuals, SSR, RMSE, s = sqrt(SSR/(n − p)) and the covariance s²·(JᵀJ)⁻¹
// (ceres::Covariance, dense SVD). Parameters marked `log_parameter` are fitted as their
// natural logarithm and reported (value, bounds, covariance by the delta method) as exp().
// Ceres itself stays in the .cpp files.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "irme/identify/fit_statistics.hpp"

namespace ceres {
class Problem;
}

namespace irme::identify {

// Ceres reports through glog (LOG(ERROR) "Covariance matrix is near rank deficient", LOG(WARNING)
// "Error in evaluating the ResidualBlock", "Terminating: Residual and Jacobian evaluation
// failed", each after glog's "Logging before InitGoogleLogging"), straight to stderr. Those
// outcomes are in the fit's result already, so a fit holds one of these while it runs: it
// silences glog below FATAL and restores the level afterwards.
class QuietCeresLog {
 public:
  QuietCeresLog();
  ~QuietCeresLog();
  QuietCeresLog(const QuietCeresLog&) = delete;
  QuietCeresLog& operator=(const QuietCeresLog&) = delete;

 private:
  int saved_;
};

// How the covariance s²·(JᵀJ)⁻¹ is computed at the optimum.
enum class CovarianceMethod {
  // ceres::Covariance (dense SVD of J, which it evaluates once more); the lab fits.
  ceres_dense_svd,
  // From the Jacobian already evaluated at the optimum: JᵀJ inverted by Eigen's full-pivot LU
  // (singular when the LU says it is not invertible), no further model evaluation; for models
  // where one evaluation is a whole simulation (calibrate). The standard error of a log-fitted
  // parameter is value·se(ln value).
  normal_equations,
};

struct LeastSquaresProblem {
  std::vector<std::string> names;
  // Bounds in the fitted (internal) parameterisation; both empty = unbounded (no bound is set on
  // the Ceres problem, no parameter is "at its bound", and none is judged undetermined by its
  // standard error against the bound interval).
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<bool> log_parameter;  // empty = none
  std::function<void(ceres::Problem&, double* parameters)> add_residuals;
  int max_iterations = 200;
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-10;
  CovarianceMethod covariance = CovarianceMethod::ceres_dense_svd;
};

struct LeastSquaresResult : FitOutcome {
  std::vector<double> parameters;  // reported parameterisation (exp() applied to log ones)
  std::vector<double> internal;    // fitted parameterisation
  std::vector<double> residuals;
  FitStatistics statistics;        // r2 left at 0: the caller knows what the measured values are
  bool evaluated = false;          // residuals and Jacobian evaluated, and finite, at the optimum
  std::string report;              // Ceres's BriefReport() of the best start
};

LeastSquaresResult solve_multistart(const LeastSquaresProblem& problem, const std::vector<std::vector<double>>& starts);

}  // namespace irme::identify
