// Rutting laws: MEPDG asphalt and Tseng–Lytton unbound rutting against their closed forms (the
// spec's equations written out in inches, °F and psi with literal constants), block-splitting
// invariance of the strain-hardening updates, strain hardening under changing conditions against
// a Runge–Kutta integration of each law's rate form, the subgrade depth integral against
// quadrature, the sublayer scheme, and the readers and shipped constants files.
#include "irme/materials/rutting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "irme/core/error.hpp"

namespace irme::materials {
namespace {

using nlohmann::json;

json parse(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}
std::filesystem::path model_file(const std::string& name) {
  return std::filesystem::path(IRME_SOURCE_DIR) / "data" / "models" / name;
}

// ---- asphalt ---------------------------------------------------------------------------------

// ε_p/ε_r of the spec with 2008 constants, inches and °F (design-mode.md §6).
double spec_asphalt_ratio(double D_in, double h_in, double T_F, double N) {
  const double C1 = -0.1039 * h_in * h_in + 2.4868 * h_in - 17.342;
  const double C2 = 0.0172 * h_in * h_in - 1.7331 * h_in + 27.428;
  const double kz = (C1 + C2 * D_in) * std::pow(0.328196, D_in);
  return kz * std::pow(10.0, -3.35412) * std::pow(T_F, 1.5606) * std::pow(N, 0.4791);
}

TEST(MepdgAsphaltRutting, KzMatchesTheSpecAndIsClampedNearTheSurface) {
  const AsphaltRuttingConstants c;
  const double h = 0.2;  // 7.87 in
  const double h_in = h / 0.0254;
  const double C1 = -0.1039 * h_in * h_in + 2.4868 * h_in - 17.342;
  const double C2 = 0.0172 * h_in * h_in - 1.7331 * h_in + 27.428;
  for (double D : {0.02, 0.05, 0.1, 0.19}) {
    const double D_in = D / 0.0254;
    EXPECT_NEAR(mepdg_kz(D, h, c), (C1 + C2 * D_in) * std::pow(0.328196, D_in), 1e-12);
  }
  // The zero crossing D0 = −C1/C2 (a fraction of an inch): negative above it, clamped to 0.
  const double D0 = -C1 / C2 * 0.0254;
  ASSERT_GT(D0, 0.0);
  EXPECT_LT(D0, 0.0254);
  EXPECT_LT(mepdg_kz_unclamped(0.5 * D0, h, c), 0.0);
  EXPECT_EQ(mepdg_kz(0.5 * D0, h, c), 0.0);
  EXPECT_GT(mepdg_kz(1.5 * D0, h, c), 0.0);
}

TEST(MepdgAsphaltRutting, ConstantConditionsEqualTheClosedForm) {
  const AsphaltRuttingModel m;
  const double h = 0.15, D = 0.04, eps_r = 150e-6, T_C = 35.0;
  const double kz = mepdg_kz(D, h, m.constants);
  for (double N : {1.0, 1e3, 1e6, 3.7e7}) {
    const double expected = eps_r * spec_asphalt_ratio(D / 0.0254, h / 0.0254, 1.8 * T_C + 32.0, N);
    EXPECT_NEAR(mepdg_asphalt_plastic_strain(m, kz, eps_r, T_C, N), expected, 1e-12 * expected);
    // One strain-hardening block from zero is the closed form too.
    EXPECT_NEAR(mepdg_asphalt_plastic_strain_after(m, kz, eps_r, T_C, 0.0, N), expected, 1e-12 * expected);
  }
}

TEST(MepdgAsphaltRutting, SplittingABlockChangesNothing) {
  AsphaltRuttingModel m;
  m.beta_r1 = 0.8;
  m.beta_r2 = 1.1;
  m.beta_r3 = 0.9;
  const double kz = mepdg_kz(0.03, 0.12, m.constants);
  const double eps = 2e-4, T = 40.0, total = 2.5e6;
  const double once = mepdg_asphalt_plastic_strain_after(m, kz, eps, T, 1e-4, total);
  double split = 1e-4;
  for (double part : {0.1, 0.25, 0.05, 0.3, 0.3})
    split = mepdg_asphalt_plastic_strain_after(m, kz, eps, T, split, part * total);
  EXPECT_NEAR(split, once, 1e-13 * once);
  // Equivalent repetitions invert the closed form.
  const double ep = mepdg_asphalt_plastic_strain(m, kz, eps, T, 12345.0);
  EXPECT_NEAR(mepdg_asphalt_equivalent_repetitions(m, kz, eps, T, ep), 12345.0, 1e-8);
}

// RK4 on an arbitrary grid of N.
double rk4(const std::function<double(double, double)>& f, double y, double N0, double N1, int steps, bool geometric) {
  const double r = geometric ? std::pow(N1 / N0, 1.0 / steps) : 0.0;
  double N = N0;
  for (int i = 0; i < steps; ++i) {
    const double Nn = geometric ? (i + 1 == steps ? N1 : N * r) : N0 + (N1 - N0) * (i + 1) / steps;
    const double h = Nn - N;
    const double k1 = f(N, y), k2 = f(N + h / 2, y + h / 2 * k1), k3 = f(N + h / 2, y + h / 2 * k2),
                 k4 = f(Nn, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    N = Nn;
  }
  return y;
}

TEST(MepdgAsphaltRutting, StrainHardeningUnderChangingConditionsMatchesTheRateForm) {
  // Rate form of ε_p = a·N^k at fixed a: dε/dN = k·a^(1/k)·ε^(1 − 1/k) (depends on the state, not on
  // N: that is strain hardening). Blocks of different temperature and strain, integrated by RK4.
  const AsphaltRuttingModel m;
  const double kz = mepdg_kz(0.05, 0.15, m.constants);
  const double k = mepdg_asphalt_exponent(m);
  struct Block {
    double T, eps, N;
  };
  const std::vector<Block> blocks{{30, 1.5e-4, 2e5}, {45, 1.0e-4, 5e4}, {15, 2.5e-4, 1e6}, {38, 1.2e-4, 3e5}};
  double hardening = 0.0, reference = 0.0;
  bool first = true;
  for (const Block& b : blocks) {
    hardening = mepdg_asphalt_plastic_strain_after(m, kz, b.eps, b.T, hardening, b.N);
    const double a = mepdg_asphalt_coefficient(m, kz, b.eps, b.T);
    const auto rate = [&](double, double e) { return k * std::pow(a, 1.0 / k) * std::pow(e, 1.0 - 1.0 / k); };
    if (first) {
      // Start the ODE after one load (the rate is singular at ε = 0); the rest by RK4.
      reference = a;
      reference = rk4(rate, reference, 1.0, b.N, 4000, true);
      first = false;
    } else {
      reference = rk4(rate, reference, 0.0, b.N, 4000, false);
    }
  }
  EXPECT_NEAR(hardening, reference, 1e-9 * reference);
}

TEST(AsphaltSublayers, FollowTheSchemeAndTheLayerBoundaries) {
  const std::vector<double> layers{0.1, 0.078};
  const auto subs = asphalt_sublayers(layers);
  const std::vector<double> tops{0.0, 0.0125, 0.025, 0.05, 0.075, 0.1, 0.125};
  ASSERT_EQ(subs.size(), tops.size());
  double total = 0.0;
  for (std::size_t i = 0; i < subs.size(); ++i) {
    EXPECT_NEAR(subs[i].top_m, tops[i], 1e-15);
    EXPECT_GE(subs[i].thickness_m, kMinimumSublayerThickness_m);
    EXPECT_EQ(subs[i].layer, subs[i].top_m < 0.1 - 1e-12 ? 0u : 1u);
    total += subs[i].thickness_m;
  }
  EXPECT_NEAR(total, 0.178, 1e-15);
  EXPECT_NEAR(subs.back().thickness_m, 0.053, 1e-15);  // the 3 mm remainder merged upwards
  // A thin top layer is one sublayer.
  const std::vector<double> thin{0.004, 0.1};
  EXPECT_NEAR(asphalt_sublayers(thin).front().thickness_m, 0.004, 1e-15);
}

// ---- Tseng–Lytton ----------------------------------------------------------------------------

TEST(TsengLytton, CoefficientsMatchTheSpec) {
  const TsengLyttonConstants c;
  for (double Mr_MPa : {40.0, 100.0, 250.0}) {
    for (double gwt_m : {1.0, 3.0, 10.0}) {
      const double Mr_psi = Mr_MPa * 1e6 / 6894.757293168361, gwt_ft = gwt_m / 0.3048;
      const double Wc = 51.712 * std::pow(std::pow(Mr_psi / 2555.0, 1.0 / 0.64), -0.3586 * std::pow(gwt_ft, 0.1192));
      EXPECT_NEAR(tseng_lytton_water_content_percent(c, Mr_MPa * 1e6, gwt_m), Wc, 1e-12 * Wc);
      const double beta = std::pow(10.0, -0.61119 - 0.017638 * Wc);
      const double rho = 1e9 * std::pow(std::log(0.15 / 20.0) / (1.0 - std::pow(1e9, beta)), 1.0 / beta);
      const double ratio = (std::exp(std::pow(rho, beta)) * 0.15 + std::exp(std::pow(rho / 1e9, beta)) * 20.0) / 2.0;
      const TsengLyttonCoefficients k = tseng_lytton_coefficients(c, Wc);
      EXPECT_NEAR(k.beta, beta, 1e-14 * beta);
      EXPECT_NEAR(k.rho, rho, 1e-10 * rho);
      EXPECT_NEAR(k.eps0_over_epsr, ratio, 1e-10 * ratio);
    }
  }
  // Wetter soils (shallower groundwater, lower modulus) are wetter.
  EXPECT_GT(tseng_lytton_water_content_percent(c, 40e6, 1.0), tseng_lytton_water_content_percent(c, 250e6, 1.0));
}

// The law is evaluated for water contents in (0, 80] %: there its coefficients are finite (ρ
// ≈ 1e149 at 80 %); beyond, ρ overflows at about 96 % and the rut would silently stop. Outside
// the range, directly or estimated from a soft modulus, it is a domain_error giving the value
// (and the modulus and depth of the estimate); the reader refuses such a given water content
// (RuttingReaders.ReadAndRefuse).
TEST(TsengLytton, WaterContentOutsideTheLawsRangeIsRefused) {
  const TsengLyttonConstants c;
  const TsengLyttonCoefficients at80 = tseng_lytton_coefficients(c, kTsengLyttonMaxWaterContentPercent);
  EXPECT_TRUE(std::isfinite(at80.rho) && std::isfinite(at80.eps0_over_epsr));
  EXPECT_GT(at80.rho, 1e140);
  const double beta97 = std::pow(10.0, -0.61119 - 0.017638 * 97.0);
  EXPECT_FALSE(std::isfinite(1e9 * std::pow(std::log(0.15 / 20.0) / (1.0 - std::pow(1e9, beta97)), 1.0 / beta97)));
  for (double Wc : {0.0, -5.0, 80.5, 97.0, std::nan("")}) EXPECT_THROW(tseng_lytton_coefficients(c, Wc), std::domain_error) << Wc;
  UnboundRuttingModel m;
  m.groundwater_depth_m = 3.0;
  ASSERT_GT(tseng_lytton_water_content_percent(c, 1e6, 3.0), 100.0);
  try {
    tseng_lytton_coefficients(m, 1e6);
    ADD_FAILURE() << "no error";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("modulus 1 MPa and the groundwater depth 3 m"), std::string::npos) << e.what();
  }
}

TEST(TsengLytton, TendsToTheAsymptoteAsNGrows) {
  UnboundRuttingModel m;
  m.groundwater_depth_m = 3.0;
  const TsengLyttonCoefficients k = tseng_lytton_coefficients(m, 200e6);
  const double eps = 400e-6, h = 0.3;
  const double limit = 1.673 * eps * h * k.eps0_over_epsr;
  EXPECT_NEAR(granular_rut_asymptote_m(m, k, eps, h), limit, 1e-15 * limit);
  const double far = tseng_lytton_rut_m(limit, k, 1e40);
  EXPECT_NEAR(far, limit, 1e-6 * limit);
  EXPECT_LT(tseng_lytton_rut_m(limit, k, 1e6), far);
  // By strain hardening in blocks too.
  double rut = 0.0;
  for (int i = 0; i < 60; ++i) rut = tseng_lytton_rut_after(limit, k, rut, std::pow(10.0, i * 0.7));
  EXPECT_NEAR(rut, limit, 1e-6 * limit);
  EXPECT_LE(rut, limit);
}

TEST(TsengLytton, SplittingABlockChangesNothing) {
  UnboundRuttingModel m;
  m.kind = UnboundRutKind::subgrade;
  m.water_content_percent = 18.0;
  const TsengLyttonCoefficients k = tseng_lytton_coefficients(m, 60e6);
  const double inf = subgrade_rut_asymptote_m(m, k, 300e-6, 200e-6);
  const double start = 0.2 * inf, total = 4e6;
  const double once = tseng_lytton_rut_after(inf, k, start, total);
  double split = start;
  for (double part : {0.5, 0.125, 0.125, 0.25}) split = tseng_lytton_rut_after(inf, k, split, part * total);
  EXPECT_NEAR(split, once, 1e-12 * once);
  EXPECT_NEAR(tseng_lytton_rut_after(inf, k, 0.0, total), tseng_lytton_rut_m(inf, k, total), 1e-15 * inf);
  EXPECT_NEAR(tseng_lytton_equivalent_repetitions(inf, k, tseng_lytton_rut_m(inf, k, 777.0)), 777.0, 1e-7);
}

TEST(TsengLytton, StrainHardeningUnderChangingConditionsMatchesTheRateForm) {
  // Rate form at fixed conditions: with L = ln(δ∞/δ) = (ρ/N)^β, dδ/dN = β·δ·L^(1+1/β)/ρ.
  UnboundRuttingModel m;
  m.groundwater_depth_m = 2.0;
  struct Block {
    double modulus_Pa, strain, N;
  };
  const std::vector<Block> blocks{
      {150e6, 300e-6, 1e5}, {90e6, 500e-6, 4e5}, {220e6, 250e-6, 2e6}, {120e6, 450e-6, 5e5}};
  const double h = 0.25;
  double hardening = 0.0, reference = 0.0;
  bool first = true;
  for (const Block& b : blocks) {
    const TsengLyttonCoefficients k = tseng_lytton_coefficients(m, b.modulus_Pa);
    const double inf = granular_rut_asymptote_m(m, k, b.strain, h);
    hardening = tseng_lytton_rut_after(inf, k, hardening, b.N);
    const auto rate = [&](double, double d) {
      if (!(d < inf)) return 0.0;
      return k.beta * d * std::pow(std::log(inf / d), 1.0 + 1.0 / k.beta) / k.rho;
    };
    if (first) {
      // Start where the rut is 1e-6 of its limit (closed form), then RK4 on a geometric grid.
      const double N0 = k.rho * std::pow(std::log(1e6), -1.0 / k.beta);
      ASSERT_LT(N0, b.N);
      reference = rk4(rate, 1e-6 * inf, N0, b.N, 20000, true);
      first = false;
    } else {
      reference = rk4(rate, reference, 0.0, b.N, 20000, false);
    }
  }
  EXPECT_NEAR(hardening, reference, 1e-7 * reference);
}

TEST(TsengLytton, SubgradeIntegralMatchesQuadrature) {
  const double top = 400e-6, below = 250e-6, H = 6.096;
  const double k = std::log(top / below) / 0.1524;
  // Composite Simpson on ε_top·e^(−kz).
  const int n = 20000;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double z = H * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += w * top * std::exp(-k * z);
  }
  s *= H / n / 3.0;
  EXPECT_NEAR(subgrade_strain_integral_m(top, below, H), s, 1e-12 * s);
  // Thick subgrade: → ε_top/k; no decay: ε_top·H.
  EXPECT_NEAR(subgrade_strain_integral_m(top, below, 1e6), top / k, 1e-15);
  EXPECT_NEAR(subgrade_strain_integral_m(top, top, H), top * H, 1e-18);
  EXPECT_NEAR(subgrade_strain_integral_m(top, 1.2 * top, H), top * H, 1e-18);
  EXPECT_EQ(subgrade_strain_integral_m(top, -10e-6, H), 0.0);
  EXPECT_LT(subgrade_strain_integral_m(top, 1e-9, H), 0.02 * top);  // ... the limit of fast decay
  EXPECT_EQ(subgrade_strain_integral_m(-top, below, H), 0.0);
  // The subgrade asymptote uses k_s = 1.35.
  UnboundRuttingModel m;
  m.kind = UnboundRutKind::subgrade;
  m.water_content_percent = 20.0;
  const auto c = tseng_lytton_coefficients(m, 50e6);
  EXPECT_NEAR(subgrade_rut_asymptote_m(m, c, top, below),
              1.35 * c.eps0_over_epsr * subgrade_strain_integral_m(top, below, H), 1e-15);
}

// ---- readers and constants files -------------------------------------------------------------

std::string error_where(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.where();
  }
  return "no error";
}

