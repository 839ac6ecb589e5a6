// irme/identify/fatigue_fit.hpp — CalME fatigue damage parameters from 4PB beam tests.
//
// Method (seed paper §3.3.2, calme-materials §3.4, shared decisions "Fatigue damage"): with the
// mix's master curve known, every constant-strain beam is simulated with continuous time
// hardening at its own temperature, frequency and strain, φ = 1
// (irme/materials/time_hardening.hpp), and the parameters of Eqs 4–6 are fitted by bounded
// nonlinear least squares on the stiffness ratio
//     minimise Σ_beams Σ_points (SR_measured − E(N)/Ei)²
// SR_measured = measured stiffness / the beam's initial stiffness (median of its logged
// stiffnesses up to `initial_cycle`, 50 by default); E and Ei from the damaged and intact master
// curve. Only points with SR_measured ≥ the cutoff (0.3) are used (below it macro-cracking
// dominates the beam). Fitted: A, β, α0 with γ = β/2, δ = 0, α1 = 0 unless freed; α1 needs beams
// at two or more temperatures and δ at two or more (temperature, frequency) conditions. A is
// fitted as ln A (reported as A by the delta method). Derivatives are exact (Ceres Jets through
// the closed-form beam solution). Starts: for each of a few α0, β from the spread of the
// beams' equivalent A values and A from their geometric mean; the lowest converged cost wins.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/identify/fit_statistics.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/materials/fatigue.hpp"
#include "irme/materials/master_curve.hpp"

namespace irme::identify {

struct FatigueFitOptions {
  double stiffness_ratio_cutoff = 0.3;  // points with measured E/Ei below are ignored
  double initial_cycle = 50;            // Ei_measured = median stiffness at cycles ≤ this
  bool free_gamma = false;              // otherwise γ = β/2
  bool free_delta = false;              // otherwise δ = 0
  bool free_alpha1 = false;             // otherwise α1 = 0
  double strain_ref_microstrain = 200.0;
  double E_ref_MPa = 3000.0;
  int max_iterations = 200;             // per start
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-10;
  // Throws InputError("--option", ...) for a value out of range.
  void validate() const;
};

// Parses the CLI's --free list ("gamma,delta,alpha1", any subset); throws InputError("--free").
void parse_free_parameters(const std::string& list, FatigueFitOptions& options);

struct BeamFitResult {
  std::string specimen;
  double temperature_C = 0.0, frequency_Hz = 0.0, strain_microstrain = 0.0;
  double initial_stiffness_MPa = 0.0;       // measured (median up to initial_cycle)
  double model_initial_modulus_MPa = 0.0;   // Ei from the master curve
  std::size_t points_used = 0;
  double rmse = 0.0;                        // stiffness ratio, points used
  std::optional<double> measured_cycles_to_half_stiffness;  // nullopt if never below 0.5
  double fitted_cycles_to_half_stiffness = 0.0;
  // For plots: the measured ratios (all points) and the fitted curve.
  double model_ratio_at_initial_cycle = 1.0;  // fitted E/Ei at options.initial_cycle
  std::vector<double> cycles, measured_ratio;
  std::vector<double> curve_cycles, curve_ratio;
};

// The stiffness loss a fatigue fit needs at least (one beam's lowest measured ratio used ≤ 1 − this),
// or the data do not determine the damage law: the fit is not usable (its message says so).
inline constexpr double kMinFatigueLoss = 0.10;

struct FatigueFitSummary : FitOutcome {  // usable, termination, message, iterations, starts
  materials::FatigueModel fatigue;   // fitted (tied/fixed parameters filled in)
  FitStatistics statistics;          // residuals in stiffness ratio; parameters A, beta, alpha0 [, gamma, delta, alpha1]
  std::vector<BeamFitResult> beams;
  FatigueFitOptions options;
  // Diagnostics that do not make the fit unusable, e.g. a beam whose fitted model has lost more
  // than 2 % of its stiffness by the initial cycle (the measured initial stiffness, and so every
  // measured ratio of that beam, is then biased; consider a smaller --initial-cycle).
  std::vector<std::string> warnings;

  // The "fit" block of the material file.
  nlohmann::json to_json() const;
};

// Throws InputError for: no beam, a beam with no stiffness logged up to initial_cycle, too few
// points above the cutoff for the parameters, all beams at one strain level (within 20 %; β is then not
// identifiable), α1 or δ freed without the conditions that identify them, invalid options. Non-convergence is reported in the summary.
FatigueFitSummary fit_fatigue(const FatigueData& data, const materials::MasterCurve& master_curve,
                              const FatigueFitOptions& options = {});

// Measured cycles at which a beam's stiffness ratio first falls through `ratio`: linear
// interpolation of the ratio in log10 cycles between the last point at or above and the first
// point below. nullopt if it never falls below.
std::optional<double> measured_cycles_to_ratio(const std::vector<double>& cycles, const std::vector<double>& ratios,
                                               double ratio);

}  // namespace irme::identify
