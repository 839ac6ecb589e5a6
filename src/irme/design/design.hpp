// irme/design/design.hpp — design mode: a pavement's whole life under mixed traffic and climate.
//
// A design project (docs/design-project.md) is a trial structure for a real road: the layers of
// an HVS project (same schema: asphalt lifts with master curve and fatigue model, unbound layers
// with confinement and load level, interfaces), a temperature source (the climate model of
// irme::climate, a table, or a constant), axle-group traffic, a design life, and distress models
// with limits. run_design() simulates the life in increments (30 days by default), each
// represented by its middle day split into daily periods (5 periods of 4, 4, 5, 5, 6 h from
// 13:00 by default), on the incremental-recursive engine (irme/engine/): per period, moduli
// from the committed state, responses, trial damage / permanent deformation, checks, commit.
// Every rule is written out in docs/design-simulation.md.
//
// Typed project: read_design_project() validates everything (irme::InputError naming the JSON
// pointer and the value). A Monte Carlo driver perturbs a *copy* of the typed project (layer
// thickness_m, asphalt modulus_factor, unbound E0, shift_factor) and calls run_design() again;
// nothing is re-parsed. A precomputed temperature history may be shared between runs.
//
// Units: SI at the interfaces (m, N, Pa, s) unless a name carries its unit (modulus_MPa,
// temperature_C, rut_mm, microstrain).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/climate/climate.hpp"
#include "irme/engine/temperatures.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/materials/aging.hpp"
#include "irme/materials/cracking.hpp"
#include "irme/materials/rutting.hpp"
#include "irme/materials/seasonal.hpp"
#include "irme/response/radial_weight_cache.hpp"
#include "irme/simulate/project.hpp"
#include "irme/traffic/traffic.hpp"

