// The design project reader (docs/design-project.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/design/design.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"
#include "irme/simulate/outputs.hpp"

namespace irme::design {
namespace {

using io::check_keys;
using io::child_pointer;
using io::optional_number;
using io::optional_quantity;
using io::positive;
using io::quantity;
using io::quantity_value;

int integer_field(const json& object, std::string_view key, const std::string& where, int fallback, int min_value,
                  int max_value) {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string field = child_pointer(where, key);
  if (!it->is_number_integer()) throw InputError(field, "expected an integer, got " + it->dump());
  const auto v = it->get<long long>();
  if (v < min_value || v > max_value)
    throw InputError(field, fmt::format("must be an integer in [{}, {}], got {}", min_value, max_value, it->dump()));
  return static_cast<int>(v);
}

// A multiplicative factor of the design file (modulus_factor, shift_factor): kDesignFactorRange.
double design_factor(double value, const std::string& where) {
  if (!kDesignFactorRange.contains(value))
    throw InputError(where, std::string("must be ") + kDesignFactorRange.text + ", got " + io::format_number(value));
  return value;
}

const std::vector<std::string> kDesignLayerKeys = {"thermal", "modulus_factor", "rutting", "seasonal"};

DesignLayer parse_design_layer(const json& v, const std::string& where, bool last, const std::filesystem::path& dir,
                               std::vector<std::filesystem::path>& inputs) {
  DesignLayer L;
  L.spec = simulate::parse_layer_spec(v, where, last, dir, inputs, kDesignLayerKeys);
  const bool asphalt = L.spec.kind == simulate::LayerKind::asphalt;
  const auto defaults = climate::default_thermal(asphalt ? climate::LayerMaterial::asphalt : climate::LayerMaterial::unbound);
  L.thermal = defaults;
  if (auto t = v.find("thermal"); t != v.end()) L.thermal = climate::read_thermal(*t, child_pointer(where, "thermal"), defaults);
  if (auto f = optional_number(v, "modulus_factor", where)) {
    if (!asphalt) throw InputError(child_pointer(where, "modulus_factor"), "only asphalt layers take a modulus_factor (unbound layers: E0)");
    L.modulus_factor = design_factor(*f, child_pointer(where, "modulus_factor"));
  }
  if (auto s = v.find("seasonal"); s != v.end()) {
    if (asphalt) throw InputError(child_pointer(where, "seasonal"), "only unbound layers take a seasonal factor");
    L.seasonal = materials::read_seasonal(*s, child_pointer(where, "seasonal"));
  }
  const std::string rw = child_pointer(where, "rutting");
  auto r = v.find("rutting");
  const bool none = r != v.end() && r->is_string() && r->get<std::string>() == "none";
  if (asphalt) {
    if (!none) L.asphalt_rutting = materials::read_asphalt_rutting(r != v.end() ? *r : json{{"model", "mepdg"}}, rw, dir);
  } else if (r != v.end() && !none) {
    L.unbound_rutting = materials::read_unbound_rutting(*r, rw, last ? materials::UnboundRutKind::subgrade : materials::UnboundRutKind::granular, dir);
    // A kind given against the layer's place: the granular law takes the strain at the layer's
    // mid-depth times its thickness (the half-space has neither: an infinite evaluation depth),
    // the subgrade law integrates the strain down to integration_depth below the layer's top
    // (on a finite layer: through the layers below it).
    const bool granular = L.unbound_rutting->kind == materials::UnboundRutKind::granular;
    if (granular && last)
      throw InputError(child_pointer(rw, "kind"),
                       "\"granular\" needs a finite layer (its rut is the strain at mid-depth times the thickness), and the "
                       "last layer is the half-space: use \"subgrade\" (the default there)");
    if (!granular && !last)
      throw InputError(child_pointer(rw, "kind"),
                       fmt::format("\"subgrade\" integrates the strain down to integration_depth ({} m) below the layer's "
                                   "top, through the layers below this {} m layer; it is for the last layer (the half-space): "
                                   "use \"granular\" (the default here)",
                                   io::format_number(L.unbound_rutting->integration_depth_m), io::format_number(L.spec.thickness_m)));
  }
  return L;
}

Time parse_time(const json& v, const std::string& where) {
  check_keys(v, {"start_date", "design_life_years", "increment_days", "periods", "period_temperatures"}, where);
  Time t;
  if (auto pt = v.find("period_temperatures"); pt != v.end()) {
    const std::string w = child_pointer(where, "period_temperatures");
    constexpr const char* kExpected = "expected \"middle_day\", \"increment_mean\", {\"classes\": 1..8} or {\"days_per_class\": 1..366}";
    if (pt->is_object()) {
      check_keys(*pt, {"classes", "days_per_class"}, w);
      const bool by_count = pt->contains("classes"), by_size = pt->contains("days_per_class");
      if (by_count == by_size)
        throw InputError(w, std::string(by_count ? "give one of \"classes\" and \"days_per_class\", not both" : kExpected) + ", got " + pt->dump());
      if (by_count) t.temperature_classes = integer_field(*pt, "classes", w, 0, 1, 8);
      else t.days_per_class = integer_field(*pt, "days_per_class", w, 0, 1, 366);
    } else {
      if (!pt->is_string()) throw InputError(w, std::string(kExpected) + ", got " + pt->dump());
      const std::string s = io::string_field(v, "period_temperatures", where);
      if (s == "increment_mean") t.increment_mean_temperatures = true;
      else if (s != "middle_day") throw InputError(w, std::string(kExpected) + ", got \"" + s + "\"");
    }
  }
  {
    const std::string w = child_pointer(where, "start_date");
    if (!v.contains("start_date")) throw InputError(w, "missing required field");
    t.start = parse_date(io::string_field(v, "start_date", where), w);
    // 9999-12-31 wrote 5-digit years into distress.csv; with at most 100 years of life a start
    // in this range keeps every date of the run at 4 digits.
    if (t.start.year < kFirstStartYear || t.start.year > kLastStartYear)
      throw InputError(w, fmt::format("must be a date in the years {} to {} (the design life, at most 100 years, then ends "
                                      "with a 4-digit year), got \"{}\"",
                                      kFirstStartYear, kLastStartYear, format_date(t.start)));
  }
  t.design_life_years = io::number(v, "design_life_years", where);
  if (!(t.design_life_years > 0.0) || t.design_life_years > 100.0)
    throw InputError(child_pointer(where, "design_life_years"), "must be > 0 and <= 100, got " + v["design_life_years"].dump());
  const auto life_days = static_cast<std::int64_t>(std::llround(365.0 * t.design_life_years));
  if (life_days < 1)
    throw InputError(child_pointer(where, "design_life_years"), "is shorter than one day, got " + v["design_life_years"].dump());
  t.increment_days = integer_field(v, "increment_days", where, 30, 1, 36500);
  if (t.increment_days > life_days)
    throw InputError(child_pointer(where, "increment_days"),
                     fmt::format("is longer than the design life ({} days), got {}", life_days, t.increment_days));
  if (auto p = v.find("periods"); p != v.end()) {
    const std::string w = child_pointer(where, "periods");
    if (!p->is_array() || p->empty()) throw InputError(w, "expected a non-empty array of {start_hour, hours}, got " + p->dump());
    t.periods.clear();
    int total = 0;
    for (std::size_t i = 0; i < p->size(); ++i) {
      const std::string pw = child_pointer(w, i);
      check_keys((*p)[i], {"start_hour", "hours"}, pw);
      Period q;
      q.start_hour = integer_field((*p)[i], "start_hour", pw, -1, 0, 23);
      if (q.start_hour < 0) throw InputError(child_pointer(pw, "start_hour"), "missing required field");
      q.hours = integer_field((*p)[i], "hours", pw, -1, 1, 24);
      if (q.hours < 0) throw InputError(child_pointer(pw, "hours"), "missing required field");
      if (i > 0) {
        const auto& prev = t.periods.back();
        const int expect = (prev.start_hour + prev.hours) % 24;
        if (q.start_hour != expect)
          throw InputError(child_pointer(pw, "start_hour"),
                           fmt::format("periods must follow each other: expected {} (where period {} ends), got {}", expect, i,
                                       q.start_hour));
      }
      total += q.hours;
      t.periods.push_back(q);
    }
    if (total != 24) throw InputError(w, fmt::format("the periods must cover the 24 hours of a day, they cover {}", total));
  }
  return t;
}

Numerics parse_numerics(const json& v, const std::string& where) {
  check_keys(v, {"exact", "reference_loads", "kernel_order", "interface_esal", "slipped_below", "full_bond", "full_slip", "max_damage", "strain_floor_microstrain"},
             where);
  Numerics n;
  if (auto e = v.find("exact"); e != v.end()) {
    if (!e->is_boolean()) throw InputError(child_pointer(where, "exact"), "expected true or false, got " + e->dump());
    n.exact = e->get<bool>();
  }
  if (auto r = v.find("reference_loads"); r != v.end() && !(r->is_string() && r->get<std::string>() == "auto")) {
    if (!r->is_number_integer())
      throw InputError(child_pointer(where, "reference_loads"), "expected \"auto\" or an integer in [2, 12], got " + r->dump());
    n.reference_loads = integer_field(v, "reference_loads", where, 0, 2, 12);
  }
  n.kernel_order = integer_field(v, "kernel_order", where, 8, 8, 12);
  if (n.kernel_order != 8 && n.kernel_order != 12)
    throw InputError(child_pointer(where, "kernel_order"), fmt::format("expected 8 or 12, got {}", n.kernel_order));
  if (v.contains("interface_esal")) {
    const std::string s = io::string_field(v, "interface_esal", where);
    if (s == "start") n.interface_esal_at_middle = false;
    else if (s != "middle") throw InputError(child_pointer(where, "interface_esal"), "expected \"middle\" or \"start\", got \"" + s + "\"");
  }
  simulate::read_slip_and_damage_settings(v, where, n.settings);
  return n;
}

void parse_distress(const json& v, const std::string& where, DesignProject& p) {
  check_keys(v, {"aging", "cracking", "limits"}, where);
  if (auto a = v.find("aging"); a != v.end()) p.aging = materials::read_aging(*a, child_pointer(where, "aging"), p.directory);
  if (auto c = v.find("cracking"); c != v.end()) p.cracking = materials::read_cracking(*c, child_pointer(where, "cracking"));
  if (auto l = v.find("limits"); l != v.end()) {
    const std::string w = child_pointer(where, "limits");
    check_keys(*l, {"pwc_percent", "rut"}, w);
    p.limits.pwc_percent = optional_number(*l, "pwc_percent", w).value_or(p.limits.pwc_percent);
    if (!(p.limits.pwc_percent > 0.0 && p.limits.pwc_percent < 100.0))
      throw InputError(child_pointer(w, "pwc_percent"), "must be in (0, 100), got " + io::format_number(p.limits.pwc_percent));
    if (auto r = optional_quantity(*l, "rut", Dimension::length_m, w)) p.limits.rut_m = positive(*r, child_pointer(w, "rut"));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Dates (H. Hinnant's civil-calendar algorithms).

std::int64_t days_from_civil(const Date& d) {
  const int y = d.year - (d.month <= 2 ? 1 : 0);
  const int era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned mp = static_cast<unsigned>(d.month + (d.month > 2 ? -3 : 9));
  const unsigned doy = (153 * mp + 2) / 5 + static_cast<unsigned>(d.day) - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return std::int64_t(era) * 146097 + std::int64_t(doe) - 719468;
}

Date civil_from_days(std::int64_t z) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t y = std::int64_t(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  const unsigned d = doy - (153 * mp + 2) / 5 + 1;
  const unsigned m = mp < 10 ? mp + 3 : mp - 9;
  return {static_cast<int>(y + (m <= 2 ? 1 : 0)), static_cast<int>(m), static_cast<int>(d)};
}

int day_of_year(const Date& d) {
  static const int before[] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};
  const int day = (d.month == 2 && d.day == 29) ? 28 : d.day;
  return before[d.month - 1] + day;
}

Date parse_date(const std::string& text, const std::string& where) {
  int y = 0, m = 0, d = 0;
  char c1 = 0, c2 = 0;
  bool ok = text.size() == 10 && std::sscanf(text.c_str(), "%4d%c%2d%c%2d", &y, &c1, &m, &c2, &d) == 5 && c1 == '-' && c2 == '-';
  for (std::size_t i : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u}) ok = ok && i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]));
  if (ok) {
    const Date date{y, m, d};
    ok = m >= 1 && m <= 12 && d >= 1 && d <= 31 && civil_from_days(days_from_civil(date)) == date;
    if (ok) return date;
  }
  throw InputError(where, "expected a date YYYY-MM-DD, got \"" + text + "\"");
}

