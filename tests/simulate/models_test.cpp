// Closed forms of the simulation's small models: ESAL per pass, the bending stiffness S of
// Eq 8 (single layer, bonded and slipped pairs, partial bond), the unbound modulus of Eq 7 with
// the load term, slip-table interpolation (log10 k linear in ESAL), bond degree, temperatures.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "irme/simulate/climate.hpp"
#include "irme/simulate/interface_slip.hpp"
#include "irme/simulate/unbound.hpp"

namespace irme::simulate {
namespace {

TEST(Esal, FourPointTwoPowerOfHalfStandardAxle) {
  EXPECT_DOUBLE_EQ(esal_per_pass(40e3), 1.0);
  EXPECT_NEAR(esal_per_pass(80e3), std::pow(2.0, 4.2), 1e-12);  // 18.379
  EXPECT_NEAR(esal_per_pass(100e3), std::exp(4.2 * std::log(2.5)), 1e-10);  // 46.9
}

TEST(BendingStiffness, SingleLayerIsCubeOfThicknessTimesCubeRootModulus) {
  // h = 100 mm, E = 1000 MPa: (100 · 10)³ = 1e9 N·mm.
  const std::vector<double> h{0.1}, E{1000.0}, b{};
  EXPECT_NEAR(bending_stiffness_Nmm(h, E, b, 1), 1e9, 1e-3);
  EXPECT_EQ(bending_stiffness_Nmm(h, E, b, 0), 0.0);
}

TEST(BendingStiffness, BondedSlippedAndPartialPairs) {
  // 63 mm at 8000 MPa over 84 mm at 1000 MPa.
  const std::vector<double> h{0.063, 0.084, 0.274}, E{8000.0, 1000.0, 300.0};
  const double g1 = 63.0 * 20.0, g2 = 84.0 * 10.0;  // cube roots are exact
  const double bonded = std::pow(g1 + g2, 3), slipped = std::pow(g1, 3) + std::pow(g2, 3);
  std::vector<double> b{1.0, 1.0};
  EXPECT_NEAR(bending_stiffness_Nmm(h, E, b, 2) / bonded, 1.0, 1e-12);
  b[0] = 0.0;
  EXPECT_NEAR(bending_stiffness_Nmm(h, E, b, 2) / slipped, 1.0, 1e-12);
  b[0] = 0.25;
  EXPECT_NEAR(bending_stiffness_Nmm(h, E, b, 2) / (0.25 * bonded + 0.75 * slipped), 1.0, 1e-12);
  // Two partial interfaces: multilinear over the four states.
  b = {0.5, 0.2};
  const double g3 = 274.0 * std::cbrt(300.0);
  const double s11 = std::pow(g1 + g2 + g3, 3), s10 = std::pow(g1 + g2, 3) + std::pow(g3, 3),
               s01 = std::pow(g1, 3) + std::pow(g2 + g3, 3), s00 = std::pow(g1, 3) + std::pow(g2, 3) + std::pow(g3, 3);
  const double expect = 0.5 * 0.2 * s11 + 0.5 * 0.8 * s10 + 0.5 * 0.2 * s01 + 0.5 * 0.8 * s00;
  EXPECT_NEAR(bending_stiffness_Nmm(h, E, b, 3) / expect, 1.0, 1e-12);
}

TEST(UnboundModulus, Eq7WithLoadLevel) {
  UnboundProperties u;
  u.E0_Pa = 300e6;
  u.stiffness_factor = 0.5;
  u.load_exponent = 0.3;
  // S = S_ref: E = E0 at P_ref; S = S_ref/2: factor 1 − 0.5·0.5 = 0.75.
  EXPECT_NEAR(unbound_modulus_MPa(u, kDefaultSrefNmm, 40e3), 300.0, 1e-9);
  EXPECT_NEAR(unbound_modulus_MPa(u, 0.5 * kDefaultSrefNmm, 40e3), 225.0, 1e-9);
  EXPECT_NEAR(unbound_modulus_MPa(u, 0.5 * kDefaultSrefNmm, 100e3), 225.0 * std::pow(2.5, 0.3), 1e-9);
  // The floor keeps E positive when SF > 1 and S is small.
  u.stiffness_factor = 2.0;
  EXPECT_NEAR(unbound_modulus_MPa(u, 0.0, 40e3), 300.0 * u.min_factor, 1e-9);
  EXPECT_DOUBLE_EQ(kDefaultSrefNmm, 4.2875e10);
}

TEST(SlipTable, LogLinearInEsalAndConstantBeyondEnds) {
  const std::vector<std::pair<double, double>> t{{0.0, 1e14}, {2e6, 1e9}};
  EXPECT_DOUBLE_EQ(slip_table_k(t, -1.0), 1e14);
  EXPECT_DOUBLE_EQ(slip_table_k(t, 0.0), 1e14);
  EXPECT_NEAR(slip_table_k(t, 1e6) / std::sqrt(1e14 * 1e9), 1.0, 1e-12);  // geometric mean
  EXPECT_NEAR(slip_table_k(t, 1.6e6) / 1e10, 1.0, 1e-12);                // 10 MPa/mm at 1.6 MESAL
  EXPECT_DOUBLE_EQ(slip_table_k(t, 5e6), 1e9);
}

TEST(BondDegree, LinearInLogKBetweenFullSlipAndFullBond) {
  SimulationSettings st;  // 1 MPa/mm … 100000 MPa/mm
  EXPECT_EQ(bond_degree(0.0, st), 0.0);
  EXPECT_EQ(bond_degree(1e9, st), 0.0);
  EXPECT_EQ(bond_degree(1e14, st), 1.0);
  EXPECT_EQ(bond_degree(INFINITY, st), 1.0);
  EXPECT_NEAR(bond_degree(1e10, st), 0.2, 1e-12);
  InterfaceSpec s;
  s.kind = InterfaceKind::slip_table;
  s.table = {{0.0, 1e14}, {2e6, 1e9}};
  // A log-linear table gives a bond degree linear in ESAL.
  EXPECT_NEAR(bond_degree(interface_k(s, 0.5e6), st), 0.75, 1e-12);
  EXPECT_EQ(interface_k(InterfaceSpec{}, 1e9), INFINITY);
}

TEST(Temperature, ConstantDailyCycleAndTable) {
  TemperatureSpec c;
  c.constant_C = 18.0;
  EXPECT_EQ(temperature_C(c, 0.3, 123.0), 18.0);
  TemperatureSpec d;
  d.kind = TemperatureSpec::Kind::daily_cycle;
  d.mean_C = 20.0;
  d.amplitude_C = 4.0;
  d.peak_hour = 15.0;
  d.damping_depth_m = 0.1;
  EXPECT_NEAR(temperature_C(d, 0.0, 15.0), 24.0, 1e-12);
  EXPECT_NEAR(temperature_C(d, 0.0, 3.0), 16.0, 1e-12);
  EXPECT_NEAR(temperature_C(d, 0.1, 15.0 + 24.0 / (2.0 * M_PI)), 20.0 + 4.0 * std::exp(-1.0), 1e-12);  // lag z/d
  TemperatureSpec t;
  t.kind = TemperatureSpec::Kind::table;
  t.table.hours = {0.0, 2.0};
  t.table.profiles = {{{0.0, 20.0}, {0.2, 18.0}}, {{0.0, 24.0}, {0.2, 20.0}}};
  EXPECT_NEAR(temperature_C(t, 0.1, 0.0), 19.0, 1e-12);
  EXPECT_NEAR(temperature_C(t, 0.1, 1.0), 20.5, 1e-12);  // mean of 19 and 22
  EXPECT_NEAR(temperature_C(t, 0.5, 2.0), 20.0, 1e-12);  // constant below the deepest point
  EXPECT_NEAR(temperature_C(t, 0.0, 9.0), 24.0, 1e-12);  // last hour after the table
}

}  // namespace
}  // namespace irme::simulate
