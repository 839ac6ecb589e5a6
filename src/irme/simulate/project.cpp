#include "irme/simulate/project.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/materials/layer_reader.hpp"
#include "irme/materials/material_file.hpp"
#include "irme/simulate/outputs.hpp"

namespace irme::simulate {
namespace {

using io::check_keys;
using io::child_pointer;
using io::optional_number;
using io::optional_quantity;
using io::positive;
using io::quantity;
using io::quantity_value;

const Dimension kNm{1, 1, 0};  // N·m (bending stiffness S); stored in N·mm

std::filesystem::path resolve(const std::filesystem::path& directory, const std::string& name) {
  std::filesystem::path p(name);
  return p.is_absolute() ? p : directory / p;
}

int integer_field(const json& object, std::string_view key, const std::string& where, int fallback, int min_value,
                  int max_value = 1000000000, const char* why_max = "") {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string field = child_pointer(where, key);
  if (!it->is_number_integer()) throw InputError(field, "expected an integer, got " + it->dump());
  const auto v = it->get<long long>();
  if (v < min_value) throw InputError(field, "must be >= " + std::to_string(min_value) + ", got " + it->dump());
  if (v > max_value) {
    throw InputError(field, "must be <= " + std::to_string(max_value) + std::string(why_max) + ", got " + it->dump());
  }
  return static_cast<int>(v);
}

// Every wander position is a strain point of every traffic solve and every increment a solve of
// the whole structure: 1e5 positions took a minute and 4 GB, 1e9 ran out of memory.
constexpr int kMaxWanderPositions = 1000;
constexpr int kMaxIncrementsPerHour = 1000;

LayerSpec parse_layer(const json& v, const std::string& where, bool last, const std::filesystem::path& dir,
                      std::vector<std::filesystem::path>& inputs) {
  io::require_object(v, where);
  LayerSpec layer;
  const std::string type = io::string_field(v, "type", where);
  if (type == "asphalt") {
    check_keys(v, {"name", "type", "thickness", "poisson", "material", "interface_below"}, where);
    layer.kind = LayerKind::asphalt;
  } else if (type == "unbound") {
    check_keys(v, {"name", "type", "thickness", "poisson", "E0", "stiffness_factor", "S_ref", "S_ref_Nmm",
                   "load_exponent", "P_ref", "min_factor", "interface_below"},
               where);
    layer.kind = LayerKind::unbound;
  } else {
    throw InputError(child_pointer(where, "type"), "expected \"asphalt\" or \"unbound\", got \"" + type + "\"");
  }
  // name, thickness, poisson, interface_below: the reader shared with respond files.
  const materials::LayerCommon common = materials::read_layer_common(v, where, last, materials::kProjectLayerRules);
  layer.name = common.name;
  layer.thickness_m = common.thickness_m;
  layer.poisson = common.poisson;
  layer.interface_below = common.interface_below;
  if (layer.kind == LayerKind::asphalt) {
    const std::string mw = child_pointer(where, "material");
    auto it = v.find("material");
    if (it == v.end()) throw InputError(mw, "missing required field (a material file name or an inline material)");
    if (it->is_string()) {
      if (it->get<std::string>().empty()) throw InputError(mw, "the material file name is empty");
      const auto path = resolve(dir, it->get<std::string>());
      if (!std::filesystem::exists(path)) throw InputError(mw, "material file not found: \"" + path.string() + "\"");
      materials::AsphaltMaterial m;
      try {
        m = materials::read_material_file(path);
      } catch (const InputError& e) {
        throw InputError(mw, e.what());
      }
      layer.asphalt = {m.master_curve, materials::require_fatigue(m, mw), path.string()};
      inputs.push_back(path);
    } else if (it->is_object()) {
      const auto m = materials::material_from_json(*it, mw);
      layer.asphalt = {m.master_curve, materials::require_fatigue(m, mw), "inline"};
    } else {
      throw InputError(mw, "expected a file name or an object, got " + it->dump());
    }
  } else {
    auto& u = layer.unbound;
    u.E0_Pa = positive(quantity(v, "E0", Dimension::stress_Pa, where), child_pointer(where, "E0"));
    if (!kModulusRange_Pa.contains(u.E0_Pa))
      throw InputError(child_pointer(where, "E0"), std::string("must be ") + kModulusRange_Pa.text + ", got " +
                                                       io::format_number(u.E0_Pa) + " Pa");
    u.stiffness_factor = optional_number(v, "stiffness_factor", where).value_or(0.0);
    if (u.stiffness_factor < 0.0)
      throw InputError(child_pointer(where, "stiffness_factor"), "must be >= 0, got " + io::format_number(u.stiffness_factor));
    if (v.contains("S_ref") && v.contains("S_ref_Nmm"))
      throw InputError(child_pointer(where, "S_ref"), "give S_ref (a quantity, SI N*m or with a unit) or S_ref_Nmm, not both");
    if (auto s = optional_number(v, "S_ref_Nmm", where)) u.S_ref_Nmm = positive(*s, child_pointer(where, "S_ref_Nmm"));
    if (auto s = optional_quantity(v, "S_ref", kNm, where)) u.S_ref_Nmm = positive(*s, child_pointer(where, "S_ref")) * 1e3;
    u.load_exponent = optional_number(v, "load_exponent", where).value_or(0.0);
    if (auto p = optional_quantity(v, "P_ref", Dimension::force_N, where)) u.P_ref_N = positive(*p, child_pointer(where, "P_ref"));
    if (auto m = optional_number(v, "min_factor", where)) {
      if (!(*m > 0.0 && *m <= 1.0)) throw InputError(child_pointer(where, "min_factor"), "must be in (0, 1], got " + io::format_number(*m));
      u.min_factor = *m;
    }
  }
  return layer;
}

void parse_wander(const json& v, const std::string& where, Traffic& t) {
  check_keys(v, {"positions", "half_width", "offsets", "shares"}, where);
  t.wander.clear();
  if (v.contains("offsets")) {
    if (v.contains("positions") || v.contains("half_width"))
      throw InputError(where, "give either offsets (and shares) or positions and half_width");
    const std::string ow = child_pointer(where, "offsets");
    const auto& o = v["offsets"];
    if (!o.is_array() || o.empty()) throw InputError(ow, "expected a non-empty array, got " + o.dump());
    if (o.size() > static_cast<std::size_t>(kMaxWanderPositions))
      throw InputError(ow, "at most " + std::to_string(kMaxWanderPositions) + " wander positions, got " + std::to_string(o.size()));
    for (std::size_t i = 0; i < o.size(); ++i)
      t.wander.push_back({quantity_value(o[i], Dimension::length_m, child_pointer(ow, i)), 1.0 / double(o.size())});
    if (v.contains("shares")) {
      const std::string sw = child_pointer(where, "shares");
      const auto& s = v["shares"];
      if (!s.is_array() || s.size() != o.size())
        throw InputError(sw, "expected " + std::to_string(o.size()) + " shares, got " + s.dump());
      double sum = 0.0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double x = io::fraction_value(s[i], child_pointer(sw, i));
        if (x < 0.0) throw InputError(child_pointer(sw, i), "must be >= 0, got " + s[i].dump());
        t.wander[i].share = x;
        sum += x;
      }
      if (!(sum > 0.0)) throw InputError(sw, "shares must not all be zero");
      for (auto& w : t.wander) w.share /= sum;  // normalised to 1
    }
  } else {
    if (v.contains("shares")) throw InputError(child_pointer(where, "shares"), "shares need offsets");
    const int n = integer_field(v, "positions", where, 5, 1, kMaxWanderPositions, " (the cost grows with the positions)");
    const double half = optional_quantity(v, "half_width", Dimension::length_m, where).value_or(0.05);
    if (half < 0.0) throw InputError(child_pointer(where, "half_width"), "must be >= 0, got " + v["half_width"].dump());
    for (int i = 0; i < n; ++i) {
      const double off = n == 1 ? 0.0 : -half + 2.0 * half * double(i) / double(n - 1);
      t.wander.push_back({off, 1.0 / double(n)});
    }
  }
}

Traffic parse_traffic(const json& v, const std::string& where, const std::filesystem::path& dir,
                      std::vector<std::filesystem::path>& inputs) {
  check_keys(v, {"phases", "file", "dual_spacing", "tyre_pressure", "speed", "wander"}, where);
  Traffic t;
  if (auto x = optional_quantity(v, "dual_spacing", Dimension::length_m, where)) t.dual_spacing_m = positive(*x, child_pointer(where, "dual_spacing"));
  if (auto x = optional_quantity(v, "tyre_pressure", Dimension::stress_Pa, where)) t.tyre_pressure_Pa = positive(*x, child_pointer(where, "tyre_pressure"));
  if (auto x = optional_quantity(v, "speed", Dimension::speed_m_per_s, where)) t.speed_m_per_s = positive(*x, child_pointer(where, "speed"));
  if (auto it = v.find("wander"); it != v.end()) {
    parse_wander(*it, child_pointer(where, "wander"), t);
  } else {
    for (int i = 0; i < 5; ++i) t.wander.push_back({-0.05 + 0.025 * i, 0.2});
  }
  const bool has_phases = v.contains("phases"), has_file = v.contains("file");
  if (has_phases == has_file) throw InputError(where, "give exactly one of \"phases\" or \"file\"");
  if (has_phases) {
    const std::string pw = child_pointer(where, "phases");
    const auto& phases = v["phases"];
    if (!phases.is_array() || phases.empty()) throw InputError(pw, "expected a non-empty array of phases, got " + phases.dump());
    for (std::size_t i = 0; i < phases.size(); ++i) {
      const std::string w = child_pointer(pw, i);
      const auto& p = phases[i];
      check_keys(p, {"wheel_load", "repetitions", "repetitions_per_hour"}, w);
      const double load = positive(quantity(p, "wheel_load", Dimension::force_N, w), child_pointer(w, "wheel_load"));
      const double reps = io::number(p, "repetitions", w);
      if (!(reps >= 1.0) || reps != std::floor(reps) || reps > 1e12)
        throw InputError(child_pointer(w, "repetitions"), "must be a whole number >= 1, got " + p["repetitions"].dump());
      const double rate = io::number(p, "repetitions_per_hour", w);
      if (!(rate >= 1.0) || rate != std::floor(rate))
        throw InputError(child_pointer(w, "repetitions_per_hour"), "must be a whole number >= 1, got " + p["repetitions_per_hour"].dump());
      auto left = static_cast<std::int64_t>(reps);
      const auto per = static_cast<std::int64_t>(rate);
      // Checked before the hours are made: 9e8 repetitions at 1 per hour threw std::bad_alloc.
      const double phase_hours = std::ceil(reps / rate);
      if (double(t.hours.size()) + phase_hours > 1e7) {
        throw InputError(w, fmt::format("this phase is {:.0f} hours ({} repetitions at {} per hour), and the test may "
                                        "have at most 10 million hours",
                                        phase_hours, p["repetitions"].dump(), p["repetitions_per_hour"].dump()));
      }
      while (left > 0) {
        const auto n = std::min(left, per);
        t.hours.push_back({n, load});
        left -= n;
      }
      if (t.hours.size() > 10'000'000) throw InputError(pw, "more than 10 million hours of traffic");
    }
  } else {
    const std::string fw = child_pointer(where, "file");
    const auto path = resolve(dir, io::string_field(v, "file", where));
    if (!std::filesystem::exists(path)) throw InputError(fw, "traffic file not found: \"" + path.string() + "\"");
    inputs.push_back(path);
    const auto table = io::read_csv(path);
    const auto ch = table.require_column("hour");
    const auto cr = table.require_column("repetitions");
    const auto cl = table.require_column("load_kN");
    if (table.rows.empty()) throw InputError(fw, "traffic file has no rows: \"" + path.string() + "\"");
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      const double h = table.number(r, ch);
      if (h != double(r)) throw InputError(table.where(r), "column 'hour': expected hour " + std::to_string(r) + " (consecutive from 0), got " + table.cell(r, ch));
      const double n = table.number(r, cr);
      if (n < 0.0 || n != std::floor(n)) throw InputError(table.where(r), "column 'repetitions': must be a whole number >= 0, got " + table.cell(r, cr));
      // The same bound as a phase's repetitions; 1e300 became -9.2e18 repetitions (int64 overflow).
      if (n > 1e12) throw InputError(table.where(r), "column 'repetitions': must be at most 1e12 in one hour, got " + table.cell(r, cr));
      const double load = table.number(r, cl);
      if (!(load > 0.0)) throw InputError(table.where(r), "column 'load_kN': must be > 0, got " + table.cell(r, cl));
      t.hours.push_back({static_cast<std::int64_t>(n), load * 1e3});
    }
  }
  return t;
}

