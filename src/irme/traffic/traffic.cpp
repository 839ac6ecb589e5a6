#include "irme/traffic/traffic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_input.hpp"

namespace irme::traffic {

std::string group_type_name(GroupType t) {
  switch (t) {
    case GroupType::steering:
      return "steering";
    case GroupType::single:
      return "single";
    case GroupType::tandem:
      return "tandem";
    case GroupType::tridem:
      return "tridem";
  }
  return "?";
}

int axles_per_group(GroupType t) {
  switch (t) {
    case GroupType::steering:
    case GroupType::single:
      return 1;
    case GroupType::tandem:
      return 2;
    case GroupType::tridem:
      return 3;
  }
  return 1;
}

int tyres_per_hub(GroupType t) { return t == GroupType::steering ? 1 : 2; }

double contact_radius_m(double tyre_load_N, double tyre_pressure_Pa) {
  return std::sqrt(tyre_load_N / (std::numbers::pi * tyre_pressure_Pa));
}

std::vector<Wheel> wheel_layout(GroupType type, double group_load_N, const Geometry& g, double lateral_offset_m) {
  const int n = axles_per_group(type);
  const int tyres = tyres_per_hub(type);
  const double spacing = type == GroupType::tridem   ? g.tridem_axle_spacing_m
                         : type == GroupType::tandem ? g.tandem_axle_spacing_m
                                                     : 0.0;
  const double tyre_load = group_load_N / (2.0 * n * tyres);
  const double radius = contact_radius_m(tyre_load, g.tyre_pressure_Pa);
  std::vector<Wheel> wheels;
  wheels.reserve(static_cast<std::size_t>(n * tyres));
  for (int i = 0; i < n; ++i) {
    const double x = (i - 0.5 * (n - 1)) * spacing;
    if (tyres == 1) {
      wheels.push_back({x, lateral_offset_m, tyre_load, radius});
    } else {
      wheels.push_back({x, lateral_offset_m - 0.5 * g.dual_spacing_m, tyre_load, radius});
      wheels.push_back({x, lateral_offset_m + 0.5 * g.dual_spacing_m, tyre_load, radius});
    }
  }
  return wheels;
}

double esal_per_group_pass(GroupType type, double group_load_N, const EsalLaw& law) {
  const int n = axles_per_group(type);
  if (!(group_load_N > 0.0)) return 0.0;
  return n * std::pow(group_load_N / n / law.reference_axle_load_N, law.exponent);
}

double traffic_index_from_esal(double esal) { return 9.0 * std::pow(esal / 1e6, 0.119); }
double esal_from_traffic_index(double traffic_index) { return 1e6 * std::pow(traffic_index / 9.0, 1.0 / 0.119); }

double AxleGroup::esal_per_pass(const EsalLaw& law) const {
  double s = 0.0;
  for (const auto& b : brackets) s += b.share * esal_per_group_pass(type, b.load_N, law);
  return s;
}

// ------------------------------------------------------------------------------------------
// Wander

namespace {

double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// Standard normal quantile by Newton on the CDF from a rational start (|error| < 1e-15).
double normal_quantile(double p) {
  if (p <= 0.0) return -INFINITY;
  if (p >= 1.0) return INFINITY;
  // Start: logistic approximation, then Newton (the CDF is smooth and monotone).
  double z = std::log(p / (1.0 - p)) / 1.702;
  for (int i = 0; i < 100; ++i) {
    const double f = normal_cdf(z) - p;
    const double step = f / normal_pdf(z);
    z -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(z))) break;
  }
  return z;
}

