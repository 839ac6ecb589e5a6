// Layered elastic engine against the shared converged references (tests/data/lea/cases.json).
#include <cstdio>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "reference_cases.hpp"

namespace {

using namespace irme::test;

bool all_bonded(const r::Structure& s) {
  for (std::size_t i = 0; i + 1 < s.layers.size(); ++i) {
    if (s.layers[i].interface_below.type != r::InterfaceType::bonded) return false;
  }
  return true;
}

// Every case within the brief's bounds (1e-6 bonded below the surface, 1e-5 otherwise) with the
// default 12 kernel nodes per wavenumber panel; within 1e-5 everywhere with the design run's 8
// (measured worst 6e-6, a strain in the thin-layer case).
void expect_every_reference_case(int kernel_order, double relative_tolerance = r::SolverOptions{}.relative_tolerance) {
  const json all = load_reference_json();
  ASSERT_GE(all.at("cases").size(), 10u);
  r::SolverOptions o;
  o.kernel_order = kernel_order;
  o.relative_tolerance = relative_tolerance;
  std::printf("kernel order %d, relative tolerance %.0e\n%-28s %12s %12s %12s\n", kernel_order, relative_tolerance, "case", "displacement", "stress", "strain");
  for (const auto& c : all.at("cases")) {
    const ReferenceCase rc = to_case(c);
    const auto got = r::solve(rc.structure, rc.loads, rc.points, o);
    ASSERT_EQ(got.size(), rc.points.size());
    const bool bonded = all_bonded(rc.structure);
    double worst[3] = {0, 0, 0};
    for (int f = 0; f < 3; ++f) {
      const double scale = family_scale(rc.expected, f);
      for (std::size_t p = 0; p < rc.points.size(); ++p) {
        const double e = normalised_error(rc.expected[p], got[p], f, scale);
        const bool surface = rc.points[p].z_m <= 1e-9;
        const double tol = (bonded && !surface && kernel_order == 12) ? 1e-6 : 1e-5;
        EXPECT_LE(e, tol) << rc.id << " point " << p << " family " << f;
        worst[f] = std::max(worst[f], e);
      }
    }
    std::printf("%-28s %12.2e %12.2e %12.2e\n", rc.id.c_str(), worst[0], worst[1], worst[2]);
  }
}

TEST(LayeredElastic, MatchesEveryReferenceCase) { expect_every_reference_case(12); }
TEST(LayeredElastic, MatchesEveryReferenceCaseWithEightKernelNodesPerPanel) { expect_every_reference_case(8); }
// The design's solves: 8 nodes and a relative tolerance of 1e-6 (design/simulation.cpp).
TEST(LayeredElastic, MatchesEveryReferenceCaseWithTheDesignsSettings) { expect_every_reference_case(8, 1e-6); }

TEST(LayeredElastic, RefusesAKernelOrderOtherThanEightOrTwelve) {
  const ReferenceCase rc = to_case(load_reference_json().at("cases").at(0));
  r::SolverOptions o;
  o.kernel_order = 10;
  try {
    r::solve(rc.structure, rc.loads, rc.points, o);
    FAIL() << "kernel order 10 was accepted";
  } catch (const irme::InputError& e) {
    EXPECT_EQ(e.where(), "kernel_order");
    EXPECT_NE(std::string(e.what()).find("got 10"), std::string::npos) << e.what();
  }
}

}  // namespace
