// irme/materials/time_hardening.hpp — accumulating CalME fatigue damage by time hardening, and
// the constant-strain four-point-bending (4PB) beam test simulated to the continuous limit.
//
// Method (seed paper §3.4 and Eqs 4–6; shared decisions "Fatigue damage"): with u = ω^(1/a),
// a block of ΔMN millions of loads under constant conditions does u ← u + ΔMN/(φ·MNp). "Time
// hardening" = first find the loads that would have caused the present damage under the present
// conditions (equivalent_MN), then add the block's loads.
//
// Constant-strain beam. At the beam's temperature T and loading time lt (from the frequency, in
// the master curve's convention), the damaged master curve gives log10 E = log10 Ei − s·ω with
// s = log10 Ei − δ (MasterCurve::damage_span), so E/Ei = 10^(−s·ω) and
//     MNp(ω) = MNp0·exp(c·ω),  MNp0 = MNp(E = Ei),  c = −γ_f·s·ln 10
// (γ_f the fatigue γ). The continuous limit dMN/du = φ·MNp(E(u^a)) integrates in closed form:
//     MN(ω) = φ·MNp0·∫0^ω e^(c·w)·(1/a)·w^(1/a−1) dw = φ·MNp0·ω^b·M(b, b+1, c·ω),   b = 1/a,
// with M Kummer's confluent hypergeometric function, summed by its everywhere convergent series
// (positive terms; Kummer's transformation for c < 0). So cycles to a stiffness ratio are exact
// (no stepping), and the stiffness ratio at given cycles comes from inverting this monotone
// function by safeguarded Newton in log ω. docs/materials.md gives the derivation and the
// convergence evidence (a stepped block simulation converges to it; it reproduces the noise-free
// cycles_to_half_stiffness of tests/data/lab/*/parameters.json).
//
// The beam functions are templates on the scalar of the fatigue parameters (double or a Ceres
// Jet) for identification: the inversion runs in double and the result is corrected with one
// Newton step in T, which gives the exact derivatives (implicit function theorem). No adaptive
// branching depends on the parameters except series lengths, whose truncation is below 1e-16.
//
// Units: cycles are load applications, MN millions of them; strain in microstrain (magnitude of
// the tensile strain); moduli in MPa; temperatures in °C; frequency in Hz.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "irme/materials/fatigue.hpp"
#include "irme/materials/master_curve.hpp"

namespace irme::materials {

// Value of a double or of a Ceres Jet (its .a), for branching and for the double solver.
template <class T>
double scalar_part(const T& v) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(v);
  } else {
    return v.a;
  }
}

// ---------------------------------------------------------------------------------------------
// Single time-hardening block under constant conditions.

// Equivalent loads (MN) that cause `damage` under the present MNp, a and φ: φ·MNp·ω^(1/a).
template <class T>
T equivalent_MN(const T& damage, const T& MNp, const T& a, const T& shift_factor) {
  using std::pow;
  if (scalar_part(damage) <= 0.0) return T(0.0);
  return shift_factor * MNp * pow(damage, T(1.0) / a);
}

// Damage after ΔMN more loads: ω = ((MN_eq + ΔMN)/(φ·MNp))^a = (ω0^(1/a) + ΔMN/(φ·MNp))^a.
// Not clamped (the beam and identification need the smooth law); see the pavement overload.
template <class T>
T damage_after_block(const T& damage, const T& delta_MN, const T& MNp, const T& a,
                     const T& shift_factor) {
  using std::pow;
  const T u0 = scalar_part(damage) <= 0.0 ? T(0.0) : pow(damage, T(1.0) / a);
  const T u = u0 + delta_MN / (shift_factor * MNp);
  if (scalar_part(u) <= 0.0) return T(0.0);
  return pow(u, a);
}

// Default upper bound of pavement damage (the asphalt keeps 10^(0.001·span) above its lower
// asymptote). CalME does not document one for asphalt; the simulation may pass its own.
inline constexpr double kDefaultMaxDamage = 0.999;

// A pavement block with CalME's non-iterative rule: strain and moduli are held at the values
// at the start of the increment. `E_MPa` is the damaged modulus E(ω0), `Ei_MPa` the intact one,
// both at the layer's temperature and loading time; `strain_microstrain` the tensile strain
// (a non-positive strain does no damage). Returns min(ω, max_damage).
double damage_after_block(const FatigueModel& fatigue, double damage, double delta_MN,
                          double strain_microstrain, double E_MPa, double Ei_MPa,
                          double temperature_C, double shift_factor,
                          double max_damage = kDefaultMaxDamage);

// ---------------------------------------------------------------------------------------------
// Constant-strain 4PB beam.

struct BeamTest {
  double temperature_C = 20.0;
  double frequency_Hz = 10.0;
  double strain_microstrain = 200.0;
  double shift_factor = 1.0;  // φ; 1 in the laboratory
};

