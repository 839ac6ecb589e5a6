// irme/identify/master_curve_fit.hpp — stiffness master curve from a frequency sweep.
//
// Fits δ, α, β, γ and aT of the seed paper's Eqs 1–3 (irme/materials/master_curve.hpp) to
// measured moduli by bounded nonlinear least squares on log10 E (MPa):
//     minimise Σ (log10 E_measured − log10 E(T, lt; δ, α, β, γ, aT))²
// with the binder A–VTS (T in kelvin) and the reference temperature fixed (the CalME
// documentation notes that the curve is insensitive to them; defaults are the paper's Table 2)
// and lt from the test frequency (1/(2πf) by default, 1/f selectable). Levenberg–Marquardt in
// Ceres with automatic derivatives of the templated equations, started from several
// data-driven guesses (asymptotes beyond the measured extremes, β and γ by linear regression
// of the logit of the data, a range of aT); the best optimum is kept and its statistics
// (n, RMSE and R² of log10 E, standard errors and covariance) are reported. See
// docs/identification.md.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/identify/fit_statistics.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/materials/master_curve.hpp"

namespace irme::identify {

struct MasterCurveFitOptions {
  double A = 9.6307;                     // A–VTS intercept, T in kelvin (seed Table 2)
  double VTS = -3.5047;                  // A–VTS slope, T in kelvin
  double reference_temperature_C = 20.0;
  materials::LoadingTimeConvention loading_time = materials::LoadingTimeConvention::inverse_angular_frequency;
  int max_iterations = 200;              // per start
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-10;
  // Throws InputError("--option", ...) for a value out of range.
  void validate() const;
};

struct MasterCurveFitSummary : FitOutcome {  // usable, termination, message, iterations, starts
  materials::MasterCurve curve;  // fitted (with the options' A, VTS, reference, convention)
  FitStatistics statistics;      // residuals in log10 MPa; parameters delta, alpha, beta, gamma, aT
  std::vector<double> residuals_log10;  // measured − fitted, per point

  // The "fit" block of the material file.
  nlohmann::json to_json() const;
};

// Throws InputError for too few points (fewer than 6 for the five parameters), for a single
// temperature (aT is then not identifiable) or invalid options. Non-convergence is reported in
// the summary, not thrown.
MasterCurveFitSummary fit_master_curve(const FrequencySweep& sweep, const MasterCurveFitOptions& options = {});

// Sum of squared log10 residuals of a given curve on a sweep (for checks and tests).
double master_curve_ssr(const materials::MasterCurve& curve, const FrequencySweep& sweep);

}  // namespace irme::identify
