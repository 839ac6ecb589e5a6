// Design mode against independent references: the reduction to `irme simulate` (an HVS project
// and a design project set up to be the same experiment give the same damage histories), the
// fast method against the brute-force `exact` one, halving the increment length, time-hardening
// splitting, and the distress laws' closed forms at constant conditions.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/design/design.hpp"
#include "irme/engine/temperatures.hpp"
#include "irme/io/json_input.hpp"
#include "irme/traffic/traffic.hpp"
#include "irme/simulate/hvs_simulation.hpp"

namespace {

using irme::design::DesignProject;
using json = nlohmann::json;
const std::filesystem::path kMaterials = std::filesystem::path(IRME_SOURCE_DIR) / "data/materials";

json layers_json(bool rutting) {
  json top = {{"name", "HMA top lift"}, {"type", "asphalt"}, {"thickness", "63 mm"}, {"poisson", 0.35},
              {"material", (kMaterials / "hvs-top-lift.json").string()},
              {"interface_below", {{"type", "slip_table"}, {"points", {{0, "100000 MPa/mm"}, {2000000, "1 MPa/mm"}}}}}};
  json bottom = {{"name", "HMA bottom lift"}, {"type", "asphalt"}, {"thickness", "84 mm"}, {"poisson", 0.35},
                 {"material", (kMaterials / "hvs-bottom-lift.json").string()}};
  json ab = {{"name", "AB"}, {"type", "unbound"}, {"thickness", "274 mm"}, {"E0", "350 MPa"}, {"stiffness_factor", 0.5}, {"load_exponent", 0.3}};
  json asb = {{"name", "ASB"}, {"type", "unbound"}, {"thickness", "215 mm"}, {"E0", "160 MPa"}, {"stiffness_factor", 0.3}, {"load_exponent", 0.2}};
  json sg = {{"name", "SG"}, {"type", "unbound"}, {"E0", "70 MPa"}, {"stiffness_factor", 0.2}, {"load_exponent", -0.3}};
  if (rutting) {
    ab["rutting"] = {{"model", "tseng_lytton"}, {"water_content_percent", 8}};
    asb["rutting"] = {{"model", "tseng_lytton"}, {"water_content_percent", 10}};
    sg["rutting"] = {{"model", "tseng_lytton"}, {"water_content_percent", 20}};
    ab["seasonal"] = {{"range", 0.2}, {"max_day", 240}};
    sg["seasonal"] = {{"range", 0.3}, {"max_day", 240}};
  } else {
    top["rutting"] = "none";
    bottom["rutting"] = "none";
  }
  return json::array({top, bottom, ab, asb, sg});
}

// Four groups, 15 to 16 brackets each (tyre loads from 7 to 40 kN).
json mixed_traffic() {
  json groups = json::array();
  const auto spectrum = [](double lo, double hi, int n, double peak) {
    json b = json::array();
    for (int i = 0; i < n; ++i) {
      const double P = lo + (hi - lo) * i / (n - 1);
      b.push_back({{"load", std::to_string(P) + " kN"}, {"count", std::exp(-std::pow((P - peak) / (0.3 * (hi - lo)), 2)) + 0.01}});
    }
    return b;
  };
  groups.push_back({{"type", "steering"}, {"per_truck", 1}, {"brackets", spectrum(20, 80, 15, 50)}});
  groups.push_back({{"type", "single"}, {"per_truck", 0.4}, {"brackets", spectrum(20, 120, 16, 60)}});
  groups.push_back({{"type", "tandem"}, {"per_truck", 1.8}, {"brackets", spectrum(40, 240, 16, 140)}});
  groups.push_back({{"type", "tridem"}, {"per_truck", 0.1}, {"brackets", spectrum(60, 300, 15, 180)}});
  return {{"volume", {{"first_year_daily_trucks", 2000}, {"growth_rate", 0.03}}}, {"speed", "80 km/h"}, {"groups", groups}};
}

json design_json(double years, int increment_days) {
  return {{"name", "test"},
          {"shift_factor", 3},
          {"layers", layers_json(true)},
          {"temperature", {{"daily_cycle", {{"mean_C", 22}, {"amplitude_C", 8}, {"peak_hour", 15}, {"damping_depth", "0.15 m"}}}}},
          {"traffic", mixed_traffic()},
          {"time", {{"start_date", "2027-04-01"}, {"design_life_years", years}, {"increment_days", increment_days}}}};
}

// The bound on fast vs exact is 0.5 %; the tests hold the method to half of it (the
// measured differences are 1e-5 to 1.3e-3, docs/design-simulation.md).
constexpr double kExactBound = 0.0025;

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(b), 1e-300); }

