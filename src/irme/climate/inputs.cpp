// Readers of the climate inputs: layers[i].thermal, the layers' thermal view, weather CSV files,
// the "climate" object and its alternative sources.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "irme/climate/climate.hpp"
#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"

namespace irme::climate {
namespace {

using io::check_keys;
using io::child_pointer;

constexpr int kDaysInMonth[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

double positive(double v, const std::string& where, const json& raw) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(where, "must be > 0, got " + raw.dump());
  return v;
}

std::filesystem::path resolve(const std::filesystem::path& dir, const std::string& name) {
  std::filesystem::path p(name);
  return p.is_absolute() ? p : dir / p;
}

// The named source file of the climate object: a non-empty string naming an existing file.
std::filesystem::path source_file(const json& v, const char* key, const std::filesystem::path& dir,
                                  const std::string& where) {
  const std::string w = child_pointer(where, key);
  const auto& x = v[key];
  if (!x.is_string() || x.get<std::string>().empty()) throw InputError(w, "expected a file name, got " + x.dump());
  const auto path = resolve(dir, x.get<std::string>());
  if (!std::filesystem::exists(path)) throw InputError(w, "file not found: \"" + path.string() + "\"");
  if (std::filesystem::is_directory(path)) throw InputError(w, "is a directory, not a file: \"" + path.string() + "\"");
  return path;
}

// Re-throws an error of a file read with the JSON field that named the file in front.
template <class F>
auto naming_field(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(where, e.what());
  }
}

int integer_cell(const io::CsvTable& t, std::size_t r, std::size_t c, int lo, int hi) {
  const double x = t.number(r, c);
  if (x != std::floor(x) || x < lo || x > hi)
    throw InputError(t.where(r), fmt::format("column '{}': expected an integer {}..{}, got \"{}\"", t.header[c], lo, hi,
                                             t.cell(r, c)));
  return static_cast<int>(x);
}

void above_absolute_zero(const io::CsvTable& t, std::size_t r, std::size_t c, double T) {
  if (!(T > -273.15))
    throw InputError(t.where(r), "column '" + t.header[c] + "': must be above absolute zero (-273.15 C), got \"" +
                                     t.cell(r, c) + "\"");
}

// Physical ranges of what the surface balance and the conduction model are given (docs/climate.md
// "Bad input"): every value inside keeps q(T) finite with a root (T⁴ of 1e300 °C does not), and
// values outside are unit or column mistakes (Fahrenheit, kJ/m² per hour), not weather.
constexpr double kAirMin_C = -100.0, kAirMax_C = 70.0;  // records: -89.2 °C, 56.7 °C
constexpr double kWindMax_mps = 100.0;
constexpr double kMaxDeepDepth_m = 100.0;
constexpr double kGhiMax_Wm2 = 2000.0;                      // solar constant 1361 W/m²

void within(const io::CsvTable& t, std::size_t r, std::size_t c, double x, double lo, double hi, const char* what,
            const char* unit) {
  if (!(x >= lo && x <= hi))
    throw InputError(t.where(r), fmt::format("column '{}': {} must be {} to {} {}, got \"{}\"", t.header[c], what, lo,
                                             hi, unit, t.cell(r, c)));
}

const std::vector<std::string> kWeatherColumns{"month",          "day",     "hour_ending_lst",   "dry_bulb_C",
                                               "wind_speed_mps", "ghi_Wm2", "total_cloud_tenths"};

}  // namespace

// ---------------------------------------------------------------------------------------------
ThermalProperties default_thermal(LayerMaterial m) {
  return m == LayerMaterial::asphalt ? ThermalProperties{1.5, 2.1e6} : ThermalProperties{1.6, 2.0e6};
}

ThermalProperties read_thermal(const json& v, const std::string& where,
                               const std::optional<ThermalProperties>& defaults) {
  io::require_object(v, where);
  check_keys(v, {"conductivity", "heat_capacity"}, where);
  ThermalProperties p = defaults.value_or(ThermalProperties{});
  auto read = [&](const char* key, const Dimension& dim, double& out) {
    if (!v.contains(key)) {
      if (!defaults)
        throw InputError(child_pointer(where, key),
                         "missing required field (the layer has no type to take a default from)");
      return;
    }
    out = positive(io::quantity(v, key, dim, where), child_pointer(where, key), v[key]);
  };
  read("conductivity", Dimension::conductivity_W_per_mK, p.conductivity_W_per_mK);
  read("heat_capacity", Dimension::heat_capacity_J_per_m3K, p.heat_capacity_J_per_m3K);
  return p;
}

