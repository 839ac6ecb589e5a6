#include "irme/identify/master_curve_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>

#include <ceres/ceres.h>
#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/identify/least_squares.hpp"

namespace irme::identify {
namespace {

constexpr int kParams = 5;  // delta, alpha, beta, gamma, aT
const std::array<const char*, kParams> kNames = {"delta", "alpha", "beta", "gamma", "aT"};

struct SweepPoint {
  double log10_lt;
  double temperature_C;
  double log10_E;
};

// Residual of one measured modulus: log10 E_measured − log10 E_model (MPa).
struct SweepResidual {
  SweepPoint point;
  double A, VTS, reference_temperature_C;
  template <class T>
  bool operator()(const T* p, T* residual) const {
    const T log10_tr = materials::log10_reduced_time(T(point.log10_lt), p[4], T(A), T(VTS), point.temperature_C,
                                                     reference_temperature_C);
    residual[0] = T(point.log10_E) - materials::log10_modulus_MPa(p[0], p[1], p[2], p[3], log10_tr, T(0.0));
    return true;
  }
};

// Shift of log10 tr per unit aT at a temperature: −(log10 η(T) − log10 η(T_ref)).
double shift_per_aT(double temperature_C, const MasterCurveFitOptions& o) {
  return -(materials::log10_viscosity_cP(o.A, o.VTS, temperature_C) -
           materials::log10_viscosity_cP(o.A, o.VTS, o.reference_temperature_C));
}

// β, γ by linear regression of z = ln(α/(y − δ) − 1) on x = log10 tr (the sigmoid linearised
// for fixed asymptotes and aT).
std::array<double, 2> logit_regression(const std::vector<SweepPoint>& pts, double delta, double alpha, double aT,
                                       const MasterCurveFitOptions& o) {
  double sx = 0, sz = 0, sxx = 0, sxz = 0;
  const double n = static_cast<double>(pts.size());
  for (const auto& p : pts) {
    const double x = p.log10_lt + aT * shift_per_aT(p.temperature_C, o);
    const double ratio = alpha / (p.log10_E - delta) - 1.0;
    const double z = std::log(std::max(ratio, 1e-6));
    sx += x;
    sz += z;
    sxx += x * x;
    sxz += x * z;
  }
  const double var = sxx - sx * sx / n;
  double gamma = var > 0 ? (sxz - sx * sz / n) / var : 0.5;
  if (!(gamma > 0.05)) gamma = 0.5;  // a wrong aT can give nonsense; fall back to a typical slope
  const double beta = (sz - gamma * sx) / n;
  return {beta, gamma};
}

}  // namespace

void MasterCurveFitOptions::validate() const {
  if (!std::isfinite(A)) throw InputError("--A", fmt::format("must be finite, got {}", A));
  if (!std::isfinite(VTS) || VTS >= 0) throw InputError("--VTS", fmt::format("must be negative, got {}", VTS));
  if (!std::isfinite(reference_temperature_C) || reference_temperature_C <= -273.15) {
    throw InputError("--reference-temperature", fmt::format("must be above absolute zero, got {}", reference_temperature_C));
  }
  // The same bound as a material file's (materials::material_from_json): beyond it log10 eta
  // overflows and every start failed with "ParameterBlock ... has at least one invalid value".
  if (const double v = A + VTS * std::log10(reference_temperature_C + 273.15); !(v <= 300.0)) {
    throw InputError("--A", fmt::format("the viscosity at the reference temperature overflows: A + VTS*log10(T_ref "
                                        "in K) = {} must be <= 300 (log10 log10 of the viscosity in cP)",
                                        v));
  }
  if (max_iterations < 1) throw InputError("--max-iterations", fmt::format("must be at least 1, got {}", max_iterations));
  if (!(function_tolerance > 0) || !(gradient_tolerance > 0) || !(parameter_tolerance > 0)) {
    throw InputError("tolerances", "must be positive");
  }
}

double master_curve_ssr(const materials::MasterCurve& curve, const FrequencySweep& sweep) {
  double ssr = 0;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const double r = std::log10(sweep.modulus_MPa[i]) -
                     std::log10(curve.modulus_at_frequency_MPa(sweep.temperature_C[i], sweep.frequency_Hz[i]));
    ssr += r * r;
  }
  return ssr;
}

