// irme/simulate/project.hpp — the HVS / test-track project file (docs/project-file.md).
//
// A project describes one pavement section and one accelerated test: the layers (asphalt lifts
// with their master curve and fatigue model, unbound layers with the confinement / load-level
// model of the seed paper's Eqs 7–8), the interfaces (bonded, frictionless, a shear spring, or a
// slip table of cumulative ESAL → k), the traffic log, the temperatures, the field shift factor
// φ and the multi-depth deflectometer (MDD) measurements to compute.
//
// The file is strict JSON: an unknown key, a missing required field or a bad value throws
// irme::InputError naming the JSON pointer ("/layers/2/thickness") and the value. Quantities
// may carry units ("63 mm", "40 kN", "1 MPa/mm"); they are stored here in SI (m, N, Pa, Pa/m,
// m/s). Relative file names are resolved against the project file's folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/climate/climate.hpp"
#include "irme/materials/fatigue.hpp"
#include "irme/materials/interface_slip.hpp"
#include "irme/materials/unbound.hpp"
#include "irme/materials/master_curve.hpp"

namespace irme::simulate {

using json = nlohmann::json;

// The unbound-layer and interface laws live in materials/ (shared by HVS and design projects).
using materials::kDefaultSrefNmm;
using materials::UnboundProperties;
using materials::InterfaceKind;
using materials::InterfaceSpec;

// Asphalt material: the damaged master curve (Eqs 1–4) and the fatigue law (Eqs 4–6).
struct AsphaltProperties {
  materials::MasterCurve master_curve;
  materials::FatigueModel fatigue;
  std::string source;  // file it was read from, or "inline"
};

enum class LayerKind { asphalt, unbound };

struct LayerSpec {
  std::string name;
  LayerKind kind = LayerKind::unbound;
  double thickness_m = 0.0;  // +inf for the last layer (half-space)
  double poisson = 0.35;
  AsphaltProperties asphalt;      // kind == asphalt
  UnboundProperties unbound;      // kind == unbound
  InterfaceSpec interface_below;  // not used for the last layer
};

// One hour of the test log.
struct TrafficHour {
  std::int64_t repetitions = 0;  // >= 0 passes of the dual wheel in this hour
  double wheel_load_N = 0.0;     // dual-wheel load (both tyres together)
};

struct WanderPosition {
  double offset_m = 0.0;  // lateral shift of the dual wheels
  double share = 0.0;     // fraction of the repetitions (shares sum to 1)
};

struct Traffic {
  std::vector<TrafficHour> hours;        // hour h = index h, starting at 0
  double dual_spacing_m = 0.305;         // centre-to-centre distance of the two tyres
  double tyre_pressure_Pa = 690e3;       // contact pressure, gives the circle radius
  double speed_m_per_s = 7.6 / 3.6;      // trafficking speed
  std::vector<WanderPosition> wander;    // default five positions over ±50 mm, equal shares
};

// Temperatures in the pavement as a function of depth z (m) and time t (hours from the start).
struct TemperatureSpec {
  enum class Kind { constant, daily_cycle, table } kind = Kind::constant;
  double constant_C = 20.0;
  // daily cycle: T = mean + amplitude·exp(−z/d)·cos(2π(t − peak_hour)/24 − z/d)
  double mean_C = 20.0;
  double amplitude_C = 0.0;
  double peak_hour = 15.0;
  double damping_depth_m = 0.15;
  // table: rows (hour, depth_m, temperature_C), read and interpolated by the climate module's one
  // temperature-table reader (climate::read_depth_temperature_table; each hour has its own depths).
  climate::DepthTemperatureTable table;
};

struct Measurements {
  std::vector<double> depths_m;               // MDD module depths (surface = 0)
  double x_m = 0.0;                           // position; default centreline between the duals
  double y_m = 0.0;
  double anchor_depth_m = 3.0;
  std::vector<double> loads_N{40e3};          // measurement wheel loads
  double speed_m_per_s = 1.8 / 3.6;           // measurement speed
  int record_every_hours = 10;                // also at the start and the end
  std::vector<double> at_repetitions;         // extra records (interpolated between hours)
  std::vector<std::string> stations{"1"};     // labels written to deflections.csv
};

struct SimulationSettings {
  int increments_per_hour = 1;                // sub-increments of each hour (>= 1)
  double slipped_below_Pa_per_m = 10e9;       // an asphalt interface with k below this has slipped
  double full_bond_Pa_per_m = 1e14;           // bond degree 1 at or above (100000 MPa/mm)
  double full_slip_Pa_per_m = 1e9;            // bond degree 0 at or below (1 MPa/mm)
  double max_damage = 0.999;                  // damage cap, < 1 (materials::kDefaultMaxDamage)
  double strain_floor_microstrain = 1.0;      // strains below this (or compressive) use this
};

struct Project {
  std::string name;
  std::filesystem::path directory;  // folder of the project file (for relative paths)
  std::vector<LayerSpec> layers;
  Traffic traffic;
  TemperatureSpec temperature;
  Measurements measurements;
  SimulationSettings settings;
  double shift_factor = 1.0;        // φ, applies to every asphalt layer
  std::vector<std::filesystem::path> input_files;  // every file read (for ensure_not_input)

  std::size_t hours() const { return traffic.hours.size(); }
  double depth_of_top_m(std::size_t layer) const;
};

// The one reader of a layer object ("/layers/<i>": name, type, thickness, poisson, material or
// the unbound model, interface_below), shared by HVS and design projects. `last` marks the
// half-space. Keys in `extra_keys` are left to the caller (a design layer's thermal, seasonal,
// rutting, modulus_factor); any other unknown key is an error. Material files are appended to
// `inputs`.
// The interface-slip thresholds (slipped_below, full_bond, full_slip) and the damage settings
// (max_damage, strain_floor_microstrain) of a settings object at `where`, into `s` (keys absent
// keep their defaults); shared by the HVS project's "simulation" and the design's "numerics".
void read_slip_and_damage_settings(const nlohmann::json& v, const std::string& where, SimulationSettings& s);

LayerSpec parse_layer_spec(const json& value, const std::string& where, bool last, const std::filesystem::path& directory,
                           std::vector<std::filesystem::path>& inputs, const std::vector<std::string>& extra_keys = {});

// The "temperature" object of docs/project-file.md (a number, constant_C, daily_cycle or file);
// a table file is appended to `inputs`.
TemperatureSpec parse_temperature(const json& value, const std::string& where, const std::filesystem::path& directory,
                                  std::vector<std::filesystem::path>& inputs);

// Applies "--set" overrides: each "/json/pointer=value"; the value is parsed as JSON, or taken
// as a string if it is not valid JSON. Throws InputError("--set", ...) for a malformed item, an
// array index beyond the end, or a pointer through a number, string or boolean ("/traffic/volume/x"
// where "traffic" is a file name: --set cannot reach into the file).
void apply_overrides(json& document, const std::vector<std::string>& assignments);

// Parses a project document. `directory` resolves relative file names. Throws InputError.
Project parse_project(const json& document, const std::filesystem::path& directory);

// Reads PROJECT.json, applies the overrides, and parses it.
Project load_project(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});

}  // namespace irme::simulate