namespace irme::design {

using json = nlohmann::json;

// A calendar date (proleptic Gregorian). Parsed from "YYYY-MM-DD".
struct Date {
  int year = 2000;
  int month = 1;
  int day = 1;
  friend bool operator==(const Date&, const Date&) = default;
};
Date parse_date(const std::string& text, const std::string& where);  // throws InputError
std::string format_date(const Date& d);                               // "YYYY-MM-DD"
std::int64_t days_from_civil(const Date& d);                           // days since 1970-01-01
Date civil_from_days(std::int64_t days);
int day_of_year(const Date& d);  // 1..365; 29 February counts as 28 February (365-day climate year)

// ---------------------------------------------------------------------------------------------
// Project.

// The asphalt layers of a design together (m): the thickest asphalt pavements (airfields,
// perpetual pavements) are about 0.6 m. The run's work grows with it beyond proportion (rutting
// sublayers every 50 mm, climate temperatures every 5 mm through the asphalt: 5 m took 20 s,
// 10 m 160 s, 50 m more than 10 minutes and 2 GB), so the reader refuses more.
inline constexpr double kMaxAsphaltThickness_m = 2.0;

struct DesignLayer {
  simulate::LayerSpec spec;       // shared with HVS projects (thickness_m, poisson, asphalt, unbound, interface)
  double modulus_factor = 1.0;    // asphalt: multiplies the master-curve modulus (intact and damaged)
  // Asphalt layers rut by MEPDG (global constants unless "rutting" says otherwise; "rutting":
  // "none" switches it off); unbound layers rut by Tseng–Lytton when they have a "rutting" object.
  std::optional<materials::AsphaltRuttingModel> asphalt_rutting;
  std::optional<materials::UnboundRuttingModel> unbound_rutting;
  materials::SeasonalVariation seasonal;  // unbound layers (range 0: none)
  climate::ThermalProperties thermal;  // layers[i].thermal (defaults by layer type), for the climate model
};

struct Period {
  int start_hour = 13;  // clock hour 0..23
  int hours = 4;
};

// The years a design's start_date may have: with a life of at most 100 years every date of the
// run (distress.csv, summary.json) keeps 4 digits.
inline constexpr int kFirstStartYear = 1900;
inline constexpr int kLastStartYear = 2200;

struct Time {
  Date start;
  double design_life_years = 20.0;  // years of 365 days
  int increment_days = 30;
  std::vector<Period> periods{{13, 4}, {17, 4}, {21, 5}, {2, 5}, {7, 6}};
  // A period's temperature: the mean over its hours on the middle day (CalME, default), or over
  // its hours on every day of the increment ("increment_mean": less sensitive to one day's weather).
  bool increment_mean_temperatures = false;
  // {"classes": C} (1..8; 0 = not used): the increment's days ranked by the period's mean
  // temperature at one third of the top asphalt layer and split into C classes of (nearly) equal
  // numbers of consecutive-ranked days; each class is a sub-period at its days' mean temperatures
  // with its share of the period's traffic (docs/design-simulation.md "Time").
  int temperature_classes = 0;
  // {"days_per_class": D} (1..366; 0 = not used): as "classes", with C = ⌈N/D⌉ classes of an
  // increment of N days (classes of D days, or nearly).
  int days_per_class = 0;
};

struct Limits {
  double pwc_percent = 10.0;
  double rut_m = 0.0125;
};

// The middle-day rule on longer increments is a warning (DesignResult::warnings): one day stands
// for more than a month.
inline constexpr int kLongestSampledIncrementDays = 31;

inline constexpr double kMaxReferenceLoadRatio = 2.0;
// "auto" takes at most this many (a tyre-load span of 2^31); beyond, neighbours are further apart.
inline constexpr std::size_t kMaxAutoReferenceLoads = 32;

struct Numerics {
  bool exact = false;       // brute force: one solve per distinct tyre load × period
  // Solves per period in the fast method (tyre loads, log-spaced); 0 = "auto": the fewest, at
  // least 5 and at most kMaxAutoReferenceLoads, whose neighbours are at most
  // kMaxReferenceLoadRatio apart in load. Each bracket is interpolated from the 5 nearest
  // (engine::BracketStrains).
  int reference_loads = 0;
  int kernel_order = 8;     // response::SolverOptions::kernel_order of the design's solves (8 or 12)
  // Cumulative ESAL at which a period's interface stiffnesses (slip tables) are taken: the middle
  // of the period (start + half the period's ESAL, known in advance: the midpoint rule) or its
  // start ("interface_esal": "start", what `simulate` does hour by hour).
  bool interface_esal_at_middle = true;
  simulate::SimulationSettings settings;  // max_damage, strain floor, interface thresholds
};

// Temperature source: exactly one of climate (irme::climate) or "temperature" (constant, daily
// cycle, or a table in hours from 00:00 of the start date).
struct TemperatureInput {
  enum class Kind { climate, simulate_spec } kind = Kind::simulate_spec;
  climate::ClimateSpec climate;        // the "climate" object (irme::climate::read_climate)
  simulate::TemperatureSpec spec;
};

struct DesignProject {
  std::string name;
  std::string description;
  std::filesystem::path directory;
  std::vector<DesignLayer> layers;
  double shift_factor = 1.0;  // φ
  TemperatureInput temperature;
  traffic::Traffic traffic;
  Time time;
  materials::AgingParameters aging;    // project-wide ("aging": "none" switches it off)
  materials::CrackingModel cracking;   // PWC from the top asphalt layer's damage
  Limits limits;
  Numerics numerics;
  // Explicit wander positions (offset, weight) replacing traffic.wander's normal discretisation;
  // empty from a file. Set on a typed project to reproduce an HVS wander pattern.
  std::vector<traffic::WanderPoint> wander_override;
  std::vector<std::filesystem::path> input_files;

