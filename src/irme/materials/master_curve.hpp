// irme/materials/master_curve.hpp — HMA stiffness master curve (seed paper Eqs 1–4).
//
//   log10 E = δ + α(1 − ω) / (1 + exp(β + γ·log10 tr))          E in MPa, tr in s, ω damage
//   log10 tr = log10 lt − aT·(log10 η − log10 η_ref)            lt loading time in s
//   log10 log10 η = A + VTS·log10 T                             η in cP, T in kelvin
//
// η_ref is the viscosity at the reference temperature (20 °C by default). Parameter sets that
// use Rankine are converted on reading: A_K = A_R + VTS·log10(9/5). The laboratory loading time
// is lt = 1/(2πf) by default, 1/f selectable (docs/materials.md, shared decisions).
//
// The equations are templates on the scalar type so that identification can differentiate them
// with Ceres Jets; MasterCurve::modulus_MPa is the double-precision convenience.
#pragma once

#include <cmath>
#include <numbers>

namespace irme::materials {

enum class LoadingTimeConvention {
  inverse_angular_frequency,  // lt = 1/(2πf)  ("1/(2*pi*f)", default)
  inverse_frequency,          // lt = 1/f      ("1/f")
};

inline double loading_time_s(double frequency_Hz, LoadingTimeConvention c) {
  return c == LoadingTimeConvention::inverse_angular_frequency
             ? 1.0 / (2.0 * std::numbers::pi * frequency_Hz)
             : 1.0 / frequency_Hz;
}

// Pavement rule (CalME documentation, shared decisions): an asphalt layer's temperature and
// loading time are taken one third of its thickness below its top, z = z_top + h/3 (m) ...
inline double layer_evaluation_depth_m(double layer_top_depth_m, double layer_thickness_m) {
  return layer_top_depth_m + layer_thickness_m / 3.0;
}
// ... and the loading time under a moving wheel is lt = (0.2 m + z)/v (s), v in m/s.
inline double pavement_loading_time_s(double depth_m, double speed_m_per_s) {
  return (0.2 + depth_m) / speed_m_per_s;
}

// A–VTS intercept for T in kelvin from one for T in Rankine: A_K = A_R + VTS·log10(9/5).
inline double A_kelvin_from_rankine(double A_rankine, double VTS) {
  return A_rankine + VTS * std::log10(9.0 / 5.0);
}

// log10 η (cP) at temperature T_C (°C), with A, VTS for T in kelvin.
template <class T>
T log10_viscosity_cP(const T& A, const T& VTS, double temperature_C) {
  using std::log10;
  using std::pow;
  return pow(T(10.0), A + VTS * log10(temperature_C + 273.15));
}

// log10 of the reduced time tr (s) from the log10 viscosities at the temperature and at the
// reference temperature.
template <class T>
T log10_reduced_time_of_viscosity(const T& log10_loading_time_s, const T& aT, const T& log10_viscosity,
                                  const T& log10_viscosity_ref) {
  return log10_loading_time_s - aT * (log10_viscosity - log10_viscosity_ref);
}

// log10 of the reduced time tr (s).
template <class T>
T log10_reduced_time(const T& log10_loading_time_s, const T& aT, const T& A, const T& VTS,
                     double temperature_C, double reference_temperature_C) {
  return log10_reduced_time_of_viscosity(log10_loading_time_s, aT, log10_viscosity_cP(A, VTS, temperature_C),
                                         log10_viscosity_cP(A, VTS, reference_temperature_C));
}

// log10 E (MPa) of the damaged master curve at reduced time tr; damage ω in [0, 1).
template <class T>
T log10_modulus_MPa(const T& delta, const T& alpha, const T& beta, const T& gamma,
                    const T& log10_tr, const T& damage) {
  using std::exp;
  return delta + alpha * (T(1.0) - damage) / (T(1.0) + exp(beta + gamma * log10_tr));
}

// A master curve with its shift model. Parameters in the units of the equations above.
struct MasterCurve {
  double delta = 0.0;
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
  double aT = 0.0;
  double A = 0.0;    // A–VTS intercept, T in kelvin
  double VTS = 0.0;  // A–VTS slope, T in kelvin
  double reference_temperature_C = 20.0;
  LoadingTimeConvention loading_time = LoadingTimeConvention::inverse_angular_frequency;

  friend bool operator==(const MasterCurve&, const MasterCurve&) = default;

  double log10_reduced_time(double temperature_C, double loading_time_s) const {
    return materials::log10_reduced_time(std::log10(loading_time_s), aT, A, VTS, temperature_C,
                                         reference_temperature_C);
  }
  // Modulus (MPa) at a temperature (°C) and loading time (s), for damage ω in [0, 1).
  double modulus_MPa(double temperature_C, double loading_time_s, double damage = 0.0) const {
    return std::pow(10.0, materials::log10_modulus_MPa(delta, alpha, beta, gamma,
                                                       log10_reduced_time(temperature_C, loading_time_s), damage));
  }
  // The intact and the damaged modulus (MPa) at one condition, each to the last bit what
  // modulus_MPa gives (the reduced time computed once).
  // Given log10 of the loading time and the log10 viscosity at the reference temperature
  // (log10_viscosity_cP(A, VTS, reference_temperature_C)), computed once by a caller.
  void moduli_MPa(double temperature_C, double log10_loading_time_s, double log10_viscosity_ref, double damage, double& intact,
                  double& damaged) const {
    const double log10_tr =
        materials::log10_reduced_time_of_viscosity(log10_loading_time_s, aT, log10_viscosity_cP(A, VTS, temperature_C), log10_viscosity_ref);
    intact = std::pow(10.0, materials::log10_modulus_MPa(delta, alpha, beta, gamma, log10_tr, 0.0));
    damaged = std::pow(10.0, materials::log10_modulus_MPa(delta, alpha, beta, gamma, log10_tr, damage));
  }
  // log10 of the intact modulus (MPa) and the damage sensitivity at one condition: at fixed
  // temperature and loading time, log10 E(ω) = log10 Ei − span·ω with span = α/(1+exp(β+γ·log10 tr)).
  double log10_intact_modulus_MPa(double temperature_C, double loading_time_s) const {
    return materials::log10_modulus_MPa(delta, alpha, beta, gamma,
                                        log10_reduced_time(temperature_C, loading_time_s), 0.0);
  }
  double damage_span(double temperature_C, double loading_time_s) const {
    return log10_intact_modulus_MPa(temperature_C, loading_time_s) - delta;
  }
  // Loading time (s) of a laboratory frequency (Hz) in this curve's convention.
  double loading_time_at_frequency_s(double frequency_Hz) const {
    return materials::loading_time_s(frequency_Hz, loading_time);
  }
  // Modulus (MPa) at a laboratory frequency (Hz), with this curve's loading-time convention.
  double modulus_at_frequency_MPa(double temperature_C, double frequency_Hz, double damage = 0.0) const {
    return modulus_MPa(temperature_C, materials::loading_time_s(frequency_Hz, loading_time), damage);
  }
};

}  // namespace irme::materials
