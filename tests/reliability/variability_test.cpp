// The variability block reader (strict) and the sampling of realisations against closed forms.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/reliability/random.hpp"
#include "irme/reliability/variability.hpp"

namespace rl = irme::reliability;
using nlohmann::json;

namespace {
const std::vector<std::string> kNames = {"AC", "base", "subgrade"};

std::string error_of(const json& block) {
  try {
    rl::read_variability(block, "/variability", kNames);
  } catch (const irme::InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Variability, ReadsTheBlock) {
  const auto v = rl::read_variability(
      json::parse(R"({"realisations": 40, "seed": 77, "shift_factor_sdf": 1.2,
                      "layers": {"AC": {"thickness_cov": 0.08, "modulus_sdf": 1.3}, "subgrade": {"modulus_sdf": 1.5}}})"),
      "/variability", kNames);
  EXPECT_EQ(v.realisations, 40);
  EXPECT_EQ(v.seed, 77u);
  EXPECT_EQ(v.shift_factor_sdf, 1.2);
  ASSERT_EQ(v.layers.size(), 3u);
  EXPECT_EQ(v.layers[0].thickness_cov, 0.08);
  EXPECT_EQ(v.layers[0].modulus_sdf, 1.3);
  EXPECT_EQ(v.layers[1].thickness_cov, 0.0);
  EXPECT_EQ(v.layers[1].modulus_sdf, 1.0);
  EXPECT_EQ(v.layers[2].modulus_sdf, 1.5);
  const auto d = rl::read_variability(json::object(), "/variability", kNames);
  EXPECT_EQ(d.realisations, 60);
  EXPECT_EQ(d.seed, 1u);
}

TEST(Variability, BadValuesNameTheField) {
  EXPECT_NE(error_of(json::parse(R"({"realisation": 3})")).find("unknown key 'realisation'"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"realisations": -1})")).find("/variability/realisations"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"realisations": 2.5})")).find("/variability/realisations"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"seed": -4})")).find("/variability/seed"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"layers": {"AC": {"thickness_cov": -0.1}}})")).find("/variability/layers/AC/thickness_cov: must be between 0 and 1"),
            std::string::npos);
  // Spreads beyond a CoV of 1 or an Sdf of 10 (1e300 made an infinite thickness, whose sublayers a
  // design run counted without end).
  EXPECT_NE(error_of(json::parse(R"({"layers": {"AC": {"thickness_cov": 1e300}}})"))
                .find("/variability/layers/AC/thickness_cov: must be between 0 and 1 (a coefficient of variation, 0.08 = 8 %), got 1e+300"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"layers": {"AC": {"modulus_sdf": 11}}})")).find("/variability/layers/AC/modulus_sdf: must be between 1 and 10"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"shift_factor_sdf": 1e9})")).find("/variability/shift_factor_sdf: must be between 1 and 10"),
            std::string::npos);
  EXPECT_EQ(error_of(json::parse(R"({"shift_factor_sdf": 10, "layers": {"AC": {"thickness_cov": 1, "modulus_sdf": 10}}})")), "");
  EXPECT_NE(error_of(json::parse(R"({"layers": {"AC": {"modulus_sdf": 0.9}}})")).find("/variability/layers/AC/modulus_sdf"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"layers": {"ACC": {"modulus_sdf": 1.1}}})")).find("no layer named \"ACC\""), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"layers": {"subgrade": {"thickness_cov": 0.1}}})")).find("half-space"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"layers": {"AC": {"cov": 0.1}}})")).find("unknown key 'cov'"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"shift_factor_sdf": "big"})")).find("/variability/shift_factor_sdf"), std::string::npos);
}

// The block's rules for realisations and seed are also those of the command line's text
// (--realisations, --seed) and of a batch manifest's column: --seed -1 used to wrap to 2^64 - 1.
TEST(Variability, CommandLineTextFollowsTheBlocksRules) {
  EXPECT_EQ(rl::realisations_from_text("60", "--realisations"), 60);
  EXPECT_EQ(rl::realisations_from_text("0", "--realisations"), 0);
  EXPECT_EQ(rl::realisations_from_text("10000000", "--realisations"), 10000000);
  EXPECT_EQ(rl::seed_from_text("0", "--seed"), 0u);
  EXPECT_EQ(rl::seed_from_text("18446744073709551615", "--seed"), 18446744073709551615u);
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const irme::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const char* bad : {"-1", "18446744073709551616", "1e23", "99999999999999999999999", "1.5"})
    EXPECT_EQ(message([&] { rl::seed_from_text(bad, "--seed"); }),
              std::string("--seed: expected a whole number 0 .. 18446744073709551615, got ") + bad);
  EXPECT_EQ(message([&] { rl::seed_from_text("seven", "--seed"); }),
            "--seed: expected a whole number 0 .. 18446744073709551615, got \"seven\"");
  EXPECT_EQ(message([&] { rl::realisations_from_text("20000000", "--realisations"); }),
            "--realisations: must be 0 (deterministic) or a positive number up to 10000000, got 20000000");
  EXPECT_EQ(message([&] { rl::realisations_from_text("-1", "--realisations"); }),
            "--realisations: must be 0 (deterministic) or a positive number up to 10000000, got -1");
  EXPECT_EQ(message([&] { rl::realisations_from_text("1e400", "--realisations"); }).rfind("--realisations: ", 0), 0u);
  // The block itself says the same about the same values.
  EXPECT_EQ(error_of(json::parse(R"({"seed": -1})")), "/variability/seed: expected a whole number 0 .. 18446744073709551615, got -1");
  EXPECT_EQ(error_of(json::parse(R"({"realisations": 20000000})")),
            "/variability/realisations: must be 0 (deterministic) or a positive number up to 10000000, got 20000000");
}

