#include "irme/identify/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <ceres/ceres.h>
#include <glog/logging.h>
#include <fmt/core.h>

namespace irme::identify {
namespace {


struct StartOutcome {
  std::vector<double> x;
  double cost = std::numeric_limits<double>::infinity();
  bool converged = false;
  ceres::Solver::Summary summary;
};

bool bounded(const LeastSquaresProblem& p) { return !p.lower.empty() || !p.upper.empty(); }

void set_bounds(ceres::Problem& pb, double* x, const LeastSquaresProblem& p) {
  if (!bounded(p)) return;
  for (std::size_t i = 0; i < p.names.size(); ++i) {
    pb.SetParameterLowerBound(x, static_cast<int>(i), p.lower[i]);
    pb.SetParameterUpperBound(x, static_cast<int>(i), p.upper[i]);
  }
}

bool is_log(const LeastSquaresProblem& p, std::size_t i) {
  return i < p.log_parameter.size() && p.log_parameter[i];
}

}  // namespace

QuietCeresLog::QuietCeresLog() : saved_(FLAGS_minloglevel) { FLAGS_minloglevel = google::GLOG_FATAL; }
QuietCeresLog::~QuietCeresLog() { FLAGS_minloglevel = saved_; }

LeastSquaresResult solve_multistart(const LeastSquaresProblem& p, const std::vector<std::vector<double>>& starts) {
  const QuietCeresLog quiet;
  const std::size_t np = p.names.size();
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.max_num_iterations = p.max_iterations;
  options.function_tolerance = p.function_tolerance;
  options.gradient_tolerance = p.gradient_tolerance;
  options.parameter_tolerance = p.parameter_tolerance;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.num_threads = 1;

  LeastSquaresResult result;
  StartOutcome best;
  for (const auto& start : starts) {
    StartOutcome o;
    o.x = start;
    if (bounded(p))
      for (std::size_t i = 0; i < np; ++i) o.x[i] = std::clamp(o.x[i], p.lower[i], p.upper[i]);
    ceres::Problem pb;
    p.add_residuals(pb, o.x.data());
    set_bounds(pb, o.x.data(), p);
    ceres::Solve(options, &pb, &o.summary);
    ++result.starts;
    o.converged = o.summary.termination_type == ceres::CONVERGENCE && std::isfinite(o.summary.final_cost);
    for (double v : o.x) o.converged = o.converged && std::isfinite(v);
    o.cost = std::isfinite(o.summary.final_cost) ? o.summary.final_cost : std::numeric_limits<double>::infinity();
    if (o.converged) ++result.starts_converged;
    const bool better = (o.converged && !best.converged) || (o.converged == best.converged && o.cost < best.cost);
    if (better || best.x.empty()) best = std::move(o);
  }

  result.usable = best.converged;
  result.termination = ceres::TerminationTypeToString(best.summary.termination_type);
  result.message = best.summary.message;
  if (!best.converged) {
    result.message = fmt::format("no start converged ({} tried; best: {}: {})", result.starts, result.termination,
                                 best.summary.message);
  }
  result.report = best.summary.BriefReport();
  result.iterations = static_cast<int>(best.summary.iterations.size());
  result.internal = best.x;

  // Residuals and covariance at the best optimum.
  ceres::Problem pb;
  std::vector<double> x = best.x;
  p.add_residuals(pb, x.data());
  double cost = 0;
  ceres::CRSMatrix jacobian;
  const bool evaluated = pb.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &result.residuals, nullptr, &jacobian);
  // Eigen's SVD (inside ceres::Covariance) crashes on a non-finite Jacobian (--A 250: log10 of the
  // viscosity about 1e241, segmentation fault); such an optimum has no covariance.
  bool finite_jacobian = evaluated;
  for (double v : jacobian.values) finite_jacobian = finite_jacobian && std::isfinite(v);
  for (double v : result.residuals) finite_jacobian = finite_jacobian && std::isfinite(v);
  FitStatistics& st = result.statistics;
  st.n = result.residuals.size();
  st.p = np;
  st.ssr = 0;
  for (double r : result.residuals) st.ssr += r * r;
  st.rmse = st.n ? std::sqrt(st.ssr / static_cast<double>(st.n)) : std::numeric_limits<double>::quiet_NaN();
  const double dof = static_cast<double>(st.n) - static_cast<double>(np);
  const double s2 = dof > 0 ? st.ssr / dof : std::numeric_limits<double>::quiet_NaN();
  st.residual_standard_error = std::sqrt(s2);

  result.evaluated = finite_jacobian;

