#include "irme/materials/aging.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/detail/model_constants.hpp"

namespace irme::materials {

namespace {

// log10 log10 η (cP) of an A–VTS (kelvin) at T (°C).
double loglog_viscosity(double A, double VTS, double T_C) { return A + VTS * std::log10(T_C + 273.15); }

// log10 E of the intact curve at T, lt, with the A–VTS intercept raised by ΔA and the reference
// viscosity of the UNAGED binder.
double log10_modulus_aged(const MasterCurve& c, double delta_A, double T_C, double lt_s) {
  const double log_eta = std::pow(10.0, loglog_viscosity(c.A + delta_A, c.VTS, T_C));
  const double log_eta_ref = std::pow(10.0, loglog_viscosity(c.A, c.VTS, c.reference_temperature_C));
  const double log_tr = std::log10(lt_s) - c.aT * (log_eta - log_eta_ref);
  return log10_modulus_MPa(c.delta, c.alpha, c.beta, c.gamma, log_tr, 0.0);
}

}  // namespace

double aging_factor_temperature_C(const MasterCurve& c, double frequency_Hz) {
  const double lt = c.loading_time_at_frequency_s(frequency_Hz);
  const double target = c.delta + 0.5 * c.alpha;
  const auto f = [&](double T) { return c.log10_intact_modulus_MPa(T, lt) - target; };
  double lo = -100.0, hi = 200.0;
  double flo = f(lo), fhi = f(hi);
  // The modulus falls with temperature: f(lo) > 0 > f(hi).
  if (!(flo > 0.0 && fhi < 0.0)) {
    throw std::domain_error("aging: the master curve does not pass 10^(delta+alpha/2) at 10 Hz between -100 and 200 C");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double aging_modulus_ratio(const MasterCurve& c, double delta_A, double T_C, double lt_s) {
  return std::pow(10.0, log10_modulus_aged(c, delta_A, T_C, lt_s) - log10_modulus_aged(c, 0.0, T_C, lt_s));
}

AgingLaw::AgingLaw(const AgingParameters& p, const MasterCurve& curve, double driving_temperature_C) {
  if (p.model == AgingModelKind::none) return;
  if (!(fahrenheit_from_celsius(driving_temperature_C) > 0.0)) {
    throw std::domain_error("aging: the driving temperature must be above -17.78 C (0 F)");
  }
  active_ = true;
  curve_ = curve;
  T_star_C_ = aging_factor_temperature_C(curve, p.factor_frequency_Hz);
  lt_s_ = curve.loading_time_at_frequency_s(p.factor_frequency_Hz);
  loglog_material_ = loglog_viscosity(curve.A, curve.VTS, T_star_C_);
  loglog_t0_ = p.binder_state == BinderState::original
                   ? gas_short_term_loglog(loglog_material_, p.hardening_code, p.constants)
                   : loglog_material_;
  rates_ = gas_surface_rates(loglog_t0_, T_star_C_, driving_temperature_C, p.constants);
}

double AgingLaw::delta_A(double age_months) const {
  if (!active_) return 0.0;
  const double t = age_months > 0.0 ? age_months : 0.0;
  return (loglog_t0_ + rates_.A * t) / (1.0 + rates_.B * t) - loglog_material_;
}

double AgingLaw::factor(double age_months) const {
  if (!active_) return 1.0;
  return aging_modulus_ratio(curve_, delta_A(age_months), T_star_C_, lt_s_);
}

double mean_temperature_C(std::span<const double> t) {
  if (t.empty()) throw std::invalid_argument("mean_temperature_C: empty series");
  return std::accumulate(t.begin(), t.end(), 0.0) / static_cast<double>(t.size());
}

// ---------------------------------------------------------------------------------------------
// Reading

namespace {

using nlohmann::json;

using detail::constants_object;
std::string num(double v) { return detail::number_text(v); }


}  // namespace

GlobalAgingConstants read_global_aging_constants(const json& value, const std::string& where) {
  std::string w;
  const json& c = constants_object(value, where, w);
  io::check_keys(c,
                 {"a0_base", "a0_per_code", "a1_base", "a1_per_code", "A_base", "A_C", "A_C_logMAAT", "A_D", "B_base",
                  "B_logC", "logC_0", "logC_1", "logC_2", "D_0", "D_1", "D_2"},
                 w);
  GlobalAgingConstants k;
  k.a0_base = io::number(c, "a0_base", w);
  k.a0_per_code = io::number(c, "a0_per_code", w);
  k.a1_base = io::number(c, "a1_base", w);
  k.a1_per_code = io::number(c, "a1_per_code", w);
  k.A_base = io::number(c, "A_base", w);
  k.A_C = io::number(c, "A_C", w);
  k.A_C_logMAAT = io::number(c, "A_C_logMAAT", w);
  k.A_D = io::number(c, "A_D", w);
  k.B_base = io::number(c, "B_base", w);
  k.B_logC = io::number(c, "B_logC", w);
  k.logC_0 = io::number(c, "logC_0", w);
  k.logC_1 = io::number(c, "logC_1", w);
  k.logC_2 = io::number(c, "logC_2", w);
  k.D_0 = io::number(c, "D_0", w);
  k.D_1 = io::number(c, "D_1", w);
  k.D_2 = io::number(c, "D_2", w);
  return k;
}

AgingParameters read_aging(const json& value, const std::string& where, const std::filesystem::path& base_dir) {
  AgingParameters p;
  const auto model_of = [&](const std::string& s, const std::string& w) {
    if (s == "none") return AgingModelKind::none;
    if (s == "mepdg_global") return AgingModelKind::mepdg_global;
    throw InputError(w, "expected \"none\" or \"mepdg_global\", got \"" + s + "\"");
  };
  if (value.is_string()) {
    p.model = model_of(value.get<std::string>(), where);
    return p;
  }
  io::check_keys(value,
                 {"model", "binder_state", "hardening_code", "driving_temperature", "factor_frequency", "constants"},
                 where);
  if (value.contains("model"))
    p.model = model_of(io::string_field(value, "model", where), io::child_pointer(where, "model"));
  if (value.contains("binder_state")) {
    const std::string s = io::string_field(value, "binder_state", where);
    if (s == "as_constructed")
      p.binder_state = BinderState::as_constructed;
    else if (s == "original")
      p.binder_state = BinderState::original;
    else
      throw InputError(io::child_pointer(where, "binder_state"),
                       "expected \"as_constructed\" or \"original\", got \"" + s + "\"");
  }
  if (value.contains("hardening_code")) {
    const json& h = value.at("hardening_code");
    const std::string hw = io::child_pointer(where, "hardening_code");
    if (h.is_string()) {
      const std::string s = h.get<std::string>();
      if (s == "excellent")
        p.hardening_code = -1;
      else if (s == "average")
        p.hardening_code = 0;
      else if (s == "fair")
        p.hardening_code = 1;
      else if (s == "poor")
        p.hardening_code = 2;
      else
        throw InputError(hw,
                         "expected -1, 0, 1, 2 or \"excellent\", \"average\", \"fair\", \"poor\", got \"" + s + "\"");
    } else {
      const double c = io::number(value, "hardening_code", where);
      if (!(c == -1.0 || c == 0.0 || c == 1.0 || c == 2.0))
        throw InputError(hw, "expected -1, 0, 1 or 2, got " + num(c));
      p.hardening_code = static_cast<int>(c);
    }
  }
  if (value.contains("driving_temperature")) {
    const json& d = value.at("driving_temperature");
    const std::string dw = io::child_pointer(where, "driving_temperature");
    if (d.is_string() && d.get<std::string>() == "layer_mean") {
      p.driving = AgingDrivingTemperature::layer_mean;
    } else if (d.is_string() && d.get<std::string>() == "air_mean") {
      p.driving = AgingDrivingTemperature::air_mean;
    } else {
      double T = 0.0;
      if (d.is_number())
        T = io::number(value, "driving_temperature", where);
      else if (d.is_string())
        T = parse_temperature_C(d.get<std::string>(), dw);
      else
        throw InputError(dw, "expected \"layer_mean\", \"air_mean\" or a temperature, got " + d.dump());
      if (!(fahrenheit_from_celsius(T) > 0.0)) {
        throw InputError(dw, "must be above -17.78 C (0 F; the GAS takes log10 of MAAT in F), got " + num(T) + " C");
      }
      // The upper end of every pavement temperature (core/ranges.hpp): 200 C was accepted.
      if (!(T <= kPavementTemperatureRange_C.max)) {
        throw InputError(dw, fmt::format("must be at most {} C (a pavement temperature, {}), got {} C",
                                         kPavementTemperatureRange_C.max, kPavementTemperatureRange_C.text, io::format_number(T)));
      }
      p.driving = AgingDrivingTemperature::fixed;
      p.driving_temperature_C = T;
    }
  }
  if (auto f = io::optional_quantity(value, "factor_frequency", Dimension::frequency_Hz, where)) {
    if (!(*f > 0.0)) throw InputError(io::child_pointer(where, "factor_frequency"), "must be positive, got " + num(*f));
    p.factor_frequency_Hz = *f;
  }
  if (value.contains("constants")) {
    const json& c = value.at("constants");
    const std::string cw = io::child_pointer(where, "constants");
    if (c.is_string()) {
      const std::filesystem::path path = base_dir / c.get<std::string>();
      try {
        p.constants = read_global_aging_constants(io::read_json_file(path), path.string() + ":");
      } catch (const InputError& e) {
        throw InputError(cw, e.what());
      }
    } else {
      p.constants = read_global_aging_constants(c, cw);
    }
  }
  return p;
}

}  // namespace irme::materials