  double depth_of_top_m(std::size_t layer) const;
  std::size_t increments() const;   // ceil(life days / increment days)
  std::int64_t life_days() const;   // round(365 · life years)
};

// Reads PROJECT.json, applies "--set /ptr=value" overrides (as simulate does), validates.
DesignProject read_design_project(const std::filesystem::path& path, const std::vector<std::string>& sets = {});
DesignProject parse_design_project(const json& document, const std::filesystem::path& directory);

// ---------------------------------------------------------------------------------------------
// Run.

// Hourly temperatures for the whole life at the depths the project needs (computed once; may be
// shared between runs whose layer depths differ: values are interpolated in depth). From the
// climate model only the hours a run reads are kept (the first year and the days of each
// increment's periods), so share it only between runs with the same `time` settings; reading
// another hour throws std::out_of_range.
// `climate_options`: the climate model's numerics (e.g. periodic_tolerance_C < 0 steps every hour).
// `shared`: for runs of other layer depths too (every 5 mm through the asphalt); otherwise a
// project whose period temperatures read every day (increment mean, classes) keeps only its own
// depths (run_design's own call).
std::shared_ptr<const engine::HourlyTemperatures> precompute_temperatures(const DesignProject& project,
                                                                          const climate::SolverOptions& climate_options = {},
                                                                          bool shared = false);

// The wavenumber grids and Bessel weights shared by the runs of one Monte Carlo design
// (run_monte_carlo sets it up; docs/reliability.md "Shared wavenumber grids"). A run that finds reference_depth_m
// empty records its responders' grid depths (one per reference load); later runs lay their
// grids out on those depths wherever they resolve their own structures
// (response::SolverOptions::reference_depth_m) and look the Bessel weights up in `weights`. A
// later run's outputs then depend on the first run's structure within the grid's quadrature error
// (measured on the example's Monte Carlo: within 1.9e-6 relative), not on the order or threads of
// the later runs, which must only start once the first has finished.
struct SharedGrids {
  std::vector<double> reference_depth_m;
  std::shared_ptr<response::RadialWeightCache> weights = std::make_shared<response::RadialWeightCache>();
};

struct DesignRunOptions {
  bool exact = false;  // overrides project.numerics.exact when true
  // Called after each committed increment with (increments done, total).
  std::function<void(std::size_t, std::size_t)> progress;
  std::shared_ptr<const engine::HourlyTemperatures> temperatures;  // null: computed by run_design
  // Threads of the run's own loops (a period's reference solves and axle groups), the caller
  // included; 0 = the hardware's count, and never more than it. The outputs do not depend on it.
  // Monte Carlo and batch runs use 1 per run and spread their runs over threads instead.
  unsigned threads = 1;
  std::shared_ptr<SharedGrids> grids;  // null: the run's own grids and weights
};

// One increment (the state at its end), a row of distress.csv.
struct IncrementRecord {
  std::size_t increment = 0;   // 1-based
  Date date;                   // last day of the increment
  double age_years = 0.0;      // at the end of the increment
  double cumulative_trucks = 0.0;
  double cumulative_esal = 0.0;
  double pwc_percent = 0.0;
  double rut_total_m = 0.0;
  std::vector<double> damage;     // per layer (0 for unbound layers)
  std::vector<double> rut_m;      // per layer (0 for layers that do not rut)
  std::vector<double> E_min_MPa;  // per layer over the increment's periods
  std::vector<double> E_max_MPa;
  std::vector<double> aging_factor;  // per layer (1 for unbound layers)
};

// One period of one increment, a row of periods.csv.
struct PeriodRecord {
  std::size_t increment = 0;
  std::size_t period = 0;                 // 1-based
  double trucks = 0.0;
  std::vector<double> temperature_C;      // per layer at its evaluation depth (asphalt 1/3 depth; unbound NaN)
  std::vector<double> modulus_MPa;        // per layer (unbound: at the 40 kN dual-wheel reference load)
  std::vector<std::vector<double>> critical_microstrain;  // [layer][group]: largest tensile strain (asphalt bottom) or vertical strain (unbound top)
  std::vector<double> damage_increment;   // per layer
  std::vector<double> rut_increment_m;    // per layer
};

struct FailureAge {
  std::string criterion;            // "cracking" or "rutting"
  double limit = 0.0;               // PWC % or rut m
  std::optional<double> age_years;  // first increment end at or above the limit (linear inside it)
};

struct DesignResult {
  bool usable = true;
  std::string message;              // numerical failure: where it stopped
  // Results outside the models' meaning that do not stop the run, once each (e.g. a layer whose
  // rut exceeds its thickness: the age and increment from which it does).
  std::vector<std::string> warnings;
  std::vector<IncrementRecord> increments;
  std::vector<PeriodRecord> periods;
  std::vector<FailureAge> failures;
  std::vector<double> temperature_depths_m;  // depths of PeriodRecord::temperature_C (per layer)
  std::size_t solves = 0;           // layered-elastic solves done
  std::size_t reference_loads = 0;  // solves per period (temperature class): the fast method's R, or every distinct load
  double seconds = 0.0;
};

// Runs the life. Throws InputError for problems only visible when the run starts (a computed
// structure the response engine refuses); a non-finite value stops the run (usable = false,
// message says increment, period and quantity).
DesignResult run_design(const DesignProject& project, const DesignRunOptions& options = {});

// distress.csv, periods.csv, summary.json, distress.svg, moduli.svg, damage.svg, temperatures.svg.
std::vector<io::OutputFile> design_outputs(const DesignProject& project, const DesignResult& result);
// The names of design_outputs()' files, in order (the CLI adds provenance.json).
inline const std::vector<std::string> kDesignOutputFiles = {"distress.csv", "periods.csv",    "summary.json",    "distress.svg",
                                                            "moduli.svg",   "damage.svg",     "temperatures.svg"};
void write_design_outputs(const DesignProject& project, const DesignResult& result, const std::filesystem::path& outdir);

}  // namespace irme::design