// Final damage of both asphalt layers, PWC, total and per-layer rut of the fast run within
// kExactBound of the brute force; prints the figures (`what` names the case).
void expect_fast_near_exact(const irme::design::DesignResult& fast, const irme::design::DesignResult& exact,
                            const char* what) {
  const auto& f = fast.increments.back();
  const auto& e = exact.increments.back();
  for (std::size_t a = 0; a < 2; ++a) EXPECT_LT(rel(f.damage[a], e.damage[a]), kExactBound) << a << " " << f.damage[a] << " " << e.damage[a];
  EXPECT_LT(rel(f.pwc_percent, e.pwc_percent), kExactBound);
  EXPECT_LT(rel(f.rut_total_m, e.rut_total_m), kExactBound);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT(rel(f.rut_m[i], e.rut_m[i]), kExactBound) << i;
  std::printf("%s, fast vs exact: damage %.2e %.2e, PWC %.2e, rut %.2e; solves %zu vs %zu\n", what,
              rel(f.damage[0], e.damage[0]), rel(f.damage[1], e.damage[1]), rel(f.pwc_percent, e.pwc_percent),
              rel(f.rut_total_m, e.rut_total_m), fast.solves, exact.solves);
}

// Two runs' final damage (both asphalt layers) and PWC within `bound` relative, printed with the
// total rut's difference under `what`.
void expect_final_damage_and_pwc_near(const irme::design::IncrementRecord& a, const irme::design::IncrementRecord& b,
                                      double bound, const std::string& what) {
  std::printf("%s: damage %.2e %.2e, PWC %.2e, rut %.2e\n", what.c_str(), rel(a.damage[0], b.damage[0]),
              rel(a.damage[1], b.damage[1]), rel(a.pwc_percent, b.pwc_percent), rel(a.rut_total_m, b.rut_total_m));
  for (std::size_t k = 0; k < 2; ++k) EXPECT_LT(rel(a.damage[k], b.damage[k]), bound) << what << " layer " << k;
  EXPECT_LT(rel(a.pwc_percent, b.pwc_percent), bound) << what;
}

// The bundled Sacramento example (its climate, traffic and structure) cut to its first `years`.
DesignProject example_first_years(double years) {
  DesignProject p = irme::design::read_design_project(std::filesystem::path(IRME_SOURCE_DIR) / "examples/design-sacramento/project.json");
  p.time.design_life_years = years;
  return p;
}

TEST(DesignReducesToSimulate, SameDamageHistoryAsAnHvsTest) {
  // HVS: 48 hours of 1000 passes of a 40 kN dual wheel at 20 C, five wander positions over ±50 mm.
  const json hvs = {{"shift_factor", 3},
                    {"layers", layers_json(false)},
                    {"traffic", {{"phases", {{{"wheel_load", "40 kN"}, {"repetitions", 2400000}, {"repetitions_per_hour", 50000}}}},
                                 {"dual_spacing", "305 mm"}, {"tyre_pressure", "690 kPa"}, {"speed", "7.6 km/h"},
                                 {"wander", {{"positions", 5}, {"half_width", "50 mm"}}}}},
                    {"temperature", 20},
                    {"measurements", {{"depths", {"0 mm"}}}}};
  json hvs_doc = hvs;
  for (auto& l : hvs_doc["layers"]) l.erase("rutting");
  const auto project = irme::simulate::parse_project(hvs_doc, ".");
  const irme::simulate::HvsSimulation sim(project);
  irme::simulate::MemoryRecorder rec;
  irme::simulate::RunOptions ro;
  ro.regular_records = false;
  ASSERT_TRUE(sim.run({&rec}, ro).usable);

  // Design: one-day increments, one 24-hour period, 1000 single-axle passes of 80 kN (40 kN per
  // dual) a day, the same wander, constant 20 C, no aging, no seasonal factor.
  const json d = {{"shift_factor", 3},
                  {"layers", layers_json(false)},
                  {"temperature", 20},
                  {"traffic", {{"volume", {{"first_year_daily_trucks", 50000}}},
                               {"dual_spacing", "305 mm"}, {"tyre_pressure", "690 kPa"}, {"speed", "7.6 km/h"},
                               {"groups", {{{"type", "single"}, {"per_truck", 1}, {"brackets", {{{"load", "80 kN"}, {"percent", 100}}}}}}}}},
                  {"time", {{"start_date", "2027-01-01"}, {"design_life_years", 48.0 / 365.0}, {"increment_days", 1},
                            {"periods", {{{"start_hour", 0}, {"hours", 24}}}}}},
                  {"distress", {{"aging", "none"}}},
                  // simulate's rule (hour by hour) and quadrature (12 kernel nodes per panel)
                  {"numerics", {{"interface_esal", "start"}, {"kernel_order", 12}}}};
  DesignProject dp = irme::design::parse_design_project(d, ".");
  for (const auto& w : project.traffic.wander) dp.wander_override.push_back({w.offset_m, w.share});
  const auto r = irme::design::run_design(dp);
  ASSERT_TRUE(r.usable) << r.message;
  ASSERT_EQ(r.increments.size(), 48u);
  ASSERT_EQ(rec.hours.size(), 48u);
  for (std::size_t k = 0; k < 48; ++k) {
    for (std::size_t a = 0; a < 2; ++a) EXPECT_LT(rel(r.increments[k].damage[a], rec.hours[k].damage[a]), 1e-9) << k << " " << a;
    EXPECT_LT(rel(r.increments[k].cumulative_esal, rec.hours[k].cumulative_esal), 1e-12);
  }
  EXPECT_GT(r.increments.back().damage[0], 0.01);  // a real test: the damage is not negligible
}