TEST(RuttingReaders, ReadAndRefuse) {
  const AsphaltRuttingModel a =
      read_asphalt_rutting(json::parse(R"({"model": "mepdg", "beta_r1": 0.9})"), "/layers/0/rutting");
  EXPECT_EQ(a.beta_r1, 0.9);
  EXPECT_EQ(a.beta_r3, 1.0);
  EXPECT_EQ(a.constants, AsphaltRuttingConstants{});
  const UnboundRuttingModel u =
      read_unbound_rutting(json::parse(R"({"model": "tseng_lytton", "groundwater_depth": "10 ft"})"),
                           "/layers/2/rutting", UnboundRutKind::subgrade);
  EXPECT_EQ(u.kind, UnboundRutKind::subgrade);
  EXPECT_NEAR(*u.groundwater_depth_m, 3.048, 1e-12);
  EXPECT_EQ(u.k_s(), 1.35);

  EXPECT_EQ(error_where([] { read_asphalt_rutting(json::parse(R"({"model": "mepdg", "k1": 1})"), "/l/0/rutting"); }),
            "/l/0/rutting/k1");
  EXPECT_EQ(error_where([] { read_asphalt_rutting(json::parse(R"({"beta_r1": 1})"), "/l/0/rutting"); }),
            "/l/0/rutting/model");
  EXPECT_EQ(error_where([] { read_asphalt_rutting(json::parse(R"({"model": "mepdg", "beta_r2": -1})"), "/r"); }),
            "/r/beta_r2");
  EXPECT_EQ(error_where([] { read_unbound_rutting(json::parse(R"({"model": "tseng_lytton"})"), "/l/1/rutting"); }),
            "/l/1/rutting/groundwater_depth");
  EXPECT_EQ(error_where([] {
              read_unbound_rutting(
                  json::parse(R"({"model": "tseng_lytton", "kind": "rock", "water_content_percent": 9})"), "/r");
            }),
            "/r/kind");
  EXPECT_EQ(error_where([] {
              read_unbound_rutting(json::parse(R"({"model": "tseng_lytton", "water_content_percent": 120})"), "/r");
            }),
            "/r/water_content_percent");
  EXPECT_EQ(error_where([] {
              read_unbound_rutting(json::parse(R"({"model": "tseng_lytton", "water_content_percent": 81})"), "/r");
            }),
            "/r/water_content_percent");
}