  std::vector<double> cov_internal(np * np, std::numeric_limits<double>::quiet_NaN());
  if (p.covariance == CovarianceMethod::normal_equations) {
    if (std::isfinite(s2) && finite_jacobian) {
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(jacobian.num_rows, jacobian.num_cols);
      for (int r = 0; r < jacobian.num_rows; ++r)
        for (int k = jacobian.rows[r]; k < jacobian.rows[r + 1]; ++k) J(r, jacobian.cols[k]) = jacobian.values[k];
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
      st.covariance_available = lu.isInvertible();
      if (st.covariance_available) {
        const Eigen::MatrixXd inverse = lu.inverse();
        for (std::size_t i = 0; i < np; ++i)
          for (std::size_t j = 0; j < np; ++j)
            cov_internal[i * np + j] = inverse(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      }
    }
  } else {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.num_threads = 1;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> blocks = {{x.data(), x.data()}};
    st.covariance_available = std::isfinite(s2) && finite_jacobian && covariance.Compute(blocks, &pb) &&
                              covariance.GetCovarianceBlock(x.data(), x.data(), cov_internal.data());
  }

  result.parameters.resize(np);
  std::vector<double> jac(np, 1.0);  // d reported / d internal
  for (std::size_t i = 0; i < np; ++i) {
    result.parameters[i] = is_log(p, i) ? std::exp(x[i]) : x[i];
    if (is_log(p, i)) jac[i] = result.parameters[i];
  }
  // Converged but JᵀJ singular: some combination of the parameters is not determined by the data
  // (every measured stiffness ratio at 1, a sweep without spread), so the values are arbitrary.
  if (result.usable && !st.covariance_available) {
    result.usable = false;
    result.message = "the data do not determine the parameters: J^T J is singular at the optimum (no covariance; " +
                     result.message + ")";
  }
  if (st.covariance_available) {
    st.covariance.assign(np, std::vector<double>(np));
    for (std::size_t i = 0; i < np; ++i) {
      for (std::size_t j = 0; j < np; ++j) st.covariance[i][j] = s2 * cov_internal[i * np + j] * jac[i] * jac[j];
    }
  }
  for (std::size_t i = 0; i < np; ++i) {
    ParameterEstimate e;
    e.name = p.names[i];
    e.value = result.parameters[i];
    const double inf = std::numeric_limits<double>::infinity();
    const double lower = bounded(p) ? p.lower[i] : -inf, upper = bounded(p) ? p.upper[i] : inf;
    e.lower_bound = is_log(p, i) ? std::exp(lower) : lower;
    e.upper_bound = is_log(p, i) ? std::exp(upper) : upper;
    const double tol = 1e-6 * (upper - lower);
    e.at_bound = bounded(p) && (x[i] - lower <= tol || upper - x[i] <= tol);
    if (!st.covariance_available) {
      e.standard_error = std::numeric_limits<double>::quiet_NaN();
    } else if (p.covariance == CovarianceMethod::normal_equations) {
      e.standard_error = jac[i] * std::sqrt(std::max(0.0, s2 * cov_internal[i * np + i]));
    } else {
      e.standard_error = std::sqrt(std::max(st.covariance[i][i], 0.0));
    }
    st.parameters.push_back(e);
  }
  // A parameter whose standard error (in the fitted, internal units: ln A for A) is wider than
  // its whole bound interval is not determined by the data: its value is wherever the solver
  // stopped, typically on a bound (beams that lose no stiffness gave A = 1e10 and beta = +2,
  // both at their bounds, "usable"). Such a fit is not usable (docs/identification.md).
  if (result.usable && st.covariance_available && bounded(p)) {
    std::string undetermined;
    for (std::size_t i = 0; i < np; ++i) {
      const double se_internal = std::sqrt(std::max(s2 * cov_internal[i * np + i], 0.0));
      const double width = p.upper[i] - p.lower[i];
      if (!(se_internal <= width)) {
        undetermined += fmt::format("{}{} = {:.6g}{} (standard error {:.3g}{} against bounds [{:.6g}, {:.6g}])",
                                    undetermined.empty() ? "" : "; ", p.names[i], result.parameters[i],
                                    st.parameters[i].at_bound ? ", at its bound" : "", se_internal,
                                    is_log(p, i) ? " in ln" : "", st.parameters[i].lower_bound,
                                    st.parameters[i].upper_bound);
      }
    }
    if (!undetermined.empty()) {
      result.usable = false;
      result.message = "the data do not determine the parameters: " + undetermined;
    }
  }
  return result;
}

}  // namespace irme::identify
