// Response engine on degenerate-but-valid structures: results against Boussinesq's closed form
// for points far deeper than the structure, and a refusal (not a hang) for points whose
// wavenumber integrals are beyond any sensible cost.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/response/layered_elastic.hpp"
#include "irme/response/respond_io.hpp"
#include "support/error_message.hpp"

namespace {

using namespace irme::response;
using irme::test::message_of;

constexpr double kE = 1e8, kNu = 0.4, kForce = 40e3, kPressure = 690e3;

// Vertical displacement on the axis of a uniform circular load on a homogeneous half-space.
double boussinesq_w(double z) {
  const double a = std::sqrt(kForce / (std::numbers::pi * kPressure));
  const double R = std::hypot(a, z);
  return (1 + kNu) * kPressure * a / kE * (a / R + (1 - 2 * kNu) / a * (R - z));
}

std::vector<EvaluationPoint> axis_points(const std::vector<double>& depths) {
  std::vector<EvaluationPoint> pts;
  for (double z : depths) pts.push_back({0.0, 0.0, z, 0});
  return pts;
}

const std::vector<double> kDepths = {0.01, 0.1, 0.5, 1.0, 3.0, 10.0, 100.0};

// Before the fix a 1 µm top layer put the first wavenumber panel at [0, 2e4 1/m], so e^{-mz}
// at z = 0.1 m was integrated with 12 nodes over 2000 decay lengths: w came out 3e-10 m
// instead of 1.2e-3 m, and 0 deeper down.
// An error about one evaluation point carries that point's index as well as its pointer, so a
// caller that built the points from its own fields (the HVS MDD depths) names its own field.
TEST(ResponseRobustness, PointErrorsCarryThePointIndex) {
  Structure s;
  s.layers = {{0.1, 3e9, 0.35}, {kHalfSpace, 1e8, 0.4}};
  const std::vector<CircularLoad> loads{CircularLoad::from_force_pressure(0.0, 0.0, 20e3, 700e3)};
  std::vector<EvaluationPoint> pts{{0.0, 0.0, 0.05, 0}, {0.1, 0.0, 0.2, 0}, {0.0, std::nan(""), 0.3, 0}};
  try {
    solve(s, loads, pts);
    FAIL() << "a NaN coordinate was accepted";
  } catch (const PointError& e) {
    EXPECT_EQ(e.point(), 2u);
    EXPECT_EQ(e.where(), "/points/2/y");
  }
  pts[2].y_m = 0.0;
  pts[1].z_m = -0.01;
  try {
    solve(s, loads, pts);
    FAIL() << "a negative depth was accepted";
  } catch (const PointError& e) {
    EXPECT_EQ(e.point(), 1u);
    EXPECT_EQ(e.where(), "/points/1/z");
  }
}

TEST(ResponseRobustness, ThinTopLayerOfTheSameMaterialIsTheHalfSpace) {
  for (double h : {1e-3, 1e-6, 1e-9}) {
    Structure s;
    s.layers = {{h, kE, kNu}, {kHalfSpace, kE, kNu}};
    const auto r = solve(s, {CircularLoad::from_force_pressure(0, 0, kForce, kPressure)}, axis_points(kDepths));
    for (std::size_t i = 0; i < kDepths.size(); ++i) {
      EXPECT_NEAR(r[i].displacement_m[2] / boussinesq_w(kDepths[i]), 1.0, 1e-8) << "h = " << h << ", z = " << kDepths[i];
    }
  }
}

// A homogeneous half-space laid its grid on the load radius: at z = 100 m (740 radii) the
// displacement was 5.4 % too large.
TEST(ResponseRobustness, HalfSpaceFarBelowTheLoad) {
  Structure s;
  s.layers = {{kHalfSpace, kE, kNu}};
  const auto r = solve(s, {CircularLoad::from_force_pressure(0, 0, kForce, kPressure)}, axis_points(kDepths));
  for (std::size_t i = 0; i < kDepths.size(); ++i) {
    EXPECT_NEAR(r[i].displacement_m[2] / boussinesq_w(kDepths[i]), 1.0, 1e-8) << "z = " << kDepths[i];
  }
}

// A surface point under a top layer 1e-12 m thick needed ~1e12 Bessel evaluations (the
// wavenumber range scales like 1/h1): the run never finished. It is now refused, naming the
// point. (The point is under the load, r < a, where no half-space split can help.)
TEST(ResponseRobustness, HopelesslyCostlyPointIsRefusedNotHung) {
  Structure s;
  s.layers = {{1e-12, 3e9, 0.35}, {kHalfSpace, kE, kNu}};
  const auto load = CircularLoad::from_force_pressure(0, 0, kForce, kPressure);
  const std::string msg = message_of([&] { solve(s, {load}, {{0, 0, 0.1, 0}, {0, 0, 0.0, 0}}); });
  EXPECT_NE(msg.find("/points/1: too costly to evaluate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at 0 m from load 0"), std::string::npos) << msg;
  // The same point under a top layer 1 mm thick is ordinary.
  s.layers[0].thickness_m = 1e-3;
  EXPECT_NO_THROW(solve(s, {load}, {{0, 0, 0.1, 0}, {0, 0, 0.0, 0}}));
}

// A 1e25 Pa "rigid" top layer on 1e8 Pa gave an upward surface displacement (-3.8e-9 m under a
// downward load) and 1e308 Pa a non-finite result (exit 4). Ratios up to 1e12 stay accurate:
// the surface deflection of a stiff plate falls like E1^(-1/3), ratio 2.154 per decade.
TEST(ResponseRobustness, ModulusRatioBeyondResolutionIsRefused) {
  const auto load = CircularLoad::from_force_pressure(0, 0, kForce, kPressure);
  Structure s;
  s.layers = {{0.1, 1e25, 0.35}, {kHalfSpace, kE, kNu}};
  EXPECT_EQ(message_of([&] { solve(s, {load}, {{0, 0, 0.0, 0}}); }),
            "/layers/0/modulus: the moduli of layers 0 (1e+25 Pa) and 1 (100000000 Pa) differ by a factor 1e+17, "
            "more than the 1e+12 the solution can resolve");
  s.layers = {{0.1, kE, kNu}, {kHalfSpace, 1e-5, kNu}};
  EXPECT_NE(message_of([&] { solve(s, {load}, {{0, 0, 0.0, 0}}); }).find("/layers/0/modulus: "), std::string::npos);
  std::vector<double> w;
  for (double E1 : {1e19, 1e20}) {
    s.layers = {{0.1, E1, 0.35}, {kHalfSpace, kE, kNu}};
    w.push_back(solve(s, {load}, {{0, 0, 0.0, 0}})[0].displacement_m[2]);
  }
  EXPECT_GT(w[1], 0.0);
  EXPECT_NEAR(w[0] / w[1], std::cbrt(10.0), 1e-3);
}

// `null` is "not given" for every key of the respond format, as it already was for x, y and the
// required quantities: {"force", "pressure", "radius": null} was "got 3" of the two allowed,
// and "thickness": null on the half-space and "layer": null were errors.
TEST(ResponseRobustness, NullMeansNotGivenInTheRespondFormat) {
  const auto j = nlohmann::json::parse(R"({"layers": [{"modulus": 1e8, "poisson": 0.4, "thickness": null,
      "interface_below": null}], "loads": [{"force": 40000, "pressure": 690000, "radius": null, "x": null}],
      "points": [{"z": 0.1, "layer": null}]})");
  const RespondInput in = parse_respond_input(j);
  ASSERT_EQ(in.cases.size(), 1u);
  EXPECT_DOUBLE_EQ(in.cases[0].loads[0].pressure_Pa, 690000.0);
  EXPECT_EQ(in.cases[0].points[0].layer, 0);
  const auto bad = nlohmann::json::parse(R"({"layers": [{"modulus": 1e8, "poisson": 0.4}],
      "loads": [{"force": 40000, "pressure": null, "radius": null}], "points": [{"z": 0.1}]})");
  EXPECT_EQ(message_of([&] { parse_respond_input(bad); }),
            "/loads/0: give exactly two of force, pressure and radius (got 1): "
            "{\"force\":40000,\"pressure\":null,\"radius\":null}");
}

}  // namespace