// Gauss–Hermite nodes/weights for the standard normal (probabilists' Hermite He_n), by Newton on
// He_n with deflation-free starts from the asymptotic formula and refinement.
std::vector<WanderPoint> gauss_hermite_standard(int n) {
  // Physicists' Hermite H_n on x, nodes x_i, weights w_i for ∫e^{−x²}; then z = √2·x, w/√π.
  std::vector<WanderPoint> pts(static_cast<std::size_t>(n));
  const double pim4 = std::pow(std::numbers::pi, -0.25);
  double z = 0.0;
  const int m = (n + 1) / 2;
  for (int i = 0; i < m; ++i) {
    // Initial guesses (Numerical Recipes gauher).
    if (i == 0)
      z = std::sqrt(2.0 * n + 1.0) - 1.85575 * std::pow(2.0 * n + 1.0, -0.16667);
    else if (i == 1)
      z -= 1.14 * std::pow(double(n), 0.426) / z;
    else if (i == 2)
      z = 1.86 * z - 0.86 * pts[0].offset_m;
    else if (i == 3)
      z = 1.91 * z - 0.91 * pts[1].offset_m;
    else
      z = 2.0 * z - pts[static_cast<std::size_t>(i - 2)].offset_m;
    double pp = 0.0;
    for (int it = 0; it < 200; ++it) {
      double p1 = pim4, p2 = 0.0;
      for (int j = 0; j < n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = z * std::sqrt(2.0 / (j + 1)) * p2 - std::sqrt(double(j) / (j + 1)) * p3;
      }
      pp = std::sqrt(2.0 * n) * p2;
      const double z1 = z;
      z = z1 - p1 / pp;
      if (std::abs(z - z1) <= 1e-15) break;
    }
    pts[static_cast<std::size_t>(i)] = {z, 2.0 / (pp * pp)};
    pts[static_cast<std::size_t>(n - 1 - i)] = {-z, 2.0 / (pp * pp)};
  }
  for (auto& p : pts) {
    p.offset_m *= std::numbers::sqrt2;
    p.weight /= std::sqrt(std::numbers::pi);
  }
  std::sort(pts.begin(), pts.end(), [](const WanderPoint& a, const WanderPoint& b) { return a.offset_m < b.offset_m; });
  if (n % 2 == 1) pts[static_cast<std::size_t>(n / 2)].offset_m = 0.0;
  return pts;
}

}  // namespace

std::vector<WanderPoint> wander_points(const Wander& w) {
  const int n = w.positions;
  if (!(w.standard_deviation_m > 0.0) || n <= 1) return {{0.0, 1.0}};
  std::vector<WanderPoint> pts;
  if (w.method == WanderMethod::gauss_hermite) {
    pts = gauss_hermite_standard(n);
  } else {
    pts.resize(static_cast<std::size_t>(n));
    // Bin i spans quantiles [i/n, (i+1)/n]; its conditional mean is (φ(z_i) − φ(z_{i+1}))·n.
    for (int i = 0; i < n; ++i) {
      const double za = i == 0 ? -INFINITY : normal_quantile(double(i) / n);
      const double zb = i == n - 1 ? INFINITY : normal_quantile(double(i + 1) / n);
      const double pa = std::isinf(za) ? 0.0 : normal_pdf(za);
      const double pb = std::isinf(zb) ? 0.0 : normal_pdf(zb);
      pts[static_cast<std::size_t>(i)] = {(pa - pb) * n, 1.0 / n};
    }
    // Exact symmetry (the quantiles are computed independently).
    for (int i = 0; i < n / 2; ++i) {
      const double m =
          0.5 * (pts[static_cast<std::size_t>(n - 1 - i)].offset_m - pts[static_cast<std::size_t>(i)].offset_m);
      pts[static_cast<std::size_t>(i)].offset_m = -m;
      pts[static_cast<std::size_t>(n - 1 - i)].offset_m = m;
    }
    if (n % 2 == 1) pts[static_cast<std::size_t>(n / 2)].offset_m = 0.0;
  }
  for (auto& p : pts) p.offset_m *= w.standard_deviation_m;
  return pts;
}

// ------------------------------------------------------------------------------------------
// Volume

