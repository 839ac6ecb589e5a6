// largest_eigenvalues (irme/engine/largest_eigenvalue.hpp) against Eigen's iterative symmetric
// solver: within 1e-13 of the norm whatever the gap between the two largest eigenvalues (Eigen's
// closed form computeDirect, printed alongside, loses accuracy like 1e-16·norm/gap), exact for
// multiples of the identity and simple diagonal cases, the same values in lanes as alone.
#include "irme/engine/largest_eigenvalue.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/core.h>
#include <gtest/gtest.h>

namespace {

struct Tensors {
  std::vector<double> xx, yy, zz, xy, xz, yz;
  void add(double a, double b, double c, double d, double e, double f) {
    xx.push_back(a), yy.push_back(b), zz.push_back(c), xy.push_back(d), xz.push_back(e), yz.push_back(f);
  }
  std::vector<double> largest() const {
    std::vector<double> out(xx.size());
    irme::engine::largest_eigenvalues(xx.data(), yy.data(), zz.data(), xy.data(), xz.data(), yz.data(), out.data(), out.size());
    return out;
  }
  // Eigen's iterative solver; the norm; the gap between the two largest eigenvalues.
  void reference(std::size_t i, double& value, double& norm, double& gap) const {
    Eigen::Matrix3d M;
    M << xx[i], xy[i], xz[i], xy[i], yy[i], yz[i], xz[i], yz[i], zz[i];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M, Eigen::EigenvaluesOnly);
    value = es.eigenvalues()[2];
    norm = M.norm();
    gap = es.eigenvalues()[2] - es.eigenvalues()[1];
  }
};

TEST(LargestEigenvalue, MatchesEigensIterativeSolver) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  Tensors t;
  for (int i = 0; i < 20000; ++i) {
    const double scale = std::pow(10.0, -6.0 + 3.0 * (i % 5));  // microstrain to large values
    t.add(scale * g(rng), scale * g(rng), scale * g(rng), 0.3 * scale * g(rng), 0.3 * scale * g(rng), 0.3 * scale * g(rng));
  }
  // Near-coincident largest pairs: in-plane isotropic under a wheel (xx = yy) plus small shear.
  for (int i = 0; i < 2000; ++i) {
    const double e = 1e-4 * (1.0 + g(rng) * 0.1), tiny = std::pow(10.0, -3.0 - 10.0 * (i % 7) / 6.0) * e;
    t.add(e, e, -0.5 * e, tiny * g(rng), tiny * g(rng), 0.0);
  }
  const auto got = t.largest();
  double worst_separated = 0.0, worst_close = 0.0;
  double bucket[8] = {}, bucket_direct[8] = {};
  for (std::size_t i = 0; i < got.size(); ++i) {
    double value, norm, gap;
    t.reference(i, value, norm, gap);
    const double err = std::fabs(got[i] - value) / norm;
    Eigen::Matrix3d M;
    M << t.xx[i], t.xy[i], t.xz[i], t.xy[i], t.yy[i], t.yz[i], t.xz[i], t.yz[i], t.zz[i];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(M, Eigen::EigenvaluesOnly);
    const double err_direct = std::fabs(es.eigenvalues()[2] - value) / norm;
    const int b = std::clamp(static_cast<int>(-std::log10(std::max(gap / norm, 1e-30))), 0, 7);
    bucket[b] = std::max(bucket[b], err);
    bucket_direct[b] = std::max(bucket_direct[b], err_direct);
    EXPECT_LE(err, 1e-13) << i;
    if (gap > 1e-6 * norm) worst_separated = std::max(worst_separated, err);
    else worst_close = std::max(worst_close, err);
  }
  for (int b = 0; b < 8; ++b) std::printf("gap/norm ~1e-%d: closed form %.2e, computeDirect %.2e\n", b, bucket[b], bucket_direct[b]);
  EXPECT_LT(worst_separated, 1e-13);
  EXPECT_LT(worst_close, 1e-13);
  RecordProperty("worst_separated", fmt::format("{:.3g}", worst_separated));
  RecordProperty("worst_close", fmt::format("{:.3g}", worst_close));
}

TEST(LargestEigenvalue, ExactCasesAndLanesAgree) {
  Tensors t;
  t.add(2.5, 2.5, 2.5, 0.0, 0.0, 0.0);    // isotropic: p = 0
  t.add(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  t.add(3.0, 1.0, -2.0, 0.0, 0.0, 0.0);   // diagonal
  t.add(1.0, 1.0, -2.0, 0.0, 0.0, 0.0);   // double largest
  t.add(1.0, -2.0, -2.0, 0.0, 0.0, 0.0);  // double smallest
  t.add(0.0, 0.0, 0.0, 1.0, 0.0, 0.0);    // eigenvalues ±1, 0
  for (int i = 0; i < 11; ++i) t.add(0.1 * i, -0.2 * i, 0.05, 0.01 * i, -0.03, 0.02 * i);
  const auto all = t.largest();
  EXPECT_EQ(all[0], 2.5);
  EXPECT_EQ(all[1], 0.0);
  EXPECT_NEAR(all[2], 3.0, 1e-15);
  EXPECT_NEAR(all[3], 1.0, 1e-15);
  EXPECT_NEAR(all[4], 1.0, 1e-15);
  EXPECT_NEAR(all[5], 1.0, 1e-15);
  for (std::size_t i = 0; i < all.size(); ++i) {
    double one;
    irme::engine::largest_eigenvalues(&t.xx[i], &t.yy[i], &t.zz[i], &t.xy[i], &t.xz[i], &t.yz[i], &one, 1);
    EXPECT_EQ(one, all[i]) << i;
  }
}

}  // namespace
