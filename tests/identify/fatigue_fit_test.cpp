// Fatigue identification: the shared 4PB sets against their known cycles to half stiffness,
// a C++-generated round trip at several temperatures with α1 freed, and the input checks.
#include "irme/identify/fatigue_fit.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"
#include "irme/identify/master_curve_fit.hpp"
#include "irme/materials/time_hardening.hpp"

namespace irme::identify {
namespace {

const std::string kLab = std::string(IRME_TEST_DATA_DIR) + "/lab/";

nlohmann::json parameters_of(const std::string& set) {
  std::ifstream in(kLab + set + "/parameters.json");
  return nlohmann::json::parse(in);
}

class SharedBeams : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedBeams, FittedModelReproducesTrueCyclesToHalfStiffness) {
  const auto truth = parameters_of(GetParam());
  // The pipeline of the CLI: master curve fitted to the sweep, then fatigue on the beams.
  const auto mc = fit_master_curve(read_frequency_sweep(kLab + GetParam() + "/frequency_sweep.csv"));
  ASSERT_TRUE(mc.usable);
  const auto data = read_fatigue_data(kLab + GetParam() + "/fatigue.csv");
  ASSERT_EQ(data.beams.size(), 6u);
  const auto fit = fit_fatigue(data, mc.curve);
  ASSERT_TRUE(fit.usable) << fit.message;
  EXPECT_EQ(fit.termination, "CONVERGENCE");
  ASSERT_EQ(fit.beams.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& tb = truth["beams"][k];
    const auto& b = fit.beams[k];
    ASSERT_EQ(b.specimen, tb["specimen"].get<std::string>());
    const double nf = tb["cycles_to_half_stiffness"];
    EXPECT_NEAR(b.fitted_cycles_to_half_stiffness / nf, 1.0, 0.05) << b.specimen;
    ASSERT_TRUE(b.measured_cycles_to_half_stiffness.has_value());
    EXPECT_NEAR(*b.measured_cycles_to_half_stiffness / nf, 1.0, 0.10) << b.specimen;
    EXPECT_GT(b.points_used, 50u);
    // Beam noise is 2 % lognormal: residual RMSE in the ratio of that order.
    EXPECT_LT(b.rmse, 0.03) << b.specimen;
  }
  // γ tied to β/2, δ = α1 = 0.
  EXPECT_DOUBLE_EQ(fit.fatigue.gamma, 0.5 * fit.fatigue.beta);
  EXPECT_EQ(fit.fatigue.delta, 0.0);
  EXPECT_EQ(fit.fatigue.alpha1, 0.0);
  ASSERT_TRUE(fit.statistics.covariance_available);
  ASSERT_EQ(fit.statistics.parameters.size(), 3u);
  // The true β and α0 lie within 4 standard errors of the estimates (A too, it is correlated
  // with the master curve's small errors, so it gets a relative tolerance as well).
  const auto& tf = truth["fatigue"];
  const auto& P = fit.statistics.parameters;
  EXPECT_NEAR(P[1].value, tf["beta"].get<double>(), std::max(4 * P[1].standard_error, 0.05));
  EXPECT_NEAR(P[2].value, tf["alpha0"].get<double>(), std::max(4 * P[2].standard_error, 0.05));
  EXPECT_NEAR(P[0].value / tf["A"].get<double>(), 1.0, 0.15);
  EXPECT_GT(fit.statistics.r2, 0.98);

