#include "irme/materials/time_hardening.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"

namespace irme::materials {

double damage_after_block(const FatigueModel& fatigue, double damage, double delta_MN,
                          double strain_microstrain, double E_MPa, double Ei_MPa,
                          double temperature_C, double shift_factor, double max_damage) {
  if (!(strain_microstrain > 0.0) || !(delta_MN > 0.0)) return std::min(damage, max_damage);
  const double MNp = allowable_MN(fatigue, strain_microstrain, E_MPa, Ei_MPa);
  const double a = damage_exponent(fatigue, temperature_C);
  return std::min(damage_after_block(damage, delta_MN, MNp, a, shift_factor), max_damage);
}

BeamCondition beam_condition(const MasterCurve& master_curve, const BeamTest& beam) {
  BeamCondition c;
  c.loading_time_s = master_curve.loading_time_at_frequency_s(beam.frequency_Hz);
  const double log10_Ei = master_curve.log10_intact_modulus_MPa(beam.temperature_C, c.loading_time_s);
  c.intact_modulus_MPa = std::pow(10.0, log10_Ei);
  c.span = log10_Ei - master_curve.delta;
  return c;
}

namespace detail {

double solve_damage(const BeamLaw<double>& law, double MN, double guess) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!(MN > 0.0)) return 0.0;
  if (law.c < 0.0) {
    // MN(ω) is bounded: MN(∞) = φ·MNp0·Γ(b+1)/|c|^b; more loads than that destroy the beam.
    const double sup = law.phi_MNp0 * std::tgamma(law.b + 1.0) / std::pow(-law.c, law.b);
    if (MN >= sup) return inf;
  }
  // g(ℓ) = log MN(e^ℓ) − log MN is increasing, almost linear (slope b at small ω):
  // g'(ℓ) = ω·MN'(ω)/MN(ω) = b·e^(cω)/M(b, b+1, cω).
  const double target = std::log(MN);
  const double log_phi_MNp0 = std::log(law.phi_MNp0);
  double l = guess > 0.0 ? std::log(guess) : law.a * (target - log_phi_MNp0);
  double lo = -inf, hi = inf;
  for (int it = 0; it < 200; ++it) {
    const double w = std::exp(l);
    const double S = kummer_b_b1(law.b, law.c * w);
    const double g = log_phi_MNp0 + law.b * l + std::log(S) - target;
    if (g == 0.0) return w;
    if (g < 0.0) lo = std::max(lo, l);
    else hi = std::min(hi, l);
    const double dg = law.b * std::exp(law.c * w) / S;
    double next = l - g / dg;
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) next = 0.5 * (lo + hi);
      else next = g < 0.0 ? l + 2.0 : l - 2.0;
    }
    if (std::abs(next - l) <= 1e-14 * std::max(1.0, std::abs(l))) return std::exp(next);
    l = next;
  }
  return std::exp(l);
}

}  // namespace detail

namespace {

BeamPoint make_point(const BeamCondition& cond, double cycles, double damage) {
  BeamPoint p;
  p.cycles = cycles;
  p.damage = damage;
  p.stiffness_ratio = std::pow(10.0, -cond.span * damage);
  p.stiffness_MPa = cond.intact_modulus_MPa * p.stiffness_ratio;
  return p;
}

}  // namespace

std::vector<BeamPoint> beam_response(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                     const BeamTest& beam, std::span<const double> cycles) {
  const BeamCondition cond = beam_condition(master_curve, beam);
  std::vector<double> damage(cycles.size());
  beam_damages_at_cycles(cond, fatigue_parameters(fatigue), beam, cycles, std::span<double>(damage));
  std::vector<BeamPoint> out;
  out.reserve(cycles.size());
  for (std::size_t i = 0; i < cycles.size(); ++i) out.push_back(make_point(cond, cycles[i], damage[i]));
  return out;
}

double cycles_to_stiffness_ratio(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                 const BeamTest& beam, double ratio) {
  if (!(ratio > 0.0 && ratio < 1.0)) {
    throw std::invalid_argument("stiffness ratio must be in (0, 1), got " + std::to_string(ratio));
  }
  const BeamCondition cond = beam_condition(master_curve, beam);
  const double damage = -std::log10(ratio) / cond.span;
  return 1e6 * beam_MN_at_damage(cond, fatigue_parameters(fatigue), beam, damage);
}

void check_beam_test(const FatigueModel& fatigue, const BeamTest& beam, const BeamTestFields& fields) {
  const double T = beam.temperature_C;
  if (!(T > -273.15)) {
    throw InputError(fields.temperature,
                     fmt::format("temperature must be above absolute zero (-273.15 C), got {}", T));
  }
  if (!kTemperatureRange_C.contains(T)) {
    throw InputError(fields.temperature, fmt::format("temperature must be {}, got {}", kTemperatureRange_C.text, T));
  }
  const double f = beam.frequency_Hz;
  if (!(f > 0.0)) throw InputError(fields.frequency, fmt::format("frequency must be positive, got {}", f));
  if (!kFrequencyRange_Hz.contains(f)) {
    throw InputError(fields.frequency, fmt::format("frequency must be {}, got {}", kFrequencyRange_Hz.text, f));
  }
  if (!(beam.strain_microstrain > 0.0 && std::isfinite(beam.strain_microstrain))) {
    throw InputError(fields.strain,
                     fmt::format("strain (microstrain) must be positive, got {}", beam.strain_microstrain));
  }
  if (!kStrainRange_microstrain.contains(beam.strain_microstrain)) {  // as a lab file's strain column
    throw InputError(fields.strain, fmt::format("strain must be {}, got {}", kStrainRange_microstrain.text, beam.strain_microstrain));
  }
  if (!(beam.shift_factor > 0.0 && std::isfinite(beam.shift_factor))) {
    throw InputError(fields.shift_factor, fmt::format("shift factor must be positive, got {}", beam.shift_factor));
  }
  if (!kDesignFactorRange.contains(beam.shift_factor)) {  // as a design file's shift_factor (1e300 gave 5e306 cycles)
    throw InputError(fields.shift_factor, fmt::format("shift factor must be {}, got {}", kDesignFactorRange.text, beam.shift_factor));
  }
  // alpha0 and alpha1 are each in range, but together they may still make a = exp(alpha0 +
  // alpha1*T) absurd at this temperature.
  if (const double a = damage_exponent(fatigue, T); !(a >= 1e-3 && a <= 1e3)) {
    throw InputError(fields.damage_exponent,
                     fmt::format("the damage exponent a = exp(alpha0 + alpha1*T) = exp({} + {}*{}) = {:.4g} at "
                                 "{} C is outside [0.001, 1000]",
                                 fatigue.alpha0, fatigue.alpha1, T, a, T));
  }
}

