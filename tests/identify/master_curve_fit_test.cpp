// Master-curve identification: against the known truth of the shared synthetic sweeps, an
// independent optimiser (Nelder–Mead, no Ceres, no derivatives), first-order optimality by
// finite differences, a C++-generated round trip and the real TFHRC binder sweep.
#include "irme/identify/master_curve_fit.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/core/error.hpp"

namespace irme::identify {
namespace {

const std::string kLab = std::string(IRME_TEST_DATA_DIR) + "/lab/";

materials::MasterCurve truth_of(const std::string& set) {
  std::ifstream in(kLab + set + "/parameters.json");
  const auto j = nlohmann::json::parse(in)["master_curve"];
  materials::MasterCurve c;
  c.delta = j["delta"];
  c.alpha = j["alpha"];
  c.beta = j["beta"];
  c.gamma = j["gamma"];
  c.aT = j["aT"];
  c.A = j["A"];
  c.VTS = j["VTS"];
  c.reference_temperature_C = j["reference_temperature_C"];
  return c;
}

materials::MasterCurve with_params(materials::MasterCurve c, const std::vector<double>& p) {
  c.delta = p[0];
  c.alpha = p[1];
  c.beta = p[2];
  c.gamma = p[3];
  c.aT = p[4];
  return c;
}
std::vector<double> params_of(const materials::MasterCurve& c) { return {c.delta, c.alpha, c.beta, c.gamma, c.aT}; }

// Plain Nelder–Mead on the SSR (independent of Ceres and of derivatives).
std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                                int iterations) {
  const std::size_t n = x0.size();
  std::vector<std::vector<double>> s(n + 1, x0);
  for (std::size_t i = 0; i < n; ++i) s[i + 1][i] += 0.05 * std::max(std::abs(x0[i]), 0.2);
  std::vector<double> fv(n + 1);
  for (std::size_t i = 0; i <= n; ++i) fv[i] = f(s[i]);
  for (int it = 0; it < iterations; ++it) {
    std::vector<std::size_t> idx(n + 1);
    for (std::size_t i = 0; i <= n; ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return fv[a] < fv[b]; });
    auto s2 = s;
    auto f2 = fv;
    for (std::size_t i = 0; i <= n; ++i) {
      s[i] = s2[idx[i]];
      fv[i] = f2[idx[i]];
    }
    std::vector<double> c(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < n; ++k) c[k] += s[i][k] / n;
    auto along = [&](double t) {
      std::vector<double> x(n);
      for (std::size_t k = 0; k < n; ++k) x[k] = c[k] + t * (s[n][k] - c[k]);
      return x;
    };
    auto xr = along(-1.0);
    double fr = f(xr);
    if (fr < fv[0]) {
      auto xe = along(-2.0);
      double fe = f(xe);
      if (fe < fr) {
        s[n] = xe, fv[n] = fe;
      } else {
        s[n] = xr, fv[n] = fr;
      }
    } else if (fr < fv[n - 1]) {
      s[n] = xr, fv[n] = fr;
    } else {
      auto xc = along(0.5);
      double fc = f(xc);
      if (fc < fv[n]) {
        s[n] = xc, fv[n] = fc;
      } else {
        for (std::size_t i = 1; i <= n; ++i) {
          for (std::size_t k = 0; k < n; ++k) s[i][k] = s[0][k] + 0.5 * (s[i][k] - s[0][k]);
          fv[i] = f(s[i]);
        }
      }
    }
  }
  return s[std::min_element(fv.begin(), fv.end()) - fv.begin()];
}

// Largest relative modulus difference between two curves over the tested range: every test
// temperature, 40 log-spaced frequencies between the lowest and highest tested.
double max_relative_difference(const materials::MasterCurve& a, const materials::MasterCurve& b,
                               const FrequencySweep& sweep) {
  const double fmin = *std::min_element(sweep.frequency_Hz.begin(), sweep.frequency_Hz.end());
  const double fmax = *std::max_element(sweep.frequency_Hz.begin(), sweep.frequency_Hz.end());
  std::vector<double> temps = sweep.temperature_C;
  std::sort(temps.begin(), temps.end());
  temps.erase(std::unique(temps.begin(), temps.end()), temps.end());
  double worst = 0;
  for (double T : temps) {
    for (int k = 0; k <= 40; ++k) {
      const double f = fmin * std::pow(fmax / fmin, k / 40.0);
      const double ea = a.modulus_at_frequency_MPa(T, f), eb = b.modulus_at_frequency_MPa(T, f);
      worst = std::max(worst, std::abs(ea / eb - 1.0));
    }
  }
  return worst;
}

class SharedSweep : public ::testing::TestWithParam<std::string> {};