// Thickness: N(μ, (CoV·μ)²) truncated to a layer's range [1 mm, 100 m] (the upper end is 1000 σ
// away here). With CoV = 0.5 the truncation at α = (1 mm − μ)/σ ≈ −2 is visible:
// mean = μ + σ·φ(α)/(1 − Φ(α)), var = σ²[1 + αφ(α)/(1 − Φ(α)) − (φ(α)/(1 − Φ(α)))²].
TEST(Variability, ThicknessIsATruncatedNormal) {
  for (double cov : {0.1, 0.5, 1.0}) {
    rl::Variability v;
    v.layers = {{cov, 1.0}, {0.0, 1.0}, {0.0, 1.0}};
    const double mu = 0.1, sd = cov * mu, a = (1e-3 - mu) / sd;
    const double phi = std::exp(-0.5 * a * a) / std::sqrt(2 * std::numbers::pi), Z = 1.0 - rl::normal_cdf(a);
    const double mean = mu + sd * phi / Z, var = sd * sd * (1 + a * phi / Z - (phi / Z) * (phi / Z));
    const int n = 40000;
    double s = 0, s2 = 0, lo = 1;
    for (int i = 0; i < n; ++i) {
      const auto smp = rl::sample_realisation(v, {mu, 0.2, INFINITY}, 11, i);
      const double h = smp.thickness_m[0];
      s += h, s2 += h * h, lo = std::min(lo, h);
      ASSERT_EQ(smp.thickness_m[1], 0.2);
      ASSERT_TRUE(std::isinf(smp.thickness_m[2]));
      ASSERT_EQ(smp.modulus_factor[0], 1.0);
    }
    const double m = s / n, vr = s2 / n - m * m;
    EXPECT_GE(lo, 1e-3);
    EXPECT_NEAR(m, mean, 5 * std::sqrt(var / n)) << cov;
    EXPECT_NEAR(vr, var, 5 * var * std::sqrt(2.0 / n) * (cov >= 1.0 ? 1.5 : 1.0)) << cov;
  }
}

// Modulus: log10(factor) ~ N(0, log10(Sdf)²): median 1, and the share within [1/Sdf, Sdf] is
// Φ(1) − Φ(−1) = 0.6827.
TEST(Variability, ModulusFactorIsLognormalWithLog10SdOfLog10Sdf) {
  rl::Variability v;
  v.layers = {{0.0, 1.0}, {0.0, 1.4}, {0.0, 1.0}};
  v.shift_factor_sdf = 2.0;
  const int n = 40000;
  double s = 0, s2 = 0, sp = 0, sp2 = 0;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const auto smp = rl::sample_realisation(v, {0.1, 0.2, INFINITY}, 5, i);
    const double l = std::log10(smp.modulus_factor[1]), lp = std::log10(smp.shift_factor_factor);
    s += l, s2 += l * l, sp += lp, sp2 += lp * lp;
    inside += (smp.modulus_factor[1] >= 1 / 1.4 && smp.modulus_factor[1] <= 1.4) ? 1 : 0;
    ASSERT_EQ(smp.modulus_factor[0], 1.0);
  }
  const double sd = std::log10(1.4), sdp = std::log10(2.0);
  EXPECT_NEAR(s / n, 0.0, 5 * sd / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(s2 / n), sd, 5 * sd / std::sqrt(2.0 * n));
  EXPECT_NEAR(sp / n, 0.0, 5 * sdp / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sp2 / n), sdp, 5 * sdp / std::sqrt(2.0 * n));
  EXPECT_NEAR(double(inside) / n, 0.682689492137, 5 * std::sqrt(0.68 * 0.32 / n));
}

TEST(Variability, EachParameterHasItsOwnStream) {
  rl::Variability v;
  v.layers = {{0.1, 1.3}, {0.1, 1.0}, {0.0, 1.2}};
  const auto a = rl::sample_realisation(v, {0.1, 0.2, INFINITY}, 3, 17);
  EXPECT_EQ(a.thickness_m, rl::sample_realisation(v, {0.1, 0.2, INFINITY}, 3, 17).thickness_m);  // reproducible
  // Switching other parameters on or off leaves a parameter's draws unchanged.
  rl::Variability w = v;
  w.layers[0].modulus_sdf = 1.0;
  w.shift_factor_sdf = 1.5;
  const auto b = rl::sample_realisation(w, {0.1, 0.2, INFINITY}, 3, 17);
  EXPECT_EQ(a.thickness_m[0], b.thickness_m[0]);
  EXPECT_EQ(a.thickness_m[1], b.thickness_m[1]);
  EXPECT_EQ(a.modulus_factor[2], b.modulus_factor[2]);
  EXPECT_NE(a.thickness_m[0], rl::sample_realisation(v, {0.1, 0.2, INFINITY}, 4, 17).thickness_m[0]);  // seed
  EXPECT_NE(a.thickness_m[0], rl::sample_realisation(v, {0.1, 0.2, INFINITY}, 3, 18).thickness_m[0]);  // index
}