void check_beam_damage_below_one(const MasterCurve& master_curve, const BeamTest& beam, double damage,
                                 const std::string& field, const std::string& what, const std::string& note) {
  if (damage < 1.0) return;
  const BeamCondition cond = beam_condition(master_curve, beam);
  throw InputError(field, fmt::format("{} needs damage {:.4g} >= 1 at {} C and {} Hz: the damaged master curve "
                                      "cannot fall below 10^delta = {:.4g} MPa (ratio {:.4g} of Ei = {:.4g} MPa){}",
                                      what, damage, beam.temperature_C, beam.frequency_Hz,
                                      std::pow(10.0, master_curve.delta), std::pow(10.0, -cond.span),
                                      cond.intact_modulus_MPa, note.empty() ? note : "; " + note));
}

double checked_cycles_to_stiffness_ratio(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                         const BeamTest& beam, double ratio, const BeamTestFields& fields) {
  check_beam_test(fatigue, beam, fields);
  if (!(ratio > 0.0 && ratio < 1.0)) {
    throw InputError(fields.ratio, fmt::format("stiffness ratio must be in (0, 1), got {}", ratio));
  }
  const BeamCondition cond = beam_condition(master_curve, beam);
  check_beam_damage_below_one(master_curve, beam, -std::log10(ratio) / cond.span, fields.ratio,
                              fmt::format("stiffness ratio {}", ratio));
  const double n = cycles_to_stiffness_ratio(master_curve, fatigue, beam, ratio);
  if (!(std::isfinite(n) && n > 0.0)) {
    // Overflow (a vanishing strain) or underflow (an absurd one) of the fatigue law.
    throw InputError(fields.strain,
                     fmt::format("the fatigue law gives {} cycles to stiffness ratio {} at {} microstrain, {} C and "
                                 "{} Hz: the strain (or shift factor) is outside any usable range",
                                 n, ratio, beam.strain_microstrain, beam.temperature_C, beam.frequency_Hz));
  }
  return n;
}

std::vector<BeamPoint> checked_beam_response(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                             const BeamTest& beam, std::span<const double> cycles,
                                             const BeamTestFields& fields) {
  check_beam_test(fatigue, beam, fields);
  for (double c : cycles) {
    if (!(c >= 0.0 && std::isfinite(c))) throw InputError(fields.cycles, fmt::format("cycles must be >= 0, got {}", c));
  }
  auto points = beam_response(master_curve, fatigue, beam, cycles);
  for (const auto& p : points) {
    if (!(p.damage < 1.0)) {
      // The count at which the stiffness reaches 10^delta, for the message.
      const BeamCondition cond = beam_condition(master_curve, beam);
      const double at_one = 1e6 * beam_MN_at_damage(cond, fatigue_parameters(fatigue), beam, 1.0);
      check_beam_damage_below_one(master_curve, beam, p.damage, fields.cycles, fmt::format("{} cycles", p.cycles),
                                  fmt::format("the beam reaches damage 1 after {:.4g} cycles", at_one));
    }
  }
  return points;
}

std::vector<BeamPoint> beam_response_stepped(const MasterCurve& master_curve, const FatigueModel& fatigue,
                                             const BeamTest& beam, std::span<const double> cycles,
                                             double blocks_per_decade) {
  const BeamCondition cond = beam_condition(master_curve, beam);
  const double a = damage_exponent(fatigue, beam.temperature_C);
  std::vector<std::size_t> order(cycles.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return cycles[i] < cycles[j]; });
  std::vector<BeamPoint> out(cycles.size());

  double n = 0.0, damage = 0.0;
  auto advance_to = [&](double target) {
    if (target <= n) return;
    const double E = cond.intact_modulus_MPa * std::pow(10.0, -cond.span * damage);
    const double MNp = allowable_MN(fatigue, beam.strain_microstrain, E, cond.intact_modulus_MPa);
    damage = damage_after_block(damage, (target - n) * 1e-6, MNp, a, beam.shift_factor);
    n = target;
  };
  long j = 0;
  for (std::size_t k : order) {
    const double target = cycles[k];
    // Grid boundaries 10^(j/blocks_per_decade) below the requested count, then the count itself.
    for (;;) {
      const double boundary = std::pow(10.0, double(j) / blocks_per_decade);
      if (boundary >= target) break;
      advance_to(boundary);
      ++j;
    }
    advance_to(target);
    out[k] = make_point(cond, target, damage);
  }
  return out;
}

}  // namespace irme::materials
