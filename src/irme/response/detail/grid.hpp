// irme/response/detail/grid.hpp — the wavenumber quadrature of the Hankel integrals.
//
// The integrands are K(m)·B(m): a layered kernel K that is smooth (sums of polynomials times
// e^{-m·d} for the depths and layer thicknesses d, no oscillation) and a Bessel factor B(m),
// J1(ma)·J_β(mr) (β = 0, 1, 2, optionally /m), that oscillates with frequency up to r + a.
// They are integrated by product integration:
//   * kernel panels, geometric in m: [0, m_1], [m_1, q·m_1], [q·m_1, q²·m_1], ... with
//     m_1 = β/H (H the larger of 3× the structure's Odemark equivalent depth and the deepest
//     evaluation depth, so that the first panel is narrow too) — every exponential e^{-m d} is
//     resolved to ~1e-10 of its local size by a panel of ratio q, whatever d is; the kernel is
//     solved at kKernelOrder Gauss–Legendre nodes per panel and interpolated (degree
//     kKernelOrder − 1);
//   * the Bessel factor is integrated against the interpolation basis of each panel exactly
//     enough: the panel is cut into ceil(width·(r + a)/Θ) pieces with kFineOrder Gauss–Legendre
//     nodes each. This gives, per load radius a, horizontal distance r and panel, weights
//     W_c with ∫_panel K(m) B(m) dm ≈ Σ_c K(m_c) W_c.
//   * a load–point pair uses the panels whose lower end is below its own cut-off m_cut = C/z_eff.
// Every breakpoint is a multiple of 1/H (dimensionless layout: the same problem in other units
// gives the same result), and nothing a pair uses depends on the other points of the run.
#pragma once

#include <cstddef>
#include <vector>

namespace irme::response::detail {

inline constexpr int kKernelOrder = 12;
inline constexpr int kFineOrder = 16;

// Gauss–Legendre nodes (ascending) and weights on [-1, 1].
const std::vector<double>& gauss_nodes(int order);
const std::vector<double>& gauss_weights(int order);

struct KernelPanels {
  double m1 = 0.0;  // upper end of the first panel [0, m1], 1/m
  double q = 2.0;   // geometric ratio
  double lower(std::size_t p) const;
  double upper(std::size_t p) const { return lower(p + 1); }
  // Number of panels whose lower end is below m_cut (0 if m_cut <= 0).
  std::size_t panels_below(double m_cut) const;
};

KernelPanels make_kernel_panels(double equivalent_depth_m);

// Kernel nodes of the first `panels` panels (kKernelOrder per panel).
std::vector<double> kernel_nodes(const KernelPanels& k, std::size_t panels);

// Product-integration weights for one (load radius a, distance r) over the first `panels`
// panels: five arrays of panels·kKernelOrder weights for the Bessel factors
//   J1(ma)J0(mr)/m, J1(ma)J1(mr)/m, J1(ma)J0(mr), J1(ma)J1(mr), J1(ma)J2(mr).
struct RadialWeights {
  std::size_t panels = 0;
  std::vector<double> w0m, w1m, w0, w1, w2;
};
RadialWeights radial_weights(const KernelPanels& k, std::size_t panels, double a, double r);

// The number of Bessel evaluation nodes radial_weights(k, panels, a, r) uses (a double, so that
// an impossible request shows as a huge or infinite count rather than overflowing).
double radial_weight_nodes(const KernelPanels& k, std::size_t panels, double a, double r);

}  // namespace irme::response::detail
