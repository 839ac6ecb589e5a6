// irme/simulate/calibration.hpp — fitting project parameters (φ by default) to measured MDD
// deflections (seed paper §3.1: "the only parameter to be calibrated is the shift factor φ").
//
// Residuals: r_i = log10(calculated_i) − log10(measured_i), one per measured row with a positive
// deflection; the calculated value is the simulation's deflection at the row's repetitions
// (interpolated linearly between the two hour boundaries around it), load and depth. Each
// parameter is a JSON pointer into the project document (its value must be a number, and one
// of the real-valued fields of calibration_parameters.hpp); a positive start value is fitted as
// its natural logarithm (so it stays positive), others as is. The project is parsed once; each
// trial applies the values to a copy of the typed Project (ProjectParameters).
// Minimiser: the shared fitting layer (identify/least_squares.hpp: Ceres Levenberg–Marquardt,
// one start, no bounds) on a DynamicNumericDiffCostFunction (central differences, every residual
// evaluation one full simulation). Standard errors from the Jacobian at the optimum
// (CovarianceMethod::normal_equations): Cov = s²·(JᵀJ)⁻¹, s² = SSR/(n − p), mapped through exp()
// by the delta method.
// docs/calibration.md has the details.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/identify/fit_statistics.hpp"
#include "irme/simulate/hvs_simulation.hpp"

namespace irme::simulate {

struct CalibrationOptions {
  std::vector<std::string> parameters{"/shift_factor"};  // JSON pointers into the project
  int max_iterations = 50;
  double function_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  // Called after every simulation with its count and rmse_log10 (NaN if it failed); may be empty.
  std::function<void(int, double)> progress;
  // Where each measured row came from ("mdd.csv:17", see read_deflections_csv), for the input
  // errors about a row; may be empty (the rows are then named "measured row <i>").
  std::vector<std::string> measured_locations;
};

struct CalibratedParameter {
  std::string pointer;
  double initial = 0.0;
  double value = 0.0;
  double standard_error = 0.0;
  bool log_transformed = false;
};

// The outcome (usable, termination, message, iterations, starts) as every fit of the shared
// fitting layer reports it; the message is Ceres's brief report and why the fit is not usable.
struct CalibrationSummary : identify::FitOutcome {
  std::vector<CalibratedParameter> parameters;
  double rmse_log10 = 0.0;
  std::size_t n = 0;                        // residuals used
  std::size_t skipped = 0;                  // measured rows with deflection <= 0
  int simulations = 0;
  // n, p, ssr, rmse, residual standard error, the covariance of the parameters as reported
  // (delta method for log-fitted ones) and their standard errors, in log10 of the deflection;
  // r2 is not computed (0). Unavailable (covariance_available false) when the Jacobian at the
  // optimum could not be evaluated or JᵀJ is singular.
  identify::FitStatistics statistics;
  std::vector<DeflectionRow> calculated;    // at the measured rows, in their order (skipped ones too)
  std::vector<DeflectionRow> curves;        // regular records with the calibrated values, for plots
};

// The project document with measurements matching the measured rows: depths, loads and stations
// are those of the measured file (in order of first appearance), records at the measured
// repetitions only. Throws InputError if a measured repetition count is beyond the test or a
// depth is not above the anchor, named by `locations[i]` when given (else "measured row <i+1>").
Project project_for_measurements(const nlohmann::json& document, const std::filesystem::path& directory,
                                 const std::vector<DeflectionRow>& measured,
                                 const std::vector<std::string>& locations = {});

// Calculated deflections at the measured rows for the document as it is.
std::vector<DeflectionRow> calculate_at_measured(const nlohmann::json& document, const std::filesystem::path& directory,
                                                 const std::vector<DeflectionRow>& measured, bool* usable = nullptr);

// Fits the parameters. Throws InputError for a pointer that does not name a number in the
// document ("--parameter"); numerical trouble is reported in the summary (usable = false).
CalibrationSummary calibrate(const nlohmann::json& document, const std::filesystem::path& directory,
                             const std::vector<DeflectionRow>& measured, const CalibrationOptions& options = {});

nlohmann::json calibration_json(const CalibrationSummary& s);

}  // namespace irme::simulate