TEST(DesignExact, FastMethodWithinHalfAPercentOfBruteForce) {
  DesignProject p = irme::design::parse_design_project(design_json(1.0, 73), ".");
  const auto fast = irme::design::run_design(p);
  irme::design::DesignRunOptions o;
  o.exact = true;
  const auto exact = irme::design::run_design(p, o);
  ASSERT_TRUE(fast.usable && exact.usable);
  EXPECT_LT(fast.solves * 3, exact.solves);
  expect_fast_near_exact(fast, exact, "synthetic, 1 year");
}

// The fast and the brute-force runs of a project, on one precomputation of its temperatures.
std::pair<irme::design::DesignResult, irme::design::DesignResult> fast_and_exact(const DesignProject& p) {
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(p);
  auto fast = irme::design::run_design(p, o);
  o.exact = true;
  return {std::move(fast), irme::design::run_design(p, o)};
}

// The same comparison on the bundled Sacramento example (its climate, traffic and structure),
// shortened to its first 2 years so that the brute force takes about a second: the first years
// carry the fastest damage and rut growth, where the interpolation matters most.
TEST(DesignExact, FastMethodWithinHalfAPercentOfBruteForceOnTheExample) {
  const auto [fast, exact] = fast_and_exact(example_first_years(2.0));
  ASSERT_TRUE(fast.usable && exact.usable);
  EXPECT_LT(fast.solves * 5, exact.solves);
  EXPECT_GT(exact.increments.back().damage[0], 0.01);  // not trivially small
  EXPECT_GT(exact.increments.back().rut_total_m, 1e-3);  // more than 1 mm
  expect_fast_near_exact(fast, exact, "example, 2 years");
}

// A wide spectrum: the example's lightest steering bracket at 100 N instead of 20 kN (a tyre-load
// span of 800×, 11 reference loads). Each bracket is interpolated from its five nearest reference
// loads, within the bound of the brute force; one polynomial through all eleven put the rut 6 %
// off (the bottom lift's 54 %).
TEST(DesignExact, AWideSpectrumStaysWithinHalfAPercentOfBruteForce) {
  DesignProject p = example_first_years(0.5);
  auto& steering = p.traffic.groups.front();
  ASSERT_EQ(steering.type, irme::traffic::GroupType::steering);
  steering.brackets.front().load_N = 100.0;
  const auto [fast, exact] = fast_and_exact(p);
  ASSERT_TRUE(fast.usable && exact.usable);
  EXPECT_EQ(fast.reference_loads, 11u);
  EXPECT_GT(exact.increments.back().rut_m[1], 1e-3);
  expect_fast_near_exact(fast, exact, "example with a 100 N steering bracket, half a year");
}

// A run's own threads (DesignRunOptions::threads: the reference solves and the axle groups of a
// period on a TaskTeam) give the single-threaded run's results to the last bit.
TEST(DesignThreads, TwoThreadsGiveTheSingleThreadedRunBitForBit) {
  DesignProject p = example_first_years(2.0);
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(p);
  const auto one = irme::design::run_design(p, o);
  o.threads = 2;
  const auto two = irme::design::run_design(p, o);
  ASSERT_TRUE(one.usable && two.usable);
  ASSERT_EQ(one.increments.size(), two.increments.size());
  ASSERT_EQ(one.periods.size(), two.periods.size());
  for (std::size_t k = 0; k < one.increments.size(); ++k) {
    const auto &a = one.increments[k], &b = two.increments[k];
    EXPECT_EQ(a.damage, b.damage) << k;
    EXPECT_EQ(a.rut_m, b.rut_m) << k;
    EXPECT_EQ(a.pwc_percent, b.pwc_percent) << k;
    EXPECT_EQ(a.E_min_MPa, b.E_min_MPa) << k;
  }
  for (std::size_t k = 0; k < one.periods.size(); ++k) {
    EXPECT_EQ(one.periods[k].critical_microstrain, two.periods[k].critical_microstrain) << k;
    EXPECT_EQ(one.periods[k].damage_increment, two.periods[k].damage_increment) << k;
  }
  EXPECT_EQ(one.solves, two.solves);
}

