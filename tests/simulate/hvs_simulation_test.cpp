// The IRME hour loop against independent references:
//  - one hour by hand: asphalt moduli from the master curve at 1/3 depth and (0.2 m + z)/v, the
//    base modulus from Eq 7–8 on those moduli, the wander strains from a one-shot solve with the
//    duals physically shifted, and the damage from ω = (Σ_w ΔMN_w/(φ·MNp_w))^a;
//  - the slip table takes the interface to "slipped" (k < 10 MPa/mm) at 1.6 MESAL and to bond
//    degree 0 at 2 MESAL;
//  - trends of the paper's Figs 6–11 (deflections grow, moduli fall, damage rises);
//  - halving the increment moves the final damage and deflections little (numbers printed);
//  - the full example shows the slip near 2 MESAL, the damage shape of Fig 11, growing deflections.
#include "irme/simulate/hvs_simulation.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "irme/io/json_input.hpp"
#include "irme/simulate/project.hpp"
#include "irme/simulate/interface_slip.hpp"
#include "irme/simulate/unbound.hpp"

namespace irme::simulate {
namespace {

const std::filesystem::path kShort = std::filesystem::path(IRME_SOURCE_DIR) / "tests/simulate/data/short-project.json";

json short_doc() {
  auto d = io::read_json_file(kShort);
  d["temperature"] = 20.0;  // constant, so that trends are not masked by the daily cycle
  return d;
}

Project project_of(const json& d) { return parse_project(d, kShort.parent_path()); }

TEST(HvsSimulation, OneHourByHand) {
  auto d = short_doc();
  d["traffic"]["phases"] = json::array({{{"wheel_load", "40 kN"}, {"repetitions", 1000}, {"repetitions_per_hour", 1000}}});
  const Project p = project_of(d);
  const HvsSimulation sim(p);
  HourRecord rec;
  const State s1 = sim.trial_step(sim.initial_state(), 0, &rec);
  const auto& c = rec.conditions;
  const double v = 7.6 / 3.6;
  // Asphalt moduli at one third of each lift, loading time (0.2 m + z)/v, 20 °C.
  const double z0 = 0.063 / 3.0, z1 = 0.063 + 0.084 / 3.0;
  EXPECT_NEAR(c.modulus_MPa[0] / p.layers[0].asphalt.master_curve.modulus_MPa(20.0, (0.2 + z0) / v), 1.0, 1e-12);
  EXPECT_NEAR(c.modulus_MPa[1] / p.layers[1].asphalt.master_curve.modulus_MPa(20.0, (0.2 + z1) / v), 1.0, 1e-12);
  // Base: S of the two bonded lifts (k = 100000 MPa/mm at 0 ESAL), E0 = 350 MPa, SF = 0.5, n = 0.3.
  const double S = std::pow(63.0 * std::cbrt(c.modulus_MPa[0]) + 84.0 * std::cbrt(c.modulus_MPa[1]), 3);
  EXPECT_NEAR(c.bending_stiffness_Nmm[2] / S, 1.0, 1e-12);
  EXPECT_NEAR(c.modulus_MPa[2] / (350.0 * (1.0 - (1.0 - S / 3500.0 / 3500.0 / 3500.0) * 0.5)), 1.0, 1e-12);
  // Subbase: S of lifts and base.
  const double S3 = std::pow(std::cbrt(S) + 274.0 * std::cbrt(c.modulus_MPa[2]), 3);
  EXPECT_NEAR(c.modulus_MPa[3] / (160.0 * (1.0 - (1.0 - S3 / 4.2875e10) * 0.3)), 1.0, 1e-12);

  // Strains: duals shifted by the wander offset, evaluation point fixed under one tyre's
  // zero-wander centre at the bottom of the bonded package (bottom of the lower lift).
  const auto st = sim.structure(c);
  ASSERT_EQ(p.traffic.wander.size(), 5u);
  std::vector<double> eps;
  for (const auto& w : p.traffic.wander) {
    const std::vector<response::CircularLoad> loads{
        response::CircularLoad::from_force_pressure(-0.1525 + w.offset_m, 0.0, 20e3, 690e3),
        response::CircularLoad::from_force_pressure(+0.1525 + w.offset_m, 0.0, 20e3, 690e3)};
    const auto r = response::solve(st, loads, {{0.1525, 0.0, 0.147, 2}});
    eps.push_back(r[0].principal_strain[2] * 1e6);
  }
  for (std::size_t k = 0; k < eps.size(); ++k) {
    EXPECT_NEAR(rec.strain_microstrain[1][k] / eps[k], 1.0, 1e-6) << k;
    EXPECT_EQ(rec.strain_microstrain[0][k], rec.strain_microstrain[1][k]);  // bonded: top lift uses the package bottom
  }
  EXPECT_GT(eps[2], 50.0);
  EXPECT_LT(eps[2], 300.0);
  // Damage: from zero, time hardening over the five positions is ω = (Σ ΔMN_w/(φ·MNp_w))^a.
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& f = p.layers[i].asphalt.fatigue;
    double u = 0.0;
    for (double e : eps) {
      const double MNp = f.A * std::pow(e / 200.0, f.beta) * std::pow(c.modulus_MPa[i] / 3000.0, f.gamma);
      u += 1000.0 * 0.2 * 1e-6 / (3.0 * MNp);
    }
    const double a = std::exp(f.alpha0);
    EXPECT_NEAR(s1.damage[i] / std::pow(u, a), 1.0, 1e-6) << i;
  }
  EXPECT_EQ(s1.repetitions, 1000.0);
  EXPECT_EQ(s1.esal, 1000.0);
}

TEST(HvsSimulation, SlipTableSlipsAt1Point6AndFullyAt2MESAL) {
  const HvsSimulation sim(project_of(short_doc()));
  State s = sim.initial_state();
  s.esal = 1.55e6;
  auto c = sim.conditions(s, 0.0, 100e3, 2.0);
  EXPECT_GT(c.k_Pa_per_m[0], 10e9);
  s.esal = 1.65e6;
  c = sim.conditions(s, 0.0, 100e3, 2.0);
  EXPECT_LT(c.k_Pa_per_m[0], 10e9);
  EXPECT_NEAR(c.bond_degree[0], 1.0 - 1.65 / 2.0, 1e-12);
  s.esal = 2.0e6;
  c = sim.conditions(s, 0.0, 100e3, 2.0);
  EXPECT_NEAR(c.k_Pa_per_m[0], 1e9, 1e-3);
  EXPECT_EQ(c.bond_degree[0], 0.0);
  // Slipping lowers S and hence the base modulus (same asphalt moduli).
  s.esal = 0.0;
  const auto bonded = sim.conditions(s, 0.0, 100e3, 2.0);
  EXPECT_LT(c.modulus_MPa[2], bonded.modulus_MPa[2]);
}

TEST(HvsSimulation, CachedModelsStayAccurateOnADamagedSlippedStructure) {
  // Moduli far from those the cached grids were laid out with, and a soft interface spring.
  const HvsSimulation sim(project_of(short_doc()));
  State s = sim.initial_state();
  s.damage = {0.5, 0.7, 0.0, 0.0, 0.0};
  s.esal = 1.9e6;  // k ≈ 1.8 MPa/mm: slipped, spring in the solve
  s.repetitions = 220000;
  HourRecord rec;
  sim.trial_step(s, 40, &rec);  // a 100 kN hour
  const auto st = sim.structure(rec.conditions);
  ASSERT_EQ(st.layers[0].interface_below.type, response::InterfaceType::shear_spring);
  const auto& w = sim.project().traffic.wander;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const std::vector<response::CircularLoad> loads{
        response::CircularLoad::from_force_pressure(-0.1525 + w[k].offset_m, 0.0, 50e3, 690e3),
        response::CircularLoad::from_force_pressure(+0.1525 + w[k].offset_m, 0.0, 50e3, 690e3)};
    const auto r = response::solve(st, loads, {{0.1525, 0.0, 0.063, 1}, {0.1525, 0.0, 0.147, 2}});
    EXPECT_NEAR(rec.strain_microstrain[0][k] / (r[0].principal_strain[2] * 1e6), 1.0, 1e-5) << k;
    EXPECT_NEAR(rec.strain_microstrain[1][k] / (r[1].principal_strain[2] * 1e6), 1.0, 1e-5) << k;
  }
  EXPECT_EQ(rec.driving_layer[0], 0);  // slipped: own bottom
  EXPECT_EQ(rec.driving_layer[1], 1);
  // The MDD deflections agree with a one-shot solve too (relative to the 3 m anchor).
  const auto d = sim.deflections(s, 40, 40e3);
  const auto cm = sim.conditions(s, 40.0, 40e3, 0.5);
  const std::vector<response::CircularLoad> mloads{response::CircularLoad::from_force_pressure(-0.1525, 0.0, 20e3, 690e3),
                                                   response::CircularLoad::from_force_pressure(+0.1525, 0.0, 20e3, 690e3)};
  const auto r = response::solve(sim.structure(cm), mloads, {{0, 0, 0.0, 0}, {0, 0, 0.421, 0}, {0, 0, 3.0, 0}});
  EXPECT_NEAR(d.deflection_m[0] / (r[0].displacement_m[2] - r[2].displacement_m[2]), 1.0, 1e-5);
  EXPECT_NEAR(d.deflection_m[3] / (r[1].displacement_m[2] - r[2].displacement_m[2]), 1.0, 1e-5);
}

