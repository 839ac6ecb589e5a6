// The largest eigenvalue of symmetric 3×3 tensors by Smith's closed form without trigonometric
// calls (irme/engine/largest_eigenvalue.hpp).
#include "irme/engine/largest_eigenvalue.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "irme/core/lanes.hpp"

namespace irme::engine {

namespace {

constexpr int kDegree = 20;

// Chebyshev coefficients of C(s) = cos(⅔·acos s) in t = 2s − 1 on s ∈ [0, 1], from its values at
// 48 Chebyshev points (long double sums).
std::array<double, kDegree + 1> chebyshev_coefficients() {
  constexpr int N = 48;
  std::array<double, kDegree + 1> c{};
  for (int j = 0; j <= kDegree; ++j) {
    long double sum = 0.0L;
    for (int k = 0; k < N; ++k) {
      const long double angle = std::numbers::pi_v<long double> * (k + 0.5L) / N;
      const long double s = (std::cos(angle) + 1.0L) / 2.0L;
      sum += std::cos(2.0L / 3.0L * std::acos(s)) * std::cos(j * angle);
    }
    c[static_cast<std::size_t>(j)] = static_cast<double>(sum * 2.0L / N / (j == 0 ? 2.0L : 1.0L));
  }
  return c;
}

const std::array<double, kDegree + 1>& coefficients() {
  static const auto c = chebyshev_coefficients();
  return c;
}

// Clenshaw's steps j = J … 1 written out (a loop inside the vectorised loop would stop it).
template <int J>
[[gnu::always_inline]] inline void clenshaw(const double* c, double t2, double& b1, double& b2) {
  if constexpr (J >= 1) {
    const double b0 = c[J] + t2 * b1 - b2;
    b2 = b1;
    b1 = b0;
    clenshaw<J - 1>(c, t2, b1, b2);
  }
}

// Below this s = cos(θ/2) the two largest eigenvalues nearly coincide and the closed form's
// error, about 1e-17/s of the norm, is handed to the iterative solver.
constexpr double kNearDouble = 1e-3;

double largest_iterative(double xx, double yy, double zz, double xy, double xz, double yz) {
  Eigen::Matrix3d M;
  M << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M, Eigen::EigenvaluesOnly).eigenvalues()[2];
}

}  // namespace

IRME_LANE_CLONES void largest_eigenvalues(const double* xx, const double* yy, const double* zz, const double* xy,
                                          const double* xz, const double* yz, double* out, std::size_t n) {
  const double* c = coefficients().data();
  constexpr std::size_t kChunk = 64;
  double s_of[kChunk];  // each tensor's s, checked after the vectorised loop
  for (std::size_t i0 = 0; i0 < n; i0 += kChunk) {
    const std::size_t m = std::min(kChunk, n - i0);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t i = i0 + k;
      const double q = (xx[i] + yy[i] + zz[i]) / 3.0;
      const double a = xx[i] - q, b = yy[i] - q, d = zz[i] - q;
      const double off = xy[i] * xy[i] + xz[i] * xz[i] + yz[i] * yz[i];
      const double p2 = (a * a + b * b + d * d + 2.0 * off) / 6.0, p = std::sqrt(p2);
      const double det = a * (b * d - yz[i] * yz[i]) - xy[i] * (xy[i] * d - yz[i] * xz[i]) + xz[i] * (xy[i] * yz[i] - b * xz[i]);
      // s² = (1 + cos θ)/2, kept in [0, 1] against rounding (NaN when p = 0: redone below).
      const double h = 0.5 + 0.5 * (det / (2.0 * p2 * p));
      const double s = std::sqrt(std::min(std::max(h, 0.0), 1.0));
      // Clenshaw's recurrence for Σ c_j T_j(t), t = 2s − 1.
      const double t2 = 2.0 * (2.0 * s - 1.0);
      double b1 = 0.0, b2 = 0.0;
      clenshaw<kDegree>(c, t2, b1, b2);
      out[i] = q + 2.0 * p * (c[0] + 0.5 * t2 * b1 - b2);
      s_of[k] = s;
    }
    // No select in the loop above (it would stop the vectorisation): multiples of the identity
    // (p = 0, s NaN) and nearly coinciding largest eigenvalues are redone here.
    for (std::size_t k = 0; k < m; ++k)
      if (!(s_of[k] >= kNearDouble)) {
        const std::size_t i = i0 + k;
        out[i] = std::isnan(s_of[k]) ? (xx[i] + yy[i] + zz[i]) / 3.0 : largest_iterative(xx[i], yy[i], zz[i], xy[i], xz[i], yz[i]);
      }
  }
}

}  // namespace irme::engine