// Temperatures reach the master curve's viscosity, which is undefined at or below 0 K (the
// error used to surface as "/layers/0/modulus: ... got nan"); beyond the range of pavement
// temperatures a value is a unit mistake (1e300 C was accepted and gave a silent result).
double pavement_temperature(double T, const std::string& where, const std::string& what) {
  if (!(T > -273.15)) throw InputError(where, what + " must be above absolute zero (-273.15 C), got " + fmt::format("{}", T));
  if (!kPavementTemperatureRange_C.contains(T))
    throw InputError(where, fmt::format("{} must be {} (a pavement temperature), got {}", what,
                                        kPavementTemperatureRange_C.text, T));
  return T;
}

}  // namespace

TemperatureSpec parse_temperature(const json& v, const std::string& where, const std::filesystem::path& dir,
                                  std::vector<std::filesystem::path>& inputs) {
  TemperatureSpec s;
  if (v.is_number()) {
    s.constant_C = pavement_temperature(v.get<double>(), where, "the temperature");
    return s;
  }
  check_keys(v, {"constant_C", "daily_cycle", "file"}, where);
  if (v.size() != 1) throw InputError(where, "give exactly one of constant_C, daily_cycle or file");
  if (v.contains("constant_C")) {
    s.constant_C = pavement_temperature(io::number(v, "constant_C", where), child_pointer(where, "constant_C"),
                                        "the temperature");
  } else if (v.contains("daily_cycle")) {
    const std::string w = child_pointer(where, "daily_cycle");
    const auto& d = v["daily_cycle"];
    check_keys(d, {"mean_C", "amplitude_C", "peak_hour", "damping_depth"}, w);
    s.kind = TemperatureSpec::Kind::daily_cycle;
    s.mean_C = io::number(d, "mean_C", w);
    s.amplitude_C = optional_number(d, "amplitude_C", w).value_or(0.0);
    s.peak_hour = optional_number(d, "peak_hour", w).value_or(15.0);
    if (auto z = optional_quantity(d, "damping_depth", Dimension::length_m, w)) s.damping_depth_m = positive(*z, child_pointer(w, "damping_depth"));
    pavement_temperature(s.mean_C - std::fabs(s.amplitude_C), child_pointer(w, "amplitude_C"),
                         fmt::format("the coldest temperature of the cycle, mean_C - |amplitude_C| = {} - {},",
                                     s.mean_C, std::fabs(s.amplitude_C)));
    pavement_temperature(s.mean_C + std::fabs(s.amplitude_C), child_pointer(w, "amplitude_C"),
                         fmt::format("the hottest temperature of the cycle, mean_C + |amplitude_C| = {} + {},",
                                     s.mean_C, std::fabs(s.amplitude_C)));
  } else {
    const std::string fw = child_pointer(where, "file");
    s.kind = TemperatureSpec::Kind::table;
    const auto path = resolve(dir, io::string_field(v, "file", where));
    if (!std::filesystem::exists(path)) throw InputError(fw, "temperature file not found: \"" + path.string() + "\"");
    inputs.push_back(path);
    s.table = climate::read_depth_temperature_table(path);
  }
  return s;
}

