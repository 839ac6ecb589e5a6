// irme/response/detail/kernel.hpp — the layered-elastic kernel at one Hankel wavenumber m.
//
// Method: Love's strain function φ = J0(m r)·f(z)/m³ in each layer (Timoshenko & Goodier §140),
// written with decaying exponentials only, in local layer coordinates: modes e^{-σ}, σe^{-σ}
// (σ = m·(z − z_top), waves going down from the layer top) and e^{-t}, t·e^{-t}
// (t = m·(z_bottom − z), going up from the layer bottom). Only (1 − 2ν) appears, never its
// inverse, so ν = 0.5 works. Interface conditions are imposed by a bottom-up recursion
// u_i = R_i·d_i (reflection of the downgoing amplitudes d_i of layer i into its upgoing
// amplitudes u_i), which involves only factors e^{-m h} ≤ 1 and is stable for any thickness,
// number of layers or modulus ratio.
//
// Scaled state per mode (dimensionless; ρ_i = G_ref/G_i, G_ref the top layer's shear modulus):
//   Û = 2 G_ref m U,  V̂ = 2 G_ref m V  (u_z = ∫ w U J0(mr) dm, u_r = ∫ w V J1(mr) dm),
//   S (σ_zz, with J0), T (σ_rz, with J1), Σ (σ_rr + σ_θθ, with J0), g' (σ_rr − σ_θθ = −∫ w g' J2).
// A unit load in the transformed domain is S(0) = −1, T(0) = 0 (pressure pushes down).
// Units: none (all scaled); the caller supplies m in 1/m and thicknesses in m.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace irme::response::detail {

// One layer's material as the kernel needs it.
struct KernelLayer {
  double rho = 1.0;   // G_ref / G_i
  double nu = 0.35;   // Poisson's ratio
  double h = 0.0;     // thickness in m (unused for the half-space)
  // Interface below (finite layers only): k_hat_coef·(1/m) is the dimensionless spring
  // k/(2 G_ref m); bonded uses the bonded flag; frictionless is a spring of zero stiffness.
  bool bonded = true;
  double k_over_2Gref = 0.0;  // k / (2 G_ref), in 1/m
};

// Values of the six scaled quantities at one station for one wavenumber.
// (Lane = double, or a vector of wavenumbers in lanes.)
template <class Lane>
struct KernelValuesOf {
  Lane U{}, V{}, S{}, T{}, Sigma{}, gp{};
};
using KernelValues = KernelValuesOf<double>;

// Amplitudes of the four modes in every layer, for one wavenumber (the half-space has only
// d; its u is zero).
struct LayerAmplitudes {
  double d1 = 0, d2 = 0, u1 = 0, u2 = 0;
};

// Solves the layered system at wavenumber m for the unit surface load. `exp_mh[i]` must be
// e^{-m h_i} for finite layers. Writes one LayerAmplitudes per layer into `out` (resized).
// Scratch space is kept in `work` (resized as needed) so repeated calls do not allocate.
void solve_kernel(double m, const std::vector<KernelLayer>& layers, const double* exp_mh,
                  std::vector<LayerAmplitudes>& out, std::vector<double>& work);

// The same at `count` wavenumbers m[0..count), eight at a time in vector lanes (bit for bit the
// amplitudes solve_kernel gives each): exp_mh[j·(n−1) + i] = e^{-m_j h_i}; writes
// out[j·n + i] for wavenumber j and layer i (n = layers.size()).
void solve_kernels(const double* m, std::size_t count, const std::vector<KernelLayer>& layers, const double* exp_mh,
                   LayerAmplitudes* out, std::vector<double>& work);

// Evaluates the state in layer `layer` at local coordinates σ = m·(z − z_top) and, for finite
// layers, t = m·(z_bottom − z), with e_s = e^{-σ}, e_t = e^{-t}.
template <class Lane>
inline KernelValuesOf<Lane> evaluate_modes(const KernelLayer& L, Lane d1, Lane d2, Lane u1, Lane u2, bool finite, Lane sig, Lane es,
                                        Lane t, Lane et) {
  const double r = L.rho, nu = L.nu, q = 1.0 - 2.0 * nu;
  KernelValuesOf<Lane> v;
  const Lane A = d1 * es, B = d2 * es;  // downgoing
  // mode 1: [Û,V̂,S,T,Σ,g'] = E·[−ρ, −ρ, 1, 1, −1, −1]
  // mode 2: E·[ρ(−σ − 2q), ρ(1 − σ), q + σ, σ − 2ν, 1 + 4ν − σ, 1 − σ]
  v.U = r * (-A + B * (-sig - 2.0 * q));
  v.V = r * (-A + B * (1.0 - sig));
  v.S = A + B * (q + sig);
  v.T = A + B * (sig - 2.0 * nu);
  v.Sigma = -A + B * (1.0 + 4.0 * nu - sig);
  v.gp = -A + B * (1.0 - sig);
  if (finite) {
    const Lane C = u1 * et, D = u2 * et;  // upgoing
    // mode 3: E·[−ρ, ρ, −1, 1, 1, 1]
    // mode 4: E·[ρ(−t − 2q), −ρ(1 − t), −q − t, t − 2ν, −(1 + 4ν − t), −(1 − t)]
    v.U += r * (-C + D * (-t - 2.0 * q));
    v.V += r * (C - D * (1.0 - t));
    v.S += -C + D * (-q - t);
    v.T += C + D * (t - 2.0 * nu);
    v.Sigma += C - D * (1.0 + 4.0 * nu - t);
    v.gp += C - D * (1.0 - t);
  }
  return v;
}
inline KernelValues evaluate_modes(const KernelLayer& L, const LayerAmplitudes& a, bool finite,
                                   double sig, double es, double t, double et) {
  return evaluate_modes<double>(L, a.d1, a.d2, a.u1, a.u2, finite, sig, es, t, et);
}

}  // namespace irme::response::detail
