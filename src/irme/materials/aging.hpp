// irme/materials/aging.hpp — binder aging of asphalt layers: the MEPDG Global Aging System (GAS)
// gives the increase ΔA of the A–VTS relation, and CalME's aging-factor procedure turns it into
// one multiplier E_aged/E_unaged applied to the master-curve modulus at every temperature.
//
// Sources. CalME (hardening-ageing help page, shared spec design-mode.md §4, calme-materials.md
// §4): aging raises A of log10 log10 η = A + VTS·log10 T by ΔA; because that only slides the
// master curve, CalME evaluates the ratio of aged to unaged modulus at the temperature T* where
// the UNAGED modulus at 10 Hz equals 10^(δ+α/2) (the inflection of the sigmoid) and applies that
// ratio at every temperature (equivalent to raising δ by log10 of it). CalME's own ΔA equation is
// not public; irme uses the fully specified MEPDG GAS (Mirza & Witczak 1995; NCHRP 1-37A Part 2
// Ch. 2), with the constants as transcribed in the shared spec (data/models/mepdg-global-aging.json;
// they could not be re-checked against the primary report in this project, see
// docs/distress-models.md):
//   short-term (plant + laydown):  log log η_t0 = a0 + a1·log log η_orig,
//       a0 = 0.054405 + 0.004082·code, a1 = 0.972035 + 0.010886·code,
//       code −1/0/1/2 = excellent/average/fair/poor mix-laydown hardening resistance;
//   surface long-term:             log log η_aged(t) = (log log η_t0 + A_g·t)/(1 + B_g·t),
//       A_g = −0.004166 + 1.41213·C + C·log MAAT + D·log log η_t0,   B_g = 0.197725 + 0.068384·log C,
//       log C = 274.4946 − 193.831·log T_R + 33.9366·(log T_R)²,
//       D = −14.5521 + 10.47662·log T_R − 1.88161·(log T_R)²;
//   η in cP, t in months, T_R the temperature (Rankine) AT WHICH the viscosity is evaluated,
//   MAAT in °F the temperature that DRIVES aging. All logs base 10.
//
// What irme does (docs/distress-models.md "Aging"):
//   * The master curve's A–VTS describes the binder as constructed ("binder_state":
//     "as_constructed", default: η_t0 = η of the material, ΔA(0) = 0) or the original tank binder
//     ("original": η_t0 from the short-term model, so ΔA(0) > 0 is the plant/laydown hardening).
//   * ΔA(t) = log log η_aged(t, T*) − log log η_material(T*): the GAS is evaluated at the
//     aging-factor temperature T*, so the shifted A–VTS line (same VTS) passes exactly through the
//     GAS's aged viscosity where the factor is computed.
//   * Driving temperature (MAAT of the GAS): CalME drives ΔA with the pavement temperature at one
//     third of the layer depth; irme uses a constant per layer, by default the mean of the hourly
//     temperatures at the layer's one-third depth over the climate year (the design engine
//     computes it with mean_temperature_C); "air_mean" (mean annual air temperature, the GAS's own
//     MAAT) or a fixed value may be chosen instead. Must be above −17.78 °C (0 °F: log MAAT).
//   * Aging factor AF(t) = E(T*, lt10; A+ΔA) / E(T*, lt10; A), lt10 the 10 Hz loading time in the
//     curve's convention; the reference viscosity η_ref of the reduced time stays the UNAGED one
//     (aging is an increase of η relative to the material's fixed reference). E is then multiplied
//     by AF at every temperature, loading time and damage (δ_aged = δ + log10 AF).
//   * "aging": "none" gives AF = 1 and ΔA = 0 throughout.
//
// Units: temperatures in °C at the interface (converted internally to °F / Rankine / kelvin),
// age in months (a month = 365/12 days; use age_months_from_days), viscosity in cP.
#pragma once

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "irme/materials/master_curve.hpp"