std::vector<ThermalLayer> read_thermal_layers(const json& layers, const std::string& where) {
  if (!layers.is_array() || layers.empty())
    throw InputError(where, "expected a non-empty array of layers, got " + layers.dump().substr(0, 80));
  std::vector<ThermalLayer> out;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& v = layers[i];
    const std::string w = child_pointer(where, i);
    io::require_object(v, w);
    check_keys(
        v,
        {"name", "type", "thickness", "thermal", "poisson", "material", "interface_below", "E0", "stiffness_factor",
         "S_ref", "S_ref_Nmm", "load_exponent", "P_ref", "min_factor", "modulus_factor", "rutting", "seasonal"},
        w);
    ThermalLayer layer;
    layer.name = v.contains("name") ? io::check_label(io::string_field(v, "name", w), child_pointer(w, "name"))
                                    : fmt::format("layer {}", i + 1);
    std::optional<ThermalProperties> defaults;
    if (v.contains("type")) {
      const std::string type = io::string_field(v, "type", w);
      if (type == "asphalt")
        layer.material = LayerMaterial::asphalt;
      else if (type == "unbound")
        layer.material = LayerMaterial::unbound;
      else
        throw InputError(child_pointer(w, "type"), "expected \"asphalt\" or \"unbound\", got \"" + type + "\"");
      defaults = default_thermal(*layer.material);
    }
    if (v.contains("thermal")) {
      layer.thermal = read_thermal(v["thermal"], child_pointer(w, "thermal"), defaults);
    } else if (defaults) {
      layer.thermal = *defaults;
    } else {
      throw InputError(child_pointer(w, "thermal"), "missing required field (give thermal properties or a type)");
    }
    const bool last = i + 1 == layers.size();
    if (!last || v.contains("thickness")) {
      const double h = io::quantity(v, "thickness", Dimension::length_m, w);  // throws if missing
      // The message of the layer reader of respond, HVS and design files (materials::read_layer_common).
      layer.thickness_m = io::layer_thickness(h, child_pointer(w, "thickness"));
    } else
      layer.thickness_m = std::numeric_limits<double>::infinity();
    out.push_back(std::move(layer));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
double Weather::mean_air_C() const {
  double s = 0.0;
  for (const auto& h : hours) s += h.air_C;
  return hours.empty() ? 0.0 : s / double(hours.size());
}

Weather read_weather(const std::filesystem::path& path, const std::map<std::string, std::string>& columns) {
  const io::CsvTable t = io::read_csv(path);
  auto col = [&](const std::string& canonical) {
    auto it = columns.find(canonical);
    return t.require_column(it == columns.end() ? canonical : it->second);
  };
  const std::size_t cm = col("month"), cd = col("day"), ch = col("hour_ending_lst"), ct = col("dry_bulb_C"),
                    cw = col("wind_speed_mps"), cg = col("ghi_Wm2"), cc = col("total_cloud_tenths");
  Weather w;
  w.source = path.string();
  w.hours.reserve(t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    WeatherHour h;
    h.month = integer_cell(t, r, cm, 1, 12);
    h.day = integer_cell(t, r, cd, 1, kDaysInMonth[h.month - 1]);
    h.hour_ending = integer_cell(t, r, ch, 1, 24);
    if (!w.hours.empty()) {  // one row per hour, in order (the year may wrap from 31 December to 1 January)
      WeatherHour next = w.hours.back();
      if (++next.hour_ending > 24) {
        next.hour_ending = 1;
        if (++next.day > kDaysInMonth[next.month - 1]) {
          next.day = 1;
          next.month = next.month % 12 + 1;
        }
      }
      if (h.month != next.month || h.day != next.day || h.hour_ending != next.hour_ending)
        throw InputError(t.where(r),
                         fmt::format("expected the hour after the previous row (month {}, day {}, hour_ending {}), "
                                     "got month {}, day {}, hour_ending {}",
                                     next.month, next.day, next.hour_ending, h.month, h.day, h.hour_ending));
    }
    h.air_C = t.number(r, ct);
    above_absolute_zero(t, r, ct, h.air_C);
    within(t, r, ct, h.air_C, kAirMin_C, kAirMax_C, "an air temperature", "C");
    h.wind_m_per_s = t.number(r, cw);
    if (h.wind_m_per_s < 0.0)
      throw InputError(t.where(r),
                       "column '" + t.header[cw] + "': wind speed must be >= 0, got \"" + t.cell(r, cw) + "\"");
    within(t, r, cw, h.wind_m_per_s, 0.0, kWindMax_mps, "wind speed", "m/s");
    h.ghi_W_per_m2 = t.number(r, cg);
    if (h.ghi_W_per_m2 < 0.0)
      throw InputError(t.where(r),
                       "column '" + t.header[cg] + "': irradiance must be >= 0, got \"" + t.cell(r, cg) + "\"");
    within(t, r, cg, h.ghi_W_per_m2, 0.0, kGhiMax_Wm2, "irradiance", "W/m^2");
    h.cloud_tenths = t.number(r, cc);
    if (!(h.cloud_tenths >= 0.0 && h.cloud_tenths <= 10.0))
      throw InputError(
          t.where(r), "column '" + t.header[cc] + "': cloud cover must be 0..10 tenths, got \"" + t.cell(r, cc) + "\"");
    w.hours.push_back(h);
  }
  if (w.hours.size() != static_cast<std::size_t>(kHoursPerYear))
    throw InputError(w.source, fmt::format("has {} hourly rows; a weather year must have {} (365 days, no leap day)",
                                           w.hours.size(), kHoursPerYear));
  return w;
}

CalendarHour standard_calendar(std::size_t hour) {
  std::size_t day_of_year = (hour % kHoursPerYear) / 24;
  CalendarHour c;
  c.hour_ending = static_cast<int>(hour % 24) + 1;
  int m = 0;
  while (day_of_year >= static_cast<std::size_t>(kDaysInMonth[m])) day_of_year -= kDaysInMonth[m++];
  c.month = m + 1;
  c.day = static_cast<int>(day_of_year) + 1;
  return c;
}

// ---------------------------------------------------------------------------------------------
double ClimateSpec::deep_temperature() const {
  if (deep_temperature_C) return *deep_temperature_C;
  if (source == Source::surface_temperatures) {
    double s = 0.0;
    for (double x : surface_C) s += x;
    return surface_C.empty() ? 0.0 : s / double(surface_C.size());
  }
  return weather.mean_air_C();
}

namespace {

std::vector<double> read_surface_file(const std::filesystem::path& path) {
  const io::CsvTable t = io::read_csv(path);
  const std::size_t ch = t.require_column("hour"), ct = t.require_column("temperature_C");
  std::vector<double> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double h = t.number(r, ch);
    if (h != double(out.size()))
      throw InputError(t.where(r), fmt::format("column 'hour': expected hour {} (consecutive from 0), got \"{}\"",
                                               out.size(), t.cell(r, ch)));
    const double T = t.number(r, ct);
    above_absolute_zero(t, r, ct, T);
    within(t, r, ct, T, kPavementTemperatureRange_C.min, kPavementTemperatureRange_C.max, "a pavement surface temperature", "C");
    out.push_back(T);
  }
  if (out.empty() || out.size() % kHoursPerYear != 0)
    throw InputError(t.source,
                     fmt::format("has {} hourly rows; surface temperatures must cover whole years ({} rows each)",
                                 out.size(), kHoursPerYear));
  return out;
}

}  // namespace