double cumulative_trucks(double daily_trucks, double g, GrowthMode mode, double a0, double a1) {
  if (!(a1 > a0)) return 0.0;
  if (mode == GrowthMode::continuous) {
    if (g == 0.0) return 365.0 * daily_trucks * (a1 - a0);
    const double L = std::log1p(g);
    // ((1+g)^a1 − (1+g)^a0)/ln(1+g) = (1+g)^a0·expm1(L·(a1−a0))/L, accurate for small g.
    return 365.0 * daily_trucks * std::exp(L * a0) * std::expm1(L * (a1 - a0)) / L;
  }
  double total = 0.0;
  const double k_first = std::floor(a0);
  for (double k = k_first; k < a1; k += 1.0) {
    const double lo = std::max(a0, k);
    const double hi = std::min(a1, k + 1.0);
    if (hi > lo) total += std::pow(1.0 + g, k) * (hi - lo);
  }
  return 365.0 * daily_trucks * total;
}

double Traffic::esal_per_truck() const {
  double s = 0.0;
  for (const auto& grp : groups) s += grp.per_truck * grp.esal_per_pass(esal);
  return s;
}

double Traffic::resolved_first_year_daily_trucks(double design_life_years) const {
  if (first_year_daily_trucks) return *first_year_daily_trucks;
  if (!traffic_index) throw std::invalid_argument("traffic: no volume (first_year_daily_trucks or traffic_index)");
  if (!(design_life_years > 0.0))
    throw std::invalid_argument("traffic: the design life must be positive to use a Traffic Index");
  const double per_truck = esal_per_truck();
  if (!(per_truck > 0.0))
    throw std::invalid_argument("traffic: the spectrum gives no ESAL per truck; a Traffic Index cannot be converted");
  const double life_trucks_per_daily = cumulative_trucks(1.0, growth_rate, growth, 0.0, design_life_years);
  return esal_from_traffic_index(*traffic_index) / (per_truck * life_trucks_per_daily);
}

double Traffic::trucks_between(double a0, double a1, double daily_trucks) const {
  return cumulative_trucks(daily_trucks, growth_rate, growth, a0, a1);
}

namespace {
// ∫ of a piecewise-constant hourly distribution over [s, e] with 0 ≤ s ≤ e ≤ 24.
double integrate_hours(const std::array<double, 24>& d, double s, double e) {
  double total = 0.0;
  for (int h = 0; h < 24; ++h) {
    const double lo = std::max(s, double(h));
    const double hi = std::min(e, double(h + 1));
    if (hi > lo) total += d[static_cast<std::size_t>(h)] * (hi - lo);
  }
  return total;
}
}  // namespace

double Traffic::share_in_window(double start_h, double end_h, std::size_t group) const {
  const std::array<double, 24>& d =
      group != npos && group < groups.size() && groups[group].hourly ? *groups[group].hourly : hourly;
  if (start_h == end_h) return 0.0;
  if (start_h < end_h) return integrate_hours(d, start_h, end_h);
  return integrate_hours(d, start_h, 24.0) + integrate_hours(d, 0.0, end_h);
}

// ------------------------------------------------------------------------------------------
// Reading

namespace {

using io::json;

std::string num(double v) { return json(v).dump(); }

double positive_quantity(const json& o, std::string_view key, const Dimension& dim, const std::string& where,
                         double fallback) {
  const auto v = io::optional_quantity(o, key, dim, where);
  if (!v) return fallback;
  if (!(*v > 0.0)) throw InputError(io::child_pointer(where, key), "must be positive, got " + num(*v));
  return *v;
}

// A positive quantity within [lo, hi] (the plausible range of a truck's geometry or speed: beyond
// it a value is a unit or typing mistake, and a 100 km axle spacing made the strain model
// refuse a point far from the tyres with a message about depths).
double ranged_quantity(const json& o, std::string_view key, const Dimension& dim, const std::string& where, double fallback,
                       double lo, double hi, const char* range) {
  const double v = positive_quantity(o, key, dim, where, fallback);
  if (!(v >= lo && v <= hi)) throw InputError(io::child_pointer(where, key), fmt::format("must be {}, got {}", range, o.at(key).dump()));
  return v;
}

// Shares from {"percent": [...]} or {"counts": [...]} style arrays: `values` are the raw numbers
// at `where` (pointer of the array); percent must sum to 100 ± 0.05 (rounded published tables),
// counts must be ≥ 0 with a positive total. Returns fractions summing to 1.
std::vector<double> normalise_shares(const std::vector<double>& values, bool percent, const std::string& where,
                                     const std::vector<std::string>& item_pointers) {
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= 0.0)) {
      throw InputError(item_pointers[i],
                       std::string(percent ? "a share" : "a count") + " must not be negative, got " + num(values[i]));
    }
    sum += values[i];
  }
  if (percent) {
    if (std::abs(sum - 100.0) > 0.05) {
      throw InputError(where, fmt::format("the shares sum to {:.6g} %, not 100 % (tolerance 0.05 %)", sum));
    }
  } else if (!(sum > 0.0)) {
    throw InputError(where, "the counts sum to 0; at least one must be positive");
  }
  std::vector<double> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) out[i] = values[i] / sum;
  return out;
}

