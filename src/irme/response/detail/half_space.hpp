// irme/response/detail/half_space.hpp — interior field of a homogeneous half-space under a
// uniform circular load, for points outside the loaded circle (r > a) at depth z > 0.
//
// Method: Boussinesq's point-load solution (Johnson, Contact Mechanics §3.2; tension positive,
// z down, u_z positive down; force P pushing down, R² = ρ² + z², q = 1 − 2ν):
//   σ_zz = −3P z³/(2πR⁵)             σ_rz = −3P ρ z²/(2πR⁵)
//   σ_ρρ = P/(2π) [q (1 − z/R)/ρ² − 3zρ²/R⁵]      σ_θθ = −Pq/(2π) [(1 − z/R)/ρ² − z/R³]
//   u_ρ = P(1+ν)/(2πE) [ρz/R³ − q ρ/(R(R+z))]     u_z = P(1+ν)/(2πE) [2(1−ν)/R + z²/R³]
// integrated over the loaded disk in polar coordinates (ρ, ψ) centred on the evaluation point:
// the source at distance ρ in direction −(cos ψ, sin ψ), the evaluation point at (r, 0).
// The ρ-integrals of (field·ρ) are elementary (antiderivatives, per unit force):
//   σ_zz: z³/R³            σ_rz: −ρ³/R³            σ_ρρ: q ln(z+R) + 3z/R − z³/R³
//   σ_θθ: −q (ln(z+R) + z/R)   u_ρ: 2(1−ν) z ln(ρ+R) − zρ/R − q ρ   u_z: 2(1−ν) R − z²/R
// (all times 1/(2π), and (1+ν)/E for the displacements), taken between the chord's ends
// ρ₁ = (r² − a²)/ρ₂ and ρ₂ = r cos ψ + a cos θ. The field is then rotated into the load's
// radial frame (σ_rr = cos²ψ σ_ρρ + sin²ψ σ_θθ, σ_rz and u_r with cos ψ).
// The remaining ψ-integral over [−ψ_m, ψ_m], sin ψ_m = a/r, is taken with sin ψ = (a/r) sin θ
// (dψ = (a/r) cos θ dθ / cos ψ, no endpoint singularity). The integrand is then even and
// π-periodic in θ, so the midpoint rule with n nodes on the half period [0, π/2] converges
// geometrically, like e^{−4n·y}, y being the distance from the real axis of its nearest
// complex singularity: the branch point cos ψ = 0 at y = acosh(r/a), and the branch points
// R₁ = 0 (ρ₁ = ±iz) at y ≈ acosh((r² − a²)/(2az)). half_space_nodes() takes n with
// e^{−4n·y} < e^{−44} (≈ 1e-19), at least 16; 16 nodes suffice from r = 1.2a. The field is used
// where (r² − a²)/(2az) >= kMinSeparation = 2 (y >= 1.3 for that singularity) and
// n <= kMaxHalfSpaceNodes (r − a >= about 1e-5·a). Units: SI; the coefficients are per unit
// pressure and dimensionless (stresses) or in m (displacements before the factor (1 + ν)/E).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace irme::response::detail {

// The field is used where (r² − a²)/(2 a z) >= kMinSeparation (the quadrature's accuracy).
inline constexpr double kMinSeparation = 2.0;
inline constexpr int kMaxHalfSpaceNodes = 4096;

// Midpoint nodes on [0, π/2] for e^{−44} truncation at (a, r, z); > kMaxHalfSpaceNodes (or
// huge) when r is too close to a.
inline double half_space_nodes(double a, double r, double z) {
  const double sep = z > 0.0 ? (r - a) * (r + a) / (2.0 * a * z) : std::numeric_limits<double>::infinity();
  const double y = std::min(std::acosh(r / a), std::acosh(std::max(sep, 1.0)));
  return std::max(16.0, std::ceil(11.0 / y));
}

// Geometric coefficients of the half-space field at (r, z); with q = 1 − 2ν, c = p(1 + ν)/E:
//   σ_rr = p (rr_a + q rr_b), σ_θθ = p (tt_a + q tt_b), σ_zz = p zz, σ_rz = p rz,
//   u_r = c (2(1 − ν) ur_a + ur_b + q ur_c),  u_z = c (2(1 − ν) uz_a + uz_b).
struct HalfSpaceCoefficients {
  double rr_a = 0, rr_b = 0, tt_a = 0, tt_b = 0, zz = 0, rz = 0;
  double ur_a = 0, ur_b = 0, ur_c = 0, uz_a = 0, uz_b = 0;
};

// Requires r > a > 0 and z >= 0 (z = 0 gives the surface values outside the load).
inline HalfSpaceCoefficients half_space_coefficients(double a, double r, double z) {
  HalfSpaceCoefficients c;
  const double k = a / r, r2a2 = (r - a) * (r + a);
  const int n = static_cast<int>(std::min<double>(half_space_nodes(a, r, z), kMaxHalfSpaceNodes));
  for (int i = 0; i < n; ++i) {
    const double th = (i + 0.5) * (0.5 * std::numbers::pi / n);
    const double st = std::sin(th), ct = std::cos(th);
    const double sp = k * st, cp = std::sqrt((1.0 - sp) * (1.0 + sp));
    const double rho2 = r * cp + a * ct, rho1 = r2a2 / rho2;
    const double R2 = std::hypot(rho2, z), R1 = std::hypot(rho1, z);
    // Midpoint weight (π/n over the period [−π/2, π/2]) × dψ/dθ × 1/(2π).
    const double w = (1.0 / n) * 0.5 * k * ct / cp;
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
  }
  return c;
}

}  // namespace irme::response::detail
