// irme/response/detail/bessel.hpp — J0(x) and J1(x) together, for x >= 0.
//
// Below kAsymptotic the values come from glibc's j0/j1. Above it, Hankel's asymptotic expansion
// (Abramowitz & Stegun 9.2.5–9.2.10; DLMF 10.17.3) with 9 terms in P and Q,
//   J_ν(x) = sqrt(2/(πx)) [P_ν(x) cos ω − Q_ν(x) sin ω],  ω = x − νπ/2 − π/4,
// whose truncation error at x >= 25 is below 1e-15 of the envelope; one sincos serves both
// orders (cos ω and sin ω of both orders are ± (cos x ± sin x)/√2). Dimensionless.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace irme::response::detail {

inline constexpr double kAsymptotic = 25.0;

namespace bessel_impl {
inline constexpr int kTerms = 9;
// a_k(ν) = Π_{j=1..k} (4ν² − (2j − 1)²) / (k! 8^k), signs (−1)^k folded in for P (even k) and
// Q (odd k).
struct Coefficients {
  std::array<double, kTerms> p0{}, q0{}, p1{}, q1{};
  Coefficients() {
    for (int nu = 0; nu <= 1; ++nu) {
      const double mu = 4.0 * nu * nu;
      double a = 1.0;
      for (int k = 0; k < 2 * kTerms; ++k) {
        if (k > 0) a *= (mu - (2.0 * k - 1.0) * (2.0 * k - 1.0)) / (k * 8.0);
        const double sign = ((k / 2) % 2 == 0) ? 1.0 : -1.0;
        auto& P = nu == 0 ? p0 : p1;
        auto& Q = nu == 0 ? q0 : q1;
        if (k % 2 == 0) P[k / 2] = sign * a;
        else Q[k / 2] = sign * a;
      }
    }
  }
};
inline const Coefficients& coefficients() {
  static const Coefficients c;
  return c;
}
}  // namespace bessel_impl

inline void bessel_j01(double x, double& j0, double& j1) {
  if (x < kAsymptotic) {
    j0 = ::j0(x);
    j1 = ::j1(x);
    return;
  }
  const auto& C = bessel_impl::coefficients();
  const double y = 1.0 / (x * x);
  double P0 = 0, Q0 = 0, P1 = 0, Q1 = 0;
  for (int k = bessel_impl::kTerms - 1; k >= 0; --k) {
    P0 = P0 * y + C.p0[k];
    Q0 = Q0 * y + C.q0[k];
    P1 = P1 * y + C.p1[k];
    Q1 = Q1 * y + C.q1[k];
  }
  Q0 /= x;
  Q1 /= x;
  double s, c;
  ::sincos(x, &s, &c);
  const double amp = std::sqrt(1.0 / (std::numbers::pi * x));
  j0 = amp * (P0 * (c + s) - Q0 * (s - c));
  j1 = amp * (P1 * (s - c) + Q1 * (c + s));
}

}  // namespace irme::response::detail