// A Monte Carlo realisation laid out on the mean run's wavenumber grids and Bessel weights
// (DesignRunOptions::grids) gives its own-grid run's final damage, PWC and rut to 1e-5 relative
// (the fast-vs-exact bound is 500 times wider), on structures thicker, thinner, stiffer and
// softer than the mean; the weights come from the cache, and the run is the same to the last
// bit on 1 and 2 threads.
TEST(DesignNumerics, SharedGridsMoveARealisationByLessThan1e5) {
  const DesignProject mean = example_first_years(2.0);
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(mean);
  irme::design::DesignRunOptions shared = o;
  shared.grids = std::make_shared<irme::design::SharedGrids>();
  ASSERT_TRUE(irme::design::run_design(mean, shared).usable);
  ASSERT_FALSE(shared.grids->reference_depth_m.empty());
  const std::size_t filled = shared.grids->weights->size();
  for (const double f : {0.8, 1.25}) {
    DesignProject p = mean;
    p.layers[0].spec.thickness_m *= f;
    p.layers[1].spec.thickness_m *= 2.0 - f;
    p.layers[2].spec.thickness_m *= f;
    p.layers[0].modulus_factor *= f;
    p.layers[1].modulus_factor *= f;
    p.layers[4].spec.unbound.E0_Pa /= f;
    const auto own = irme::design::run_design(p, o);
    const std::size_t hits = shared.grids->weights->hits();
    const auto on_shared = irme::design::run_design(p, shared);
    ASSERT_TRUE(own.usable && on_shared.usable);
    EXPECT_GT(shared.grids->weights->hits(), hits) << f;
    const auto& a = on_shared.increments.back();
    const auto& b = own.increments.back();
    expect_final_damage_and_pwc_near(a, b, 1e-5, fmt::format("shared vs own grids (factor {:.2f})", f));
    EXPECT_LT(rel(a.rut_total_m, b.rut_total_m), 1e-5) << f;
    irme::design::DesignRunOptions two = shared;
    two.threads = 2;
    const auto on_two = irme::design::run_design(p, two);
    EXPECT_EQ(on_two.increments.back().damage, a.damage) << f;
    EXPECT_EQ(on_two.increments.back().rut_m, a.rut_m) << f;
  }
  EXPECT_GT(filled, 0u);
}

// The design's solves use 8 kernel nodes per wavenumber panel (response::SolverOptions::
// kernel_order); the response engine's default 12 gives the same final damage, PWC and rut to
// 1e-5 relative on the example's first 2 years (the fast-vs-exact bound above is 250 times wider).
TEST(DesignNumerics, EightKernelNodesPerPanelAgreeWithTwelveOnTheExample) {
  DesignProject p = example_first_years(2.0);
  ASSERT_EQ(p.numerics.kernel_order, 8);
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(p);
  const auto coarse = irme::design::run_design(p, o);
  p.numerics.kernel_order = 12;
  const auto full = irme::design::run_design(p, o);
  ASSERT_TRUE(coarse.usable && full.usable);
  const auto& c = coarse.increments.back();
  const auto& f = full.increments.back();
  expect_final_damage_and_pwc_near(c, f, 1e-5, "kernel order 8 vs 12");
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT(rel(c.rut_m[i], f.rut_m[i]), 1e-5) << i;
  EXPECT_NE(c.damage[0], f.damage[0]);  // two different quadratures were run
}

TEST(DesignIncrements, HalvingTheIncrementChangesTheResultsByLessThanOnePercent) {
  const auto a = irme::design::run_design(irme::design::parse_design_project(design_json(2.0, 30), "."));
  const auto b = irme::design::run_design(irme::design::parse_design_project(design_json(2.0, 15), "."));
  ASSERT_TRUE(a.usable && b.usable);
  const auto& x = a.increments.back();
  const auto& y = b.increments.back();
  std::printf("halving: damage %.2e %.2e, PWC %.2e, rut %.2e\n", rel(x.damage[0], y.damage[0]), rel(x.damage[1], y.damage[1]),
              rel(x.pwc_percent, y.pwc_percent), rel(x.rut_total_m, y.rut_total_m));
  EXPECT_LT(rel(x.cumulative_trucks, y.cumulative_trucks), 1e-12);
  for (std::size_t l = 0; l < 2; ++l) EXPECT_LT(rel(x.damage[l], y.damage[l]), 0.01) << l;
  // PWC = 100/(1 + (ω/ω50)^−b) amplifies a relative damage change by b·(1 − PWC/100) (here 2
  // years, PWC ≈ 0.01 %: ×5); with the interfaces' slip at the period's middle ESAL the damage
  // changes by ~0.1 %, the PWC by ~0.25 %. The 20-year example's numbers are in
  // docs/design-simulation.md.
  EXPECT_LT(rel(x.pwc_percent, y.pwc_percent), 0.01);
  EXPECT_LT(rel(x.rut_total_m, y.rut_total_m), 0.01);
}