TEST(RuttingReaders, ShippedConstantsFilesEqualTheBuiltInDefaults) {
  for (const char* name : {"mepdg-asphalt-rutting-2008.json", "tseng-lytton-mepdg.json"}) {
    const json j = parse(model_file(name));
    EXPECT_TRUE(j.at("source").is_string()) << name;
    EXPECT_TRUE(j.at("generation").is_string()) << name;
  }
  EXPECT_EQ(read_asphalt_rutting_constants(parse(model_file("mepdg-asphalt-rutting-2008.json")), ""),
            AsphaltRuttingConstants{});
  EXPECT_EQ(read_tseng_lytton_constants(parse(model_file("tseng-lytton-mepdg.json")), ""), TsengLyttonConstants{});
  const AsphaltRuttingConstants old =
      read_asphalt_rutting_constants(parse(model_file("mepdg-asphalt-rutting-2004.json")), "");
  EXPECT_EQ(old.k1, -3.4488);
  EXPECT_EQ(old.k3, 0.479244);
  // A project names a constants file relative to its folder.
  const AsphaltRuttingModel m =
      read_asphalt_rutting(json::parse(R"({"model": "mepdg", "constants": "mepdg-asphalt-rutting-2004.json"})"), "/r",
                           model_file("x").parent_path());
  EXPECT_EQ(m.constants, old);
  EXPECT_EQ(
      error_where([] { read_asphalt_rutting(json::parse(R"({"model": "mepdg", "constants": "nope.json"})"), "/r"); }),
      "/r/constants");
}

}  // namespace
}  // namespace irme::materials
