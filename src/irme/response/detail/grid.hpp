// irme/response/detail/grid.hpp — the wavenumber quadrature of the Hankel integrals.
//
// The integrands are K(m)·B(m): a layered kernel K that is smooth (sums of polynomials times
// e^{-m·d} for the depths and layer thicknesses d, no oscillation) and a Bessel factor B(m),
// J1(ma)·J_β(mr) (β = 0, 1, 2, optionally /m), that oscillates with frequency up to r + a.
// They are integrated by product integration:
//   * kernel panels, geometric in m: [0, m_1], [m_1, 2·m_1], [2·m_1, 4·m_1], ... with
//     m_1 = β/H (H = 3× the structure's Odemark equivalent depth; for a station deeper than H the
//     first panel is [0, m_1/2^k] with H·2^k >= its depth, followed by the same geometric panels
//     from m_1/2^k, see KernelGrid) — every exponential e^{-m d} is
//     resolved to ~1e-10 of its local size by a panel of ratio 2, whatever d is; the kernel is
//     solved at kKernelOrder Gauss–Legendre nodes per panel and interpolated (degree
//     kKernelOrder − 1);
//   * the Bessel factor is integrated against the interpolation basis of each panel exactly
//     enough: the panel is cut into ceil(width·(r + a)/Θ) pieces with kFineOrder Gauss–Legendre
//     nodes each. This gives, per load radius a, horizontal distance r and panel, weights
//     W_c with ∫_panel K(m) B(m) dm ≈ Σ_c K(m_c) W_c.
//   * a load–point pair uses its first panel and the geometric panels whose lower end is below its
//     own cut-off m_cut = C/z_eff.
// Every breakpoint is a power-of-two multiple of 1/H (dimensionless layout: the same problem in
// other units gives the same result), and nothing a pair uses depends on the other points of the
// run: each pair's answer is the same to the last bit whichever other points are requested.
#pragma once

#include <cstddef>
#include <vector>

namespace irme::response::detail {

// Kernel nodes per panel: kKernelOrder by default, or kCoarseKernelOrder (SolverOptions::
// kernel_order); never more than kKernelOrder.
inline constexpr int kKernelOrder = 12;
inline constexpr int kCoarseKernelOrder = 8;
inline constexpr int kFineOrder = 16;
// First panel [0, kBeta/H]; geometric ratio 2.
inline constexpr double kBeta = 0.25;

// Gauss–Legendre nodes (ascending) and weights on [-1, 1]; order kKernelOrder,
// kCoarseKernelOrder or kFineOrder.
const std::vector<double>& gauss_nodes(int order);
const std::vector<double>& gauss_weights(int order);

// A kernel panel [lo, hi] of wavenumbers, 1/m.
struct Panel {
  double lo = 0.0, hi = 0.0;
};

// The panel layout of one structure. Every breakpoint is m_ref·2^e for an integer e (exact in
// floating point: ldexp), with m_ref = kBeta/H0 and H0 fixed by the structure and the loads only
// (3× the Odemark equivalent depth; the smallest load radius for a homogeneous half-space):
//   * first panels F_j = [0, m_ref·2^j], j <= 0;
//   * geometric panels G_e = [m_ref·2^e, m_ref·2^(e+1)].
// A station at depth z uses F_j with j = first_exponent(z) (the first panel ends at or below
// kBeta/max(H0, z), so that e^{-m·z} is resolved by it), then G_j, G_{j+1}, ... up to its cut-off.
// Which panels a station uses depends on that station only: adding a deeper point adds panels
// but changes none of the others' (docs/response.md).
struct KernelGrid {
  double H0 = 0.0;     // reference depth, m
  double m_ref = 0.0;  // kBeta / H0, 1/m
  // The largest j <= 0 with H0·2^{-j} >= z.
  int first_exponent(double z) const;
  Panel first_panel(int j) const;
  Panel geometric_panel(int e) const;
  // Number of geometric panels G_j, G_{j+1}, ... whose lower end is below m_cut, at most
  // kMaxPanels − 1 (so a station never uses more than kMaxPanels panels in all).
  std::size_t geometric_panels_below(int j, double m_cut) const;
};
inline constexpr std::size_t kMaxPanels = 4096;

KernelGrid make_kernel_grid(double reference_depth_m);

// Kernel nodes of the panels, `order` per panel, in the panels' order.
std::vector<double> kernel_nodes(const std::vector<Panel>& panels, int order = kKernelOrder);

// Product-integration weights for one (load radius a, distance r) on the panels p with use[p]:
// five arrays of panels.size()·order weights (zero on the unused panels) for the Bessel
// factors J1(ma)J0(mr)/m, J1(ma)J1(mr)/m, J1(ma)J0(mr), J1(ma)J1(mr), J1(ma)J2(mr). The weights
// of a panel depend on that panel, a and r only.
struct RadialWeights {
  std::vector<double> w0m, w1m, w0, w1, w2;
};
RadialWeights radial_weights(const std::vector<Panel>& panels, const std::vector<char>& use, double a,
                             double r, int order = kKernelOrder);

// The weights of one panel alone (what radial_weights computes for it, bit for bit): out[k·order
// + c] for the five factors k in RadialWeights' order (w0m, w1m, w0, w1, w2), 5·order values.
void panel_radial_weights(const Panel& panel, double a, double r, int order, double* out);
// Copies those 5·order values into W's arrays at `panel`.
void scatter_panel_weights(const double* w, std::size_t panel, int order, RadialWeights& W);
// Weights of `panels` panels, all zero (what radial_weights gives an unused panel).
RadialWeights zero_radial_weights(std::size_t panels, int order);

// The number of Bessel evaluation nodes radial_weights(panels, use, a, r) uses (a double, so that
// an impossible request shows as a huge or infinite count rather than overflowing).
double radial_weight_nodes(const std::vector<Panel>& panels, const std::vector<char>& use, double a,
                           double r);

}  // namespace irme::response::detail
