// irme/response/detail/half_space.hpp — interior field of a homogeneous half-space under a
// uniform circular load (radius a) at horizontal distance r from its centre and depth z, for
// points not within about 2z of the load's edge.
//
// Method: Boussinesq's point-load solution (Johnson, Contact Mechanics §3.2; tension positive,
// z down, u_z positive down; force P pushing down, R² = ρ² + z², q = 1 − 2ν):
//   σ_zz = −3P z³/(2πR⁵)             σ_rz = −3P ρ z²/(2πR⁵)
//   σ_ρρ = P/(2π) [q (1 − z/R)/ρ² − 3zρ²/R⁵]      σ_θθ = −Pq/(2π) [(1 − z/R)/ρ² − z/R³]
//   u_ρ = P(1+ν)/(2πE) [ρz/R³ − q ρ/(R(R+z))]     u_z = P(1+ν)/(2πE) [2(1−ν)/R + z²/R³]
// integrated over the loaded disk in polar coordinates (ρ, ψ) centred on the evaluation point
// (r, 0): the source at distance ρ in direction −(cos ψ, sin ψ). The ρ-integrals of (field·ρ)
// are elementary (antiderivatives, per unit force):
//   σ_zz: z³/R³            σ_rz: −ρ³/R³            σ_ρρ: q ln(z+R) + 3z/R − z³/R³
//   σ_θθ: −q (ln(z+R) + z/R)   u_ρ: 2(1−ν) z ln(ρ+R) − zρ/R − q ρ   u_z: 2(1−ν) R − z²/R
// (all times 1/(2π), and (1+ν)/E for the displacements), taken along the chord of the disk in
// direction ψ, and rotated into the load's radial frame (σ_rr = cos²ψ σ_ρρ + sin²ψ σ_θθ,
// σ_θθ likewise, σ_rz and u_r with cos ψ). What is left is one smooth periodic integral over
// ψ, taken by the midpoint rule, which converges geometrically, like e^{−(nodes per period)·y}
// with y the distance from the real axis of the integrand's nearest complex singularity:
//   * outside (r > a): the chord is [ρ₁, ρ₂], ρ₂ = r cos ψ + a cos θ, ρ₁ = (r² − a²)/ρ₂, with
//     sin ψ = (a/r) sin θ (dψ = (a/r) cos θ dθ / cos ψ, no endpoint singularity at ψ_m); the
//     integrand is even and π-periodic in θ; singularities at cos ψ = 0 (y = acosh(r/a)) and
//     at R₁ = 0, ρ₁ = ±iz (y ≈ acosh((r² − a²)/(2az)));
//   * inside (r < a, z > 0): the chord is [0, ρ₂], ρ₂ = r cos ψ + sqrt(a² − r² sin²ψ), ψ over
//     the whole circle; singularities at sin ψ = a/r (y = acosh(a/r)) and R₂ = 0
//     (y ≈ asinh((a² − r²)/(2rz))).
// half_space_nodes() takes the node count for a truncation error below e^{−44} (≈ 1e-19), at
// least 16 (enough from r = 1.25a outside and up to r = 0.47a inside). The field is used where
// |r² − a²|/(2az) >= kMinSeparation = 2 and at most kMaxHalfSpaceNodes nodes are needed
// (|r − a| >= about 1e-5·a). Units: SI; the coefficients are per unit pressure and
// dimensionless (stresses) or in m (displacements before the factor (1 + ν)/E).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace irme::response::detail {

// The field is used where |r² − a²|/(2 a z) >= kMinSeparation (the quadrature's accuracy) and
// the quadrature needs at most kMaxHalfSpaceNodes nodes.
inline constexpr double kMinSeparation = 2.0;
inline constexpr int kMaxHalfSpaceNodes = 4096;

// Midpoint nodes on the half period for e^{−44} truncation at (a, r, z); huge when r is too
// close to a (or z = 0 inside the circle).
inline double half_space_nodes(double a, double r, double z) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (r > a) {  // period π in θ, error ~ e^{−4n·y}
    const double sep = z > 0.0 ? (r - a) * (r + a) / (2.0 * a * z) : inf;
    const double y = std::min(std::acosh(r / a), std::acosh(std::max(sep, 1.0)));
    return std::max(16.0, std::ceil(11.0 / y));
  }
  if (!(z > 0.0) || r == a) return inf;
  // Inside: period 2π in ψ, error ~ e^{−2n·y}; branch points sin ψ = a/r and R₂ = 0.
  const double y = r > 0.0 ? std::min(std::acosh(a / r), std::asinh((a - r) * (a + r) / (2.0 * r * z))) : inf;
  return std::max(16.0, std::ceil(22.0 / y));
}