// What the master curve says about a beam's condition (independent of the fatigue parameters;
// compute once per beam in a fit). A caller that prefers a measured initial stiffness as Ei may
// fill it in directly: intact_modulus_MPa = Ei, span = log10 Ei − δ.
struct BeamCondition {
  double loading_time_s = 0.0;
  double intact_modulus_MPa = 0.0;  // Ei
  double span = 0.0;                // s = log10 Ei − δ: log10(E/Ei) = −s·ω
};
BeamCondition beam_condition(const MasterCurve& master_curve, const BeamTest& beam);

namespace detail {

// M(b, b+1, x) = Σ b/(b+n)·x^n/n! (x ≥ 0), or e^x·Σ x'^n/((b+1)…(b+n)) with x' = −x (x < 0).
template <class T>
T kummer_b_b1(const T& b, const T& x) {
  using std::exp;
  const double xs = scalar_part(x);
  T sum = T(1.0);
  T term = T(1.0);
  if (xs >= 0.0) {
    for (int n = 1; n < 2000; ++n) {
      term = term * x / double(n);
      const T add = term * b / (b + double(n));
      sum = sum + add;
      if (double(n) > xs && scalar_part(add) <= 1e-17 * scalar_part(sum)) break;
    }
    return sum;
  }
  const T y = -x;
  for (int n = 1; n < 2000; ++n) {
    term = term * y / (b + double(n));
    sum = sum + term;
    if (double(n) > -xs && scalar_part(term) <= 1e-17 * scalar_part(sum)) break;
  }
  return exp(x) * sum;
}

// The fatigue-dependent constants of a beam: a, b = 1/a, φ·MNp0 and c.
template <class T>
struct BeamLaw {
  T a, b, phi_MNp0, c;
};

template <class T>
BeamLaw<T> beam_law(const BeamCondition& cond, const FatigueParameters<T>& f, const BeamTest& beam) {
  using std::exp;
  BeamLaw<T> law;
  law.a = damage_exponent(f.alpha0, f.alpha1, beam.temperature_C);
  law.b = T(1.0) / law.a;
  law.phi_MNp0 = beam.shift_factor * allowable_MN(f.A, f.beta, f.gamma, f.delta, beam.strain_microstrain,
                                                  cond.intact_modulus_MPa, cond.intact_modulus_MPa,
                                                  f.strain_ref_microstrain, f.E_ref_MPa);
  law.c = -f.gamma * (cond.span * std::log(10.0));
  return law;
}

template <class T>
T law_MN(const BeamLaw<T>& law, const T& damage) {
  using std::pow;
  if (scalar_part(damage) <= 0.0) return T(0.0);
  return law.phi_MNp0 * pow(damage, law.b) * kummer_b_b1(law.b, law.c * damage);
}

// dMN/dω = φ·MNp0·b·ω^(b−1)·e^(c·ω).
template <class T>
T law_dMN_ddamage(const BeamLaw<T>& law, const T& damage) {
  using std::exp;
  using std::pow;
  return law.phi_MNp0 * law.b * pow(damage, law.b - T(1.0)) * exp(law.c * damage);
}

// Damage reached after MN (>0) millions of cycles, for double parameters; `guess` (>0) warm-starts.
double solve_damage(const BeamLaw<double>& law, double MN, double guess);

}  // namespace detail

// MN (millions of cycles) for the beam to reach `damage` (continuous time hardening).
template <class T>
T beam_MN_at_damage(const BeamCondition& cond, const FatigueParameters<T>& f, const BeamTest& beam,
                    const T& damage) {
  return detail::law_MN(detail::beam_law(cond, f, beam), damage);
}

// Damage of the beam after `cycles` load cycles (not millions), continuous time hardening.
// +infinity if the damage diverges before (possible only for a fatigue γ > 0).
template <class T>
T beam_damage_at_cycles(const BeamCondition& cond, const FatigueParameters<T>& f, const BeamTest& beam,
                        double cycles, double guess = 0.0) {
  if (cycles <= 0.0) return T(0.0);
  const auto law = detail::beam_law(cond, f, beam);
  const detail::BeamLaw<double> law_d{scalar_part(law.a), scalar_part(law.b), scalar_part(law.phi_MNp0),
                                      scalar_part(law.c)};
  const double MN = cycles * 1e-6;
  const double w = detail::solve_damage(law_d, MN, guess);
  if constexpr (std::is_arithmetic_v<T>) {
    return w;
  } else {
    if (!std::isfinite(w)) return T(w);
    const T wt = T(w);
    return wt - (detail::law_MN(law, wt) - MN) / detail::law_dMN_ddamage(law, wt);
  }
}

