// irme/response/detail/grid.hpp — the wavenumber quadrature of the Hankel integrals.
//
// Point-independent, dimensionless panels (m in 1/m, but every breakpoint is a multiple of
// 1/a or of 1/H_eq, so the layout scales with the problem and does not depend on the unit
// system):
//   * base panels of width Δ0 = Θ/a (a the load radius, Θ ≈ 0.8·2π), from m = Δ0 upwards;
//   * [0, Δ0] split geometrically (halving) down to m ≈ β/H_eq, H_eq the equivalent depth of
//     the structure (Odemark), where the kernel changes from the top layers' to the
//     half-space's behaviour;
//   * refinement level k: every panel cut into pieces no wider than Δ0/2^k. A load–point pair
//     at horizontal distance r uses the smallest k with 2^k ≥ (r + a)/a, so that each piece
//     spans at most Θ radians of the fastest oscillation of J1(ma)·J(mr);
//   * a pair uses the base panels whose lower end lies below its own cut-off m_cut = C/z_eff.
// Gauss–Legendre with kGaussOrder nodes on every piece. Everything a pair uses depends only on
// that pair, on the load radius and on H_eq — never on the other points of the run.
#pragma once

#include <cstddef>
#include <vector>

namespace irme::response::detail {

inline constexpr int kGaussOrder = 12;

// Nodes and weights of Gauss–Legendre on [-1, 1] with kGaussOrder points.
const std::vector<double>& gauss_nodes();
const std::vector<double>& gauss_weights();

// The base panel layout for one load radius.
struct BasePanels {
  double delta0 = 0.0;             // width of the regular panels, 1/m
  std::vector<double> breaks;      // breakpoints of the geometric part: 0 < b_J < ... < Δ0
  // Breakpoint p (p = 0 is m = 0): lower end of base panel p.
  double lower(std::size_t p) const;
  double upper(std::size_t p) const { return lower(p + 1); }
  // Number of base panels whose lower end is below m_cut.
  std::size_t panels_below(double m_cut) const;
};

BasePanels make_base_panels(double radius_m, double equivalent_depth_m);

// Nodes (m) and weights of refinement level k over the first `panels` base panels; `offsets`
// receives, for every base panel p, the index of its first node (offsets.size() == panels + 1).
void level_nodes(const BasePanels& base, int level, std::size_t panels, std::vector<double>& m,
                 std::vector<double>& w, std::vector<std::size_t>& offsets);

}  // namespace irme::response::detail
