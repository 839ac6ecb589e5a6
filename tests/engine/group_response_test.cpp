// The axle-group responder against the response engine's own multi-load superposition: a
// tandem-dual and a steering group, with wander offsets, at an asphalt bottom (largest principal
// strain) and in the base (vertical compressive strain), must equal response::solve with every
// tyre given as a load (independent reference: the engine superposes the loads itself).
#include <cmath>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "irme/engine/group_response.hpp"

namespace {

using namespace irme;

TEST(GroupResponder, EqualsTheEnginesOwnSuperpositionOfAllTyres) {
  response::Structure s;
  s.layers = {{0.063, 6e9, 0.35}, {0.084, 4e9, 0.35}, {0.274, 3e8, 0.35}, {response::kHalfSpace, 8e7, 0.4}};
  s.layers[0].interface_below = response::Interface::shear_spring(1e11);
  const double p = 827e3, F = 17.5e3, sd = 0.305;
  engine::GroupGeometry tandem{{{-0.655, 0.0}, {-0.655, -sd}, {0.655, 0.0}, {0.655, -sd}}, {-0.655, 0.655}};
  engine::GroupGeometry steering{{{0.0, -0.5 * sd}}, {0.0}};
  // 0.5·sd puts the steering tyre's centre over the point: there ε_xx = ε_yy (axisymmetry), the
  // two largest principal strains coincide, the hardest case of the closed-form eigenvalue.
  const std::vector<double> offsets = {-0.2, 0.0, 0.13, 0.5 * sd};
  const std::vector<engine::StrainStation> stations = {{0.147, 2, engine::StrainComponent::max_principal},
                                                       {0.147 + 0.137, 3, engine::StrainComponent::vertical_compression}};
  const engine::GroupResponder g(s, stations, {tandem, steering}, offsets, F, p);
  std::vector<double> out;
  g.solve(s, out);
  ASSERT_EQ(out.size(), 2u * 4u * (2u + 1u));
  for (std::size_t st = 0; st < stations.size(); ++st)
    for (std::size_t gi = 0; gi < 2; ++gi) {
      const auto& G = gi == 0 ? tandem : steering;
      for (std::size_t w = 0; w < offsets.size(); ++w)
        for (std::size_t a = 0; a < G.application_x_m.size(); ++a) {
          std::vector<response::CircularLoad> loads;
          for (const auto& t : G.tyres) loads.push_back(response::CircularLoad::from_force_pressure(t[0], t[1] + offsets[w], F, p));
          const auto r = response::solve(s, loads, {{G.application_x_m[a], 0.0, stations[st].z_m, stations[st].layer}});
          const double ref = 1e6 * (st == 0 ? r[0].principal_strain[2] : -r[0].strain.zz);
          const double got = out[g.index(st, gi, w, a)];
          EXPECT_NEAR(got, ref, 1e-9 * std::fabs(ref)) << st << " " << gi << " " << w << " " << a;
          if (st == 0 && gi == 1 && w == 3) {
            EXPECT_NEAR(r[0].principal_strain[1], r[0].principal_strain[2], 1e-9 * std::fabs(ref));
          }
        }
    }
  // The tandem's two axles see the same strain (symmetry), and the numbers are not trivial.
  EXPECT_NEAR(out[g.index(0, 0, 1, 0)], out[g.index(0, 0, 1, 1)], 1e-9 * std::fabs(out[g.index(0, 0, 1, 0)]));
  EXPECT_GT(out[g.index(0, 0, 1, 0)], 20.0);
}

}  // namespace