TEST_P(SharedSweep, FitIsTheOptimumAndReproducesTheTruth) {
  const auto sweep = read_frequency_sweep(kLab + GetParam() + "/frequency_sweep.csv");
  ASSERT_EQ(sweep.size(), 33u);
  const auto fit = fit_master_curve(sweep);
  ASSERT_TRUE(fit.usable) << fit.message;
  EXPECT_EQ(fit.termination, "CONVERGENCE");
  const auto truth = truth_of(GetParam());

  // Reproduces the true moduli within 3 % over the tested range.
  EXPECT_LT(max_relative_difference(fit.curve, truth, sweep), 0.03);

  // Residual scatter matches the 3 % lognormal noise (sd 0.013 in log10).
  EXPECT_NEAR(fit.statistics.rmse, 0.03 / std::log(10.0), 0.006);
  EXPECT_GT(fit.statistics.r2, 0.99);
  ASSERT_TRUE(fit.statistics.covariance_available);
  for (const auto& p : fit.statistics.parameters) {
    EXPECT_FALSE(p.at_bound) << p.name;
    EXPECT_GT(p.standard_error, 0.0) << p.name;
  }
  // Truth within 4 standard errors of each estimate (the errors are meaningful).
  const auto tp = params_of(truth);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& p = fit.statistics.parameters[i];
    EXPECT_LT(std::abs(p.value - tp[i]), 4.0 * p.standard_error) << p.name;
  }

  // First-order optimality: central-difference gradient of the SSR ~ 0 (relative to the
  // gradient scale at the truth, which is not an optimum of the noisy data).
  auto ssr = [&](const std::vector<double>& p) { return master_curve_ssr(with_params(fit.curve, p), sweep); };
  const auto x = params_of(fit.curve);
  EXPECT_NEAR(ssr(x), fit.statistics.ssr, 1e-12);
  for (std::size_t i = 0; i < 5; ++i) {
    auto xp = x, xm = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    xp[i] += h;
    xm[i] -= h;
    const double g = (ssr(xp) - ssr(xm)) / (2 * h);
    // ||g|| small compared with SSR/parameter scale.
    EXPECT_LT(std::abs(g), 1e-5) << "gradient component " << i;
  }

  // Independent optimiser from other starts (the truth and a perturbed guess): no better
  // optimum, and the same moduli within 0.5 %.
  for (const auto& start : {tp, std::vector<double>{tp[0] + 0.2, tp[1] - 0.3, tp[2] + 0.5, tp[3] * 0.8, tp[4] * 1.2}}) {
    auto xn = nelder_mead(ssr, start, 4000);
    EXPECT_GE(ssr(xn), fit.statistics.ssr * (1 - 1e-6));
    EXPECT_LT(max_relative_difference(with_params(fit.curve, xn), fit.curve, sweep), 0.005);
  }
}

INSTANTIATE_TEST_SUITE_P(Lab, SharedSweep, ::testing::Values("top-lift", "bottom-lift"));

// Standard normal deviates by Box–Muller from a fixed-seed mt19937 (portable across standard
// libraries, unlike std::normal_distribution).
struct Normal {
  std::mt19937 engine;
  explicit Normal(unsigned seed) : engine(seed) {}
  double operator()() {
    const double u1 = (engine() + 1.0) / 4294967297.0, u2 = (engine() + 1.0) / 4294967297.0;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }
};

FrequencySweep synthetic_sweep(const materials::MasterCurve& c, const std::vector<double>& temps,
                               const std::vector<double>& freqs, double log_sd, unsigned seed) {
  Normal z(seed);
  FrequencySweep s;
  s.source = "synthetic";
  for (double T : temps) {
    for (double f : freqs) {
      s.temperature_C.push_back(T);
      s.frequency_Hz.push_back(f);
      s.modulus_MPa.push_back(c.modulus_at_frequency_MPa(T, f) * std::exp(log_sd * z()));
      s.specimen.push_back("S");
      s.location.push_back("synthetic");
    }
  }
  return s;
}

TEST(MasterCurveFit, RoundTripOtherMixMoreTemperaturesMoreNoise) {
  materials::MasterCurve truth;
  truth.delta = 1.6;
  truth.alpha = 2.7;
  truth.beta = -1.2;
  truth.gamma = 0.55;
  truth.aT = 1.1;
  truth.A = 10.98;    // an MEPDG PG 64-22 binder (Rankine 10.98 converted below)
  truth.VTS = -3.68;
  truth.A += truth.VTS * std::log10(9.0 / 5.0);
  truth.reference_temperature_C = 21.1;
  truth.loading_time = materials::LoadingTimeConvention::inverse_frequency;
  const auto sweep = synthetic_sweep(truth, {-10, 4.4, 21.1, 37.8, 54.4}, {25, 10, 5, 1, 0.5, 0.1}, 0.06, 20261212);

  MasterCurveFitOptions o;
  o.A = truth.A;
  o.VTS = truth.VTS;
  o.reference_temperature_C = 21.1;
  o.loading_time = materials::LoadingTimeConvention::inverse_frequency;
  const auto fit = fit_master_curve(sweep, o);
  ASSERT_TRUE(fit.usable) << fit.message;
  EXPECT_LT(max_relative_difference(fit.curve, truth, sweep), 0.05);
  const auto tp = params_of(truth);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& p = fit.statistics.parameters[i];
    EXPECT_LT(std::abs(p.value - tp[i]), 4.0 * p.standard_error) << p.name << " " << p.value << " vs " << tp[i];
  }
  EXPECT_NEAR(fit.statistics.rmse, 0.06 / std::log(10.0), 0.01);
}

