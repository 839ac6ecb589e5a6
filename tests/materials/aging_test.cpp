// Aging: the MEPDG Global Aging System against the spec's equations written out with their
// literal constants, ΔA(0) = 0, monotone growth, CalME's aging factor against an independent
// evaluation with the existing master curve (a viscosity increase is a loading-time shift), the
// spec's sanity window at California temperatures for the seed-paper mixes, and the reader.
#include "irme/materials/aging.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "irme/core/error.hpp"
#include "irme/materials/material_file.hpp"

namespace irme::materials {
namespace {

using nlohmann::json;

MasterCurve mix(const std::string& name) {
  return read_material_file(std::filesystem::path(IRME_SOURCE_DIR) / "data" / "materials" / name).master_curve;
}

json parse(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// The spec's surface model, transcribed independently (design-mode.md §4).
double spec_surface_loglog(double x0, double t_months, double T_C, double maat_F) {
  const double TR = (T_C + 273.15) * 1.8;
  const double lt = std::log10(TR);
  const double logC = 274.4946 - 193.831 * lt + 33.9366 * lt * lt;
  const double C = std::pow(10.0, logC);
  const double D = -14.5521 + 10.47662 * lt - 1.88161 * lt * lt;
  const double A = -0.004166 + 1.41213 * C + C * std::log10(maat_F) + D * x0;
  const double B = 0.197725 + 0.068384 * logC;
  return (x0 + A * t_months) / (1.0 + B * t_months);
}

TEST(GlobalAgingSystem, SurfaceModelMatchesTheSpecEquations) {
  const GlobalAgingConstants c;
  for (double T : {10.0, 25.0, 36.0, 50.0})
    for (double x0 : {0.9, 1.0, 1.1})
      for (double t : {0.0, 1.0, 12.0, 240.0})
        for (double maat : {10.0, 16.0, 22.0})
          EXPECT_NEAR(gas_surface_loglog(x0, t, T, maat, c), spec_surface_loglog(x0, t, T, 1.8 * maat + 32.0), 1e-13);
}

TEST(GlobalAgingSystem, SurfaceModelLimits) {
  // x(0) = x0; x(t) → A/B as t → ∞; for A > B·x0 the viscosity rises monotonically.
  const GlobalAgingConstants c;
  const double x0 = 0.93, T = 30.0, maat = 16.0;  // log log η of the seed-paper A–VTS at 30 °C
  const GasRates r = gas_surface_rates(x0, T, maat, c);
  EXPECT_EQ(gas_surface_loglog(x0, 0.0, T, maat, c), x0);
  EXPECT_NEAR(gas_surface_loglog(x0, 1e12, T, maat, c), r.A / r.B, 1e-9);
  ASSERT_GT(r.A, r.B * x0);
  double prev = x0;
  for (double t = 1.0; t <= 600.0; t += 1.0) {
    const double x = gas_surface_loglog(x0, t, T, maat, c);
    EXPECT_GT(x, prev);
    prev = x;
  }
}

TEST(GlobalAgingSystem, ShortTermModelMatchesTheSpec) {
  const GlobalAgingConstants c;
  for (int code : {-1, 0, 1, 2}) {
    const double a0 = 0.054405 + 0.004082 * code, a1 = 0.972035 + 0.010886 * code;
    EXPECT_NEAR(gas_short_term_loglog(1.02, code, c), a0 + a1 * 1.02, 1e-15);
  }
  // A poorer hardening resistance hardens more.
  EXPECT_LT(gas_short_term_loglog(1.0, -1, c), gas_short_term_loglog(1.0, 2, c));
}

TEST(AgingFactor, TemperatureIsWhereTheUnagedModulusIsAtTheInflection) {
  for (const char* name : {"hvs-top-lift.json", "hvs-bottom-lift.json"}) {
    const MasterCurve m = mix(name);
    const double T = aging_factor_temperature_C(m, 10.0);
    EXPECT_NEAR(std::log10(m.modulus_at_frequency_MPa(T, 10.0)), m.delta + 0.5 * m.alpha, 1e-9) << name;
  }
}

TEST(AgingFactor, EqualsALoadingTimeShiftOfTheUnagedCurve) {
  // log10 tr is linear in log10 lt, so raising η at T by the factor 10^(Δlog η) is the same as
  // multiplying the loading time by 10^(−aT·Δlog η) on the unaged curve (η_ref unchanged).
  const MasterCurve m = mix("hvs-top-lift.json");
  for (double dA : {0.005, 0.02, 0.05}) {
    for (double T : {0.0, 20.0, 36.0}) {
      const double lt = m.loading_time_at_frequency_s(10.0);
      const double logeta0 = std::pow(10.0, m.A + m.VTS * std::log10(T + 273.15));
      const double logeta1 = std::pow(10.0, m.A + dA + m.VTS * std::log10(T + 273.15));
      const double shifted_lt = lt * std::pow(10.0, -m.aT * (logeta1 - logeta0));
      const double expected = m.modulus_MPa(T, shifted_lt) / m.modulus_MPa(T, lt);
      EXPECT_NEAR(aging_modulus_ratio(m, dA, T, lt), expected, 1e-12 * expected);
      EXPECT_GT(expected, 1.0);
    }
  }
}

TEST(AgingLaw, DeltaAIsZeroAtConstructionAndGrowsWithTime) {
  const AgingParameters p;
  for (const char* name : {"hvs-top-lift.json", "hvs-bottom-lift.json"}) {
    const AgingLaw law(p, mix(name), 20.0);
    EXPECT_EQ(law.delta_A(0.0), 0.0);
    EXPECT_EQ(law.factor(0.0), 1.0);
    double dA = 0.0, af = 1.0;
    for (double t = 0.5; t <= 480.0; t += 0.5) {
      EXPECT_GT(law.delta_A(t), dA);
      EXPECT_GT(law.factor(t), af);
      dA = law.delta_A(t);
      af = law.factor(t);
    }
  }
}

TEST(AgingLaw, DeltaAIsTheGasIncreaseAtTheFactorTemperature) {
  const AgingParameters p;
  const MasterCurve m = mix("hvs-bottom-lift.json");
  const double Tdrive = 18.0;
  const AgingLaw law(p, m, Tdrive);
  const double Ts = law.factor_temperature_C();
  const double x0 = m.A + m.VTS * std::log10(Ts + 273.15);
  for (double t : {1.0, 60.0, 240.0}) {
    EXPECT_NEAR(law.delta_A(t), spec_surface_loglog(x0, t, Ts, 1.8 * Tdrive + 32.0) - x0, 1e-13);
    const double lt = m.loading_time_at_frequency_s(10.0);
    EXPECT_NEAR(law.factor(t), aging_modulus_ratio(m, law.delta_A(t), Ts, lt), 1e-14);
  }
}

TEST(AgingLaw, TwentyYearFactorAtCaliforniaTemperaturesIsInTheSpecWindow) {
  // Driving temperatures: Sacramento's mean annual air temperature (15.9 °C, TMY3 of the shared
  // reference data) — the GAS's own MAAT — and a pavement mean at one-third depth ~5 °C warmer.
  const AgingParameters p;
  for (const char* name : {"hvs-top-lift.json", "hvs-bottom-lift.json"}) {
    for (double Tdrive : {15.9, 21.0}) {
      const AgingLaw law(p, mix(name), Tdrive);
      const double af = law.factor(240.0);
      EXPECT_GE(af, 1.2) << name << " at " << Tdrive;
      EXPECT_LE(af, 2.5) << name << " at " << Tdrive;
    }
  }
  // Warmer climates age faster.
  const MasterCurve m = mix("hvs-top-lift.json");
  EXPECT_LT(AgingLaw(p, m, 12.0).factor(240.0), AgingLaw(p, m, 20.0).factor(240.0));
}

TEST(AgingLaw, OriginalBinderIncludesShortTermHardening) {
  AgingParameters p;
  p.binder_state = BinderState::original;
  const MasterCurve m = mix("hvs-top-lift.json");
  const AgingLaw law(p, m, 18.0);
  const double x = m.A + m.VTS * std::log10(law.factor_temperature_C() + 273.15);
  EXPECT_NEAR(law.delta_A(0.0), gas_short_term_loglog(x, 0, p.constants) - x, 1e-14);
  EXPECT_GT(law.factor(0.0), 1.0);
}

TEST(AgingLaw, NoneMeansNoAging) {
  AgingParameters p;
  p.model = AgingModelKind::none;
  const AgingLaw law(p, mix("hvs-top-lift.json"), 18.0);
  EXPECT_FALSE(law.active());
  EXPECT_EQ(law.factor(240.0), 1.0);
  EXPECT_EQ(law.delta_A(240.0), 0.0);
  EXPECT_EQ(AgingLaw().factor(100.0), 1.0);
}

TEST(AgingReader, ReadsFormsAndRefusesBadInput) {
  EXPECT_EQ(read_aging(json("none"), "/aging").model, AgingModelKind::none);
  EXPECT_EQ(read_aging(json("mepdg_global"), "/aging").model, AgingModelKind::mepdg_global);
  const AgingParameters p =
      read_aging(json::parse(R"({"model": "mepdg_global", "binder_state": "original", "hardening_code": "poor",
                      "driving_temperature": "68 F", "factor_frequency": "5 Hz"})"),
                 "/aging");
  EXPECT_EQ(p.binder_state, BinderState::original);
  EXPECT_EQ(p.hardening_code, 2);
  EXPECT_EQ(p.driving, AgingDrivingTemperature::fixed);
  EXPECT_NEAR(p.driving_temperature_C, 20.0, 1e-12);
  EXPECT_EQ(p.factor_frequency_Hz, 5.0);
  EXPECT_EQ(read_aging(json::parse(R"({"driving_temperature": "air_mean"})"), "").driving,
            AgingDrivingTemperature::air_mean);
  const auto where = [](const char* text) {
    try {
      read_aging(json::parse(text), "/layers/0/aging");
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  EXPECT_EQ(where(R"({"modle": "none"})"), "/layers/0/aging/modle");
  EXPECT_EQ(where(R"("sometimes")"), "/layers/0/aging");
  EXPECT_EQ(where(R"({"hardening_code": 3})"), "/layers/0/aging/hardening_code");
  EXPECT_EQ(where(R"({"driving_temperature": "-30 C"})"), "/layers/0/aging/driving_temperature");
  EXPECT_EQ(where(R"({"constants": {"a0_base": 1}})"), "/layers/0/aging/constants/a0_per_code");
  // At most 100 C like every other pavement temperature (200 C was accepted).
  EXPECT_EQ(where(R"({"driving_temperature": 100})"), "no error");
  try {
    read_aging(json::parse(R"({"driving_temperature": "200 C"})"), "/layers/0/aging");
    ADD_FAILURE() << "200 C accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/layers/0/aging/driving_temperature: must be at most 100 C (a pavement temperature, between -100 C and "
              "100 C), got 200 C");
  }
  EXPECT_EQ(where(R"({"driving_temperature": "250 F"})"), "/layers/0/aging/driving_temperature");
}

TEST(AgingReader, ShippedConstantsFileEqualsTheBuiltInDefaults) {
  const auto path = std::filesystem::path(IRME_SOURCE_DIR) / "data" / "models" / "mepdg-global-aging.json";
  const json j = parse(path);
  EXPECT_TRUE(j.at("source").is_string());
  EXPECT_TRUE(j.at("generation").is_string());
  EXPECT_EQ(read_global_aging_constants(j, ""), GlobalAgingConstants{});
  // A project may name the file.
  const AgingParameters p =
      read_aging(json::parse(R"({"constants": "mepdg-global-aging.json"})"), "/aging", path.parent_path());
  EXPECT_EQ(p.constants, GlobalAgingConstants{});
}

}  // namespace
}  // namespace irme::materials