std::array<double, 24> read_hourly(const json& v, const std::string& where) {
  io::check_keys(v, {"percent", "counts"}, where);
  const bool has_p = v.contains("percent"), has_c = v.contains("counts");
  if (has_p == has_c)
    throw InputError(where, "give exactly one of \"percent\" and \"counts\" (24 values, hours 0-1 ... 23-24)");
  const std::string key = has_p ? "percent" : "counts";
  const std::string ptr = io::child_pointer(where, key);
  const json& arr = v.at(key);
  if (!arr.is_array() || arr.size() != 24) {
    throw InputError(ptr, "expected an array of 24 numbers (hours 0-1 ... 23-24), got " +
                              (arr.is_array() ? std::to_string(arr.size()) + " values" : arr.dump()));
  }
  std::vector<double> vals;
  std::vector<std::string> ptrs;
  for (std::size_t i = 0; i < 24; ++i) {
    const std::string p = io::child_pointer(ptr, i);
    if (!arr[i].is_number() || !std::isfinite(arr[i].get<double>()))
      throw InputError(p, "expected a number, got " + arr[i].dump());
    vals.push_back(arr[i].get<double>());
    ptrs.push_back(p);
  }
  const auto s = normalise_shares(vals, has_p, ptr, ptrs);
  std::array<double, 24> out{};
  std::copy(s.begin(), s.end(), out.begin());
  return out;
}

GroupType parse_group_type(const json& g, const std::string& where) {
  const std::string t = io::string_field(g, "type", where);
  if (t == "steering") return GroupType::steering;
  if (t == "single") return GroupType::single;
  if (t == "tandem") return GroupType::tandem;
  if (t == "tridem") return GroupType::tridem;
  throw InputError(io::child_pointer(where, "type"),
                   "unknown axle group type \"" + t + "\"; expected one of: steering, single, tandem, tridem");
}