TEST(MasterCurveFit, NoiseFreeDataRecoverParametersExactly) {
  auto truth = truth_of("bottom-lift");
  const auto sweep = synthetic_sweep(truth, {10, 20, 30}, {15, 10, 5, 2, 1, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01}, 0.0, 1);
  const auto fit = fit_master_curve(sweep);
  ASSERT_TRUE(fit.usable);
  const auto tp = params_of(truth);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(fit.statistics.parameters[i].value, tp[i], 1e-5 * std::max(1.0, std::abs(tp[i])));
  EXPECT_LT(fit.statistics.rmse, 1e-8);
}

TEST(MasterCurveFit, RealBinderSweepConverges) {
  LabCsvOptions lab;
  lab.columns = {{"modulus_Pa", "G_star_Pa"}};
  lab.where = {{"lane", "Lane 1"}, {"condition", "recovered 0-Month, No Laboratory Aging"}};
  const auto sweep = read_frequency_sweep(kLab + "binder-sweep-tfhrc/tfhrc_ptf_binder_frequency_sweep.csv", lab);
  ASSERT_EQ(sweep.size(), 403u);
  EXPECT_NEAR(sweep.frequency_Hz[0], 0.1 / (2 * std::numbers::pi), 1e-12);
  EXPECT_NEAR(sweep.modulus_MPa[0], 5.41, 1e-9);
  const auto fit = fit_master_curve(sweep);
  ASSERT_TRUE(fit.usable) << fit.message;
  EXPECT_GT(fit.statistics.r2, 0.99);
  EXPECT_LT(fit.statistics.rmse, 0.1);
  EXPECT_TRUE(fit.statistics.covariance_available);
}

TEST(MasterCurveFit, RejectsTooFewPointsAndOneTemperature) {
  auto truth = truth_of("top-lift");
  auto few = synthetic_sweep(truth, {10, 20}, {10, 1, 0.1}, 0.0, 1);
  few.temperature_C.pop_back();
  few.frequency_Hz.pop_back();
  few.modulus_MPa.pop_back();
  EXPECT_THROW(fit_master_curve(few), InputError);
  auto one = synthetic_sweep(truth, {20}, {15, 10, 5, 2, 1, 0.5, 0.2, 0.1}, 0.0, 1);
  try {
    fit_master_curve(one);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one temperature"), std::string::npos) << e.what();
  }
  MasterCurveFitOptions bad;
  bad.VTS = 1.0;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(MasterCurveFit, IterationLimitIsReportedNotThrown) {
  const auto sweep = read_frequency_sweep(kLab + "top-lift/frequency_sweep.csv");
  MasterCurveFitOptions o;
  o.max_iterations = 1;
  const auto fit = fit_master_curve(sweep, o);
  EXPECT_FALSE(fit.usable);
  EXPECT_EQ(fit.termination, "NO_CONVERGENCE");
  EXPECT_FALSE(fit.message.empty());
}

}  // namespace
}  // namespace irme::identify

namespace irme::identify {
namespace {

// Robustness of the starts and bounds: 24 random mixes (parameters over the range seen in
// practice, 3–5 temperatures, 4 % noise, fixed seed) must all converge to the least-squares
// optimum (checked by the Nelder–Mead cross-check) and reproduce their true moduli.
TEST(MasterCurveFit, RandomMixesAllConverge) {
  std::mt19937 engine(77);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); };
  const std::vector<std::vector<double>> temperature_sets = {
      {10, 20, 30}, {4.4, 21.1, 37.8}, {-10, 4.4, 21.1, 37.8, 54.4}, {5, 15, 25, 35}};
  for (int k = 0; k < 24; ++k) {
    materials::MasterCurve truth;
    truth.delta = uniform(0.5, 2.5);
    truth.alpha = uniform(1.5, 3.0);
    truth.beta = uniform(-1.5, 0.5);
    truth.gamma = uniform(0.35, 1.0);
    truth.aT = uniform(0.8, 1.6);
    truth.A = 9.6307;
    truth.VTS = -3.5047;
    const auto& temps = temperature_sets[k % temperature_sets.size()];
    const auto sweep = synthetic_sweep(truth, temps, {25, 10, 5, 2, 1, 0.5, 0.2, 0.1}, 0.04, 1000 + k);
    const auto fit = fit_master_curve(sweep);
    ASSERT_TRUE(fit.usable) << "mix " << k << ": " << fit.message;
    // 4 % noise on 24–40 points: the optimum's worst modulus error over the whole tested range
    // (its edges included) is a few percent.
    EXPECT_LT(max_relative_difference(fit.curve, truth, sweep), 0.08) << "mix " << k;
    auto ssr = [&](const std::vector<double>& p) { return master_curve_ssr(with_params(fit.curve, p), sweep); };
    const auto xn = nelder_mead(ssr, params_of(truth), 3000);
    EXPECT_GE(ssr(xn), fit.statistics.ssr * (1 - 1e-6)) << "mix " << k;
  }
}

}  // namespace
}  // namespace irme::identify