// Temperature classes ("period_temperatures": {"classes": C}) on the Sacramento example's first 2
// years (TMY3 weather) against the converged reference of one-day increments (every day of the
// life evaluated, where every rule gives the same run): more classes represent the distribution
// of the increment's temperatures better, so the 30-day run's rut (driven by the hottest days,
// averaged away by one class) approaches the reference monotonically, and the top layer's damage
// and PWC are nearer with 2, 4 or 8 classes than with one. One class is "increment_mean" exactly.
TEST(DesignTemperatureClasses, MoreClassesApproachTheOneDayIncrementReference) {
  DesignProject p = example_first_years(2.0);
  irme::design::DesignRunOptions o;
  p.time.increment_mean_temperatures = true;  // keeps every day's hours of the climate history
  o.temperatures = irme::design::precompute_temperatures(p);
  const auto mean = irme::design::run_design(p, o);
  p.time.increment_mean_temperatures = false;
  p.time.increment_days = 1;
  const auto ref = irme::design::run_design(p, o);
  ASSERT_TRUE(mean.usable && ref.usable);
  const auto& R = ref.increments.back();
  p.time.increment_days = 30;
  std::vector<irme::design::IncrementRecord> runs;
  for (int c : {1, 2, 4, 8}) {
    p.time.temperature_classes = c;
    const auto r = irme::design::run_design(p, o);
    ASSERT_TRUE(r.usable) << r.message;
    runs.push_back(r.increments.back());
    const auto& x = runs.back();
    std::printf("classes %d vs 1-day increments: damage %+.2e %+.2e, PWC %+.2e, rut %+.2e\n", c, x.damage[0] / R.damage[0] - 1,
                x.damage[1] / R.damage[1] - 1, x.pwc_percent / R.pwc_percent - 1, x.rut_total_m / R.rut_total_m - 1);
  }
  const auto& one = runs[0];
  const auto& m = mean.increments.back();
  EXPECT_EQ(one.damage, m.damage);  // one class is the increment mean, to the last digit
  EXPECT_EQ(one.rut_total_m, m.rut_total_m);
  for (std::size_t i = 1; i < runs.size(); ++i) {
    EXPECT_LT(rel(runs[i].rut_total_m, R.rut_total_m), rel(runs[i - 1].rut_total_m, R.rut_total_m)) << i;
    EXPECT_LT(rel(runs[i].damage[0], R.damage[0]), rel(one.damage[0], R.damage[0])) << i;
    EXPECT_LT(rel(runs[i].pwc_percent, R.pwc_percent), rel(one.pwc_percent, R.pwc_percent)) << i;
  }
  EXPECT_GT(rel(one.rut_total_m, R.rut_total_m), 0.1);   // the effect is real: one class loses > 10 % of the rut
  EXPECT_LT(rel(runs.back().rut_total_m, R.rut_total_m), 0.02);
  EXPECT_LT(rel(runs.back().pwc_percent, R.pwc_percent), 0.02);
}

// Halving the increment (30 -> 15 days) on the example's first 2 years: with the middle day each
// increment is one day of TMY3 weather and the final PWC moves by ~28 % (damage 6.5 %); with 4
// temperature classes final damage, PWC and rut move by 0.2 %, 0.9 % and 0.9 %. The bound here is
// 1.5 %: the 1 % is met on the 20-year example only from 8 classes, and within 1 % only by
// a thin margin on other lives (docs/design-simulation.md "Checks").
TEST(DesignTemperatureClasses, HalvingTheIncrementMovesTheExampleLittleWithFourClasses) {
  DesignProject p = example_first_years(2.0);
  irme::design::DesignRunOptions o;
  p.time.increment_mean_temperatures = true;  // keeps every day's hours of the climate history
  o.temperatures = irme::design::precompute_temperatures(p);
  p.time.increment_mean_temperatures = false;
  const auto halving = [&](int classes) {
    p.time.temperature_classes = classes;
    p.time.increment_days = 30;
    const auto a = irme::design::run_design(p, o);
    p.time.increment_days = 15;
    const auto b = irme::design::run_design(p, o);
    EXPECT_TRUE(a.usable && b.usable);
    const auto& x = a.increments.back();
    const auto& y = b.increments.back();
    std::printf("classes %d, 15 vs 30 days: damage %.2e %.2e, PWC %.2e, rut %.2e\n", classes, rel(y.damage[0], x.damage[0]),
                rel(y.damage[1], x.damage[1]), rel(y.pwc_percent, x.pwc_percent), rel(y.rut_total_m, x.rut_total_m));
    return std::vector<double>{rel(y.damage[0], x.damage[0]), rel(y.damage[1], x.damage[1]), rel(y.pwc_percent, x.pwc_percent),
                               rel(y.rut_total_m, x.rut_total_m)};
  };
  const auto four = halving(4);
  for (std::size_t i = 0; i < four.size(); ++i) EXPECT_LT(four[i], 0.015) << i;
  const auto middle_day = halving(0);
  EXPECT_GT(middle_day[2], 0.05);  // the middle-day rule fails this check (the test is not empty)
}

// Classes of three days ("period_temperatures": {"days_per_class": 3}) on the 20-year Sacramento
// example: every class solved at its days' mean temperatures, seasonal factors and interfaces.
// Halving the increment (30 -> 15 days) keeps the class size, so final damage, PWC and rut move
// by less than issue 8's 1 % (measured 0.01 %, 0.02 %, 0.06 %, 0.46 %), where the middle day moves
// the PWC by 10.6 % (docs/design-simulation.md "Checks").
TEST(DesignClassesOfDays, HalvingTheIncrementMovesTheTwentyYearExampleByLessThanOnePercent) {
  DesignProject p = example_first_years(20.0);
  p.time.days_per_class = 3;
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(p);
  const auto a = irme::design::run_design(p, o);
  p.time.increment_days = 15;
  const auto b = irme::design::run_design(p, o);
  ASSERT_TRUE(a.usable && b.usable) << a.message << b.message;
  const auto& x = a.increments.back();
  const auto& y = b.increments.back();
  std::printf("3-day classes, 15 vs 30 days: damage %.2e %.2e, PWC %.2e, rut %.2e\n", rel(y.damage[0], x.damage[0]),
              rel(y.damage[1], x.damage[1]), rel(y.pwc_percent, x.pwc_percent), rel(y.rut_total_m, x.rut_total_m));
  EXPECT_LT(rel(y.damage[0], x.damage[0]), 0.01);
  EXPECT_LT(rel(y.damage[1], x.damage[1]), 0.01);
  EXPECT_LT(rel(y.pwc_percent, x.pwc_percent), 0.01);
  EXPECT_LT(rel(y.rut_total_m, x.rut_total_m), 0.01);
  EXPECT_GT(x.pwc_percent, 0.1);  // the PWC is not trivially small
}