TEST(HvsSimulation, FrictionlessLiftsAreDrivenByTheirOwnBottoms) {
  auto d = short_doc();
  d["layers"][0]["interface_below"] = "frictionless";
  const HvsSimulation sim(project_of(d));
  HourRecord rec;
  sim.trial_step(sim.initial_state(), 0, &rec);
  EXPECT_EQ(rec.driving_layer[0], 0);
  EXPECT_EQ(rec.conditions.bond_degree[0], 0.0);
  EXPECT_NE(rec.strain_microstrain[0][2], rec.strain_microstrain[1][2]);
  // Slipped lifts give a smaller S, hence a softer base than bonded ones.
  const HvsSimulation bonded(project_of(short_doc()));
  HourRecord rb;
  bonded.trial_step(bonded.initial_state(), 0, &rb);
  EXPECT_LT(rec.conditions.modulus_MPa[2], rb.conditions.modulus_MPa[2]);
}

// The hour loop runs on the engine's driver: a recorder that fails after hour 10 was committed
// stops the run there; the summary's state is the committed one (ten trial steps from the
// initial state), and the MDD recorder, after it in the order, did not see boundary 10.
TEST(HvsSimulation, ARecorderFailureStopsAfterTheCommittedHour) {
  const HvsSimulation sim(project_of(short_doc()));
  struct Failing : Recorder {
    void record_hour(const HourRecord& h) override {
      if (h.hour == 9) throw std::runtime_error("recorder full");
    }
  } failing;
  MemoryRecorder rec;
  const auto summary = sim.run({&rec, &failing});
  EXPECT_FALSE(summary.usable);
  EXPECT_EQ(summary.message, "hour 10: recorder full");
  EXPECT_EQ(summary.hours_done, 10);
  State s = sim.initial_state();
  for (std::int64_t k = 0; k < 10; ++k) s = sim.trial_step(s, k, nullptr);
  EXPECT_EQ(summary.final_state.increments, 10);
  EXPECT_EQ(summary.final_state.damage, s.damage);
  EXPECT_EQ(summary.final_state.repetitions, 500000.0);
  ASSERT_EQ(rec.hours.size(), 10u);
  EXPECT_EQ(rec.hours.back().damage, s.damage);
  ASSERT_EQ(rec.deflections.size(), 4u);  // boundaries 0 and 5, at 40 and 100 kN
  EXPECT_EQ(rec.deflections.back().boundary, 5);
}

