// irme/response/detail/surface.hpp — closed forms used by the layered solver.
//
// surface_half_space: surface response of a homogeneous half-space (E, ν) under a uniform
// vertical pressure p on a circle of radius a, at distance r from its centre (Johnson, Contact
// Mechanics §3.4; Timoshenko & Goodier §138). u_z uses the complete elliptic integrals K, E
// (modulus k):
//   r < a: u_z = 4(1−ν²) p a E(r/a) / (π E),  u_r = −(1−2ν)(1+ν) p r / (2E),
//          σ_zz = −p, σ_rr + σ_θθ = −(1+2ν) p, σ_rr − σ_θθ = 0;
//   r > a: u_z = 4(1−ν²) p r [E(a/r) − (1 − a²/r²) K(a/r)] / (π E),
//          u_r = −(1−2ν)(1+ν) p a² / (2E r), σ_zz = 0, σ_rr + σ_θθ = 0,
//          σ_rr − σ_θθ = (1−2ν) p a²/r²;
//   r = a: the mean of both sides for the discontinuous stresses.
// principal_values: eigenvalues of a symmetric 3×3 tensor, ascending.
// Units: SI (Pa, m).
#pragma once

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/Eigenvalues>

#include "irme/response/layered_elastic.hpp"

namespace irme::response::detail {

struct AxisymmetricResponse {
  double uz = 0, ur = 0, szz = 0, ssum = 0, sdiff = 0;  // σ_rz = 0 at the surface
};

inline AxisymmetricResponse surface_half_space(double E, double nu, double p, double a, double r) {
  AxisymmetricResponse c;
  const double pi = std::numbers::pi;
  const double cu = 4.0 * (1.0 - nu * nu) * p / (pi * E);
  const double cr = (1.0 - 2.0 * nu) * (1.0 + nu) * p / (2.0 * E);
  if (std::fabs(r - a) <= 1e-12 * a) {
    c.uz = cu * a;
    c.ur = -cr * a;
    c.szz = -0.5 * p;
    c.ssum = -0.5 * (1.0 + 2.0 * nu) * p;
    c.sdiff = 0.5 * (1.0 - 2.0 * nu) * p;
  } else if (r < a) {
    c.uz = cu * a * std::comp_ellint_2(r / a);
    c.ur = -cr * r;
    c.szz = -p;
    c.ssum = -(1.0 + 2.0 * nu) * p;
    c.sdiff = 0.0;
  } else {
    const double k = a / r;
    c.uz = cu * r * (std::comp_ellint_2(k) - (1.0 - k * k) * std::comp_ellint_1(k));
    c.ur = -cr * a * k;
    c.sdiff = (1.0 - 2.0 * nu) * p * k * k;
  }
  return c;
}

inline std::array<double, 3> principal_values(const SymmetricTensor& t) {
  Eigen::Matrix3d M;
  M << t.xx, t.xy, t.xz, t.xy, t.yy, t.yz, t.xz, t.yz, t.zz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M, Eigen::EigenvaluesOnly);
  const auto& v = es.eigenvalues();
  return {v[0], v[1], v[2]};
}

}  // namespace irme::response::detail