// Classes of D days: an increment of N days has ⌈N/D⌉ classes per period, each solved at the
// reference loads (so the solves count them), and a class of the whole increment is the
// increment mean.
TEST(DesignClassesOfDays, AnIncrementOfNDaysHasCeilNOverDClasses) {
  json d = design_json(1.0, 30);  // 365 days: 12 increments of 30 days and one of 5
  d["time"]["period_temperatures"] = {{"days_per_class", 7}};
  const auto p = irme::design::parse_design_project(d, ".");
  EXPECT_EQ(p.time.days_per_class, 7);
  const auto r = irme::design::run_design(p);
  ASSERT_TRUE(r.usable) << r.message;
  EXPECT_EQ(r.solves, r.reference_loads * 5u * (12u * 5u + 1u));  // ⌈30/7⌉ = 5, ⌈5/7⌉ = 1
  d["time"]["period_temperatures"] = {{"days_per_class", 30}};
  d["time"]["design_life_years"] = 60.0 / 365.0;
  json m = d;
  m["time"]["period_temperatures"] = "increment_mean";
  const auto whole = irme::design::run_design(irme::design::parse_design_project(d, "."));
  const auto mean = irme::design::run_design(irme::design::parse_design_project(m, "."));
  ASSERT_TRUE(whole.usable && mean.usable);
  // The same days, temperatures and seasonal factors; the interfaces at the increment's middle ESAL
  // rather than each period's (the rut measured 2.7e-3 apart).
  EXPECT_NEAR(whole.increments.back().damage[0] / mean.increments.back().damage[0], 1.0, 1e-3);
  EXPECT_NEAR(whole.increments.back().rut_total_m / mean.increments.back().rut_total_m, 1.0, 5e-3);
  EXPECT_EQ(whole.solves, mean.solves);
}

// periods.csv's increments are the state's: over every increment the periods' damage and rut
// increments add up to the change of the committed damage and rut (per layer), with one class per
// period and with classes of days; a group without passes has zero critical strains.
TEST(DesignRecords, PeriodIncrementsAddUpToTheCommittedChange) {
  for (const json& rule : {json("middle_day"), json{{"days_per_class", 7}}}) {
    json d = design_json(1.0, 30);
    d["time"]["period_temperatures"] = rule;
    d["traffic"]["groups"][3]["per_truck"] = 0;
    const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
    ASSERT_TRUE(r.usable) << r.message;
    const std::size_t n = r.increments.front().damage.size();
    std::vector<double> damage(n, 0.0), rut(n, 0.0);
    std::size_t q = 0;
    for (std::size_t i = 0; i < r.increments.size(); ++i) {
      for (; q < r.periods.size() && r.periods[q].increment == i + 1; ++q) {
        for (std::size_t l = 0; l < n; ++l) {
          damage[l] += r.periods[q].damage_increment[l];
          rut[l] += r.periods[q].rut_increment_m[l];
          for (const double e : r.periods[q].critical_microstrain[l]) EXPECT_TRUE(std::isfinite(e)) << rule.dump() << " " << l;
          EXPECT_EQ(r.periods[q].critical_microstrain[l][3], 0.0) << rule.dump() << " layer " << l;
        }
      }
      for (std::size_t l = 0; l < n; ++l) {
        EXPECT_NEAR(damage[l], r.increments[i].damage[l], 1e-12 + 1e-12 * r.increments[i].damage[l]) << rule.dump() << " " << i;
        EXPECT_NEAR(rut[l], r.increments[i].rut_m[l], 1e-15 + 1e-12 * r.increments[i].rut_m[l]) << rule.dump() << " " << i << " " << l;
      }
    }
    EXPECT_EQ(q, r.periods.size());
    EXPECT_GT(r.increments.back().rut_m[0], 1e-3);  // the asphalt and the unbound layers rut
    EXPECT_GT(r.increments.back().rut_m[2], 1e-5);
  }
}

