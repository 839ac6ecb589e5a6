// irme/materials/fatigue.hpp — CalME fatigue damage of HMA (seed paper Eqs 4–6).
//
//   ω   = (MN / (φ·MNp))^a                     MN millions of load applications, φ shift factor
//   a   = exp(α0 + α1·T)                        T in °C
//   MNp = A·(με/με_ref)^β·(E/E_ref)^γ·(Ei/E_ref)^δ
//
// με the tensile strain (microstrain), E the damaged and Ei the intact modulus (MPa) at the same
// temperature and loading time; με_ref = 200, E_ref = 3000 MPa by default. These constants are
// unrelated to the master curve's δ, α, β, γ. Damage is accumulated by time hardening (see
// time_hardening.hpp): with u = ω^(1/a), a block of ΔMN loads under constant conditions does
// u ← u + ΔMN/(φ·MNp).
#pragma once

#include <cmath>

namespace irme::materials {

struct FatigueModel {
  double A = 0.0;
  double alpha0 = 0.0;
  double alpha1 = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
  double delta = 0.0;
  double strain_ref_microstrain = 200.0;
  double E_ref_MPa = 3000.0;

  friend bool operator==(const FatigueModel&, const FatigueModel&) = default;
};

// The fitted constants of a FatigueModel on a scalar type T (double or a Ceres Jet), for
// identification; the reference strain and modulus stay plain numbers.
template <class T>
struct FatigueParameters {
  T A, alpha0, alpha1, beta, gamma, delta;
  double strain_ref_microstrain = 200.0;
  double E_ref_MPa = 3000.0;
};

inline FatigueParameters<double> fatigue_parameters(const FatigueModel& m) {
  return {m.A, m.alpha0, m.alpha1, m.beta, m.gamma, m.delta, m.strain_ref_microstrain, m.E_ref_MPa};
}
inline FatigueModel fatigue_model(const FatigueParameters<double>& f) {
  return {f.A, f.alpha0, f.alpha1, f.beta, f.gamma, f.delta, f.strain_ref_microstrain, f.E_ref_MPa};
}

// Damage exponent a = exp(α0 + α1·T).
template <class T>
T damage_exponent(const T& alpha0, const T& alpha1, double temperature_C) {
  using std::exp;
  return exp(alpha0 + alpha1 * temperature_C);
}

// MNp, in millions of loads.
template <class T, class S>
T allowable_MN(const T& A, const T& beta, const T& gamma, const T& delta, const S& strain_microstrain,
               const S& E_MPa, const S& Ei_MPa, double strain_ref_microstrain, double E_ref_MPa) {
  using std::pow;
  return A * pow(strain_microstrain / strain_ref_microstrain, beta) * pow(E_MPa / E_ref_MPa, gamma) *
         pow(Ei_MPa / E_ref_MPa, delta);
}

inline double damage_exponent(const FatigueModel& m, double temperature_C) {
  return damage_exponent(m.alpha0, m.alpha1, temperature_C);
}
inline double allowable_MN(const FatigueModel& m, double strain_microstrain, double E_MPa, double Ei_MPa) {
  return allowable_MN(m.A, m.beta, m.gamma, m.delta, strain_microstrain, E_MPa, Ei_MPa,
                      m.strain_ref_microstrain, m.E_ref_MPa);
}

}  // namespace irme::materials