AxleGroup read_group(const json& g, const std::string& where) {
  io::check_keys(g, {"name", "type", "per_truck", "brackets", "hourly_distribution"}, where);
  AxleGroup grp;
  grp.type = parse_group_type(g, where);
  if (g.contains("name")) {
    const std::string nw = io::child_pointer(where, "name");
    grp.name = io::string_field(g, "name", where);
    if (grp.name.empty()) throw InputError(nw, "must not be empty (leave \"name\" out for the type's name)");
    io::check_label(grp.name, nw);  // it labels periods.csv's columns
  } else {
    grp.name = group_type_name(grp.type);
  }
  grp.per_truck = io::number(g, "per_truck", where);
  if (!(grp.per_truck >= 0.0)) {
    throw InputError(io::child_pointer(where, "per_truck"), "must not be negative, got " + num(grp.per_truck));
  }
  const std::string bptr = io::child_pointer(where, "brackets");
  if (!g.contains("brackets")) throw InputError(bptr, "missing required field (the group's load brackets)");
  const json& br = g.at("brackets");
  if (!br.is_array()) throw InputError(bptr, "expected an array of brackets, got " + br.dump());
  if (br.empty()) throw InputError(bptr, "an axle group needs at least one load bracket, got none");
  // Either every bracket has "percent" or every bracket has "count".
  std::vector<double> vals, loads;
  std::vector<std::string> ptrs;
  std::optional<bool> percent;
  for (std::size_t i = 0; i < br.size(); ++i) {
    const std::string p = io::child_pointer(bptr, i);
    io::check_keys(br[i], {"load", "percent", "count"}, p);
    const bool hp = br[i].contains("percent"), hc = br[i].contains("count");
    if (hp == hc) throw InputError(p, "give exactly one of \"percent\" and \"count\"");
    if (percent && *percent != hp) {
      throw InputError(io::child_pointer(p, hp ? "percent" : "count"),
                       std::string("all brackets of a group use the same form; the first uses \"") +
                           (*percent ? "percent" : "count") + "\"");
    }
    percent = hp;
    const double load = io::quantity(br[i], "load", Dimension::force_N, p);
    if (!(load > 0.0 && load < 1e7)) {
      throw InputError(io::child_pointer(p, "load"),
                       "must be positive and below 10 MN (a whole-group load), got " + num(load) + " N");
    }
    loads.push_back(load);
    vals.push_back(io::number(br[i], hp ? "percent" : "count", p));
    ptrs.push_back(io::child_pointer(p, hp ? "percent" : "count"));
  }
  const auto shares = normalise_shares(vals, *percent, bptr, ptrs);
  for (std::size_t i = 0; i < loads.size(); ++i) grp.brackets.push_back({loads[i], shares[i]});
  if (g.contains("hourly_distribution"))
    grp.hourly = read_hourly(g.at("hourly_distribution"), io::child_pointer(where, "hourly_distribution"));
  return grp;
}

// Each value may be finite and still make the totals a design run computes overflow (per_truck
// 1e300, an ESAL exponent of 1e4, a Traffic Index of 1e40): refused here, naming the value, over
// the longest design life a project allows (100 years) and the shortest (one day, for a TI).
void check_finite_totals(const Traffic& t, const std::string& where) {
  constexpr double kLongestLifeYears = 100.0, kShortestLifeYears = 1.0 / 365.0;
  const std::string gptr = io::child_pointer(where, "groups");
  for (std::size_t i = 0; i < t.groups.size(); ++i) {
    const auto& g = t.groups[i];
    const double e = g.per_truck * g.esal_per_pass(t.esal);
    if (!std::isfinite(e))
      throw InputError(io::child_pointer(gptr, i),
                       fmt::format("per_truck {} x ESAL per pass {} is not a finite number of ESALs per truck "
                                   "(ESAL law: reference_axle_load {} N, exponent {})",
                                   g.per_truck, g.esal_per_pass(t.esal), t.esal.reference_axle_load_N,
                                   t.esal.exponent));
  }
  const double per_truck = t.esal_per_truck();
  if (!std::isfinite(per_truck))
    throw InputError(gptr, fmt::format("the groups' ESALs per truck add up to {} (per_truck and loads too large)", per_truck));
  const std::string vptr = io::child_pointer(where, "volume");
  if (t.traffic_index) {
    const double esal = esal_from_traffic_index(*t.traffic_index);
    const double daily = esal / (per_truck * cumulative_trucks(1.0, t.growth_rate, t.growth, 0.0, kShortestLifeYears));
    if (!std::isfinite(esal) || !std::isfinite(daily))
      throw InputError(io::child_pointer(vptr, "traffic_index"),
                       fmt::format("{} gives {} ESALs, {} per truck: not a finite number of trucks per day",
                                   *t.traffic_index, esal, per_truck));
  } else {
    const double trucks = cumulative_trucks(*t.first_year_daily_trucks, t.growth_rate, t.growth, 0.0, kLongestLifeYears);
    double most_per_truck = per_truck;
    for (const auto& g : t.groups) most_per_truck = std::max(most_per_truck, g.per_truck);
    if (!std::isfinite(trucks) || !std::isfinite(trucks * most_per_truck))
      throw InputError(io::child_pointer(vptr, "first_year_daily_trucks"),
                       fmt::format("{} trucks a day (growth {}) do not give a finite number of trucks, axle groups "
                                   "and ESALs over {} years",
                                   *t.first_year_daily_trucks, t.growth_rate, kLongestLifeYears));
  }
}

}  // namespace