namespace {

Measurements parse_measurements(const json& v, const std::string& where) {
  check_keys(v, {"depths", "position", "anchor_depth", "loads", "speed", "record_every_hours", "at_repetitions", "stations"}, where);
  Measurements m;
  const std::string dw = child_pointer(where, "depths");
  auto it = v.find("depths");
  if (it == v.end()) throw InputError(dw, "missing required field");
  if (!it->is_array() || it->empty()) throw InputError(dw, "expected a non-empty array of depths, got " + it->dump());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const double d = quantity_value((*it)[i], Dimension::length_m, child_pointer(dw, i));
    if (d < 0.0) throw InputError(child_pointer(dw, i), "must be >= 0, got " + (*it)[i].dump());
    m.depths_m.push_back(d);
  }
  if (auto p = v.find("position"); p != v.end()) {
    const std::string pw = child_pointer(where, "position");
    check_keys(*p, {"x", "y"}, pw);
    m.x_m = optional_quantity(*p, "x", Dimension::length_m, pw).value_or(0.0);
    m.y_m = optional_quantity(*p, "y", Dimension::length_m, pw).value_or(0.0);
  }
  if (auto a = optional_quantity(v, "anchor_depth", Dimension::length_m, where)) m.anchor_depth_m = positive(*a, child_pointer(where, "anchor_depth"));
  for (std::size_t i = 0; i < m.depths_m.size(); ++i)
    if (m.depths_m[i] >= m.anchor_depth_m)
      throw InputError(child_pointer(dw, i), "must be above the anchor depth " + io::format_number(m.anchor_depth_m) + " m");
  if (auto l = v.find("loads"); l != v.end()) {
    const std::string lw = child_pointer(where, "loads");
    if (!l->is_array() || l->empty()) throw InputError(lw, "expected a non-empty array of loads, got " + l->dump());
    m.loads_N.clear();
    for (std::size_t i = 0; i < l->size(); ++i)
      m.loads_N.push_back(positive(quantity_value((*l)[i], Dimension::force_N, child_pointer(lw, i)), child_pointer(lw, i)));
  }
  if (auto s = optional_quantity(v, "speed", Dimension::speed_m_per_s, where)) m.speed_m_per_s = positive(*s, child_pointer(where, "speed"));
  m.record_every_hours = integer_field(v, "record_every_hours", where, 10, 1);
  if (auto r = v.find("at_repetitions"); r != v.end()) {
    const std::string rw = child_pointer(where, "at_repetitions");
    if (!r->is_array()) throw InputError(rw, "expected an array of repetition counts, got " + r->dump());
    for (std::size_t i = 0; i < r->size(); ++i) {
      const double x = quantity_value((*r)[i], Dimension::dimensionless, child_pointer(rw, i));
      if (x < 0.0) throw InputError(child_pointer(rw, i), "must be >= 0, got " + (*r)[i].dump());
      m.at_repetitions.push_back(x);
    }
  }
  if (auto s = v.find("stations"); s != v.end()) {
    const std::string sw = child_pointer(where, "stations");
    if (!s->is_array() || s->empty()) throw InputError(sw, "expected a non-empty array of labels, got " + s->dump());
    m.stations.clear();
    for (std::size_t i = 0; i < s->size(); ++i) {
      const auto& x = (*s)[i];
      if (x.is_string()) m.stations.push_back(io::check_label(x.get<std::string>(), child_pointer(sw, i)));
      else if (x.is_number_integer()) m.stations.push_back(std::to_string(x.get<long long>()));
      else throw InputError(child_pointer(sw, i), "expected a string label, got " + x.dump());
      for (std::size_t j = 0; j < i; ++j)
        if (m.stations[j] == m.stations[i])
          throw InputError(child_pointer(sw, i), "station \"" + m.stations[i] + "\" is listed twice (also at " +
                                                     child_pointer(sw, j) + ")");
    }
  }
  // A depth or load listed twice would double its rows in deflections.csv.
  for (std::size_t i = 0; i < m.depths_m.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (m.depths_m[j] == m.depths_m[i])
        throw InputError(child_pointer(dw, i), "depth " + io::format_number(m.depths_m[i]) + " m is listed twice (also at " +
                                                   child_pointer(dw, j) + ")");
  for (std::size_t i = 0; i < m.loads_N.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (m.loads_N[j] == m.loads_N[i])
        throw InputError(child_pointer(child_pointer(where, "loads"), i),
                         "load " + io::format_number(m.loads_N[i] * 1e-3) + " kN is listed twice (also at " +
                             child_pointer(child_pointer(where, "loads"), j) + ")");
  return m;
}

SimulationSettings parse_settings(const json& v, const std::string& where) {
  check_keys(v, {"increments_per_hour", "slipped_below", "full_bond", "full_slip", "max_damage", "strain_floor_microstrain"}, where);
  SimulationSettings s;
  s.increments_per_hour =
      integer_field(v, "increments_per_hour", where, 1, 1, kMaxIncrementsPerHour, " (each increment is a full solve)");
  read_slip_and_damage_settings(v, where, s);
  return s;
}

void check_temperature_coverage(const Project& p) {
  if (p.temperature.kind != TemperatureSpec::Kind::table) return;
  const auto& h = p.temperature.table.hours;
  const double last = double(p.hours()) - 1.0;
  if (h.front() > 0.0 || h.back() < last)
    throw InputError("/temperature/file", "\"" + p.temperature.table.source + "\" covers hours " + io::format_number(h.front()) +
                                              " to " + io::format_number(h.back()) + " but the test runs from hour 0 to " +
                                              io::format_number(last));
}

}  // namespace

LayerSpec parse_layer_spec(const json& v, const std::string& where, bool last, const std::filesystem::path& directory,
                           std::vector<std::filesystem::path>& inputs, const std::vector<std::string>& extra_keys) {
  if (extra_keys.empty() || !v.is_object()) return parse_layer(v, where, last, directory, inputs);
  json core = v;
  for (const auto& k : extra_keys) core.erase(k);
  return parse_layer(core, where, last, directory, inputs);
}

double Project::depth_of_top_m(std::size_t layer) const {
  double z = 0.0;
  for (std::size_t i = 0; i < layer; ++i) z += layers[i].thickness_m;
  return z;
}

// The reference tokens of a JSON pointer, unescaped (~1 → /, ~0 → ~).
static std::vector<std::string> split_pointer(const std::string& pointer) {
  std::vector<std::string> tokens;
  std::size_t pos = 1;
  while (pos <= pointer.size()) {
    const std::size_t slash = std::min(pointer.find('/', pos), pointer.size());
    std::string t = pointer.substr(pos, slash - pos);
    for (std::size_t k = 0; (k = t.find('~', k)) != std::string::npos; ++k) {
      if (k + 1 < t.size() && t[k + 1] == '1') t.replace(k, 2, "/");
      else if (k + 1 < t.size() && t[k + 1] == '0') t.replace(k, 2, "~");
    }
    tokens.push_back(t);
    pos = slash + 1;
  }
  return tokens;
}

void apply_overrides(json& document, const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0 || a[0] != '/')
      throw InputError("--set", "expected /json/pointer=value, got \"" + a + "\"");
    const std::string pointer = a.substr(0, eq), text = a.substr(eq + 1);
    const json value = io::parse_json_value(text, "--set", "value for \"" + pointer + "\"").value_or(json(text));
    try {
      // nlohmann pads an array with nulls up to an index beyond its end (/layers/99/E0 made 95
      // null layers, reported as "/layers/4/thickness: missing required field"); only an
      // existing element or "-" (append, as the last token) may be named.
      const json::json_pointer ptr(pointer);
      const json* node = &document;
      std::string walked;
      const auto tokens = split_pointer(pointer);
      for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string& token = tokens[i];
        if (node->is_array()) {
          const bool last = i + 1 == tokens.size();
          const bool index = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
          if (!(token == "-" && last) && !(index && token.size() < 10 && std::stoul(token) < node->size())) {
            throw InputError("--set", fmt::format("cannot set \"{}\": {} is an array of {} elements; name one of "
                                                  "0..{} or append with \"-\" at the end",
                                                  pointer, walked.empty() ? "/" : walked, node->size(),
                                                  node->size() == 0 ? 0 : node->size() - 1));
          }
          if (token == "-") break;
          node = &(*node)[std::stoul(token)];
        } else if (node->is_object() && node->contains(token)) {
          node = &(*node)[token];
        } else if (!node->is_object() && !node->is_null()) {
          // A number, string or boolean has no members: "/traffic/volume/x" where "traffic" is a
          // file name was nlohmann's "[json.exception.out_of_range.404] unresolved reference token".
          std::string shown = node->dump();
          if (shown.size() > 60) shown = shown.substr(0, 57) + "...";
          throw InputError("--set", fmt::format("cannot set \"{}\": {} is {} {}, not an object, so it has no \"{}\"{}", pointer,
                                                walked.empty() ? "/" : walked, node->is_string() ? "the string" : "the value",
                                                shown, token,
                                                node->is_string() ? " (if it names a file, --set cannot reach into that "
                                                                    "file: set the whole value, or edit the file)"
                                                                  : ""));
        } else {
          // A new key (nlohmann creates it, and the objects below it), or an error reported
          // below. Where nlohmann would create an ARRAY (a number or "-" below a missing or
          // null node) it pads it with nulls up to the index: "/x/5555555555555555554" asked
          // for a vector of 5.6e18 elements (std::length_error, found by fuzz_set_values).
          for (std::size_t k = node->is_null() ? i : i + 1; k < tokens.size(); ++k) {
            const bool index = tokens[k] == "-" || (!tokens[k].empty() &&
                                                    tokens[k].find_first_not_of("0123456789") == std::string::npos);
            if (index)
              throw InputError("--set", "cannot set \"" + pointer + "\": " + (walked.empty() ? "/" : walked) +
                                            " has no \"" + tokens[i] + "\", and --set creates objects, not arrays");
          }
          break;
        }
        walked += "/" + token;
      }
      document[ptr] = value;
    } catch (const json::exception& e) {
      throw InputError("--set", "cannot set \"" + pointer + "\": " + e.what());
    }
  }
}