ClimateSpec read_climate(const json& v, const std::filesystem::path& dir, const std::string& where) {
  io::require_object(v, where);
  check_keys(v,
             {"weather", "surface_temperatures", "temperatures_at_depth", "weather_columns", "absorptivity",
              "emissivity", "deep_depth", "deep_temperature_C", "spin_up_years"},
             where);
  const int sources =
      int(v.contains("weather")) + int(v.contains("surface_temperatures")) + int(v.contains("temperatures_at_depth"));
  if (sources != 1)
    throw InputError(
        where,
        fmt::format("give exactly one of weather, surface_temperatures or temperatures_at_depth (got {})", sources));
  ClimateSpec s;
  auto only_with = [&](std::initializer_list<const char*> keys, const char* source_names) {
    for (const char* k : keys)
      if (v.contains(k)) throw InputError(child_pointer(where, k), std::string("applies only with ") + source_names);
  };
  if (v.contains("weather")) {
    s.source = ClimateSpec::Source::weather;
    s.file = source_file(v, "weather", dir, where);
    if (auto c = v.find("weather_columns"); c != v.end()) {
      const std::string cw = child_pointer(where, "weather_columns");
      io::require_object(*c, cw);
      for (const auto& [key, header] : c->items()) {
        if (std::find(kWeatherColumns.begin(), kWeatherColumns.end(), key) == kWeatherColumns.end()) {
          std::string list;
          for (const auto& k : kWeatherColumns) list += (list.empty() ? "" : ", ") + k;
          throw InputError(child_pointer(cw, key), "unknown weather column '" + key + "'; expected one of: " + list);
        }
        if (!header.is_string() || header.get<std::string>().empty())
          throw InputError(child_pointer(cw, key), "expected the column's header in the file, got " + header.dump());
        s.weather_columns[key] = header.get<std::string>();
      }
    }
    s.weather = naming_field(child_pointer(where, "weather"), [&] { return read_weather(s.file, s.weather_columns); });
  } else {
    only_with({"weather_columns", "absorptivity", "emissivity"}, "a weather source");
    if (v.contains("surface_temperatures")) {
      s.source = ClimateSpec::Source::surface_temperatures;
      s.file = source_file(v, "surface_temperatures", dir, where);
      s.surface_C =
          naming_field(child_pointer(where, "surface_temperatures"), [&] { return read_surface_file(s.file); });
    } else {
      only_with({"deep_depth", "deep_temperature_C", "spin_up_years"}, "a weather or surface_temperatures source");
      s.source = ClimateSpec::Source::temperatures_at_depth;
      s.file = source_file(v, "temperatures_at_depth", dir, where);
      naming_field(child_pointer(where, "temperatures_at_depth"), [&] {
        s.depth_table = read_depth_temperature_table(s.file);
        return 0;
      });
    }
  }
  s.input_files.push_back(s.file);
  auto fraction = [&](const char* key, double& out) {
    if (auto x = io::optional_number(v, key, where)) {
      if (!(*x >= 0.0 && *x <= 1.0))
        throw InputError(child_pointer(where, key), "must be in 0..1, got " + v[key].dump());
      out = *x;
    }
  };
  fraction("absorptivity", s.absorptivity);
  fraction("emissivity", s.emissivity);
  if (auto d = io::optional_quantity(v, "deep_depth", Dimension::length_m, where)) {
    s.deep_depth_m = positive(*d, child_pointer(where, "deep_depth"), v["deep_depth"]);
    // The annual wave is damped to e^-10 within about 25 m of soil; a deeper boundary only adds
    // mesh (1e300 m took 10 s for nothing) and is a unit mistake.
    if (!(s.deep_depth_m <= kMaxDeepDepth_m))
      throw InputError(child_pointer(where, "deep_depth"),
                       fmt::format("must be at most {} m, got {}", kMaxDeepDepth_m, v["deep_depth"].dump()));
  }
  if (auto t = io::optional_number(v, "deep_temperature_C", where)) {
    if (!(*t > -273.15))
      throw InputError(child_pointer(where, "deep_temperature_C"),
                       "must be above absolute zero (-273.15 C), got " + v["deep_temperature_C"].dump());
    if (!(*t >= kAirMin_C && *t <= kAirMax_C))
      throw InputError(child_pointer(where, "deep_temperature_C"),
                       fmt::format("must be {} to {} C (a ground temperature), got {}", kAirMin_C, kAirMax_C,
                                   v["deep_temperature_C"].dump()));
    s.deep_temperature_C = *t;
  }
  if (auto y = v.find("spin_up_years"); y != v.end()) {
    const std::string yw = child_pointer(where, "spin_up_years");
    if (!y->is_number_integer() || y->get<long long>() < 0 || y->get<long long>() > 100)
      throw InputError(yw, "expected an integer 0..100, got " + y->dump());
    s.spin_up_years = static_cast<int>(y->get<long long>());
  }
  return s;
}

}  // namespace irme::climate
