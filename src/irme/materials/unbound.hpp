// irme/materials/unbound.hpp — unbound-layer moduli from confinement and load level.
//
// Seed paper Eqs 7–8 (shared decisions "Unbound layers"):
//   S = (Σ_i h_i·E_i^(1/3))³           h in mm, E in MPa → S in N·mm, over the layers above
//   E = E0 · max(f_min, 1 − (1 − S/S_ref)·SF) · (P/P_ref)^n
// With interfaces that slip, the layers above act in bonded groups: for one combination of
// interface states (each interface bonded or slipped), S = Σ_groups (Σ_{i∈group} h_i E_i^(1/3))³.
// Partial bond is a linear interpolation on the bond degree b ∈ [0, 1] of each interface: with
// several interfaces, S is the multilinear interpolation Σ_states Π_j (b_j or 1 − b_j)·S(states),
// which reduces to b·S_bonded + (1 − b)·S_slipped for one interface (docs/simulation.md).
// Never iterative: E of a layer depends only on the layers above it.
#pragma once

#include <cmath>
#include <cstddef>
#include <array>
#include <span>
#include <vector>

namespace irme::materials {

// Default normalising bending stiffness of Eq 7, N·mm (decisions.md: 3500³, not 3500).
inline constexpr double kDefaultSrefNmm = 3500.0 * 3500.0 * 3500.0;

// Unbound layer modulus, Eqs 7–8 and the load-level term:
//   E = E0 · max(f_min, 1 − (1 − S/S_ref)·SF) · (P/P_ref)^n
struct UnboundProperties {
  double E0_Pa = 0.0;             // > 0
  double stiffness_factor = 0.0;  // SF >= 0 (0 = no confinement effect)
  double S_ref_Nmm = kDefaultSrefNmm;
  double load_exponent = 0.0;     // n (> 0 granular, < 0 cohesive)
  double P_ref_N = 40e3;
  double min_factor = 0.1;        // lower bound of the confinement factor (keeps E > 0)
};

// Bending stiffness (N·mm) of layers 0..n-1 with thicknesses h (m) and moduli E (MPa), and the
// bond degrees b[j] (0..1) of the interface below layer j (j < n-1; interfaces to layer n are
// irrelevant). b.size() >= n-1.
inline double bending_stiffness_Nmm(std::span<const double> thickness_m, std::span<const double> modulus_MPa,
                                    std::span<const double> bond_degree, std::size_t n) {
  if (n == 0) return 0.0;
  // Interfaces that are neither fully bonded nor fully slipped need both branches.
  double total = 0.0;
  const std::size_t m = n - 1;  // interfaces inside the package
  std::size_t partial_count = 0;
  for (std::size_t j = 0; j < m; ++j)
    if (bond_degree[j] > 0.0 && bond_degree[j] < 1.0) ++partial_count;
  if (partial_count > 16) partial_count = 16;  // guard; never happens with real structures
  // Each layer's h·E^(1/3) once (not once per combination of interface states).
  std::array<double, 32> small{};
  std::vector<double> large;
  double* hc = small.data();
  if (n > small.size()) {
    large.resize(n);
    hc = large.data();
  }
  for (std::size_t i = 0; i < n; ++i) hc[i] = thickness_m[i] * 1e3 * std::cbrt(modulus_MPa[i]);
  // Enumerate states of the partial interfaces; fully bonded / slipped ones are fixed.
  const std::size_t combos = std::size_t{1} << partial_count;
  for (std::size_t c = 0; c < combos; ++c) {
    double weight = 1.0, s = 0.0, group = 0.0;
    std::size_t bit = 0;
    for (std::size_t i = 0; i < n; ++i) {
      group += hc[i];
      if (i + 1 < n) {
        const double b = bond_degree[i];
        bool bonded;
        if (b >= 1.0) bonded = true;
        else if (b <= 0.0) bonded = false;
        else {
          bonded = (c >> bit) & 1u;
          weight *= bonded ? b : 1.0 - b;
          ++bit;
        }
        if (!bonded) {
          s += group * group * group;
          group = 0.0;
        }
      }
    }
    s += group * group * group;
    total += weight * s;
  }
  return total;
}

// Confinement factor max(f_min, 1 − (1 − S/S_ref)·SF).
inline double confinement_factor(const UnboundProperties& u, double S_Nmm) {
  const double f = 1.0 - (1.0 - S_Nmm / u.S_ref_Nmm) * u.stiffness_factor;
  return f < u.min_factor ? u.min_factor : f;
}

// Unbound modulus (MPa) for bending stiffness S (N·mm) above and dual-wheel load P (N).
inline double unbound_load_factor(const UnboundProperties& u, double wheel_load_N) {
  return std::pow(wheel_load_N / u.P_ref_N, u.load_exponent);
}
// The same with the load factor (unbound_load_factor) computed once for a load used many times.
inline double unbound_modulus_MPa_at(const UnboundProperties& u, double S_Nmm, double load_factor) {
  return u.E0_Pa * 1e-6 * confinement_factor(u, S_Nmm) * load_factor;
}
inline double unbound_modulus_MPa(const UnboundProperties& u, double S_Nmm, double wheel_load_N) {
  return unbound_modulus_MPa_at(u, S_Nmm, unbound_load_factor(u, wheel_load_N));
}

}  // namespace irme::materials