MasterCurveFitSummary fit_master_curve(const FrequencySweep& sweep, const MasterCurveFitOptions& o) {
  o.validate();
  const std::size_t n = sweep.size();
  if (n < kParams + 1) {
    throw InputError(sweep.source, fmt::format("too few points for a master curve: {} (need at least {} for the "
                                               "{} parameters delta, alpha, beta, gamma, aT)",
                                               n, kParams + 1, kParams));
  }
  std::set<double> temperatures(sweep.temperature_C.begin(), sweep.temperature_C.end());
  if (temperatures.size() < 2) {
    throw InputError(sweep.source, fmt::format("all points are at one temperature ({} °C): aT cannot be identified; "
                                               "a master curve needs sweeps at two or more temperatures",
                                               *temperatures.begin()));
  }
  std::vector<SweepPoint> pts;
  pts.reserve(n);
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin, ysum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    SweepPoint p{std::log10(materials::loading_time_s(sweep.frequency_Hz[i], o.loading_time)), sweep.temperature_C[i],
                 std::log10(sweep.modulus_MPa[i])};
    ymin = std::min(ymin, p.log10_E);
    ymax = std::max(ymax, p.log10_E);
    ysum += p.log10_E;
    pts.push_back(p);
  }
  const double range = std::max(ymax - ymin, 0.1);

  // Bounds wide enough for mixtures and binders (any modulus unit), tight enough to keep the
  // sigmoid's flat directions (α → ∞, δ → −∞ when the data show no asymptote) finite.
  LeastSquaresProblem problem;
  problem.names.assign(kNames.begin(), kNames.end());
  problem.lower = {ymin - 3.0 * range - 3.0, 0.05 * range, -60.0, 1e-3, 0.0};
  problem.upper = {ymin + 0.1 * range, 7.0 * range + 6.0, 60.0, 10.0, 10.0};
  problem.add_residuals = [&](ceres::Problem& pb, double* params) {
    for (const auto& p : pts) {
      auto* cost = new ceres::AutoDiffCostFunction<SweepResidual, 1, kParams>(
          new SweepResidual{p, o.A, o.VTS, o.reference_temperature_C});
      pb.AddResidualBlock(cost, nullptr, params);
    }
  };
  problem.max_iterations = o.max_iterations;
  problem.function_tolerance = o.function_tolerance;
  problem.gradient_tolerance = o.gradient_tolerance;
  problem.parameter_tolerance = o.parameter_tolerance;

  // Data-driven starts: asymptotes a margin beyond the measured extremes, a few aT values,
  // β and γ from the linearised sigmoid.
  std::vector<std::vector<double>> starts;
  for (double margin : {0.15, 0.5, 1.5}) {
    for (double aT : {0.6, 1.0, 1.4, 2.0, 3.0}) {
      const double delta = ymin - margin * range;
      const double alpha = (ymax + margin * range) - delta;
      auto [beta, gamma] = logit_regression(pts, delta, alpha, aT, o);
      starts.push_back({delta, alpha, std::clamp(beta, -59.0, 59.0), std::clamp(gamma, 2e-3, 9.9), aT});
    }
  }
  const LeastSquaresResult r = solve_multistart(problem, starts);

  MasterCurveFitSummary s;
  static_cast<FitOutcome&>(s) = r;
  s.curve.delta = r.parameters[0];
  s.curve.alpha = r.parameters[1];
  s.curve.beta = r.parameters[2];
  s.curve.gamma = r.parameters[3];
  s.curve.aT = r.parameters[4];
  s.curve.A = o.A;
  s.curve.VTS = o.VTS;
  s.curve.reference_temperature_C = o.reference_temperature_C;
  s.curve.loading_time = o.loading_time;

  FitStatistics& st = s.statistics;
  st = r.statistics;
  double sst = 0;
  const double ymean = ysum / static_cast<double>(n);
  for (const auto& p : pts) sst += (p.log10_E - ymean) * (p.log10_E - ymean);
  st.r2 = sst > 0 ? 1.0 - st.ssr / sst : std::numeric_limits<double>::quiet_NaN();
  s.residuals_log10 = r.residuals;
  return s;
}

nlohmann::json MasterCurveFitSummary::to_json() const {
  nlohmann::json j;
  j["method"] = "bounded Levenberg-Marquardt least squares on log10 E (MPa), multi-start (Ceres Solver)";
  j["fitted"] = {"delta", "alpha", "beta", "gamma", "aT"};
  j["fixed"] = {{"A", curve.A}, {"VTS", curve.VTS}, {"reference_temperature_C", curve.reference_temperature_C}};
  j.update(outcome_to_json(*this));
  j.update(statistics_to_json(statistics, "_log10"));
  return j;
}

}  // namespace irme::identify