// log10(E/Ei) of the beam after `cycles` cycles: −s·ω.
template <class T>
T beam_log10_stiffness_ratio_at_cycles(const BeamCondition& cond, const FatigueParameters<T>& f,
                                       const BeamTest& beam, double cycles, double guess = 0.0) {
  return -cond.span * beam_damage_at_cycles(cond, f, beam, cycles, guess);
}

// Damage at each of `cycles` (any order; sorted input is fastest, each solve warm-starts from
// the previous one). out.size() must equal cycles.size().
template <class T>
void beam_damages_at_cycles(const BeamCondition& cond, const FatigueParameters<T>& f, const BeamTest& beam,
                            std::span<const double> cycles, std::span<T> out) {
  double guess = 0.0;
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    out[i] = beam_damage_at_cycles(cond, f, beam, cycles[i], guess);
    const double w = scalar_part(out[i]);
    guess = std::isfinite(w) && w > 0.0 ? w : 0.0;
  }
}

// One point of a beam's stiffness curve.
struct BeamPoint {
  double cycles = 0.0;
  double stiffness_MPa = 0.0;
  double stiffness_ratio = 1.0;  // E/Ei
  double damage = 0.0;
};

// The beam's stiffness curve at the given cycle counts (continuous limit).
std::vector<BeamPoint> beam_response(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                     const BeamTest& beam, std::span<const double> cycles);

// Cycles (not millions) for the beam to fall to stiffness ratio E/Ei = `ratio` in (0, 1),
// exact closed form. Throws std::invalid_argument for a ratio outside (0, 1).
double cycles_to_stiffness_ratio(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                 const BeamTest& beam, double ratio);

// ---------------------------------------------------------------------------------------------
// The checks of a simulated beam test (`irme fatigue-test`), for every caller that takes a beam's
// conditions from a user (the Python module's beam_curve and cycles_to_stiffness_ratio). Errors are
// irme::InputError naming the caller's field for each value: the CLI's options by default.
struct BeamTestFields {
  std::string temperature = "--temperature";
  std::string frequency = "--frequency";
  std::string strain = "--strain";
  std::string shift_factor = "--shift-factor";
  std::string ratio = "--until-stiffness-ratio";
  std::string cycles = "cycles";
  std::string damage_exponent = "/fatigue/alpha0";  // the field blamed for an absurd a at the temperature
};

// The beam's conditions: temperature above absolute zero and in kTemperatureRange_C, frequency > 0
// and in kFrequencyRange_Hz, strain > 0, shift factor > 0 (all finite), and the fatigue law's
// damage exponent a = exp(alpha0 + alpha1*T) in [0.001, 1000] at the test temperature.
void check_beam_test(const FatigueModel& fatigue, const BeamTest& beam, const BeamTestFields& fields = {});

// The model's damage is below 1: the damaged master curve log10 E = log10 Ei − s·ω cannot fall
// below its lower asymptote 10^delta. Throws InputError(field) for a damage >= 1 (or NaN), the
// message starting with `what` ("stiffness ratio 0.01", "30000000 cycles") and ending with
// "; <note>" if a note is given:
//   stiffness ratio 0.01 needs damage 1.212 >= 1 at 20 C and 10 Hz: the damaged master curve cannot
//   fall below 10^delta = 200 MPa (ratio 0.02238 of Ei = 8938 MPa)
void check_beam_damage_below_one(const MasterCurve& master_curve, const BeamTest& beam, double damage,
                                 const std::string& field, const std::string& what, const std::string& note = "");

// cycles_to_stiffness_ratio after the checks of `irme fatigue-test --until-stiffness-ratio`:
// check_beam_test, a ratio in (0, 1), its damage below 1 (check_beam_damage_below_one), and a
// finite, positive number of cycles (the fatigue law neither overflows nor underflows).
double checked_cycles_to_stiffness_ratio(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                         const BeamTest& beam, double ratio, const BeamTestFields& fields = {});

// beam_response after check_beam_test, with cycles finite and >= 0, and every point's damage
// below 1 (a count of cycles past the one at which the stiffness reaches 10^delta is refused,
// naming that count: the model has no stiffness below its lower asymptote).
std::vector<BeamPoint> checked_beam_response(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                             const BeamTest& beam, std::span<const double> cycles,
                                             const BeamTestFields& fields = {});

// Reference: the beam simulated by explicit time-hardening blocks (damage_after_block with MNp
// at each block's starting modulus) on a logarithmic grid of `blocks_per_decade` blocks per
// decade from 1 cycle, plus the requested cycle counts. Converges to beam_response as the grid
// is refined (first order); used to demonstrate the continuous limit and by the benchmark.
std::vector<BeamPoint> beam_response_stepped(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                             const BeamTest& beam, std::span<const double> cycles,
                                             double blocks_per_decade);

}  // namespace irme::materials