struct RunResult {
  MemoryRecorder rec;
  SimulationSummary summary;
  std::vector<DeflectionRow> rows;
};

RunResult run(const json& d) {
  const HvsSimulation sim(project_of(d));
  RunResult r;
  r.summary = sim.run({&r.rec});
  r.rows = deflection_rows(sim, r.rec.deflections, {}, true, sim.project().measurements.loads_N);
  return r;
}

double surface(const std::vector<DeflectionRow>& rows, double reps, double load) {
  for (const auto& r : rows)
    if (r.repetitions == reps && r.load_N == load && r.depth_m == 0.0) return r.deflection_m;
  return NAN;
}

TEST(HvsSimulation, TrendsOfFigs6To11) {
  const RunResult r = run(short_doc());
  ASSERT_TRUE(r.summary.usable) << r.summary.message;
  ASSERT_EQ(r.rec.hours.size(), 50u);
  // Damage rises, stays in [0, 1), never NaN.
  double prev0 = 0.0, prev1 = 0.0;
  for (const auto& h : r.rec.hours) {
    EXPECT_GE(h.damage[0], prev0);
    EXPECT_GE(h.damage[1], prev1);
    EXPECT_LT(h.damage[1], 1.0);
    prev0 = h.damage[0];
    prev1 = h.damage[1];
  }
  EXPECT_GT(prev1, 0.3);  // bottom lift
  EXPECT_GT(prev0, 0.1);  // top lift, after slipping
  // Moduli at the measurement condition (40 kN, 1.8 km/h) fall for every layer.
  const DeflectionRecord* first = nullptr;
  const DeflectionRecord* last = nullptr;
  for (const auto& d : r.rec.deflections)
    if (d.load_N == 40e3) {
      if (!first) first = &d;
      last = &d;
    }
  ASSERT_TRUE(first && last && first != last);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_LT(last->modulus_MPa[i], first->modulus_MPa[i]) << i;
  // Deflections grow at every depth; surface under 40 kN by more than 1.5×.
  double prev = 0.0;
  for (const auto& d : r.rec.deflections)
    if (d.load_N == 40e3) {
      EXPECT_GE(d.deflection_m[0], prev * (1 - 1e-12));
      prev = d.deflection_m[0];
    }
  for (std::size_t j = 0; j < first->deflection_m.size(); ++j) EXPECT_GT(last->deflection_m[j], first->deflection_m[j]);
  EXPECT_GT(surface(r.rows, 2.5e6, 40e3) / surface(r.rows, 0.0, 40e3), 1.5);
  // Deflection decreases with depth below the asphalt (relative to the 3 m anchor, positive).
  EXPECT_GT(first->deflection_m[2], first->deflection_m[3]);
  EXPECT_GT(first->deflection_m[3], first->deflection_m[4]);
  EXPECT_GT(first->deflection_m[4], 0.0);
  // After slipping, each lift is driven by its own bottom.
  EXPECT_EQ(r.rec.hours.front().driving_layer[0], 1);
  EXPECT_EQ(r.rec.hours.back().driving_layer[0], 0);
}