// A subgrade so soft that its water content estimated from the modulus (Tseng–Lytton, with a
// groundwater depth) leaves the law's range stops the run where it happens, naming the layer and
// the water content, instead of keeping the rut (the law's ρ overflowed at about 96 %).
TEST(DesignRutting, AWaterContentOutsideTheLawsRangeStopsTheRun) {
  json d = design_json(0.2, 30);
  d["layers"][4]["E0"] = "1 MPa";
  d["layers"][4]["rutting"] = {{"model", "tseng_lytton"}, {"kind", "subgrade"}, {"groundwater_depth", "3 m"}};
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
  EXPECT_FALSE(r.usable);
  EXPECT_TRUE(r.increments.empty());
  EXPECT_NE(r.message.find("increment 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("the rutting of layer \"SG\": the water content"), std::string::npos) << r.message;
  d["layers"][4]["E0"] = "70 MPa";  // the same law on a normal subgrade runs and ruts
  const auto ok = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_TRUE(ok.usable) << ok.message;
  EXPECT_GT(ok.increments.back().rut_m[4], 0.0);
}

// A rut deeper than its layer does not stop the run (the rut limit is long reached), but is
// said once per layer, with the increment from which it holds; a normal run says nothing.
TEST(DesignRutting, ARutDeeperThanItsLayerIsAWarning) {
  json d = design_json(1.0, 30);
  const auto normal = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_TRUE(normal.usable);
  EXPECT_TRUE(normal.warnings.empty());
  d["traffic"]["volume"]["first_year_daily_trucks"] = 3e5;
  const auto heavy = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_TRUE(heavy.usable) << heavy.message;
  ASSERT_GT(heavy.increments.back().rut_m[0], 0.063);
  std::size_t first = 0;
  while (!(heavy.increments[first].rut_m[0] > 0.063)) ++first;
  ASSERT_FALSE(heavy.warnings.empty());
  EXPECT_NE(heavy.warnings[0].find(fmt::format("layer \"HMA top lift\" ({:.4g} mm) exceeds its thickness (63 mm) from increment {} ",
                                               heavy.increments[first].rut_m[0] * 1e3, first + 1)),
            std::string::npos)
      << heavy.warnings[0];
  for (std::size_t i = 1; i < heavy.warnings.size(); ++i) EXPECT_EQ(heavy.warnings[i].find("HMA top lift"), std::string::npos);
}

// Increments longer than a month with the middle-day rule are a warning: one day stands for the
// season (on the synthetic daily cycle the run is unchanged; on weather a 365-day increment took
// one winter day for each year). Every-day rules are not warned about.
TEST(DesignTime, LongIncrementsOfTheMiddleDayAreAWarning) {
  json d = design_json(2.0, 31);
  EXPECT_TRUE(irme::design::run_design(irme::design::parse_design_project(d, ".")).warnings.empty());
  d["time"]["increment_days"] = 73;
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("each increment of 73 days takes the temperatures of its middle day only"), std::string::npos) << r.warnings[0];
  d["time"]["period_temperatures"] = {{"days_per_class", 10}};
  EXPECT_TRUE(irme::design::run_design(irme::design::parse_design_project(d, ".")).warnings.empty());
}

