// irme/traffic/traffic.hpp — mixed truck traffic for design lives: axle groups, wheel layouts,
// load spectra, the 24-hour distribution of trucks, volume with growth or from a Traffic Index,
// ESALs, speed and lateral wander. Schema and every rule: docs/traffic.md.
//
// Sources: CalME (shared spec calme-framework.md §2, design-mode.md §3): trucks are converted
// into passes of axle groups steering (1 axle, single tyres), single (1 axle, duals), tandem (2),
// tridem (3); spectra are whole-group loads in brackets, the same every day; volume from the
// Caltrans HDM Traffic Index TI = 9.0·(ESAL/10⁶)^0.119 with ESAL exponent 4.2. Geometry defaults
// of Pavement ME [R]: dual spacing 305 mm (12 in), tandem axle spacing 1.31 m (51.6 in), tridem
// 1.25 m (49.2 in), tyre pressure 827 kPa (120 psi), wander σ = 0.254 m (10 in).
//
// Conventions. SI throughout (N, Pa, m, m/s). A group's load is the WHOLE-group load (both ends
// of every axle); a wheel path carries half of it: each axle end (hub) carries
// load/(2·axles), split equally over its tyres (1 for steering, 2 for duals). Layouts are those of
// ONE wheel path (one side of the vehicle; the other side, about 1.8 m away, is neglected, as in
// CalME's per-hub counting), in a frame with x along the travel direction and y lateral (m), the
// origin at the centre of the group: axles at x = (i − (n−1)/2)·spacing, dual tyres at
// y = ±dual_spacing/2, single tyres at y = 0. The wander offset of a pass adds to every y.
// Ages are in years of 365 days from the opening date; hours of day are clock hours 0–24, the
// 24-hour distribution's entry h being the share of a day's trucks in [h, h+1) (the hour ENDING
// at h+1 in the weather file's hour-ending convention).
#pragma once

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace irme::traffic {

enum class GroupType { steering, single, tandem, tridem };

// "steering", "single", "tandem", "tridem".
std::string group_type_name(GroupType t);
// Axles per group (1, 1, 2, 3) and tyres per axle end (1 for steering, 2 otherwise).
int axles_per_group(GroupType t);
int tyres_per_hub(GroupType t);

struct Geometry {
  double tyre_pressure_Pa = 827e3;
  double dual_spacing_m = 0.305;  // centre to centre of the two tyres of a dual
  double tandem_axle_spacing_m = 1.31;
  double tridem_axle_spacing_m = 1.25;

  friend bool operator==(const Geometry&, const Geometry&) = default;
};

// Contact radius (m) of a tyre carrying `tyre_load_N` at uniform pressure: a = √(P/(π·p)).
double contact_radius_m(double tyre_load_N, double tyre_pressure_Pa);

struct Wheel {
  double x_m = 0.0;       // along the travel direction
  double y_m = 0.0;       // lateral
  double load_N = 0.0;    // this tyre's load
  double radius_m = 0.0;  // contact radius at the geometry's tyre pressure
};

// The tyres of one wheel path of a group carrying `group_load_N` (whole group), offset laterally
// by `lateral_offset_m`. Steering 1 tyre, single 2, tandem 4, tridem 6.
std::vector<Wheel> wheel_layout(GroupType type, double group_load_N, const Geometry& geometry,
                                double lateral_offset_m = 0.0);

// ESAL law: per axle (P_axle/P_ref)^exponent, P_axle = group load / axles.
struct EsalLaw {
  double reference_axle_load_N = 80e3;
  double exponent = 4.2;

  friend bool operator==(const EsalLaw&, const EsalLaw&) = default;
};
// ESALs of one pass of a group carrying `group_load_N`: axles·(group_load/axles/P_ref)^exponent.
double esal_per_group_pass(GroupType type, double group_load_N, const EsalLaw& law);

// Caltrans HDM: TI = 9.0·(ESAL/10⁶)^0.119 and its inverse ESAL = 10⁶·(TI/9)^(1/0.119).
double traffic_index_from_esal(double esal);
double esal_from_traffic_index(double traffic_index);

// One load bracket of a spectrum: a whole-group load and the share of the group's passes (a
// fraction; a group's shares sum to 1 after reading).
struct LoadBracket {
  double load_N = 0.0;
  double share = 0.0;

  friend bool operator==(const LoadBracket&, const LoadBracket&) = default;
};

struct AxleGroup {
  std::string name;
  GroupType type = GroupType::tandem;
  double per_truck = 0.0;             // groups of this kind per truck (may be fractional: a fleet average)
  std::vector<LoadBracket> brackets;  // ascending loads not required; shares sum to 1
  // Optional 24-hour distribution of THIS group's passes (fractions summing to 1); when absent the
  // traffic's truck distribution applies.
  std::optional<std::array<double, 24>> hourly;

  // Σ share·esal_per_group_pass.
  double esal_per_pass(const EsalLaw& law) const;

  friend bool operator==(const AxleGroup&, const AxleGroup&) = default;
};

enum class GrowthMode {
  yearly,      // daily trucks in year k (k = 0, 1, ...) are D0·(1+g)^k: steps at each anniversary (default)
  continuous,  // daily trucks at age t are D0·(1+g)^t
};

// Lateral wander: normal N(0, σ) discretised into `positions` offsets and weights.
enum class WanderMethod {
  equal_probability,  // n bins of probability 1/n each; offset = the bin's conditional mean (default)
  gauss_hermite,      // n-point Gauss–Hermite rule for the normal (exact for polynomials of degree < 2n)
};
struct Wander {
  double standard_deviation_m = 0.254;
  int positions = 5;
  WanderMethod method = WanderMethod::equal_probability;

  friend bool operator==(const Wander&, const Wander&) = default;
};
struct WanderPoint {
  double offset_m = 0.0;
  double weight = 0.0;  // weights sum to 1
};
// The discretisation (σ = 0 or one position gives the single point {0, 1}); symmetric about 0.
std::vector<WanderPoint> wander_points(const Wander& wander);

struct Traffic {
  // Volume: exactly one of first_year_daily_trucks and traffic_index is set after reading.
  std::optional<double> first_year_daily_trucks;  // trucks per day (design lane) in the first year
  std::optional<double> traffic_index;            // Caltrans TI over the design life
  double growth_rate = 0.0;                       // per year (0.02 = 2 %/year; "2 %" in files), in (−1, 1)
  GrowthMode growth = GrowthMode::yearly;

  Geometry geometry;
  double speed_m_per_s = 80.0 / 3.6;  // 80 km/h
  Wander wander;
  EsalLaw esal;
  std::array<double, 24> hourly{};  // share of a day's trucks per clock hour (sums to 1)
  std::vector<AxleGroup> groups;

  // ESALs per truck: Σ_groups per_truck·esal_per_pass.
  double esal_per_truck() const;
  // First-year daily trucks: given, or from the TI: ESAL_life / (esal_per_truck·trucks-per-
  // first-year-daily-truck over the life). Throws std::invalid_argument for a life ≤ 0 or a TI
  // with zero ESAL per truck.
  double resolved_first_year_daily_trucks(double design_life_years) const;
  // Cumulative trucks between ages a0 ≤ a1 (years), for first-year daily trucks `daily_trucks`.
  double trucks_between(double age0_years, double age1_years, double daily_trucks) const;
  // Share (0..1) of a day's passes of group `group` (or of trucks when group is npos) between
  // clock hours start_h and end_h (0 ≤ h ≤ 24; end < start wraps midnight: 21 → 2 is 21–24 + 0–2;
  // start == end is the empty window; fractional hours take the proportional part of an hour).
  double share_in_window(double start_hour, double end_hour, std::size_t group = npos) const;

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

// Cumulative trucks between ages a0 ≤ a1 (years) for D0 first-year daily trucks and growth g:
//   yearly:     365·D0·Σ_k (1+g)^k·|[a0,a1] ∩ [k,k+1)|
//   continuous: 365·D0·((1+g)^a1 − (1+g)^a0)/ln(1+g)   (365·D0·(a1 − a0) for g = 0)
double cumulative_trucks(double daily_trucks, double growth_rate, GrowthMode mode, double age0_years,
                         double age1_years);

// Reads the "traffic" object (schema in docs/traffic.md). Strict: unknown keys, shares that do not
// sum to 100 % (the message says the sum), negative counts or shares, a group with no brackets,
// both or neither of the volume forms, a bad hour distribution, a group name that is empty, holds
// a control character or is (or labels columns as, io::column_label) another group's — InputError
// naming the pointer (for a duplicate, both groups').
Traffic read_traffic(const nlohmann::json& value, const std::string& where);

}  // namespace irme::traffic
