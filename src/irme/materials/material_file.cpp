#include "irme/materials/material_file.hpp"

#include <cmath>
#include <optional>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"

namespace irme::materials {

namespace {

using nlohmann::json;

std::string number_text(double v) { return json(v).dump(); }

double positive(const json& object, std::string_view key, const std::string& where) {
  const double v = io::number(object, key, where);
  if (!(v > 0.0)) throw InputError(io::child_pointer(where, key), "must be positive, got " + number_text(v));
  return v;
}

double number_or(const json& object, std::string_view key, const std::string& where, double fallback) {
  return io::optional_number(object, key, where).value_or(fallback);
}

// A fatigue constant within [lo, hi]: beyond these the damage exponent a = exp(alpha0 + alpha1*T)
// or MNp leaves the double range (alpha0 = 710 made a infinite, alpha0 = -30 made 1/a 1e13) and
// every later failure would blame another value.
double bounded(const json& object, std::string_view key, const std::string& where, double lo, double hi,
               std::optional<double> fallback = std::nullopt) {
  const auto v = io::optional_number(object, key, where);
  if (!v && !fallback) throw InputError(io::child_pointer(where, key), "missing required field");
  const double x = v ? *v : *fallback;
  if (!(x >= lo && x <= hi)) {
    throw InputError(io::child_pointer(where, key), fmt::format("must be between {:g} and {:g} (docs/materials.md), got {}",
                                                                lo, hi, number_text(x)));
  }
  return x;
}

}  // namespace

MasterCurve master_curve_from_json(const json& j, const std::string& where) {
  io::check_keys(j, {"delta", "alpha", "beta", "gamma", "aT", "A", "VTS", "reference_temperature_C",
                     "temperature_scale", "loading_time"},
                 where);
  MasterCurve m;
  m.delta = io::number(j, "delta", where);
  m.alpha = positive(j, "alpha", where);
  m.beta = io::number(j, "beta", where);
  m.gamma = io::number(j, "gamma", where);
  m.aT = io::number(j, "aT", where);
  m.A = io::number(j, "A", where);
  m.VTS = io::number(j, "VTS", where);
  m.reference_temperature_C = number_or(j, "reference_temperature_C", where, 20.0);
  if (!(m.reference_temperature_C > -273.15)) {
    throw InputError(io::child_pointer(where, "reference_temperature_C"),
                     "must be above absolute zero (-273.15), got " + number_text(m.reference_temperature_C));
  }
  if (auto it = j.find("temperature_scale"); it != j.end() && !it->is_null()) {
    const std::string scale = io::string_field(j, "temperature_scale", where);
    if (scale == "R") {
      m.A = A_kelvin_from_rankine(m.A, m.VTS);
    } else if (scale != "K") {
      throw InputError(io::child_pointer(where, "temperature_scale"),
                       "expected \"K\" (kelvin) or \"R\" (Rankine), got \"" + scale + "\"");
    }
  }
  // Bounds that keep every modulus and viscosity a finite, positive double: log10 E (MPa)
  // ranges over [delta, delta + alpha], and log10 log10 eta(T_ref) = A + VTS·log10 T_ref(K).
  if (!(m.delta >= -100.0)) {
    throw InputError(io::child_pointer(where, "delta"),
                     "must be >= -100 (log10 of the smallest modulus in MPa), got " + number_text(m.delta));
  }
  if (!(m.delta + m.alpha <= 100.0)) {
    throw InputError(io::child_pointer(where, "alpha"),
                     "delta + alpha (log10 of the largest modulus in MPa) must be <= 100, got " +
                         number_text(m.delta) + " + " + number_text(m.alpha));
  }
  if (const double v = m.A + m.VTS * std::log10(m.reference_temperature_C + 273.15); !(v <= 300.0)) {
    throw InputError(io::child_pointer(where, "A"),
                     "the viscosity at the reference temperature overflows: A + VTS*log10(T_ref in K) = " +
                         number_text(v) + " must be <= 300 (log10 log10 of the viscosity in cP)");
  }
  if (auto it = j.find("loading_time"); it != j.end() && !it->is_null()) {
    const std::string lt = io::string_field(j, "loading_time", where);
    if (lt == "1/(2*pi*f)") {
      m.loading_time = LoadingTimeConvention::inverse_angular_frequency;
    } else if (lt == "1/f") {
      m.loading_time = LoadingTimeConvention::inverse_frequency;
    } else {
      throw InputError(io::child_pointer(where, "loading_time"),
                       "expected \"1/(2*pi*f)\" or \"1/f\", got \"" + lt + "\"");
    }
  }
  return m;
}

FatigueModel fatigue_from_json(const json& j, const std::string& where) {
  io::check_keys(j, {"A", "alpha0", "alpha1", "beta", "gamma", "delta", "strain_ref_microstrain", "E_ref_MPa"},
                 where);
  FatigueModel f;
  f.A = positive(j, "A", where);
  f.A = bounded(j, "A", where, 1e-30, 1e30);
  f.alpha0 = bounded(j, "alpha0", where, -5.0, 5.0);
  f.alpha1 = bounded(j, "alpha1", where, -0.5, 0.5, 0.0);
  f.beta = bounded(j, "beta", where, -30.0, 30.0);
  f.gamma = bounded(j, "gamma", where, -30.0, 30.0);
  f.delta = bounded(j, "delta", where, -30.0, 30.0, 0.0);
  f.strain_ref_microstrain = 200.0;
  if (j.contains("strain_ref_microstrain")) f.strain_ref_microstrain = positive(j, "strain_ref_microstrain", where);
  f.E_ref_MPa = 3000.0;
  if (j.contains("E_ref_MPa")) f.E_ref_MPa = positive(j, "E_ref_MPa", where);
  return f;
}

std::string loading_time_convention_name(LoadingTimeConvention c) {
  return c == LoadingTimeConvention::inverse_angular_frequency ? "1/(2*pi*f)" : "1/f";
}

AsphaltMaterial material_from_json(const json& value, const std::string& where) {
  io::check_keys(value, {"name", "master_curve", "fatigue", "fit"}, where);
  AsphaltMaterial m;
  m.name = io::string_field(value, "name", where);
  const auto mc = value.find("master_curve");
  if (mc == value.end()) throw InputError(io::child_pointer(where, "master_curve"), "missing required field");
  m.master_curve = master_curve_from_json(*mc, io::child_pointer(where, "master_curve"));
  if (auto f = value.find("fatigue"); f != value.end() && !f->is_null()) {
    m.fatigue = fatigue_from_json(*f, io::child_pointer(where, "fatigue"));
  }
  if (auto f = value.find("fit"); f != value.end() && !f->is_null()) {
    io::require_object(*f, io::child_pointer(where, "fit"));
    m.fit = *f;
  }
  return m;
}

AsphaltMaterial read_material_file(const std::filesystem::path& path) {
  const json j = io::read_json_file(path);
  try {
    return material_from_json(j, "");
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string message = what.size() > e.where().size() + 2 ? what.substr(e.where().size() + 2) : what;
    throw InputError(path.string() + ": " + e.where(), message);
  }
}

json material_to_json(const AsphaltMaterial& material) {
  const MasterCurve& c = material.master_curve;
  json j;
  j["name"] = material.name;
  j["master_curve"] = {{"delta", c.delta},
                       {"alpha", c.alpha},
                       {"beta", c.beta},
                       {"gamma", c.gamma},
                       {"aT", c.aT},
                       {"A", c.A},
                       {"VTS", c.VTS},
                       {"reference_temperature_C", c.reference_temperature_C},
                       {"temperature_scale", "K"},
                       {"loading_time", loading_time_convention_name(c.loading_time)}};
  if (material.fatigue) {
    const FatigueModel& f = *material.fatigue;
    j["fatigue"] = {{"A", f.A},
                    {"alpha0", f.alpha0},
                    {"alpha1", f.alpha1},
                    {"beta", f.beta},
                    {"gamma", f.gamma},
                    {"delta", f.delta},
                    {"strain_ref_microstrain", f.strain_ref_microstrain},
                    {"E_ref_MPa", f.E_ref_MPa}};
  }
  if (!material.fit.is_null()) j["fit"] = material.fit;
  return j;
}

const FatigueModel& require_fatigue(const AsphaltMaterial& material, const std::string& where) {
  if (!material.fatigue) {
    throw InputError(where, "material '" + material.name + "' has no fatigue block (fit one with the fatigue "
                            "fitting command or add \"fatigue\" to the material file)");
  }
  return *material.fatigue;
}

}  // namespace irme::materials