TEST(HvsSimulation, ExampleShowsWhatThePaperShows) {
  // The full example (2 500 hours, daily cycle) runs in a fraction of a second.
  const auto ex = std::filesystem::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json";
  const HvsSimulation sim(load_project(ex));
  MemoryRecorder rec;
  const auto summary = sim.run({&rec});
  ASSERT_TRUE(summary.usable) << summary.message;
  ASSERT_EQ(rec.hours.size(), 2500u);
  // The slip table takes the interface to slipped (k < 10 MPa/mm) at 1.6 MESAL and to bond
  // degree 0 at 2 MESAL, shortly after the load went to 100 kN (200 000 repetitions).
  std::int64_t slipped = -1, unbonded = -1;
  for (const auto& h : rec.hours) {
    if (slipped < 0 && h.conditions.k_Pa_per_m[0] < 10e9) slipped = h.hour;
    if (unbonded < 0 && h.conditions.bond_degree[0] == 0.0) unbonded = h.hour;
  }
  ASSERT_GE(slipped, 0);
  const auto& hs = rec.hours[static_cast<std::size_t>(slipped)];
  EXPECT_NEAR((hs.cumulative_esal - hs.esal) * 1e-6, 1.6, 0.05);
  EXPECT_GT(hs.cumulative_repetitions, 200000.0);
  const auto& hu = rec.hours[static_cast<std::size_t>(unbonded)];
  EXPECT_NEAR((hu.cumulative_esal - hu.esal) * 1e-6, 2.0, 0.05);
  EXPECT_LT(hu.cumulative_repetitions, 230000.0);
  // Damage: little under 40 kN, then rising at a decreasing rate (Fig 11).
  const auto& w = rec.hours;
  EXPECT_LT(w[149].damage[1], 0.01);
  const double d1 = w[999].damage[1] - w[499].damage[1], d2 = w[1499].damage[1] - w[999].damage[1],
               d3 = w[2499].damage[1] - w[1999].damage[1];
  EXPECT_GT(d1, d2);
  EXPECT_GT(d2, d3);
  EXPECT_GT(d3, 0.0);
  // Surface deflections grow by more than 1.5× at both measurement loads (Figs 6–9).
  const auto rows = deflection_rows(sim, rec.deflections, {}, true, sim.project().measurements.loads_N);
  for (double P : {40e3, 100e3}) {
    double first = NAN, last = NAN;
    for (const auto& r : rows)
      if (r.load_N == P && r.depth_m == 0.0 && r.station == "4") {
        if (std::isnan(first)) first = r.deflection_m;
        last = r.deflection_m;
      }
    EXPECT_GT(last / first, 1.5) << P;
  }
}