Traffic read_traffic(const json& v, const std::string& where) {
  io::check_keys(v,
                 {"notes", "volume", "tyre_pressure", "dual_spacing", "tandem_axle_spacing", "tridem_axle_spacing",
                  "speed", "wander", "esal", "hourly_distribution", "groups"},
                 where);
  Traffic t;
  if (v.contains("notes") && !v.at("notes").is_string()) {
    throw InputError(io::child_pointer(where, "notes"), "expected a string (free text), got " + v.at("notes").dump());
  }
  // Volume
  const std::string vptr = io::child_pointer(where, "volume");
  if (!v.contains("volume")) throw InputError(vptr, "missing required field");
  const json& vol = v.at("volume");
  io::check_keys(vol, {"first_year_daily_trucks", "traffic_index", "growth_rate", "growth"}, vptr);
  const bool has_d = vol.contains("first_year_daily_trucks"), has_ti = vol.contains("traffic_index");
  if (has_d == has_ti) {
    throw InputError(vptr, "give exactly one of \"first_year_daily_trucks\" and \"traffic_index\"");
  }
  if (has_d) {
    const double d = io::number(vol, "first_year_daily_trucks", vptr);
    if (!(d >= 0.0))
      throw InputError(io::child_pointer(vptr, "first_year_daily_trucks"), "must not be negative, got " + num(d));
    t.first_year_daily_trucks = d;
  } else {
    const double ti = io::number(vol, "traffic_index", vptr);
    if (!(ti > 0.0)) throw InputError(io::child_pointer(vptr, "traffic_index"), "must be positive, got " + num(ti));
    t.traffic_index = ti;
  }
  t.growth_rate = io::optional_fraction(vol, "growth_rate", vptr).value_or(0.0);  // "2 %" = 0.02
  if (!(t.growth_rate > -1.0) || !(t.growth_rate < 1.0)) {
    throw InputError(io::child_pointer(vptr, "growth_rate"),
                     "must be a yearly fraction in (-1, 1) (0.02 = 2 %/year), got " + num(t.growth_rate));
  }
  if (vol.contains("growth")) {
    const std::string g = io::string_field(vol, "growth", vptr);
    if (g == "yearly")
      t.growth = GrowthMode::yearly;
    else if (g == "continuous")
      t.growth = GrowthMode::continuous;
    else
      throw InputError(io::child_pointer(vptr, "growth"), "expected \"yearly\" or \"continuous\", got \"" + g + "\"");
  }
  // Geometry, speed
  t.geometry.tyre_pressure_Pa = ranged_quantity(v, "tyre_pressure", Dimension::stress_Pa, where, t.geometry.tyre_pressure_Pa,
                                                100e3, 3e6, "between 100 kPa and 3 MPa");
  t.geometry.dual_spacing_m =
      ranged_quantity(v, "dual_spacing", Dimension::length_m, where, t.geometry.dual_spacing_m, 0.05, 1.0, "between 50 mm and 1 m");
  t.geometry.tandem_axle_spacing_m = ranged_quantity(v, "tandem_axle_spacing", Dimension::length_m, where,
                                                     t.geometry.tandem_axle_spacing_m, 0.5, 5.0, "between 0.5 m and 5 m");
  t.geometry.tridem_axle_spacing_m = ranged_quantity(v, "tridem_axle_spacing", Dimension::length_m, where,
                                                     t.geometry.tridem_axle_spacing_m, 0.5, 5.0, "between 0.5 m and 5 m");
  t.speed_m_per_s = ranged_quantity(v, "speed", Dimension::speed_m_per_s, where, t.speed_m_per_s, 0.1 / 3.6, 200.0 / 3.6,
                                    "between 0.1 km/h and 200 km/h");
  // Wander
  if (v.contains("wander")) {
    const std::string wptr = io::child_pointer(where, "wander");
    const json& w = v.at("wander");
    io::check_keys(w, {"standard_deviation", "positions", "method"}, wptr);
    if (auto sd = io::optional_quantity(w, "standard_deviation", Dimension::length_m, wptr)) {
      if (!(*sd >= 0.0 && *sd <= 2.0))
        throw InputError(io::child_pointer(wptr, "standard_deviation"), "must be between 0 and 2 m, got " + num(*sd));
      t.wander.standard_deviation_m = *sd;
    }
    if (auto n = io::optional_number(w, "positions", wptr)) {
      if (!(*n >= 1.0 && *n <= 101.0 && std::floor(*n) == *n)) {
        throw InputError(io::child_pointer(wptr, "positions"), "must be a whole number from 1 to 101, got " + num(*n));
      }
      t.wander.positions = static_cast<int>(*n);
    }
    if (w.contains("method")) {
      const std::string m = io::string_field(w, "method", wptr);
      if (m == "equal_probability")
        t.wander.method = WanderMethod::equal_probability;
      else if (m == "gauss_hermite")
        t.wander.method = WanderMethod::gauss_hermite;
      else
        throw InputError(io::child_pointer(wptr, "method"),
                         "expected \"equal_probability\" or \"gauss_hermite\", got \"" + m + "\"");
    }
  }
  // ESAL law
  if (v.contains("esal")) {
    const std::string eptr = io::child_pointer(where, "esal");
    const json& e = v.at("esal");
    io::check_keys(e, {"reference_axle_load", "exponent"}, eptr);
    t.esal.reference_axle_load_N =
        positive_quantity(e, "reference_axle_load", Dimension::force_N, eptr, t.esal.reference_axle_load_N);
    if (auto x = io::optional_number(e, "exponent", eptr)) {
      if (!(*x > 0.0)) throw InputError(io::child_pointer(eptr, "exponent"), "must be positive, got " + num(*x));
      t.esal.exponent = *x;
    }
  }
  // Hourly distribution (default uniform)
  t.hourly.fill(1.0 / 24.0);
  if (v.contains("hourly_distribution"))
    t.hourly = read_hourly(v.at("hourly_distribution"), io::child_pointer(where, "hourly_distribution"));
  // Groups
  const std::string gptr = io::child_pointer(where, "groups");
  if (!v.contains("groups")) throw InputError(gptr, "missing required field");
  const json& gs = v.at("groups");
  if (!gs.is_array() || gs.empty())
    throw InputError(gptr, "expected a non-empty array of axle groups, got " + gs.dump());
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const std::string w = io::child_pointer(gptr, i);
    t.groups.push_back(read_group(gs[i], w));
    // A group's name labels its columns of the design's periods.csv (strain_<layer>_<group>_...):
    // two groups of one name (or label) would give two columns that cannot be told apart.
    const std::string& name = t.groups.back().name;
    for (std::size_t j = 0; j < i; ++j) {
      const std::string& other = t.groups[j].name;
      if (io::column_label(other) != io::column_label(name)) continue;
      const std::string given = gs[i].contains("name") ? "" : " (the type's name: the group has no \"name\")";
      throw InputError(io::child_pointer(w, "name"),
                       other == name
                           ? fmt::format("group name \"{}\"{} is also the name of {}; each group's name labels its "
                                         "columns in periods.csv, give the groups different names",
                                         name, given, io::child_pointer(gptr, j))
                           : fmt::format("group names \"{}\" ({}) and \"{}\" give the same column label \"{}\" in "
                                         "periods.csv; give the groups different names",
                                         other, io::child_pointer(gptr, j), name, io::column_label(name)));
    }
  }
  if (t.traffic_index && !(t.esal_per_truck() > 0.0)) {
    throw InputError(
        io::child_pointer(vptr, "traffic_index"),
        "the groups give no ESAL per truck (all per_truck 0?), so a Traffic Index cannot be turned into trucks");
  }
  check_finite_totals(t, where);
  return t;
}

}  // namespace irme::traffic