  // First-order optimality, recomputed independently of the fit's internals: the SSR of the
  // stiffness ratios (initial stiffness = median up to cycle 50, points ≥ 0.3) from
  // materials::beam_response in double precision, and its central-difference gradient in
  // (ln A, β, α0) with γ = β/2.
  auto ssr = [&](double lnA, double beta, double alpha0) {
    materials::FatigueModel m = fit.fatigue;
    m.A = std::exp(lnA);
    m.beta = beta;
    m.gamma = beta / 2;
    m.alpha0 = alpha0;
    double sum = 0;
    for (const auto& b : data.beams) {
      std::vector<double> early;
      for (std::size_t i = 0; i < b.cycles.size(); ++i)
        if (b.cycles[i] <= 50) early.push_back(b.stiffness_MPa[i]);
      std::sort(early.begin(), early.end());
      const std::size_t n = early.size();
      const double e0 = n % 2 ? early[n / 2] : 0.5 * (early[n / 2 - 1] + early[n / 2]);
      const auto pts = materials::beam_response(mc.curve, m, {b.temperature_C, b.frequency_Hz, b.strain_microstrain, 1.0},
                                                b.cycles);
      for (std::size_t i = 0; i < b.cycles.size(); ++i) {
        const double sr = b.stiffness_MPa[i] / e0;
        if (sr >= 0.3) sum += (sr - pts[i].stiffness_ratio) * (sr - pts[i].stiffness_ratio);
      }
    }
    return sum;
  };
  const double x0 = std::log(fit.fatigue.A), x1 = fit.fatigue.beta, x2 = fit.fatigue.alpha0;
  EXPECT_NEAR(ssr(x0, x1, x2), fit.statistics.ssr, 1e-9);
  const double h = 1e-5;
  const double g0 = (ssr(x0 + h, x1, x2) - ssr(x0 - h, x1, x2)) / (2 * h);
  const double g1 = (ssr(x0, x1 + h, x2) - ssr(x0, x1 - h, x2)) / (2 * h);
  const double g2 = (ssr(x0, x1, x2 + h) - ssr(x0, x1, x2 - h)) / (2 * h);
  // A unit step in any parameter changes the SSR by orders of magnitude more than this.
  EXPECT_LT(std::abs(g0), 1e-5);
  EXPECT_LT(std::abs(g1), 1e-5);
  EXPECT_LT(std::abs(g2), 1e-5);
  EXPECT_GT(ssr(x0, x1 + 0.05, x2), fit.statistics.ssr * 1.01);
}

INSTANTIATE_TEST_SUITE_P(Lab, SharedBeams, ::testing::Values("top-lift", "bottom-lift"));

struct Normal {
  std::mt19937 engine;
  explicit Normal(unsigned seed) : engine(seed) {}
  double operator()() {
    const double u1 = (engine() + 1.0) / 4294967297.0, u2 = (engine() + 1.0) / 4294967297.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }
};

// Synthetic beams: logged on a log grid (12 points per decade from 10 cycles) down to a ratio
// of 0.2, stiffness = Ei(master curve)·ratio·lognormal noise.
FatigueData synthetic_beams(const materials::MasterCurve& mc, const materials::FatigueModel& fm,
                            const std::vector<materials::BeamTest>& tests, double log_sd, unsigned seed) {
  Normal z(seed);
  FatigueData d;
  d.source = "synthetic";
  int k = 0;
  for (const auto& t : tests) {
    FatigueBeam b;
    b.specimen = "S" + std::to_string(++k);
    b.temperature_C = t.temperature_C;
    b.frequency_Hz = t.frequency_Hz;
    b.strain_microstrain = t.strain_microstrain;
    std::vector<double> cycles;
    for (int i = 0; i < 200; ++i) cycles.push_back(std::round(10.0 * std::pow(10.0, i / 12.0)));
    const auto pts = materials::beam_response(mc, fm, t, cycles);
    for (const auto& p : pts) {
      b.cycles.push_back(p.cycles);
      b.stiffness_MPa.push_back(p.stiffness_MPa * std::exp(log_sd * z()));
      if (p.stiffness_ratio < 0.2) break;
    }
    d.beams.push_back(b);
  }
  return d;
}

TEST(FatigueFit, RoundTripSeveralTemperaturesWithAlpha1) {
  materials::MasterCurve mc;
  mc.delta = 1.9;
  mc.alpha = 2.3;
  mc.beta = -0.9;
  mc.gamma = 0.7;
  mc.aT = 1.2;
  mc.A = 9.6307;
  mc.VTS = -3.5047;
  materials::FatigueModel truth;
  truth.A = 3.2;
  truth.beta = -4.6;
  truth.gamma = -2.3;
  truth.alpha0 = 0.9;
  truth.alpha1 = -0.025;
  std::vector<materials::BeamTest> tests;
  for (double T : {10.0, 20.0, 30.0}) {
    for (double e : {180.0, 300.0, 500.0}) tests.push_back({T, 10.0, e, 1.0});
  }
  const auto data = synthetic_beams(mc, truth, tests, 0.03, 4242);
  FatigueFitOptions o;
  o.free_alpha1 = true;
  const auto fit = fit_fatigue(data, mc, o);
  ASSERT_TRUE(fit.usable) << fit.message;
  ASSERT_EQ(fit.statistics.parameters.size(), 4u);
  const std::vector<double> tp = {truth.A, truth.beta, truth.alpha0, truth.alpha1};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p = fit.statistics.parameters[i];
    EXPECT_LT(std::abs(p.value - tp[i]), 4 * p.standard_error) << p.name << " " << p.value << " vs " << tp[i];
  }
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const double nf = materials::cycles_to_stiffness_ratio(mc, truth, tests[k], 0.5);
    EXPECT_NEAR(fit.beams[k].fitted_cycles_to_half_stiffness / nf, 1.0, 0.05) << fit.beams[k].specimen;
  }
}

