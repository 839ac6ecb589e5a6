#include "irme/simulate/calibration_parameters.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/material_file.hpp"

namespace irme::simulate {

const char* const kCalibratablePointers =
    "/shift_factor; "
    "/layers/<i>/material/{master_curve, fatigue}/<key> (inline materials); "
    "/layers/<i>/{thickness, poisson, E0, stiffness_factor, S_ref, S_ref_Nmm, load_exponent, P_ref, min_factor}; "
    "/layers/<i>/interface_below/{shear_spring, k, points/<j>/0, points/<j>/1}; "
    "/traffic/{dual_spacing, tyre_pressure, speed, wander/half_width, wander/offsets/<j>, wander/shares/<j>}; "
    "/traffic/phases/<j>/{wheel_load, repetitions, repetitions_per_hour}; "
    "/temperature, /temperature/constant_C, /temperature/daily_cycle/{mean_C, amplitude_C, peak_hour, damping_depth}; "
    "/measurements/{anchor_depth, speed, position/x, position/y}; "
    "/simulation/{slipped_below, full_bond, full_slip, max_damage, strain_floor_microstrain}";

namespace {

// The reference tokens of a JSON pointer (the calibratable ones need no ~ escapes).
std::vector<std::string> tokens_of(const std::string& pointer) {
  std::vector<std::string> t;
  std::size_t pos = 1;
  while (pos <= pointer.size()) {
    const std::size_t slash = std::min(pointer.find('/', pos), pointer.size());
    t.push_back(pointer.substr(pos, slash - pos));
    pos = slash + 1;
  }
  return t;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

// The checks of project.cpp for one value (the messages only name the pointer: a trial value
// that fails is infeasible, and the error is never shown).
double positive(double v, const std::string& where) {
  if (!(v > 0.0)) throw InputError(where, "must be > 0, got " + io::format_number(v));
  return v;
}

double pavement_temperature(double T, const std::string& where) {
  if (!(T > -273.15) || !kPavementTemperatureRange_C.contains(T))
    throw InputError(where, fmt::format("must be {} (a pavement temperature), got {}", kPavementTemperatureRange_C.text, T));
  return T;
}

}  // namespace

ProjectParameters::ProjectParameters(const nlohmann::json& document, Project base, std::vector<double> document_depths_m,
                                     const std::vector<DeflectionRow>& measured, const std::vector<std::string>& pointers)
    : base_(std::move(base)), document_depths_m_(std::move(document_depths_m)) {
  for (const auto& r : measured) {
    measured_depths_m_.push_back(r.depth_m);
    max_measured_repetitions_ = std::max(max_measured_repetitions_, r.repetitions);
  }
  const auto refuse = [](const std::string& pointer) {
    return InputError("--parameter", "\"" + pointer + "\" cannot be calibrated; the values that can are: " +
                                         std::string(kCalibratablePointers));
  };
  for (const auto& pointer : pointers) {
    const auto t = tokens_of(pointer);
    Target g{pointer, Field::shift_factor, 0, 0, {}};
    const auto key = [&](std::size_t n, std::initializer_list<std::pair<const char*, Field>> fields) {
      for (const auto& [name, f] : fields)
        if (t.size() == n && t[n - 1] == name) {
          g.field = f;
          return true;
        }
      return false;
    };
    bool ok = false;
    if (t.size() == 1 && t[0] == "shift_factor") {
      ok = true;
    } else if (t.size() >= 3 && t[0] == "layers" && is_index(t[1]) && std::stoul(t[1]) < base_.layers.size()) {
      g.index = std::stoul(t[1]);
      ok = key(3, {{"thickness", Field::thickness}, {"poisson", Field::poisson}, {"E0", Field::E0},
                   {"stiffness_factor", Field::stiffness_factor}, {"S_ref", Field::S_ref}, {"S_ref_Nmm", Field::S_ref_Nmm},
                   {"load_exponent", Field::load_exponent}, {"P_ref", Field::P_ref}, {"min_factor", Field::min_factor}});
      if (ok && base_.layers[g.index].kind != LayerKind::unbound && g.field != Field::thickness && g.field != Field::poisson)
        ok = false;
      if (t.size() == 5 && t[2] == "material" && (t[3] == "master_curve" || t[3] == "fatigue") &&
          base_.layers[g.index].kind == LayerKind::asphalt) {
        const auto& m = document.at("layers").at(g.index).at("material");
        if (m.is_object()) {
          ok = true;
          g.field = Field::material;
          g.member = "/" + t[3] + "/" + t[4];
          materials_[g.index] = m;
        }
      }
      if (t.size() >= 4 && t[2] == "interface_below") {
        const auto& spec = base_.layers[g.index].interface_below;
        if (spec.kind == InterfaceKind::spring) ok = key(4, {{"shear_spring", Field::spring_k}, {"k", Field::spring_k}});
        if (spec.kind == InterfaceKind::slip_table && t.size() == 6 && t[3] == "points" && is_index(t[4]) &&
            std::stoul(t[4]) < spec.table.size() && (t[5] == "0" || t[5] == "1")) {
          ok = true;
          g.sub = std::stoul(t[4]);
          g.field = t[5] == "0" ? Field::slip_esal : Field::slip_k;
        }
      }
    } else if (t.size() >= 2 && t[0] == "traffic") {
      ok = key(2, {{"dual_spacing", Field::dual_spacing}, {"tyre_pressure", Field::tyre_pressure}, {"speed", Field::traffic_speed}});
      if (t.size() == 3 && t[1] == "wander" && t[2] == "half_width") ok = true, g.field = Field::wander_half_width;
      if (t.size() == 4 && t[1] == "wander" && is_index(t[3]) && std::stoul(t[3]) < base_.traffic.wander.size()) {
        g.index = std::stoul(t[3]);
        if (t[2] == "offsets") ok = true, g.field = Field::wander_offset;
        if (t[2] == "shares") ok = true, g.field = Field::wander_share;
      }
      if (t.size() == 4 && t[1] == "phases" && is_index(t[2])) {
        g.index = std::stoul(t[2]);
        ok = key(4, {{"wheel_load", Field::phase_wheel_load}, {"repetitions", Field::phase_repetitions},
                     {"repetitions_per_hour", Field::phase_rate}});
      }
    } else if (t.size() >= 1 && t[0] == "temperature") {
      if (t.size() == 1 || (t.size() == 2 && t[1] == "constant_C")) ok = true, g.field = Field::temperature_constant;
      if (t.size() == 3 && t[1] == "daily_cycle")
        ok = key(3, {{"mean_C", Field::mean_C}, {"amplitude_C", Field::amplitude_C}, {"peak_hour", Field::peak_hour},
                     {"damping_depth", Field::damping_depth}});
    } else if (t.size() >= 2 && t[0] == "measurements") {
      ok = key(2, {{"anchor_depth", Field::anchor_depth}, {"speed", Field::measurement_speed}});
      if (t.size() == 3 && t[1] == "position") ok = key(3, {{"x", Field::position_x}, {"y", Field::position_y}});
    } else if (t.size() == 2 && t[0] == "simulation") {
      ok = key(2, {{"slipped_below", Field::slipped_below}, {"full_bond", Field::full_bond}, {"full_slip", Field::full_slip},
                   {"max_damage", Field::max_damage}, {"strain_floor_microstrain", Field::strain_floor}});
    }
    if (!ok) throw refuse(pointer);
    targets_.push_back(g);
    if (g.field == Field::phase_wheel_load || g.field == Field::phase_repetitions || g.field == Field::phase_rate) {
      if (phases_.empty()) {  // the phases as parse_traffic reads them
        const auto& ph = document.at("traffic").at("phases");
        for (std::size_t i = 0; i < ph.size(); ++i) {
          const std::string w = "/traffic/phases/" + std::to_string(i);
          phases_.push_back({io::quantity(ph[i], "wheel_load", Dimension::force_N, w), io::number(ph[i], "repetitions", w),
                             io::number(ph[i], "repetitions_per_hour", w)});
        }
      }
      if (g.index >= phases_.size()) throw refuse(pointer);
    }
    if (g.field == Field::wander_share && wander_shares_.empty()) {
      const auto& s = document.at("traffic").at("wander").at("shares");
      for (std::size_t i = 0; i < s.size(); ++i)
        wander_shares_.push_back(io::fraction_value(s[i], "/traffic/wander/shares/" + std::to_string(i)));
    }
  }
}

Project ProjectParameters::apply(const std::vector<double>& values) const {
  Project p = base_;
  std::vector<Phase> phases = phases_;
  std::vector<double> shares = wander_shares_;
  bool rebuild_hours = false, renormalise = false, regenerate_wander = false, check_cycle = false, check_slip = false,
       check_anchor = false, check_table = false;
  double half_width = 0.0;
  std::map<std::size_t, nlohmann::json> materials;  // the inline materials with trial values
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& g = targets_[i];
    const std::string& w = g.pointer;
    const double v = values[i];
    if (!std::isfinite(v)) throw InputError(w, "value is not finite");
    LayerSpec* layer = g.index < p.layers.size() ? &p.layers[g.index] : nullptr;
    switch (g.field) {
      case Field::shift_factor: p.shift_factor = positive(v, w); break;
      case Field::material: {
        auto it = materials.try_emplace(g.index, materials_.at(g.index)).first;
        it->second[nlohmann::json::json_pointer(g.member)] = v;
        break;
      }
      case Field::thickness: layer->thickness_m = positive(v, w); break;
      case Field::poisson:
        if (!(v > 0.0 && v <= 0.5)) throw InputError(w, "must be in (0, 0.5], got " + io::format_number(v));
        layer->poisson = v;
        break;
      case Field::E0:
        layer->unbound.E0_Pa = positive(v, w);
        if (!kModulusRange_Pa.contains(v)) throw InputError(w, std::string("must be ") + kModulusRange_Pa.text);
        break;
      case Field::stiffness_factor:
        if (v < 0.0) throw InputError(w, "must be >= 0, got " + io::format_number(v));
        layer->unbound.stiffness_factor = v;
        break;
      case Field::S_ref: layer->unbound.S_ref_Nmm = positive(v, w) * 1e3; break;
      case Field::S_ref_Nmm: layer->unbound.S_ref_Nmm = positive(v, w); break;
      case Field::load_exponent: layer->unbound.load_exponent = v; break;
      case Field::P_ref: layer->unbound.P_ref_N = positive(v, w); break;
      case Field::min_factor:
        if (!(v > 0.0 && v <= 1.0)) throw InputError(w, "must be in (0, 1], got " + io::format_number(v));
        layer->unbound.min_factor = v;
        break;
      case Field::spring_k:
        if (!(v >= 0.0)) throw InputError(w, "the spring stiffness must be >= 0 (Pa/m), got " + io::format_number(v));
        layer->interface_below.k_Pa_per_m = v;
        break;
      case Field::slip_esal:
        if (!(v >= 0.0)) throw InputError(w, "ESAL must be >= 0, got " + io::format_number(v));
        layer->interface_below.table[g.sub].first = v;
        check_table = true;
        break;
      case Field::slip_k:
        if (!(v > 0.0)) throw InputError(w, "k must be > 0 (log-linear table), got " + io::format_number(v));
        layer->interface_below.table[g.sub].second = v;
        break;
      case Field::dual_spacing: p.traffic.dual_spacing_m = positive(v, w); break;
      case Field::tyre_pressure: p.traffic.tyre_pressure_Pa = positive(v, w); break;
      case Field::traffic_speed: p.traffic.speed_m_per_s = positive(v, w); break;
      case Field::wander_half_width:
        if (v < 0.0) throw InputError(w, "must be >= 0, got " + io::format_number(v));
        half_width = v;
        regenerate_wander = true;
        break;
      case Field::wander_offset: p.traffic.wander[g.index].offset_m = v; break;
      case Field::wander_share:
        if (v < 0.0) throw InputError(w, "must be >= 0, got " + io::format_number(v));
        shares[g.index] = v;
        renormalise = true;
        break;
      case Field::phase_wheel_load: phases[g.index].load_N = positive(v, w); rebuild_hours = true; break;
      case Field::phase_repetitions: phases[g.index].repetitions = v; rebuild_hours = true; break;
      case Field::phase_rate: phases[g.index].rate = v; rebuild_hours = true; break;
      case Field::temperature_constant: p.temperature.constant_C = pavement_temperature(v, w); break;
      case Field::mean_C: p.temperature.mean_C = v; check_cycle = true; break;
      case Field::amplitude_C: p.temperature.amplitude_C = v; check_cycle = true; break;
      case Field::peak_hour: p.temperature.peak_hour = v; break;
      case Field::damping_depth: p.temperature.damping_depth_m = positive(v, w); break;
      case Field::anchor_depth: p.measurements.anchor_depth_m = positive(v, w); check_anchor = true; break;
      case Field::measurement_speed: p.measurements.speed_m_per_s = positive(v, w); break;
      case Field::position_x: p.measurements.x_m = v; break;
      case Field::position_y: p.measurements.y_m = v; break;
      case Field::slipped_below: p.settings.slipped_below_Pa_per_m = positive(v, w); break;
      case Field::full_bond: p.settings.full_bond_Pa_per_m = positive(v, w); check_slip = true; break;
      case Field::full_slip: p.settings.full_slip_Pa_per_m = positive(v, w); check_slip = true; break;
      case Field::max_damage:
        if (!(v > 0.0 && v < 1.0)) throw InputError(w, "must be in (0, 1), got " + io::format_number(v));
        p.settings.max_damage = v;
        break;
      case Field::strain_floor: p.settings.strain_floor_microstrain = positive(v, w); break;
    }
  }
  // The checks that involve more than one value, after all are set (as parsing sees them).
  for (const auto& [i, object] : materials) {  // as parse_layer reads an inline material
    const std::string mw = "/layers/" + std::to_string(i) + "/material";
    const auto m = materials::material_from_json(object, mw);
    p.layers[i].asphalt = {m.master_curve, materials::require_fatigue(m, mw), "inline"};
  }
  if (check_table) {
    for (const auto& l : p.layers)
      for (std::size_t j = 1; j < l.interface_below.table.size(); ++j)
        if (!(l.interface_below.table[j].first > l.interface_below.table[j - 1].first))
          throw InputError("--parameter", "slip-table ESAL values must increase");
  }
  if (regenerate_wander) {  // parse_wander's positions over ±half_width
    const std::size_t n = p.traffic.wander.size();
    for (std::size_t i = 0; i < n; ++i)
      p.traffic.wander[i].offset_m = n == 1 ? 0.0 : -half_width + 2.0 * half_width * double(i) / double(n - 1);
  }
  if (renormalise) {  // parse_wander's shares, normalised to 1
    double sum = 0.0;
    for (double x : shares) sum += x;
    if (!(sum > 0.0)) throw InputError("/traffic/wander/shares", "shares must not all be zero");
    for (std::size_t i = 0; i < shares.size(); ++i) p.traffic.wander[i].share = shares[i] / sum;
  }
  if (rebuild_hours) {  // parse_traffic's hours of the phases
    p.traffic.hours.clear();
    for (std::size_t i = 0; i < phases.size(); ++i) {
      const auto& ph = phases[i];
      const std::string w = "/traffic/phases/" + std::to_string(i);
      if (!(ph.repetitions >= 1.0) || ph.repetitions != std::floor(ph.repetitions) || ph.repetitions > 1e12)
        throw InputError(w + "/repetitions", "must be a whole number >= 1, got " + io::format_number(ph.repetitions));
      if (!(ph.rate >= 1.0) || ph.rate != std::floor(ph.rate))
        throw InputError(w + "/repetitions_per_hour", "must be a whole number >= 1, got " + io::format_number(ph.rate));
      auto left = static_cast<std::int64_t>(ph.repetitions);
      const auto per = static_cast<std::int64_t>(ph.rate);
      if (double(p.traffic.hours.size()) + std::ceil(ph.repetitions / ph.rate) > 1e7)
        throw InputError(w, "the test may have at most 10 million hours");
      while (left > 0) {
        const auto n = std::min(left, per);
        p.traffic.hours.push_back({n, ph.load_N});
        left -= n;
      }
    }
    if (p.temperature.kind == TemperatureSpec::Kind::table) {  // check_temperature_coverage
      const auto& h = p.temperature.table.hours;
      if (h.front() > 0.0 || h.back() < double(p.hours()) - 1.0)
        throw InputError("/temperature/file", "the temperature table does not cover the test");
    }
    double total = 0.0;  // project_for_measurements: no measured row beyond the end of the test
    for (const auto& h : p.traffic.hours) total += double(h.repetitions);
    if (max_measured_repetitions_ > total) throw InputError("--measured", "a measured row is beyond the end of the test");
  }
  if (check_cycle) {
    const auto& t = p.temperature;
    pavement_temperature(t.mean_C - std::fabs(t.amplitude_C), "/temperature/daily_cycle/amplitude_C");
    pavement_temperature(t.mean_C + std::fabs(t.amplitude_C), "/temperature/daily_cycle/amplitude_C");
  }
  if (check_slip && !(p.settings.full_bond_Pa_per_m > p.settings.full_slip_Pa_per_m))
    throw InputError("/simulation/full_bond", "must be greater than full_slip");
  if (check_anchor) {
    for (double d : document_depths_m_)
      if (d >= p.measurements.anchor_depth_m) throw InputError("/measurements/depths", "must be above the anchor depth");
    for (double d : measured_depths_m_)
      if (d >= p.measurements.anchor_depth_m) throw InputError("--measured", "a depth is not above the anchor depth");
  }
  return p;
}

}  // namespace irme::simulate