std::string format_date(const Date& d) { return fmt::format("{:04d}-{:02d}-{:02d}", d.year, d.month, d.day); }

// ---------------------------------------------------------------------------------------------

double DesignProject::depth_of_top_m(std::size_t layer) const {
  double z = 0.0;
  for (std::size_t i = 0; i < layer; ++i) z += layers[i].spec.thickness_m;
  return z;
}

std::int64_t DesignProject::life_days() const { return std::llround(365.0 * time.design_life_years); }

std::size_t DesignProject::increments() const {
  const auto d = life_days();
  return static_cast<std::size_t>((d + time.increment_days - 1) / time.increment_days);
}

DesignProject parse_design_project(const json& doc, const std::filesystem::path& directory) {
  check_keys(doc, {"name", "description", "shift_factor", "layers", "climate", "temperature", "traffic", "time", "distress",
                   "numerics"},
             "");
  DesignProject p;
  p.directory = directory;
  if (doc.contains("name")) p.name = io::string_field(doc, "name", "");
  if (doc.contains("description")) p.description = io::string_field(doc, "description", "");
  if (auto phi = optional_number(doc, "shift_factor", "")) p.shift_factor = design_factor(*phi, "/shift_factor");
  auto it = doc.find("layers");
  if (it == doc.end()) throw InputError("/layers", "missing required field");
  if (!it->is_array() || it->size() < 2) throw InputError("/layers", "expected an array of at least two layers, got " + it->dump().substr(0, 80));
  bool below_unbound = false;
  double asphalt_m = 0.0;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string w = child_pointer("/layers", i);
    p.layers.push_back(parse_design_layer((*it)[i], w, i + 1 == it->size(), directory, p.input_files));
    const auto& L = p.layers.back().spec;
    if (L.kind == simulate::LayerKind::asphalt && below_unbound)
      throw InputError(child_pointer(w, "type"), "asphalt layers must be above every unbound layer");
    if (L.kind != simulate::LayerKind::asphalt) below_unbound = true;
    if (L.kind == simulate::LayerKind::asphalt) {
      asphalt_m += L.thickness_m;
      if (asphalt_m > kMaxAsphaltThickness_m)
        throw InputError(child_pointer(w, "thickness"),
                         fmt::format("the asphalt layers down to this one are {} m thick; a design's asphalt may be at "
                                     "most {} m thick in all (its rutting sublayers and climate depths are sized by it)",
                                     io::format_number(asphalt_m), io::format_number(kMaxAsphaltThickness_m)));
    }
    for (std::size_t j = 0; j < i; ++j)
      if (simulate::column_label(p.layers[j].spec.name) == simulate::column_label(L.name))
        throw InputError(child_pointer(w, "name"), "layer names \"" + p.layers[j].spec.name + "\" and \"" + L.name +
                                                       "\" are the same or give the same column label");
  }
  if (p.layers.back().spec.kind != simulate::LayerKind::unbound)
    throw InputError(child_pointer("/layers", it->size() - 1), "the last layer (half-space) must be unbound");
  if (p.layers.front().spec.kind != simulate::LayerKind::asphalt)
    throw InputError("/layers/0/type", "design mode needs an asphalt top layer (its damage gives the cracking)");

  const bool has_climate = doc.contains("climate"), has_temp = doc.contains("temperature");
  if (has_climate == has_temp) throw InputError("", "give exactly one of \"climate\" (weather -> temperatures) or \"temperature\"");
  if (has_climate) {
    p.temperature.kind = TemperatureInput::Kind::climate;
    p.temperature.climate = climate::read_climate(doc["climate"], directory, "/climate");
    for (const auto& f : p.temperature.climate.input_files) p.input_files.push_back(f);
  } else {
    p.temperature.spec = simulate::parse_temperature(doc["temperature"], "/temperature", directory, p.input_files);
  }
  if (!doc.contains("traffic")) throw InputError("/traffic", "missing required field");
  if (doc["traffic"].is_string()) {  // a traffic file (docs/traffic.md), relative to the project
    std::filesystem::path f(doc["traffic"].get<std::string>());
    if (f.is_relative()) f = directory / f;
    if (!std::filesystem::exists(f)) throw InputError("/traffic", "traffic file not found: \"" + f.string() + "\"");
    p.traffic = traffic::read_traffic(io::read_json_file(f), f.string() + ":");
    p.input_files.push_back(f);
  } else {
    p.traffic = traffic::read_traffic(doc["traffic"], "/traffic");
  }
  if (!doc.contains("time")) throw InputError("/time", "missing required field");
  p.time = parse_time(doc["time"], "/time");
  if (auto d = doc.find("distress"); d != doc.end()) parse_distress(*d, "/distress", p);
  if (auto n = doc.find("numerics"); n != doc.end()) p.numerics = parse_numerics(*n, "/numerics");

  // A hand-given table must cover every hour the run looks up.
  if (p.temperature.kind == TemperatureInput::Kind::simulate_spec &&
      p.temperature.spec.kind == simulate::TemperatureSpec::Kind::table) {
    const auto& h = p.temperature.spec.table.hours;
    const double need = double((p.life_days() + 1) * 24 - 1);
    if (h.front() > 0.0 || h.back() < need)
      throw InputError("/temperature/file", fmt::format("\"{}\" covers hours {} to {} but the design life ({} days from {}) needs "
                                                        "hours 0 to {} (hour 0 = 00:00-01:00 of the start date)",
                                                        p.temperature.spec.table.source, io::format_number(h.front()),
                                                        io::format_number(h.back()), p.life_days(), format_date(p.time.start),
                                                        io::format_number(need)));
  }
  return p;
}

DesignProject read_design_project(const std::filesystem::path& path, const std::vector<std::string>& sets) {
  json doc = io::read_json_file(path);
  simulate::apply_overrides(doc, sets);
  auto dir = path.parent_path();
  if (dir.empty()) dir = ".";
  DesignProject p = parse_design_project(doc, dir);
  p.input_files.insert(p.input_files.begin(), path);
  return p;
}

}  // namespace irme::design