TEST(HvsSimulation, InterpolatesRecordsBetweenHourBoundaries) {
  auto d = short_doc();
  d["measurements"]["at_repetitions"] = json::array({125000});  // midway through hour 2
  const HvsSimulation sim(project_of(d));
  MemoryRecorder rec;
  sim.run({&rec});
  const auto rows = deflection_rows(sim, rec.deflections, {}, true, {40e3});
  double a = NAN, b = NAN, m = NAN;
  for (const auto& r : rec.deflections)
    if (r.load_N == 40e3 && r.boundary == 2) a = r.deflection_m[0];
    else if (r.load_N == 40e3 && r.boundary == 3) b = r.deflection_m[0];
  for (const auto& r : rows)
    if (r.repetitions == 125000 && r.depth_m == 0.0) m = r.deflection_m;
  EXPECT_NEAR(m, 0.5 * (a + b), 1e-15);
}

TEST(HvsSimulation, HalvingTheIncrementMovesResultsLittle) {
  std::vector<RunResult> runs;
  for (int m : {1, 2, 4}) {
    auto d = short_doc();
    d["simulation"] = {{"increments_per_hour", m}};
    runs.push_back(run(d));
    ASSERT_TRUE(runs.back().summary.usable);
  }
  auto rel = [](double a, double b) { return std::fabs(a - b) / std::fabs(b); };
  const auto& w1 = runs[0].summary.final_state.damage;
  const auto& w2 = runs[1].summary.final_state.damage;
  const auto& w4 = runs[2].summary.final_state.damage;
  const double d1 = surface(runs[0].rows, 2.5e6, 40e3), d2 = surface(runs[1].rows, 2.5e6, 40e3),
               d4 = surface(runs[2].rows, 2.5e6, 40e3);
  std::printf("[ increment ] 50000 reps/h: final damage top %.5f / %.5f / %.5f, bottom %.5f / %.5f / %.5f\n", w1[0], w2[0],
              w4[0], w1[1], w2[1], w4[1]);
  std::printf("[ increment ] final surface deflection 40 kN (um): %.3f / %.3f / %.3f (1, 1/2, 1/4 h)\n", d1 * 1e6, d2 * 1e6,
              d4 * 1e6);
  std::printf("[ increment ] halving: damage top %.3f%%, bottom %.3f%%, deflection %.3f%%\n", 100 * rel(w1[0], w2[0]),
              100 * rel(w1[1], w2[1]), 100 * rel(d1, d2));
  // Halving moves the results by well under 1 % although this project's increments are 50 times
  // coarser than the example's. The change is not monotone in the increment because the slip
  // threshold (k < 10 MPa/mm) is checked at increment starts, so finer increments detect it
  // earlier inside hour 4; all three runs agree within 0.5 %.
  EXPECT_LT(rel(w1[1], w2[1]), 0.005);
  EXPECT_LT(rel(w1[0], w2[0]), 0.01);
  EXPECT_LT(rel(d1, d2), 0.005);
  EXPECT_LT(rel(w4[1], w2[1]), 0.005);
  EXPECT_LT(rel(w4[0], w2[0]), 0.01);
  EXPECT_LT(rel(d4, d2), 0.005);
}

}  // namespace
}  // namespace irme::simulate
