// irme/climate/climate.hpp — pavement temperatures from hourly weather (docs/climate.md).
//
// The model (issue 7, implemented exactly):
//   * weather: one CSV row per hour (TMY3 columns month, day, hour_ending_lst, dry_bulb_C,
//     wind_speed_mps, ghi_Wm2, total_cloud_tenths); 8 760 rows = one year, repeated for longer
//     runs; a row's values hold constant over the hour that ENDS at its stamp;
//   * surface energy balance, heat flux into the pavement (W/m², temperatures in K):
//       q = a·G + ε·(L↓ − σ·T_s⁴) + h_c·(T_a − T_s),
//       L↓ = σ·T_a⁴·[ε_clear·(1 − 0.84·c) + 0.84·c],  ε_clear = 9.2e-6·T_a²,  c = cloud/10,
//       h_c = 5.6 + 4.0·U  (U wind speed, m/s),  σ = 5.670374419e-8;
//   * conduction C·∂T/∂t = ∂/∂z(k·∂T/∂z) through the layers, the last layer continued down to
//     deep_depth (default 4 m) where T = deep_temperature_C (default: mean air temperature of the
//     weather file); −k·∂T/∂z = q(T_s) at the surface;
//   * start: uniform deep temperature, then spin_up_years (default 1) of weather, not reported.
//
// Time convention (shared with the design simulation): reported hour 0 is the weather file's first
// row (hour ending 01:00 on its first day); reported hour h uses weather row h mod 8760; a year is
// 365 days (no leap days); a TemperatureHistory value is the temperature at the END of the hour.
// Depths z are in m, positive down from the surface; temperatures in °C.
//
// Example:
//   auto doc = irme::io::read_json_file("project.json");
//   auto spec = irme::climate::read_climate(doc["climate"], "examples/x", "/climate");
//   auto layers = irme::climate::read_thermal_layers(doc["layers"], "/layers");
//   auto hist = irme::climate::compute_temperatures(layers, spec, 20, {0.0, 0.021, 0.105});
//   double t = hist.at_depth(4000, 0.05);   // °C at the end of hour 4000, 50 mm down
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace irme::climate {

using json = nlohmann::json;

inline constexpr int kHoursPerYear = 8760;
inline constexpr double kStefanBoltzmann = 5.670374419e-8;  // W/(m²·K⁴)

// ---------------------------------------------------------------------------------------------
// Thermal properties of a layer.
struct ThermalProperties {
  double conductivity_W_per_mK = 1.5;      // k > 0
  double heat_capacity_J_per_m3K = 2.1e6;  // volumetric, ρc > 0
};

enum class LayerMaterial { asphalt, unbound };

// Documented defaults: asphalt 1.5 W/(m·K) and 2.1 MJ/(m³·K); unbound 1.6 and 2.0.
ThermalProperties default_thermal(LayerMaterial material);

// Reads `layers[i].thermal` = {"conductivity": ..., "heat_capacity": ...} (numbers in SI or
// strings with units, "1.5 W/(m*K)", "2.1 MJ/(m^3*K)"). A key that is absent takes its value
// from `defaults`; without defaults both keys are required. Strict (unknown keys are errors);
// throws InputError naming `pointer`/<key> and the value for a non-positive value or a bad unit.
ThermalProperties read_thermal(const json& value, const std::string& pointer,
                               const std::optional<ThermalProperties>& defaults);

// One layer of the thermal model: thickness in m (the last layer's thickness is ignored: it
// continues to the deep depth; +inf is allowed there).
struct ThermalLayer {
  std::string name;
  double thickness_m = 0.0;
  ThermalProperties thermal;
  std::optional<LayerMaterial> material;  // the layer's `type`, if given
};

// Reads the thermal view of a project's `layers` array (the keys irme temperatures reads:
// name, thickness, type, thermal). Accepts, and ignores, the other keys of the HVS and design
// layer schemas (poisson, material, interface_below, E0, stiffness_factor, S_ref, S_ref_Nmm,
// load_exponent, P_ref, min_factor, modulus_factor, rutting, seasonal) and refuses any other
// key. `type` ("asphalt" or "unbound") gives the default properties and may be absent when
// `thermal` gives both values. Every layer but the last needs a thickness > 0; the last one's
// is optional.
std::vector<ThermalLayer> read_thermal_layers(const json& layers, const std::string& pointer);

// ---------------------------------------------------------------------------------------------
// Weather.
struct WeatherHour {
  int month = 1;              // 1..12
  int day = 1;                // 1..31
  int hour_ending = 1;        // 1..24, local standard time
  double air_C = 0.0;         // dry bulb
  double wind_m_per_s = 0.0;  // >= 0
  double ghi_W_per_m2 = 0.0;  // global horizontal irradiance, >= 0
  double cloud_tenths = 0.0;  // total sky cover, 0..10
};

struct Weather {
  std::string source;              // file name, for messages
  std::vector<WeatherHour> hours;  // exactly 8 760
  double mean_air_C() const;
};

// Reads a weather CSV. `columns` maps a canonical column name (month, day, hour_ending_lst,
// dry_bulb_C, wind_speed_mps, ghi_Wm2, total_cloud_tenths) to the header used in the file.
// Throws InputError("<file>:<line>", ...) naming the column and the value for text, NaN, wind
// < 0, GHI < 0, cloud outside 0..10, a bad month/day/hour, a row that is not the hour after the
// previous one (31 December may wrap to 1 January); InputError(<file>) for a missing
// column or a row count other than 8 760 (saying how many).
Weather read_weather(const std::filesystem::path& path, const std::map<std::string, std::string>& columns = {});

// Calendar of a reported hour: the weather row's own stamp for a weather source, otherwise the
// standard 365-day year from 1 January, hour ending 01:00.
struct CalendarHour {
  int month = 1;
  int day = 1;
  int hour_ending = 1;
};
CalendarHour standard_calendar(std::size_t hour);

// ---------------------------------------------------------------------------------------------
// A table of temperatures at depth: the one reader and interpolation of CSV files
// `hour,depth_m,temperature_C`, shared by the climate object's `temperatures_at_depth` and the HVS
// project's {"temperature": {"file": ...}} (irme simulate, calibrate, design). Hours (≥ 0, not
// necessarily whole, not necessarily evenly spaced) and depths (m, ≥ 0) in any row order; each
// listed hour has its own set of depths (at least one).
struct DepthTemperatureTable {
  std::string source;                                           // the file, for messages
  std::vector<double> hours;                                    // distinct, ascending
  std::vector<std::vector<std::pair<double, double>>> profiles;  // per hour: (depth_m, °C), depth ascending

  // °C at `depth_m` and time `hour`: linear in depth within each listed hour's profile (constant
  // above its shallowest and below its deepest depth), then linear in time between the two listed
  // hours around `hour` (constant before the first and after the last).
  double at(double hour, double depth_m) const;
};

// Reads a table. Throws InputError("<file>:<line>", ...) naming the column and the value for a
// cell that is not a finite number, an hour or depth < 0, a temperature at or below absolute zero
// or outside -100..100 °C (the physical range of pavement temperatures), a repeated (hour, depth) pair; InputError(<file>, ...) for a missing column or a file without
// rows.
DepthTemperatureTable read_depth_temperature_table(const std::filesystem::path& path);

// ---------------------------------------------------------------------------------------------
// The top-level "climate" object of a project.
struct ClimateSpec {
  enum class Source { weather, surface_temperatures, temperatures_at_depth };
  Source source = Source::weather;
  std::filesystem::path file;  // the source file (resolved)
  std::map<std::string, std::string> weather_columns;
  Weather weather;                           // source == weather
  double absorptivity = 0.85;                // a, 0..1
  double emissivity = 0.90;                  // ε, 0..1
  double deep_depth_m = 4.0;                 // > 0
  std::optional<double> deep_temperature_C;  // default: weather.mean_air_C()
  int spin_up_years = 1;                     // >= 0

  // source == surface_temperatures: CSV hour,temperature_C, hours 0..N−1 consecutive, N a
  // multiple of 8 760; row h is the surface temperature at the END of hour h (h mod N, spin-up
  // included), linear in time within the hour from the previous row's value (the first hour of
  // the spin-up starts from the deep temperature). Its deep temperature default is the file's
  // mean.
  std::vector<double> surface_C;

  // source == temperatures_at_depth: the table used as is (DepthTemperatureTable::at); a table
  // of every whole hour 0 .. 8760·k − 1 repeats every 8760·k hours, any other table must cover
  // every reported hour.
  DepthTemperatureTable depth_table;

  std::vector<std::filesystem::path> input_files;  // files read (for ensure_not_input)

  double deep_temperature() const;  // deep_temperature_C or the documented default
};

// Parses `climate` (strict): exactly one of "weather" (file name, relative to base_dir),
// "surface_temperatures", "temperatures_at_depth"; "weather_columns" (object canonical -> header),
// "absorptivity", "emissivity", "deep_depth" (length), "deep_temperature_C", "spin_up_years".
// Reads the named file. Throws InputError naming `pointer`/<key> (or file:line) and the value.
ClimateSpec read_climate(const json& value, const std::filesystem::path& base_dir, const std::string& pointer);

// ---------------------------------------------------------------------------------------------
// Hourly temperatures at a set of depths.
class TemperatureHistory {
 public:
  TemperatureHistory() = default;
  TemperatureHistory(std::vector<double> depths_m, std::size_t hours, std::vector<double> values_C,
                     std::vector<CalendarHour> calendar_of_year);
  // Only some hours kept: `kept_hours` (ascending, each < hours) are the hours of the rows of
  // values_C; asking for another hour throws std::out_of_range.
  TemperatureHistory(std::vector<double> depths_m, std::size_t hours, std::vector<std::size_t> kept_hours,
                     std::vector<double> values_C, std::vector<CalendarHour> calendar_of_year);

  std::size_t hours() const { return hours_; }
  const std::vector<double>& depths_m() const { return depths_; }
  // °C at the end of reported hour `hour` (0-based) at depths_m()[depth_index].
  double at(std::size_t hour, std::size_t depth_index) const { return values_[row(hour) * depths_.size() + depth_index]; }
  // Linear in depth between kept depths (they are ascending); constant beyond the first/last.
  double at_depth(std::size_t hour, double depth_m) const;
  // sums[k] += Σ_i at_depth(hours[i] + offset, depths[k]), adding in the order of `hours` (the
  // same sums, to the last bit, as calling at_depth hour by hour; the depth brackets found once).
  void add_at_depths(const std::int64_t* hours, std::size_t count, std::int64_t offset, const double* depths,
                     std::size_t n_depths, double* sums) const;
  // Pointer to the depths_m().size() values of one hour.
  const double* profile(std::size_t hour) const { return values_.data() + row(hour) * depths_.size(); }
  CalendarHour calendar(std::size_t hour) const;
  bool kept(std::size_t hour) const { return hour < hours_ && (row_.empty() || row_[hour] != kNotKept); }
  // Hours the conduction model stepped after the spin-up (the others repeat a converged periodic
  // cycle, SolverOptions::periodic_tolerance_C); hours() for tables and when every hour was stepped.
  std::size_t stepped_hours() const { return stepped_hours_ ? stepped_hours_ : hours_; }
  void set_stepped_hours(std::size_t n) { stepped_hours_ = n; }

 private:
  static constexpr std::uint32_t kNotKept = 0xffffffffu;
  std::size_t row(std::size_t hour) const {
    if (row_.empty()) return hour;
    if (hour >= row_.size() || row_[hour] == kNotKept) throw_not_kept(hour);
    return row_[hour];
  }
  [[noreturn]] void throw_not_kept(std::size_t hour) const;
  std::vector<double> depths_;
  std::size_t hours_ = 0;
  std::vector<std::uint32_t> row_;      // hour -> row of values_ (empty: every hour kept, row = hour)
  std::vector<double> values_;          // hour-major
  std::vector<CalendarHour> calendar_;  // one year (8 760), repeated
  std::size_t stepped_hours_ = 0;       // 0: every hour
};

// Numerical settings (docs/climate.md "Numerics"). The defaults are converged: doubling both
// refinement factors changes no hourly temperature by more than 0.05 °C.
struct SolverOptions {
  int mesh_refinement = 1;  // each cell of the default graded mesh split into this many
  int step_refinement = 1;  // each sub-step of the default within-hour pattern split into this many
  // The forcing repeats (one weather year, or the surface series): once the states at the start
  // of two successive cycles differ by at most this much at every node (°C), the later cycles are
  // copies of the last one instead of being stepped. Negative: every hour is stepped.
  double periodic_tolerance_C = 1e-10;
};

// The depths reported by default: the surface, one third of each asphalt-like layer listed in
// `third_points_of` (indices into layers), and every layer boundary above the deep depth.
std::vector<double> default_depths(const std::vector<ThermalLayer>& layers,
                                   const std::vector<std::size_t>& third_points_of, double deep_depth_m);

// Runs the model: spin-up, then `years` reported years (8 760·years hours), keeping the
// temperatures at `depths_m` (each in [0, deep depth]; sorted ascending and duplicates removed
// in the result's depths_m()). layers: thicknesses and properties from the top; the last continues to the deep
// depth, which must lie below its top. Throws InputError for bad arguments; std::runtime_error if
// the surface balance has no solution (non-finite weather cannot reach here).
// `keep_hour` (optional, one flag per reported hour): keep only the flagged hours (the model
// still runs through every hour; a caller that reads a few days of each year saves the storage).
// `window` (optional): per-depth statistics of the reported hours [first_hour, first_hour + hours)
// whether kept or not (mean_C and min_C are filled, one value per depth of the history, °C).
struct WindowStatistics {
  std::size_t first_hour = 0, hours = 0;
  std::vector<double> mean_C, min_C;
};
TemperatureHistory compute_temperatures(const std::vector<ThermalLayer>& layers, const ClimateSpec& spec, int years,
                                        const std::vector<double>& depths_m, const SolverOptions& options = {},
                                        const std::vector<bool>* keep_hour = nullptr, WindowStatistics* window = nullptr);

}  // namespace irme::climate
