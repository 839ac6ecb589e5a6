// Layered elastic engine against the shared converged references (tests/data/lea/cases.json).
#include <cstdio>

#include <gtest/gtest.h>

#include "reference_cases.hpp"

namespace {

using namespace irme::test;

bool all_bonded(const r::Structure& s) {
  for (std::size_t i = 0; i + 1 < s.layers.size(); ++i) {
    if (s.layers[i].interface_below.type != r::InterfaceType::bonded) return false;
  }
  return true;
}

TEST(LayeredElastic, MatchesEveryReferenceCase) {
  const json all = load_reference_json();
  ASSERT_GE(all.at("cases").size(), 10u);
  std::printf("%-28s %12s %12s %12s\n", "case", "displacement", "stress", "strain");
  for (const auto& c : all.at("cases")) {
    const ReferenceCase rc = to_case(c);
    const auto got = r::solve(rc.structure, rc.loads, rc.points);
    ASSERT_EQ(got.size(), rc.points.size());
    const bool bonded = all_bonded(rc.structure);
    double worst[3] = {0, 0, 0};
    for (int f = 0; f < 3; ++f) {
      const double scale = family_scale(rc.expected, f);
      for (std::size_t p = 0; p < rc.points.size(); ++p) {
        const double e = normalised_error(rc.expected[p], got[p], f, scale);
        const bool surface = rc.points[p].z_m <= 1e-9;
        const double tol = (bonded && !surface) ? 1e-6 : 1e-5;
        EXPECT_LE(e, tol) << rc.id << " point " << p << " family " << f;
        worst[f] = std::max(worst[f], e);
      }
    }
    std::printf("%-28s %12.2e %12.2e %12.2e\n", rc.id.c_str(), worst[0], worst[1], worst[2]);
  }
}

}  // namespace