namespace {

// The far-field interpolation against direct evaluation of every position: the design example's
// structure, groups (steering, single, tandem 1.31 m, tridem 1.25 m, duals 0.305 m) and five
// wander positions, stations from near the surface to the subgrade.
// A position the engine refuses (a tyre 100 km from a shallow station: too costly) is a
// StationError naming the station, not the engine's internal "/points/<n>".
TEST(GroupResponder, AnEngineRefusedPositionNamesItsStation) {
  response::Structure s;
  s.layers = {{0.063, 6e9, 0.35}, {0.3, 3e8, 0.35}, {response::kHalfSpace, 8e7, 0.4}};
  const std::vector<engine::StrainStation> stations = {{0.3, 2, engine::StrainComponent::vertical_compression},
                                                       {0.063, 1, engine::StrainComponent::max_principal}};
  engine::GroupGeometry far{{{0.0, 0.0}, {1e6, 0.0}}, {0.0}};
  try {
    const engine::GroupResponder g(s, stations, {far}, {0.0}, 20e3, 700e3, {}, false);
    FAIL() << "no error";
  } catch (const engine::StationError& e) {
    EXPECT_EQ(e.station(), 1u);  // the shallower one runs out first
    EXPECT_EQ(e.where(), "/stations/1");
    EXPECT_NE(e.message().find("too costly"), std::string::npos) << e.message();
  }
}

TEST(GroupResponder, FarFieldInterpolationMatchesDirectEvaluation) {
  response::Structure s;
  s.layers = {{0.063, 3e9, 0.35}, {0.084, 6e9, 0.35}, {0.274, 2.5e8, 0.35}, {0.215, 1.3e8, 0.35}, {response::kHalfSpace, 6e7, 0.35}};
  s.layers[0].interface_below = response::Interface::shear_spring(5e10);
  const double p = 827e3, F = 22e3, sd = 0.305;
  const auto axle_group = [&](std::vector<double> axles, bool dual) {
    engine::GroupGeometry g;
    for (double x : axles) {
      g.tyres.push_back({x, 0.0});
      if (dual) g.tyres.push_back({x, -sd});
      g.application_x_m.push_back(x);
    }
    return g;
  };
  const std::vector<engine::GroupGeometry> groups = {axle_group({0.0}, false), axle_group({0.0}, true),
                                                     axle_group({-0.655, 0.655}, true), axle_group({-1.25, 0.0, 1.25}, true)};
  const std::vector<double> offsets = {-0.33, -0.13, 0.0, 0.13, 0.33};
  std::vector<engine::StrainStation> stations;
  for (double z : {0.006, 0.03, 0.1}) stations.push_back({z, z < 0.063 ? 1 : 2, engine::StrainComponent::vertical_compression});
  stations.push_back({0.063, 1, engine::StrainComponent::max_principal});
  stations.push_back({0.147, 2, engine::StrainComponent::max_principal});
  stations.push_back({0.284, 3, engine::StrainComponent::vertical_compression});
  stations.push_back({0.636, 5, engine::StrainComponent::vertical_compression});
  const engine::GroupResponder fast(s, stations, groups, offsets, F, p, {}, true);
  const engine::GroupResponder direct(s, stations, groups, offsets, F, p, {}, false);
  EXPECT_GT(fast.interpolated_points(), 0u);
  EXPECT_EQ(direct.interpolated_points(), 0u);
  EXPECT_LT(fast.engine_points() + 5 * stations.size(), direct.engine_points());  // fewer solves of positions
  std::vector<double> a, b;
  fast.solve(s, a);
  direct.solve(s, b);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t st = 0; st < stations.size(); ++st) {
    double peak = 0.0, diff = 0.0;
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t w = 0; w < offsets.size(); ++w)
        for (std::size_t ap = 0; ap < groups[g].application_x_m.size(); ++ap) {
          const std::size_t i = fast.index(st, g, w, ap);
          peak = std::max(peak, std::fabs(b[i]));
          diff = std::max(diff, std::fabs(a[i] - b[i]));
        }
    EXPECT_LT(diff, 1e-9 * peak) << "station " << st;
    worst = std::max(worst, diff / peak);
  }
  RecordProperty("worst_relative_difference", fmt::format("{:.3g}", worst));
  RecordProperty("engine_points", fmt::format("{} of {}", fast.engine_points(), direct.engine_points()));
}

}  // namespace