// A computed modulus outside 1 kPa … 1e13 Pa (a base whose floor factor is 1e-9 under a large
// stiffness factor: 0.36 Pa) stops the run where it happens, naming the layer and the value.
TEST(DesignModuli, AComputedModulusOutsideTheMaterialsRangeStopsTheRun) {
  json d = design_json(0.2, 30);
  d["layers"][2]["stiffness_factor"] = 5;
  d["layers"][2]["min_factor"] = 1e-9;
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
  EXPECT_FALSE(r.usable);
  EXPECT_NE(r.message.find("increment 1"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("the modulus of layer \"AB\" is "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("MPa; it must be between 1 kPa and 1e13 Pa"), std::string::npos) << r.message;
}

TEST(DesignTemperatureClasses, ClassesAreReadStrictly) {
  json d = design_json(1.0, 30);
  d["time"]["period_temperatures"] = {{"classes", 3}};
  EXPECT_EQ(irme::design::parse_design_project(d, ".").time.temperature_classes, 3);
  for (const json& bad : {json{{"classes", 0}}, json{{"classes", 9}}, json{{"classes", 2.5}}, json{{"classes", 2}, {"x", 1}},
                          json::object(), json(3), json("weekly")}) {
    d["time"]["period_temperatures"] = bad;
    EXPECT_THROW(irme::design::parse_design_project(d, "."), irme::InputError) << bad.dump();
  }
}

TEST(DesignTraffic, TrafficIndexGivesTheLifeEsal) {
  json d = design_json(2.0, 60);
  d["traffic"]["volume"] = {{"traffic_index", 9.0}};  // 1e6 ESAL over the life
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_TRUE(r.usable);
  EXPECT_LT(rel(r.increments.back().cumulative_esal, 1e6), 1e-9);
}

TEST(DesignAging, AgingStiffensTheAsphaltWithinTheSanityWindow) {
  json d = design_json(20.0, 365);
  d["traffic"]["volume"] = {{"first_year_daily_trucks", 1}};
  d["time"]["periods"] = {{{"start_hour", 0}, {"hours", 24}}};
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."));
  ASSERT_TRUE(r.usable) << r.message;
  double prev = 1.0;
  for (const auto& x : r.increments) {
    EXPECT_GT(x.aging_factor[0], prev);  // monotone, and > 1 after construction (ΔA(0) = 0 gives 1 at age 0)
    prev = x.aging_factor[0];
  }
  EXPECT_GT(prev, 1.2);  // spec's sanity window after 20 years at California-like temperatures
  EXPECT_LT(prev, 2.5);
  EXPECT_GT(r.increments.back().E_max_MPa[0] / r.increments.front().E_max_MPa[0], 1.2);
  json none = d;
  none["distress"] = {{"aging", "none"}};
  const auto r0 = irme::design::run_design(irme::design::parse_design_project(none, "."));
  for (const auto& x : r0.increments) EXPECT_EQ(x.aging_factor[0], 1.0);
}

}  // namespace

namespace {

// 20 °C everywhere, except not a number from 17:00 on from day 65 (the third 30-day increment's
// representative day is day 75; its second period, 17:00–21:00, reads those hours).
class NanAfterDay65 : public irme::engine::HourlyTemperatures {
 public:
  std::int64_t hours() const override { return std::numeric_limits<std::int64_t>::max(); }
  double at(std::int64_t hour, double) const override {
    return hour >= 65 * 24 && hour % 24 >= 17 ? std::numeric_limits<double>::quiet_NaN() : 20.0;
  }
};

}  // namespace

// The design life runs on the engine's driver: a non-finite value in period 2 of increment 3
// stops the run there, naming the increment, its representative date and the period; only the
// two committed increments and their periods are recorded, and progress saw those two.
TEST(DesignCommittedState, AFailingPeriodRecordsOnlyTheCommittedIncrements) {
  json d = design_json(1.0, 30);
  d["distress"] = {{"aging", "none"}};
  irme::design::DesignRunOptions o;
  o.temperatures = std::make_shared<NanAfterDay65>();
  std::vector<std::size_t> progress;
  o.progress = [&](std::size_t done, std::size_t total) {
    progress.push_back(done);
    EXPECT_EQ(total, 13u);  // 365 days in 30-day increments
  };
  const auto r = irme::design::run_design(irme::design::parse_design_project(d, "."), o);
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.message.rfind("increment 3 (2027-06-15), period 2: the modulus of layer ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("nan MPa"), std::string::npos) << r.message;
  ASSERT_EQ(r.increments.size(), 2u);
  EXPECT_EQ(r.periods.size(), 10u);  // 2 increments × 5 periods; none of the failed increment
  EXPECT_EQ(r.periods.back().increment, 2u);
  EXPECT_EQ(progress, (std::vector<std::size_t>{1, 2}));
  EXPECT_GT(r.increments[1].damage[0], r.increments[0].damage[0]);
}

namespace {

// "reference_loads": "auto" (the default) takes the fewest log-spaced reference loads, at least
// 5, whose neighbours are at most 2× apart: the example's tyre loads span 2.5–40 kN (16×: 5
// loads); halving its lightest bracket makes the span 32× (6 loads); an integer is used as given;
// anything else is refused naming the field.
TEST(DesignNumerics, AutoReferenceLoadsAreNeighboursAtMostTwiceApart) {
  DesignProject p = example_first_years(0.1);
  ASSERT_EQ(p.numerics.reference_loads, 0);
  irme::design::DesignRunOptions o;
  o.temperatures = irme::design::precompute_temperatures(p);
  const auto five = irme::design::run_design(p, o);
  EXPECT_EQ(five.reference_loads, 5u);
  EXPECT_EQ(five.solves, 5u * five.periods.size());
  double lightest = 1e300;
  std::size_t gi = 0, bi = 0;
  for (std::size_t g = 0; g < p.traffic.groups.size(); ++g)
    for (std::size_t b = 0; b < p.traffic.groups[g].brackets.size(); ++b) {
      const double tyre = p.traffic.groups[g].brackets[b].load_N /
                          (2.0 * irme::traffic::axles_per_group(p.traffic.groups[g].type) * irme::traffic::tyres_per_hub(p.traffic.groups[g].type));
      if (tyre < lightest) lightest = tyre, gi = g, bi = b;
    }
  p.traffic.groups[gi].brackets[bi].load_N *= 0.5;
  EXPECT_EQ(irme::design::run_design(p, o).reference_loads, 6u);
  p.numerics.reference_loads = 3;
  EXPECT_EQ(irme::design::run_design(p, o).reference_loads, 3u);
  const auto doc = [](const json& v) {
    json d = irme::io::read_json_file(std::filesystem::path(IRME_SOURCE_DIR) / "examples/design-sacramento/project.json");
    d["numerics"] = {{"reference_loads", v}};
    return d;
  };
  const auto dir = std::filesystem::path(IRME_SOURCE_DIR) / "examples/design-sacramento";
  EXPECT_EQ(irme::design::parse_design_project(doc("auto"), dir).numerics.reference_loads, 0);
  EXPECT_EQ(irme::design::parse_design_project(doc(7), dir).numerics.reference_loads, 7);
  for (const json& bad : {json("many"), json(1), json(2.5), json(13)}) {
    try {
      irme::design::parse_design_project(doc(bad), dir);
      ADD_FAILURE() << bad.dump();
    } catch (const irme::InputError& e) {
      EXPECT_EQ(e.where(), "/numerics/reference_loads") << bad.dump();
    }
  }
}

}  // namespace
