// Layered-elastic kernel at one wavenumber: stable bottom-up reflection recursion.
// See irme/response/detail/kernel.hpp for the formulation.
#include "irme/response/detail/kernel.hpp"
#include "irme/core/lanes.hpp"

#include <cmath>
#include <cstring>
#include <memory>
#include <type_traits>
#include <utility>

namespace irme::response::detail {
namespace {

// The kernel is written once for a lane type V: double (one wavenumber) or v8d (eight
// wavenumbers, core/lanes.hpp). Every lane performs the scalar code's operations in the scalar
// code's order (branches become per-lane selects that pick the value the branch would have
// computed; no fused multiply-adds), so a wavenumber's amplitudes are the same to the last bit
// whichever way and on whichever CPU it is solved.

[[gnu::always_inline]] inline double lane_abs(double x) { return std::fabs(x); }
[[gnu::always_inline]] inline v8d lane_abs(v8d x) {
  v8l b;
  std::memcpy(&b, &x, sizeof b);
  b &= 0x7fffffffffffffffLL;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
[[gnu::always_inline]] inline double pick(bool m, double a, double b) { return m ? a : b; }
template <class Mask>
[[gnu::always_inline]] inline v8d pick(Mask m, v8d a, v8d b) {
  return m ? a : b;
}
template <class V>
[[gnu::always_inline]] inline V splat(double x) {
  if constexpr (std::is_same_v<V, double>) return x;
  else return V{x, x, x, x, x, x, x, x};
}

template <class V>
using Col = std::array<V, 4>;

// Applies the upper/lower interface operators C_u, C_l to a state column [Û, V̂, S, T].
template <class V>
[[gnu::always_inline]] inline Col<V> apply_upper(const KernelLayer& L, V khat, const Col<V>& v) {
  if (L.bonded) return v;
  const V s = 1.0 / (1.0 + khat);
  return {v[0], v[2], v[3], s * khat * v[1]};
}
template <class V>
[[gnu::always_inline]] inline Col<V> apply_lower(const KernelLayer& L, V khat, const Col<V>& v) {
  if (L.bonded) return {-v[0], -v[1], -v[2], -v[3]};
  const V s = 1.0 / (1.0 + khat);
  return {-v[0], -v[2], -v[3], s * (v[3] - khat * v[1])};
}

// Solves M·X = B for 4×4 M (row-major, destroyed) and 4×2 B (overwritten by X), partial
// pivoting (per lane: the first row with the largest magnitude; a zero multiplier leaves its row).
template <class V>
[[gnu::always_inline]] inline void solve4x2(V M[4][4], V B[4][2]) {
  V inv_diag[4];
  #pragma GCC unroll 4
  for (int c = 0; c < 4; ++c) {
    V p = splat<V>(c);
    V best = lane_abs(M[c][c]);
    #pragma GCC unroll 4
    for (int r = c + 1; r < 4; ++r) {
      const V v = lane_abs(M[r][c]);
      const auto larger = v > best;
      best = pick(larger, v, best);
      p = pick(larger, splat<V>(r), p);
    }
    #pragma GCC unroll 4
    for (int r = c + 1; r < 4; ++r) {
      const auto swap = p == splat<V>(r);
      #pragma GCC unroll 4
      for (int k = 0; k < 4; ++k) {
        const V a = M[c][k];
        M[c][k] = pick(swap, M[r][k], a);
        M[r][k] = pick(swap, a, M[r][k]);
      }
      #pragma GCC unroll 2
      for (int j = 0; j < 2; ++j) {
        const V a = B[c][j];
        B[c][j] = pick(swap, B[r][j], a);
        B[r][j] = pick(swap, a, B[r][j]);
      }
    }
    const V inv = 1.0 / M[c][c];
    inv_diag[c] = inv;
    #pragma GCC unroll 4
    for (int r = c + 1; r < 4; ++r) {
      const V f = M[r][c] * inv;
      const auto zero = f == 0.0;
      #pragma GCC unroll 4
      for (int k = c + 1; k < 4; ++k) M[r][k] = pick(zero, M[r][k], M[r][k] - f * M[c][k]);
      B[r][0] = pick(zero, B[r][0], B[r][0] - f * B[c][0]);
      B[r][1] = pick(zero, B[r][1], B[r][1] - f * B[c][1]);
    }
  }
  #pragma GCC unroll 4
  for (int c = 3; c >= 0; --c) {
    #pragma GCC unroll 2
    for (int j = 0; j < 2; ++j) {
      V s = B[c][j];
      #pragma GCC unroll 4
      for (int k = c + 1; k < 4; ++k) s -= M[c][k] * B[k][j];
      B[c][j] = s * inv_diag[c];
    }
  }
}

// The kernel at the lanes' wavenumbers m: exp_mh(i) = e^{-m h_i} of finite layer i; RD holds
// R_i, D_i (8 values) per interface; amps(i) receives layer i's {d1, d2, u1, u2}.
template <class V, class Stored, class Exp, class Out>
[[gnu::always_inline]] inline void kernel_lanes(V m, const std::vector<KernelLayer>& layers, Exp exp_mh, Stored* RD_all, Out amps) {
  const std::size_t n = layers.size();
  // W: the state at the top of layer i+1 per unit downgoing amplitude (4×2), columns.
  Col<V> W0, W1;
  {
    const KernelLayer& L = layers[n - 1];
    const double r = L.rho, nu = L.nu, q = 1.0 - 2.0 * nu;
    W0 = {splat<V>(-r), splat<V>(-r), splat<V>(1.0), splat<V>(1.0)};
    W1 = {splat<V>(-2.0 * r * q), splat<V>(r), splat<V>(q), splat<V>(-2.0 * nu)};
  }
  for (std::size_t ii = n - 1; ii-- > 0;) {
    const KernelLayer& L = layers[ii];
    const double r = L.rho, nu = L.nu, q = 1.0 - 2.0 * nu;
    const V e = exp_mh(ii), x = m * L.h;
    Stored* RD = RD_all + 8 * ii;
    // The layer is opaque at this wavenumber where e^{-mh} < 1e-20: no wave crosses it, R = D = 0
    // to that relative precision, and the state at its top is that of its downgoing modes.
    const auto opaque = e < 1e-20;
    const V khat = L.bonded ? V{} : L.k_over_2Gref / m;
    // Bottom of layer ii: downgoing modes (A^b) and upgoing modes (B^b).
    const Col<V> Ab1 = {-r * e, -r * e, e, e};
    const Col<V> Ab2 = {r * (-x - 2.0 * q) * e, r * (1.0 - x) * e, (q + x) * e, (x - 2.0 * nu) * e};
    const Col<V> Bb3 = {splat<V>(-r), splat<V>(r), splat<V>(-1.0), splat<V>(1.0)};
    const Col<V> Bb4 = {splat<V>(-2.0 * r * q), splat<V>(-r), splat<V>(-q), splat<V>(-2.0 * nu)};
    const Col<V> c0 = apply_upper(L, khat, Bb3), c1 = apply_upper(L, khat, Bb4);
    const Col<V> c2 = apply_lower(L, khat, W0), c3 = apply_lower(L, khat, W1);
    const Col<V> b0 = apply_upper(L, khat, Ab1), b1 = apply_upper(L, khat, Ab2);
    V M[4][4], B[4][2];
    for (int k = 0; k < 4; ++k) {
      M[k][0] = c0[k];
      M[k][1] = c1[k];
      M[k][2] = c2[k];
      M[k][3] = c3[k];
      B[k][0] = -b0[k];
      B[k][1] = -b1[k];
    }
    solve4x2(M, B);
    const V zero{};
    RD[0] = pick(opaque, zero, B[0][0]); RD[1] = pick(opaque, zero, B[0][1]);  // R
    RD[2] = pick(opaque, zero, B[1][0]); RD[3] = pick(opaque, zero, B[1][1]);
    RD[4] = pick(opaque, zero, B[2][0]); RD[5] = pick(opaque, zero, B[2][1]);  // D
    RD[6] = pick(opaque, zero, B[3][0]); RD[7] = pick(opaque, zero, B[3][1]);
    // W at the top of layer ii: A^t + B^t·R (opaque: A^t).
    const Col<V> At1 = {splat<V>(-r), splat<V>(-r), splat<V>(1.0), splat<V>(1.0)};
    const Col<V> At2 = {splat<V>(-2.0 * r * q), splat<V>(r), splat<V>(q), splat<V>(-2.0 * nu)};
    const Col<V> Bt3 = {-r * e, r * e, -e, e};
    const Col<V> Bt4 = {r * (-x - 2.0 * q) * e, -r * (1.0 - x) * e, (-q - x) * e, (x - 2.0 * nu) * e};
    for (int k = 0; k < 4; ++k) {
      W0[k] = pick(opaque, At1[k], At1[k] + Bt3[k] * RD[0] + Bt4[k] * RD[2]);
      W1[k] = pick(opaque, At2[k], At2[k] + Bt3[k] * RD[1] + Bt4[k] * RD[3]);
    }
  }
  // Surface: S = −1, T = 0.
  const V a11 = W0[2], a12 = W1[2], a21 = W0[3], a22 = W1[3];
  const V det = a11 * a22 - a12 * a21;
  V d1 = -a22 / det, d2 = a21 / det;
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 1 < n) {
      const Stored* RD = RD_all + 8 * i;
      amps(i, d1, d2, RD[0] * d1 + RD[1] * d2, RD[2] * d1 + RD[3] * d2);
      const V n1 = RD[4] * d1 + RD[5] * d2;
      const V n2 = RD[6] * d1 + RD[7] * d2;
      d1 = n1;
      d2 = n2;
    } else {
      amps(i, d1, d2, V{}, V{});
    }
  }
}

// Eight wavenumbers m[0..7] in the lanes; out[l * n + i] for lane l and layer i.
IRME_LANE_CLONES void kernel_eight(const double* m, const std::vector<KernelLayer>& layers, const double* exp_mh, std::size_t nf,
                                   LayerAmplitudes* out, v8d* RD) {
  const std::size_t n = layers.size();
  v8d mv;
  std::memcpy(&mv, m, sizeof mv);
  const auto exp_of = [&](std::size_t i) __attribute__((always_inline)) {
    v8d e;
    for (int l = 0; l < 8; ++l) e[l] = exp_mh[std::size_t(l) * nf + i];
    return e;
  };
  const auto store = [&](std::size_t i, v8d d1, v8d d2, v8d u1, v8d u2) __attribute__((always_inline)) {
    for (int l = 0; l < 8; ++l) out[std::size_t(l) * n + i] = {d1[l], d2[l], u1[l], u2[l]};
  };
  kernel_lanes<v8d>(mv, layers, exp_of, RD, store);
}

// One wavenumber; out[i] for layer i.
void kernel_one(double m, const std::vector<KernelLayer>& layers, const double* exp_mh, LayerAmplitudes* out,
                std::vector<double>& work) {
  work.resize(8 * layers.size());
  const auto store = [&](std::size_t i, double d1, double d2, double u1, double u2) { out[i] = {d1, d2, u1, u2}; };
  kernel_lanes<double>(m, layers, [&](std::size_t i) { return exp_mh[i]; }, work.data(), store);
}

}  // namespace

void solve_kernel(double m, const std::vector<KernelLayer>& layers, const double* exp_mh,
                  std::vector<LayerAmplitudes>& out, std::vector<double>& work) {
  out.resize(layers.size());
  kernel_one(m, layers, exp_mh, out.data(), work);
}

void solve_kernels(const double* m, std::size_t count, const std::vector<KernelLayer>& layers, const double* exp_mh,
                   LayerAmplitudes* out, std::vector<double>& work) {
  const std::size_t n = layers.size(), nf = n - 1;
  const auto RD = std::make_unique<v8d[]>(8 * n);  // array new: aligned to the vector
  std::size_t j = 0;
  for (; j + 8 <= count; j += 8) kernel_eight(m + j, layers, exp_mh + j * nf, nf, out + j * n, RD.get());
  for (; j < count; ++j) kernel_one(m[j], layers, exp_mh + j * nf, out + j * n, work);
}

}  // namespace irme::response::detail
