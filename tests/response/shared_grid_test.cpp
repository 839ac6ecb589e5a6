// Models that share a wavenumber grid (SolverOptions::reference_depth_m) and Bessel weights
// (RadialWeightCache), as the runs of a Monte Carlo design do: against the shared converged
// references (tests/data/lea/cases.json) and bit for bit against the models' own weights.
#include <cstdio>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "reference_cases.hpp"

namespace {

using namespace irme::test;

void expect_same_bits(const std::vector<r::PointResponse>& a, const std::vector<r::PointResponse>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int f = 0; f < 3; ++f) {
      const auto x = family_values(a[p], f), y = family_values(b[p], f);
      for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(x[k], y[k]) << what << " point " << p << " family " << f;
    }
}

// A grid laid out for a deeper structure (the reference depth 1.3× and 2.2× the structure's own;
// factors 2^k apart would lay out the same breakpoints)
// still meets the references' bounds at the design run's 8 kernel nodes (1e-5); a depth that
// would resolve the structure less finely than its own re-layout rule allows is not taken.
TEST(SharedGrid, AGivenReferenceDepthMeetsEveryReferenceCase) {
  const json all = load_reference_json();
  std::printf("%-28s %10s %12s %12s\n", "case", "H0 factor", "worst error", "vs own grid");
  for (const auto& c : all.at("cases")) {
    const ReferenceCase rc = to_case(c);
    r::SolverOptions o;
    o.kernel_order = 8;
    const r::ResponseModel own(rc.structure, rc.loads, rc.points, o);
    const double H0 = own.reference_depth_m();
    ASSERT_GT(H0, 0.0);
    const auto own_answer = own.solve(rc.structure);
    for (const double factor : {1.3, 2.2}) {
      r::SolverOptions g = o;
      g.reference_depth_m = factor * H0;
      const r::ResponseModel shared(rc.structure, rc.loads, rc.points, g);
      EXPECT_EQ(shared.reference_depth_m(), factor * H0) << rc.id;
      const auto got = shared.solve(rc.structure);
      double worst = 0.0, moved = 0.0;
      for (int f = 0; f < 3; ++f) {
        const double scale = family_scale(rc.expected, f);
        for (std::size_t p = 0; p < rc.points.size(); ++p) {
          const double e = normalised_error(rc.expected[p], got[p], f, scale);
          EXPECT_LE(e, 1e-5) << rc.id << " point " << p << " family " << f << " H0 ×" << factor;
          worst = std::max(worst, e);
          const auto x = family_values(got[p], f), y = family_values(own_answer[p], f);
          for (std::size_t k = 0; k < x.size(); ++k) moved = std::max(moved, std::fabs(x[k] - y[k]) / scale);
        }
      }
      std::printf("%-28s %10.1f %12.2e %12.2e\n", rc.id.c_str(), factor, worst, moved);
    }
    if (rc.structure.layers.size() < 2) continue;  // a half-space's H0 is the load radius: any depth resolves it
    r::SolverOptions shallow = o;
    shallow.reference_depth_m = 0.7 * H0;  // the structure's equivalent depth > 1.25·(0.7·H0)/3
    EXPECT_EQ(r::ResponseModel(rc.structure, rc.loads, rc.points, shallow).reference_depth_m(), H0) << rc.id;
  }
}

// Weights from a cache are the model's own to the last bit: a first model fills the cache, a
// second (another structure on the same grid) takes every weight from it, and so do models
// built on two threads at once.
TEST(SharedGrid, CachedWeightsGiveTheModelsOwnAnswersBitForBit) {
  const json all = load_reference_json();
  for (const auto& c : all.at("cases")) {
    const ReferenceCase rc = to_case(c);
    r::SolverOptions o;
    o.kernel_order = 8;
    o.reference_depth_m = 1.5 * r::ResponseModel(rc.structure, rc.loads, rc.points, o).reference_depth_m();
    const auto plain = r::ResponseModel(rc.structure, rc.loads, rc.points, o).solve(rc.structure);
    r::SolverOptions cached = o;
    cached.radial_weight_cache = std::make_shared<r::RadialWeightCache>();
    expect_same_bits(r::ResponseModel(rc.structure, rc.loads, rc.points, cached).solve(rc.structure), plain, rc.id + " (filling)");
    const std::size_t filled = cached.radial_weight_cache->size();
    EXPECT_GT(filled, 0u) << rc.id;
    EXPECT_EQ(cached.radial_weight_cache->hits(), 0u) << rc.id;
    // Another structure (every modulus × 0.8) on the same grid: every weight from the cache.
    r::Structure softer = rc.structure;
    for (auto& L : softer.layers) L.modulus_Pa *= 0.8;
    const auto soft_plain = r::ResponseModel(softer, rc.loads, rc.points, o).solve(softer);
    expect_same_bits(r::ResponseModel(softer, rc.loads, rc.points, cached).solve(softer), soft_plain, rc.id + " (softer)");
    EXPECT_EQ(cached.radial_weight_cache->size(), filled) << rc.id;
    EXPECT_EQ(cached.radial_weight_cache->hits(), filled) << rc.id;
    // Two threads, a fresh cache.
    r::SolverOptions both = o;
    both.radial_weight_cache = std::make_shared<r::RadialWeightCache>();
    std::vector<r::PointResponse> a, b;
    std::thread t([&] { a = r::ResponseModel(rc.structure, rc.loads, rc.points, both).solve(rc.structure); });
    b = r::ResponseModel(softer, rc.loads, rc.points, both).solve(softer);
    t.join();
    expect_same_bits(a, plain, rc.id + " (thread 1)");
    expect_same_bits(b, soft_plain, rc.id + " (thread 2)");
  }
}

TEST(SharedGrid, ABadReferenceDepthIsRefused) {
  const ReferenceCase rc = to_case(load_reference_json().at("cases").at(0));
  for (const double bad : {-1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    r::SolverOptions o;
    o.reference_depth_m = bad;
    try {
      r::solve(rc.structure, rc.loads, rc.points, o);
      FAIL() << "reference_depth_m " << bad << " was accepted";
    } catch (const irme::InputError& e) {
      EXPECT_EQ(e.where(), "reference_depth_m");
    }
  }
}

}  // namespace