TEST(FatigueFit, NoiseFreeRoundTripWithFreeGammaIsExact) {
  const auto p = parameters_of("top-lift");
  materials::MasterCurve mc;
  mc.delta = p["master_curve"]["delta"];
  mc.alpha = p["master_curve"]["alpha"];
  mc.beta = p["master_curve"]["beta"];
  mc.gamma = p["master_curve"]["gamma"];
  mc.aT = p["master_curve"]["aT"];
  mc.A = 9.6307;
  mc.VTS = -3.5047;
  materials::FatigueModel truth;
  truth.A = 14.47997;
  truth.beta = -3.75102;
  truth.gamma = -1.2;  // not β/2: only a free γ can fit it
  truth.alpha0 = 0.09845;
  const auto data = synthetic_beams(mc, truth, {{20, 10, 200, 1}, {20, 10, 300, 1}, {20, 10, 400, 1}}, 0.0, 1);
  FatigueFitOptions o;
  parse_free_parameters("gamma", o);
  ASSERT_TRUE(o.free_gamma);
  o.initial_cycle = 10;  // the synthetic log starts at 10 cycles; Ei measured = stiffness at 10
  o.stiffness_ratio_cutoff = 0.3;
  const auto fit = fit_fatigue(data, mc, o);
  ASSERT_TRUE(fit.usable) << fit.message;
  // Measured ratios are relative to cycle 10, where the model has a small damage already; so
  // compare lives, which the fit reproduces to well within 1 %.
  for (std::size_t k = 0; k < 3; ++k) {
    const materials::BeamTest t{20, 10, data.beams[k].strain_microstrain, 1};
    const double nf = materials::cycles_to_stiffness_ratio(mc, truth, t, 0.5);
    EXPECT_NEAR(fit.beams[k].fitted_cycles_to_half_stiffness / nf, 1.0, 0.01);
  }
  EXPECT_NEAR(fit.fatigue.gamma, truth.gamma, 0.1);
  EXPECT_NEAR(fit.fatigue.beta, truth.beta, 0.05);
}

TEST(FatigueFit, Alpha1OrDeltaNeedSeveralConditions) {
  const auto mc = fit_master_curve(read_frequency_sweep(kLab + "top-lift/frequency_sweep.csv")).curve;
  const auto data = read_fatigue_data(kLab + "top-lift/fatigue.csv");
  FatigueFitOptions o;
  o.free_alpha1 = true;
  try {
    fit_fatigue(data, mc, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("alpha1"), std::string::npos);
    EXPECT_EQ(e.where(), "--free");
  }
  o = {};
  o.free_delta = true;
  EXPECT_THROW(fit_fatigue(data, mc, o), InputError);
  EXPECT_THROW(parse_free_parameters("gamma,A", o), InputError);
  o = {};
  o.initial_cycle = 5;  // first logged cycle is 10
  EXPECT_THROW(fit_fatigue(data, mc, o), InputError);
  auto one_strain = data;
  one_strain.beams.resize(3);  // B01–B03: 198–210 microstrain
  try {
    fit_fatigue(one_strain, mc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one strain level"), std::string::npos) << e.what();
  }
  o = {};
  o.stiffness_ratio_cutoff = 1.5;
  EXPECT_THROW(fit_fatigue(data, mc, o), InputError);
  // The beams cut to their first 100 cycles have lost no stiffness (ratios ≈ 1): the fit had come
  // out "usable" with R² = 0.003 and β ≈ 0; the data cannot determine the damage law.
  auto early = data;
  double lowest = 1.0;
  for (auto& b : early.beams) {
    std::size_t keep = 0;
    while (keep < b.cycles.size() && b.cycles[keep] <= 100.0) ++keep;
    b.cycles.resize(keep);
    b.stiffness_MPa.resize(keep);
    for (double v : b.stiffness_MPa) lowest = std::min(lowest, v / b.stiffness_MPa.front());
  }
  ASSERT_GT(lowest, 0.85);
  const auto none = fit_fatigue(early, mc);
  EXPECT_FALSE(none.usable);
  EXPECT_NE(none.message.find("the data do not determine the parameters: no beam has lost 10 % of its initial stiffness"),
            std::string::npos)
      << none.message;
}

TEST(FatigueFit, TooFewPointsAboveTheCutoff) {
  const auto mc = fit_master_curve(read_frequency_sweep(kLab + "top-lift/frequency_sweep.csv")).curve;
  FatigueData d;
  d.source = "few.csv";
  for (double e : {200.0, 400.0}) {
    FatigueBeam b;
    b.specimen = "S" + std::to_string(int(e));
    b.temperature_C = 20;
    b.frequency_Hz = 10;
    b.strain_microstrain = e;
    b.cycles = {10, 1e5, 1e6};
    b.stiffness_MPa = {9000, 2000, 1000};  // one point per beam above the 0.3 cutoff
    b.location = "few.csv:2";
    d.beams.push_back(b);
  }
  try {
    fit_fatigue(d, mc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too few points"), std::string::npos) << e.what();
  }
}

TEST(FatigueFit, MeasuredCrossingInterpolatesInLogCycles) {
  const auto n = measured_cycles_to_ratio({10, 100, 1000}, {1.0, 0.6, 0.4}, 0.5);
  ASSERT_TRUE(n.has_value());
  EXPECT_NEAR(*n, std::sqrt(100.0 * 1000.0), 1e-9);
  EXPECT_FALSE(measured_cycles_to_ratio({10, 100}, {1.0, 0.6}, 0.5).has_value());
}

}  // namespace
}  // namespace irme::identify

