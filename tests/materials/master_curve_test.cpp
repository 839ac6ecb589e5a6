// Master curve against the seed paper's Table 2 (E_ref at 20 °C and 0.015 s), the asymptotes,
// the Rankine/kelvin conversion of A, and the pavement loading-time rule.
#include "irme/materials/master_curve.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace irme::materials {
namespace {

MasterCurve top_lift() {
  MasterCurve m;
  m.delta = 2.301;
  m.alpha = 1.855;
  m.beta = -0.3984;
  m.gamma = 0.938905;
  m.aT = 1.354133;
  m.A = 9.6307;
  m.VTS = -3.5047;
  return m;
}
MasterCurve bottom_lift() {
  MasterCurve m = top_lift();
  m.alpha = 1.944;
  m.beta = -0.4012;
  m.gamma = 0.976841;
  m.aT = 1.282477;
  return m;
}

TEST(MasterCurve, Table2ReferenceModuli) {
  // Table 2: E_ref = 9028 and 11168 MPa at 20 °C and a loading time of 0.015 s. The table gives
  // α to three decimals, which alone moves E by up to ln(10)·(log10 Ei − δ)/α·0.0005 ≈ ±0.1 %;
  // we get 9027.7 and 11170.5 MPa, so the check is 0.05 % (a wrong temperature scale or
  // loading-time convention is off by tens of percent).
  EXPECT_NEAR(top_lift().modulus_MPa(20.0, 0.015), 9028.0, 9028.0 * 5e-4);
  EXPECT_NEAR(bottom_lift().modulus_MPa(20.0, 0.015), 11168.0, 11168.0 * 5e-4);
}

TEST(MasterCurve, AsymptotesAndMonotone) {
  const MasterCurve m = top_lift();
  EXPECT_NEAR(std::log10(m.modulus_MPa(20.0, 1e-30)), m.delta + m.alpha, 1e-9);
  EXPECT_NEAR(std::log10(m.modulus_MPa(20.0, 1e30)), m.delta, 1e-9);
  double previous = 1e300;
  for (double T = -10.0; T <= 50.0; T += 5.0) {
    const double E = m.modulus_MPa(T, 0.015);
    EXPECT_LT(E, previous);
    previous = E;
  }
  // Full damage leaves the lower asymptote; damage scales the log span above it.
  EXPECT_NEAR(std::log10(m.modulus_MPa(20.0, 0.015, 1.0)), m.delta, 1e-12);
  const double span = m.damage_span(20.0, 0.015);
  EXPECT_NEAR(std::log10(m.modulus_MPa(20.0, 0.015, 0.3)), m.delta + 0.7 * span, 1e-12);
}

TEST(MasterCurve, RankineConversionGivesTheSameViscosity) {
  // A parameter set for T in Rankine describing the same binder: log log η = A_R + VTS·log10(T_R).
  const double A_R = 9.6307 - (-3.5047) * std::log10(1.8);
  for (double T = 0.0; T <= 60.0; T += 15.0) {
    const double T_R = (T + 273.15) * 1.8;
    const double loglog_R = A_R + -3.5047 * std::log10(T_R);
    EXPECT_NEAR(std::log10(log10_viscosity_cP(A_kelvin_from_rankine(A_R, -3.5047), -3.5047, T)), loglog_R, 1e-12);
  }
}

TEST(MasterCurve, ViscosityAtTwentyDegrees) {
  // decisions.md: Table 2's A-VTS gives η(20 °C) ≈ 4.4e9 cP with T in kelvin.
  EXPECT_NEAR(log10_viscosity_cP(9.6307, -3.5047, 20.0), std::log10(4.4e9), 0.01);
}

TEST(MasterCurve, LoadingTimeConventionsAndPavementRule) {
  EXPECT_NEAR(loading_time_s(10.0, LoadingTimeConvention::inverse_angular_frequency), 0.0159155, 1e-7);
  EXPECT_DOUBLE_EQ(loading_time_s(10.0, LoadingTimeConvention::inverse_frequency), 0.1);
  // 63 mm top lift: evaluated at 21 mm; at 7.6 km/h lt = (0.2 + 0.021) m / 2.111 m/s.
  EXPECT_DOUBLE_EQ(layer_evaluation_depth_m(0.0, 0.063), 0.021);
  EXPECT_NEAR(pavement_loading_time_s(0.021, 7.6 / 3.6), 0.221 / (7.6 / 3.6), 1e-15);
  EXPECT_NEAR(layer_evaluation_depth_m(0.063, 0.084), 0.091, 1e-15);
}

}  // namespace
}  // namespace irme::materials