Project parse_project(const json& doc, const std::filesystem::path& directory) {
  check_keys(doc, {"name", "description", "shift_factor", "layers", "traffic", "temperature", "measurements", "simulation"}, "");
  Project p;
  p.directory = directory;
  if (auto it = doc.find("name"); it != doc.end()) p.name = io::string_field(doc, "name", "");
  if (auto phi = optional_number(doc, "shift_factor", "")) p.shift_factor = positive(*phi, "/shift_factor");
  auto it = doc.find("layers");
  if (it == doc.end()) throw InputError("/layers", "missing required field");
  if (!it->is_array() || it->size() < 2) throw InputError("/layers", "expected an array of at least two layers, got " + it->dump().substr(0, 80));
  for (std::size_t i = 0; i < it->size(); ++i) {
    p.layers.push_back(parse_layer((*it)[i], child_pointer("/layers", i), i + 1 == it->size(), directory, p.input_files));
    for (std::size_t j = 0; j < i; ++j) {
      if (p.layers[j].name == p.layers[i].name)
        throw InputError(child_pointer(child_pointer("/layers", i), "name"), "duplicate layer name \"" + p.layers[i].name + "\"");
      // "a b" and "a,b" would give history.csv two columns of the same name.
      if (column_label(p.layers[j].name) == column_label(p.layers[i].name))
        throw InputError(child_pointer(child_pointer("/layers", i), "name"),
                         "layer names \"" + p.layers[j].name + "\" and \"" + p.layers[i].name +
                             "\" give the same column label \"" + column_label(p.layers[i].name) + "\" in history.csv");
    }
  }
  if (p.layers.back().kind != LayerKind::unbound) throw InputError(child_pointer("/layers", it->size() - 1), "the last layer (half-space) must be unbound");
  if (!doc.contains("traffic")) throw InputError("/traffic", "missing required field");
  p.traffic = parse_traffic(doc["traffic"], "/traffic", directory, p.input_files);
  if (auto t = doc.find("temperature"); t != doc.end()) p.temperature = parse_temperature(*t, "/temperature", directory, p.input_files);
  if (!doc.contains("measurements")) throw InputError("/measurements", "missing required field");
  p.measurements = parse_measurements(doc["measurements"], "/measurements");
  if (auto s = doc.find("simulation"); s != doc.end()) p.settings = parse_settings(*s, "/simulation");
  check_temperature_coverage(p);
  return p;
}