namespace irme::materials {

// Constants of the MEPDG Global Aging System (defaults = shared spec / data/models/mepdg-global-aging.json).
struct GlobalAgingConstants {
  // short-term: a0 = a0_base + a0_per_code·code, a1 = a1_base + a1_per_code·code
  double a0_base = 0.054405;
  double a0_per_code = 0.004082;
  double a1_base = 0.972035;
  double a1_per_code = 0.010886;
  // surface long-term: A_g = A_base + A_C·C + A_C_logMAAT·C·log MAAT + A_D·D·loglog η_t0
  double A_base = -0.004166;
  double A_C = 1.41213;
  double A_C_logMAAT = 1.0;
  double A_D = 1.0;
  // B_g = B_base + B_logC·log C
  double B_base = 0.197725;
  double B_logC = 0.068384;
  // log C = logC_0 + logC_1·log T_R + logC_2·(log T_R)²
  double logC_0 = 274.4946;
  double logC_1 = -193.831;
  double logC_2 = 33.9366;
  // D = D_0 + D_1·log T_R + D_2·(log T_R)²
  double D_0 = -14.5521;
  double D_1 = 10.47662;
  double D_2 = -1.88161;

  friend bool operator==(const GlobalAgingConstants&, const GlobalAgingConstants&) = default;
};

enum class AgingModelKind { none, mepdg_global };
enum class BinderState { as_constructed, original };
enum class AgingDrivingTemperature {
  layer_mean,  // mean hourly temperature at the layer's one-third depth over the climate year (default)
  air_mean,    // mean annual air temperature of the weather (the GAS's MAAT)
  fixed,       // AgingParameters::driving_temperature_C
};

struct AgingParameters {
  AgingModelKind model = AgingModelKind::mepdg_global;
  BinderState binder_state = BinderState::as_constructed;
  int hardening_code = 0;  // −1 excellent, 0 average, 1 fair, 2 poor (short-term model only)
  AgingDrivingTemperature driving = AgingDrivingTemperature::layer_mean;
  double driving_temperature_C = 0.0;  // used when driving == fixed
  double factor_frequency_Hz = 10.0;   // frequency at which T* and the factor are evaluated
  GlobalAgingConstants constants;

