// The kernel solved eight wavenumbers at a time in vector lanes (solve_kernels, what the response
// engine runs, on whichever clone the CPU selects) against the one-wavenumber solve
// (solve_kernel) on structures that exercise every per-lane branch: bonded, shear-spring and frictionless interfaces, pivoting on very different
// modulus ratios, ν = 0.5, and layers opaque at some wavenumbers of a block (e^{-mh} < 1e-20) but
// not at others. The promise is bit-for-bit equality, so the test compares with ==.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "irme/response/detail/kernel.hpp"

namespace {

namespace d = irme::response::detail;

TEST(KernelLanes, VectorLanesGiveTheOneWavenumberSolveBitForBit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int opaque_mixed_blocks = 0;
  for (int c = 0; c < 200; ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(c % 6);
    std::vector<d::KernelLayer> kl(n);
    for (std::size_t i = 0; i < n; ++i) {
      kl[i].rho = i == 0 ? 1.0 : std::pow(10.0, 4.0 * u(rng) - 1.0);  // G_ref/G from 0.1 to 1000
      kl[i].nu = c % 5 == 0 ? 0.5 : 0.15 + 0.35 * u(rng);
      kl[i].h = i + 1 < n ? std::pow(10.0, -2.5 + 2.5 * u(rng)) : 0.0;  // 3 mm to 1 m
      const int kind = static_cast<int>(u(rng) * 3.0);
      kl[i].bonded = i + 1 == n || kind == 0;
      kl[i].k_over_2Gref = kind == 1 ? std::pow(10.0, 4.0 * u(rng)) : 0.0;  // kind 2: frictionless
    }
    // Wavenumbers from 0.01 to 1e4 1/m (count not a multiple of 8: the scalar tail runs too).
    const std::size_t count = 8 * 5 + static_cast<std::size_t>(c % 8);
    std::vector<double> m(count), e(count * (n - 1));
    for (std::size_t j = 0; j < count; ++j) {
      m[j] = std::pow(10.0, -2.0 + 6.0 * (double(j) + u(rng)) / double(count));
      for (std::size_t i = 0; i + 1 < n; ++i) e[j * (n - 1) + i] = std::exp(-m[j] * kl[i].h);
    }
    for (std::size_t j = 0; j + 8 <= count; j += 8) {
      int opaque = 0;
      for (std::size_t l = 0; l < 8; ++l) opaque += e[(j + l) * (n - 1)] < 1e-20;
      opaque_mixed_blocks += opaque > 0 && opaque < 8;
    }
    std::vector<d::LayerAmplitudes> lanes(count * n), one;
    std::vector<double> work;
    d::solve_kernels(m.data(), count, kl, e.data(), lanes.data(), work);
    for (std::size_t j = 0; j < count; ++j) {
      d::solve_kernel(m[j], kl, e.data() + j * (n - 1), one, work);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& a = lanes[j * n + i];
        ASSERT_TRUE(std::isfinite(a.d1) && std::isfinite(a.d2) && std::isfinite(a.u1) && std::isfinite(a.u2)) << c << " " << j << " " << i;
        EXPECT_EQ(a.d1, one[i].d1) << c << " " << j << " " << i;
        EXPECT_EQ(a.d2, one[i].d2) << c << " " << j << " " << i;
        EXPECT_EQ(a.u1, one[i].u1) << c << " " << j << " " << i;
        EXPECT_EQ(a.u2, one[i].u2) << c << " " << j << " " << i;
      }
    }
  }
  EXPECT_GT(opaque_mixed_blocks, 10);  // the per-lane opaque branch was exercised
}

}  // namespace
