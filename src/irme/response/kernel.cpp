// Layered-elastic kernel at one wavenumber: stable bottom-up reflection recursion.
// See irme/response/detail/kernel.hpp for the formulation.
#include "irme/response/detail/kernel.hpp"

#include <cmath>
#include <utility>

namespace irme::response::detail {
namespace {

using Col = std::array<double, 4>;

// Applies the upper/lower interface operators C_u, C_l to a state column [Û, V̂, S, T].
inline Col apply_upper(const KernelLayer& L, double khat, const Col& v) {
  if (L.bonded) return v;
  const double s = 1.0 / (1.0 + khat);
  return {v[0], v[2], v[3], s * khat * v[1]};
}
inline Col apply_lower(const KernelLayer& L, double khat, const Col& v) {
  if (L.bonded) return {-v[0], -v[1], -v[2], -v[3]};
  const double s = 1.0 / (1.0 + khat);
  return {-v[0], -v[2], -v[3], s * (v[3] - khat * v[1])};
}

// Solves M·X = B for 4×4 M (row-major, destroyed) and 4×2 B (overwritten by X), partial pivoting.
// The loops are unrolled (fixed sizes; the same operations in the same order).
inline void solve4x2(double M[4][4], double B[4][2]) {
  double inv_diag[4];
  #pragma GCC unroll 4
  for (int c = 0; c < 4; ++c) {
    int p = c;
    double best = std::fabs(M[c][c]);
    #pragma GCC unroll 4
    for (int r = c + 1; r < 4; ++r) {
      const double v = std::fabs(M[r][c]);
      if (v > best) { best = v; p = r; }
    }
    if (p != c) {
      #pragma GCC unroll 4
      for (int k = 0; k < 4; ++k) std::swap(M[c][k], M[p][k]);
      std::swap(B[c][0], B[p][0]);
      std::swap(B[c][1], B[p][1]);
    }
    const double inv = 1.0 / M[c][c];
    inv_diag[c] = inv;
    #pragma GCC unroll 4
    for (int r = c + 1; r < 4; ++r) {
      const double f = M[r][c] * inv;
      if (f == 0.0) continue;
      #pragma GCC unroll 4
      for (int k = c + 1; k < 4; ++k) M[r][k] -= f * M[c][k];
      B[r][0] -= f * B[c][0];
      B[r][1] -= f * B[c][1];
    }
  }
  #pragma GCC unroll 4
  for (int c = 3; c >= 0; --c) {
    #pragma GCC unroll 4
    for (int j = 0; j < 2; ++j) {
      double s = B[c][j];
      #pragma GCC unroll 4
      for (int k = c + 1; k < 4; ++k) s -= M[c][k] * B[k][j];
      B[c][j] = s * inv_diag[c];
    }
  }
}

}  // namespace

void solve_kernel(double m, const std::vector<KernelLayer>& layers, const double* exp_mh,
                  std::vector<LayerAmplitudes>& out, std::vector<double>& work) {
  const std::size_t n = layers.size();
  out.resize(n);
  // Per interface i (0..n-2): R_i (2×2) then D_i (2×2) = 8 doubles.
  work.resize(8 * (n > 0 ? n - 1 : 0) + 8);
  // W: the state at the top of layer i+1 per unit downgoing amplitude (4×2), columns.
  Col W0, W1;
  {
    const KernelLayer& L = layers[n - 1];
    const double r = L.rho, nu = L.nu, q = 1.0 - 2.0 * nu;
    W0 = {-r, -r, 1.0, 1.0};
    W1 = {-2.0 * r * q, r, q, -2.0 * nu};
  }
  for (std::size_t ii = n - 1; ii-- > 0;) {
    const KernelLayer& L = layers[ii];
    const double r = L.rho, nu = L.nu, q = 1.0 - 2.0 * nu;
    const double e = exp_mh[ii], x = m * L.h;
    double* RD = work.data() + 8 * ii;
    if (e < 1e-20) {
      // The layer is opaque at this wavenumber (e^{-mh} below 1e-20): no wave crosses it, R = D = 0
      // to that relative precision, and the state at its top is that of its downgoing modes.
      for (int k = 0; k < 8; ++k) RD[k] = 0.0;
      W0 = {-r, -r, 1.0, 1.0};
      W1 = {-2.0 * r * q, r, q, -2.0 * nu};
      continue;
    }
    const double khat = L.bonded ? 0.0 : L.k_over_2Gref / m;
    // Bottom of layer ii: downgoing modes (A^b) and upgoing modes (B^b).
    const Col Ab1 = {-r * e, -r * e, e, e};
    const Col Ab2 = {r * (-x - 2.0 * q) * e, r * (1.0 - x) * e, (q + x) * e, (x - 2.0 * nu) * e};
    const Col Bb3 = {-r, r, -1.0, 1.0};
    const Col Bb4 = {-2.0 * r * q, -r, -q, -2.0 * nu};
    const Col c0 = apply_upper(L, khat, Bb3), c1 = apply_upper(L, khat, Bb4);
    const Col c2 = apply_lower(L, khat, W0), c3 = apply_lower(L, khat, W1);
    const Col b0 = apply_upper(L, khat, Ab1), b1 = apply_upper(L, khat, Ab2);
    double M[4][4], B[4][2];
    for (int k = 0; k < 4; ++k) {
      M[k][0] = c0[k];
      M[k][1] = c1[k];
      M[k][2] = c2[k];
      M[k][3] = c3[k];
      B[k][0] = -b0[k];
      B[k][1] = -b1[k];
    }
    solve4x2(M, B);
    RD[0] = B[0][0]; RD[1] = B[0][1]; RD[2] = B[1][0]; RD[3] = B[1][1];  // R
    RD[4] = B[2][0]; RD[5] = B[2][1]; RD[6] = B[3][0]; RD[7] = B[3][1];  // D
    // W at the top of layer ii: A^t + B^t·R.
    const Col At1 = {-r, -r, 1.0, 1.0};
    const Col At2 = {-2.0 * r * q, r, q, -2.0 * nu};
    const Col Bt3 = {-r * e, r * e, -e, e};
    const Col Bt4 = {r * (-x - 2.0 * q) * e, -r * (1.0 - x) * e, (-q - x) * e, (x - 2.0 * nu) * e};
    for (int k = 0; k < 4; ++k) {
      W0[k] = At1[k] + Bt3[k] * RD[0] + Bt4[k] * RD[2];
      W1[k] = At2[k] + Bt3[k] * RD[1] + Bt4[k] * RD[3];
    }
  }
  // Surface: S = −1, T = 0.
  const double a11 = W0[2], a12 = W1[2], a21 = W0[3], a22 = W1[3];
  const double det = a11 * a22 - a12 * a21;
  double d1 = -a22 / det, d2 = a21 / det;
  for (std::size_t i = 0; i < n; ++i) {
    LayerAmplitudes& A = out[i];
    A.d1 = d1;
    A.d2 = d2;
    if (i + 1 < n) {
      const double* RD = work.data() + 8 * i;
      A.u1 = RD[0] * d1 + RD[1] * d2;
      A.u2 = RD[2] * d1 + RD[3] * d2;
      const double n1 = RD[4] * d1 + RD[5] * d2;
      const double n2 = RD[6] * d1 + RD[7] * d2;
      d1 = n1;
      d2 = n2;
    } else {
      A.u1 = A.u2 = 0.0;
    }
  }
}

}  // namespace irme::response::detail