  friend bool operator==(const AgingParameters&, const AgingParameters&) = default;
};

// Age in months of `days` days (a month = 365/12 days, as the life's 365-day years).
inline double age_months_from_days(double days) { return days * 12.0 / 365.0; }

// Temperature conversions used by the GAS.
inline double fahrenheit_from_celsius(double T_C) { return 1.8 * T_C + 32.0; }
inline double rankine_from_celsius(double T_C) { return 1.8 * (T_C + 273.15); }

// ---- the GAS equations (templated on the scalar for fits) ----------------------------------

// log log η_t0 (cP) after short-term (plant + laydown) aging.
template <class T>
T gas_short_term_loglog(const T& loglog_original, int hardening_code, const GlobalAgingConstants& c) {
  const double a0 = c.a0_base + c.a0_per_code * hardening_code;
  const double a1 = c.a1_base + c.a1_per_code * hardening_code;
  return a0 + a1 * loglog_original;
}

// The surface long-term coefficients A_g (1/month), B_g (1/month) at a viscosity temperature
// (°C) and driving temperature (°C), for the as-constructed log log η_t0 at that temperature.
struct GasRates {
  double A = 0.0;
  double B = 0.0;
};
inline GasRates gas_surface_rates(double loglog_t0, double viscosity_temperature_C, double driving_temperature_C,
                                  const GlobalAgingConstants& c) {
  const double lt = std::log10(rankine_from_celsius(viscosity_temperature_C));
  const double logC = c.logC_0 + c.logC_1 * lt + c.logC_2 * lt * lt;
  const double C = std::pow(10.0, logC);
  const double D = c.D_0 + c.D_1 * lt + c.D_2 * lt * lt;
  const double log_maat = std::log10(fahrenheit_from_celsius(driving_temperature_C));
  return {c.A_base + c.A_C * C + c.A_C_logMAAT * C * log_maat + c.A_D * D * loglog_t0, c.B_base + c.B_logC * logC};
}

// log log η (cP) at the surface after `age_months` months: (x0 + A_g·t)/(1 + B_g·t).
inline double gas_surface_loglog(double loglog_t0, double age_months, double viscosity_temperature_C,
                                 double driving_temperature_C, const GlobalAgingConstants& c) {
  const GasRates r = gas_surface_rates(loglog_t0, viscosity_temperature_C, driving_temperature_C, c);
  return (loglog_t0 + r.A * age_months) / (1.0 + r.B * age_months);
}

// ---- CalME's aging factor --------------------------------------------------------------------

// T* (°C): the temperature at which the unaged modulus at `frequency_Hz` (in the curve's
// loading-time convention) is 10^(δ+α/2). Bracketed root search on [−100, 200] °C; throws
// std::domain_error if the curve never crosses that value there (aT ≤ 0 or a degenerate curve).
double aging_factor_temperature_C(const MasterCurve& curve, double frequency_Hz = 10.0);

// E(T, lt; A+ΔA)/E(T, lt; A) with the unaged reference viscosity kept (see above).
double aging_modulus_ratio(const MasterCurve& curve, double delta_A, double temperature_C, double loading_time_s);

// One layer's aging law, precomputed for its master curve (T*, η_t0 at T*, the GAS rates).
// Cheap to evaluate per increment. For model == none every age gives ΔA = 0 and factor 1.
class AgingLaw {
 public:
  AgingLaw() = default;  // no aging
  // `driving_temperature_C` is the resolved driving temperature of this layer (see above).
  AgingLaw(const AgingParameters& parameters, const MasterCurve& curve, double driving_temperature_C);

  bool active() const { return active_; }
  double factor_temperature_C() const { return T_star_C_; }
  // ΔA after `age_months` (≥ 0) months since construction.
  double delta_A(double age_months) const;
  // Aging factor E_aged/E_unaged after `age_months` months (1 at age 0 for "as_constructed").
  double factor(double age_months) const;

 private:
  bool active_ = false;
  MasterCurve curve_{};
  double T_star_C_ = 0.0;
  double lt_s_ = 0.0;
  double loglog_material_ = 0.0;  // log log η of the master curve's A–VTS at T*
  double loglog_t0_ = 0.0;        // as constructed (after short-term aging)
  GasRates rates_{};
};

// Mean (°C) of a series of temperatures — the default driving temperature of a layer is the mean
// of its hourly temperatures at one-third depth over the climate year. Throws
// std::invalid_argument for an empty series.
double mean_temperature_C(std::span<const double> temperatures_C);

// ---- reading -----------------------------------------------------------------------------------
// The "aging" value of an asphalt layer or of the project (docs/distress-models.md):
//   "none"  |  "mepdg_global"  |  {"model": "mepdg_global" | "none",
//     "binder_state": "as_constructed" | "original", "hardening_code": -1..2 (or "excellent",
//     "average", "fair", "poor"), "driving_temperature": "layer_mean" | "air_mean" | "17 C",
//     "factor_frequency": "10 Hz", "constants": {...} | "path/to/constants.json"}
// Strict (unknown keys are InputErrors naming the pointer). `base_dir` resolves a constants path.
// A fixed driving temperature must be above -17.78 C (0 F) and at most 100 C.
AgingParameters read_aging(const nlohmann::json& value, const std::string& where,
                           const std::filesystem::path& base_dir = {});
// A GAS constants object ({"source": "...", "generation": "...", "constants": {...}} file form or the bare
// constants object); every constant required.
GlobalAgingConstants read_global_aging_constants(const nlohmann::json& value, const std::string& where);

}  // namespace irme::materials