// Whether half_space_coefficients(a, r, z) is accurate (to rounding) at this point.
inline bool half_space_field_applies(double a, double r, double z) {
  return z > 0.0 && std::fabs(r - a) * (r + a) >= kMinSeparation * 2.0 * a * z &&
         half_space_nodes(a, r, z) <= kMaxHalfSpaceNodes;
}

// Geometric coefficients of the half-space field at (r, z); with q = 1 − 2ν, c = p(1 + ν)/E:
//   σ_rr = p (rr_a + q rr_b), σ_θθ = p (tt_a + q tt_b), σ_zz = p zz, σ_rz = p rz,
//   u_r = c (2(1 − ν) ur_a + ur_b + q ur_c),  u_z = c (2(1 − ν) uz_a + uz_b).
struct HalfSpaceCoefficients {
  double rr_a = 0, rr_b = 0, tt_a = 0, tt_b = 0, zz = 0, rz = 0;
  double ur_a = 0, ur_b = 0, ur_c = 0, uz_a = 0, uz_b = 0;
};

// Requires a > 0 and either r > a, z >= 0 (z = 0 gives the surface values outside the load) or
// 0 <= r < a, z > 0.
inline HalfSpaceCoefficients half_space_coefficients(double a, double r, double z) {
  HalfSpaceCoefficients c;
  // One chord [ρ₁, ρ₂] in direction ψ (cos ψ = cp, sin ψ = sp) with weight w.
  const auto add = [&](double w, double cp, double sp, double rho1, double rho2) {
    const double R2 = std::hypot(rho2, z), R1 = std::hypot(rho1, z);
    const double c2 = cp * cp, s2 = sp * sp;
    const double zR2 = z / R2, zR1 = z / R1;
    const double d_a = (3.0 * zR2 - zR2 * zR2 * zR2) - (3.0 * zR1 - zR1 * zR1 * zR1);  // 3z/R − z³/R³
    const double d_ln = std::log((z + R2) / (z + R1));                                // ln(z + R)
    const double d_tb = d_ln + (zR2 - zR1);                                           // ln(z+R) + z/R
    c.rr_a += w * c2 * d_a;
    c.tt_a += w * s2 * d_a;
    c.rr_b += w * (c2 * d_ln - s2 * d_tb);
    c.tt_b += w * (s2 * d_ln - c2 * d_tb);
    c.zz += w * (zR2 * zR2 * zR2 - zR1 * zR1 * zR1);
    const double q2 = rho2 / R2, q1 = rho1 / R1;
    c.rz -= w * cp * (q2 * q2 * q2 - q1 * q1 * q1);
    c.ur_a += w * cp * z * std::log((rho2 + R2) / (rho1 + R1));
    c.ur_b -= w * cp * z * (q2 - q1);
    c.ur_c -= w * cp * (rho2 - rho1);
    c.uz_a += w * (R2 - R1);
    c.uz_b -= w * z * (zR2 - zR1);
  };
  const int n = static_cast<int>(std::min<double>(half_space_nodes(a, r, z), kMaxHalfSpaceNodes));
  if (r > a) {
    // Outside: sin ψ = (a/r) sin θ, θ on [0, π/2]; weight π/n (period [−π/2, π/2]) × dψ/dθ / (2π).
    const double k = a / r, r2a2 = (r - a) * (r + a);
    for (int i = 0; i < n; ++i) {
      const double th = (i + 0.5) * (0.5 * std::numbers::pi / n);
      const double st = std::sin(th), ct = std::cos(th);
      const double sp = k * st, cp = std::sqrt((1.0 - sp) * (1.0 + sp));
      const double rho2 = r * cp + a * ct;
      add((1.0 / n) * 0.5 * k * ct / cp, cp, sp, r2a2 / rho2, rho2);
    }
  } else {
    // Inside: every direction ψ on [0, π] (even), chord from the point (ρ = 0) to the circle;
    // weight 2π/n (period [−π, π]) / (2π).
    for (int i = 0; i < n; ++i) {
      const double ps = (i + 0.5) * (std::numbers::pi / n);
      const double sp = std::sin(ps), cp = std::cos(ps);
      const double rho2 = r * cp + std::sqrt((a - r * sp) * (a + r * sp));
      add(1.0 / n, cp, sp, 0.0, rho2);
    }
    if (r == 0.0) {  // axisymmetric: exact symmetry instead of rounding residue
      c.rr_a = c.tt_a = 0.5 * (c.rr_a + c.tt_a);
      c.rr_b = c.tt_b = 0.5 * (c.rr_b + c.tt_b);
      c.rz = c.ur_a = c.ur_b = c.ur_c = 0.0;
    }
  }
  return c;
}

}  // namespace irme::response::detail