Project load_project(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  json doc = io::read_json_file(path);
  apply_overrides(doc, overrides);
  auto dir = path.parent_path();
  if (dir.empty()) dir = ".";
  Project p = parse_project(doc, dir);
  p.input_files.insert(p.input_files.begin(), path);
  return p;
}

void read_slip_and_damage_settings(const json& v, const std::string& where, SimulationSettings& s) {
  if (auto x = optional_quantity(v, "slipped_below", Dimension::spring_Pa_per_m, where)) s.slipped_below_Pa_per_m = positive(*x, child_pointer(where, "slipped_below"));
  if (auto x = optional_quantity(v, "full_bond", Dimension::spring_Pa_per_m, where)) s.full_bond_Pa_per_m = positive(*x, child_pointer(where, "full_bond"));
  if (auto x = optional_quantity(v, "full_slip", Dimension::spring_Pa_per_m, where)) s.full_slip_Pa_per_m = positive(*x, child_pointer(where, "full_slip"));
  if (!(s.full_bond_Pa_per_m > s.full_slip_Pa_per_m)) throw InputError(child_pointer(where, "full_bond"), "must be greater than full_slip");
  if (auto x = optional_number(v, "max_damage", where)) {
    if (!(*x > 0.0 && *x < 1.0)) throw InputError(child_pointer(where, "max_damage"), "must be in (0, 1), got " + io::format_number(*x));
    s.max_damage = *x;
  }
  if (auto x = optional_number(v, "strain_floor_microstrain", where)) s.strain_floor_microstrain = positive(*x, child_pointer(where, "strain_floor_microstrain"));
}

}  // namespace irme::simulate