namespace irme::identify {
namespace {

TEST(FatigueFit, WarnsWhenDamagedBeforeInitialCycle) {
  materials::MasterCurve mc;
  mc.delta = 2.301;
  mc.alpha = 1.944;
  mc.beta = -0.4012;
  mc.gamma = 0.976841;
  mc.aT = 1.282477;
  mc.A = 9.6307;
  mc.VTS = -3.5047;
  materials::FatigueModel truth;
  truth.A = 0.01;  // lives of a few hundred cycles
  truth.beta = -4;
  truth.gamma = -2;
  truth.alpha0 = 0.1;
  const auto data = synthetic_beams(mc, truth, {{20, 10, 300, 1}, {20, 10, 400, 1}}, 0.0, 3);
  const auto fit = fit_fatigue(data, mc);
  ASSERT_FALSE(fit.warnings.empty());
  EXPECT_NE(fit.warnings[0].find("S1"), std::string::npos) << fit.warnings[0];
  EXPECT_TRUE(fit.to_json()["warnings"].is_array());
}

// Robustness of the starts: 10 random fatigue models (A, β, α0 over a wide range; 2–3 strain
// levels; 1 or 2 temperatures; 2 % noise; fixed seed) all converge and reproduce their lives.
TEST(FatigueFit, RandomModelsAllConverge) {
  std::mt19937 engine(99);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); };
  materials::MasterCurve mc;
  mc.delta = 2.301;
  mc.alpha = 1.944;
  mc.beta = -0.4012;
  mc.gamma = 0.976841;
  mc.aT = 1.282477;
  mc.A = 9.6307;
  mc.VTS = -3.5047;
  for (int k = 0; k < 10; ++k) {
    materials::FatigueModel truth;
    truth.A = std::exp(uniform(std::log(0.3), std::log(100.0)));
    truth.beta = uniform(-6.0, -2.5);
    truth.gamma = truth.beta / 2;
    truth.alpha0 = uniform(-0.4, 1.2);
    std::vector<materials::BeamTest> tests;
    const std::vector<double> temps = k % 2 ? std::vector<double>{20.0} : std::vector<double>{15.0, 25.0};
    for (double T : temps) {
      for (double e : {150.0, 250.0, 450.0}) tests.push_back({T, 10.0, e, 1.0});
    }
    // Lives as in lab practice (4PB beams last 10^4 to 10^7 cycles): A scaled up if the shortest
    // life would be under 20000 cycles (then the beam would lose stiffness before cycle 50 and
    // the measured initial stiffness would be biased; see FatigueFit.WarnsWhenDamagedBeforeInitialCycle).
    const double shortest = materials::cycles_to_stiffness_ratio(mc, truth, tests.back(), 0.5);
    if (shortest < 2e4) truth.A *= 2e4 / shortest;
    const auto data = synthetic_beams(mc, truth, tests, 0.02, 500 + k);
    const auto fit = fit_fatigue(data, mc);
    EXPECT_TRUE(fit.warnings.empty()) << "model " << k;
    ASSERT_TRUE(fit.usable) << "model " << k << ": " << fit.message;
    for (std::size_t b = 0; b < tests.size(); ++b) {
      const double nf = materials::cycles_to_stiffness_ratio(mc, truth, tests[b], 0.5);
      EXPECT_NEAR(fit.beams[b].fitted_cycles_to_half_stiffness / nf, 1.0, 0.05) << "model " << k << " beam " << b;
    }
  }
}

}  // namespace
}  // namespace irme::identify
