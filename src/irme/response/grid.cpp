// Wavenumber quadrature for the Hankel integrals; see irme/response/detail/grid.hpp.
#include "irme/response/detail/grid.hpp"

#include "irme/response/detail/bessel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace irme::response::detail {
namespace {

struct GaussRule {
  std::vector<double> x, w;
  explicit GaussRule(int n) : x(n), w(n) {
    // Newton iteration on P_n (Numerical Recipes gauleg), ascending nodes.
    for (int i = 0; i < n; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double pp = 1.0;
      for (int it = 0; it < 100; ++it) {
        double p1 = 1.0, p2 = 0.0;
        for (int j = 1; j <= n; ++j) {
          const double p3 = p2;
          p2 = p1;
          p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
        }
        pp = n * (z * p1 - p2) / (z * z - 1.0);
        const double z1 = z;
        z = z1 - p1 / pp;
        if (std::fabs(z - z1) < 1e-16) break;
      }
      x[n - 1 - i] = z;
      w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
  }
};

const GaussRule& rule(int n) {
  static const GaussRule k(kKernelOrder), c(kCoarseKernelOrder), f(kFineOrder);
  return n == kKernelOrder ? k : n == kCoarseKernelOrder ? c : f;
}

// Θ: radians of the fastest oscillation across one fine piece (kFineOrder nodes).
constexpr double kTheta = 6.0 * std::numbers::pi;

// J2 without cancellation at small arguments.
inline double bessel_j2(double x, double j0x, double j1x) {
  if (x < 2.0) {
    const double h2 = 0.25 * x * x;
    double term = h2 / 2.0, sum = term;
    for (int k = 1; k < 30; ++k) {
      term *= -h2 / (k * (k + 2.0));
      sum += term;
      if (std::fabs(term) < 1e-17 * std::fabs(sum)) break;
    }
    return sum;
  }
  return 2.0 * j1x / x - j0x;
}

// T[k][c] = (2k+1)/2 · w_c · P_k(t_c): Legendre coefficients from values at the n kernel nodes
// (n = kKernelOrder or kCoarseKernelOrder; entries beyond n are zero).
using LegendreTable = std::array<std::array<double, kKernelOrder>, kKernelOrder>;
LegendreTable make_legendre_transform(int n) {
  LegendreTable t{};
  const auto& x = gauss_nodes(n);
  const auto& w = gauss_weights(n);
  for (int c = 0; c < n; ++c) {
    double p0 = 1.0, p1 = x[c];
    for (int k = 0; k < n; ++k) {
      const double pk = k == 0 ? p0 : p1;
      t[k][c] = 0.5 * (2.0 * k + 1.0) * w[c] * pk;
      if (k >= 1) {
        const double p2 = ((2.0 * k + 1.0) * x[c] * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
    }
  }
  return t;
}
const LegendreTable& legendre_transform(int n) {
  static const LegendreTable full = make_legendre_transform(kKernelOrder), coarse = make_legendre_transform(kCoarseKernelOrder);
  return n == kKernelOrder ? full : coarse;
}

}  // namespace

const std::vector<double>& gauss_nodes(int order) { return rule(order).x; }
const std::vector<double>& gauss_weights(int order) { return rule(order).w; }

int KernelGrid::first_exponent(double z) const {
  int j = 0;
  double h = H0;
  while (h < z && j > -2000) {
    h *= 2.0;
    --j;
  }
  return j;
}

Panel KernelGrid::first_panel(int j) const { return {0.0, std::ldexp(m_ref, j)}; }
Panel KernelGrid::geometric_panel(int e) const { return {std::ldexp(m_ref, e), std::ldexp(m_ref, e + 1)}; }

std::size_t KernelGrid::geometric_panels_below(int j, double m_cut) const {
  std::size_t n = 0;
  while (n + 1 < kMaxPanels && std::ldexp(m_ref, j + static_cast<int>(n)) < m_cut) ++n;
  return n;
}

KernelGrid make_kernel_grid(double reference_depth_m) {
  KernelGrid k;
  k.H0 = reference_depth_m;
  k.m_ref = kBeta / reference_depth_m;
  return k;
}

std::vector<double> kernel_nodes(const std::vector<Panel>& panels, int order) {
  const auto& gx = gauss_nodes(order);
  std::vector<double> m;
  m.reserve(panels.size() * static_cast<std::size_t>(order));
  for (const Panel& P : panels) {
    for (int c = 0; c < order; ++c) m.push_back(0.5 * (P.lo + P.hi) + 0.5 * (P.hi - P.lo) * gx[c]);
  }
  return m;
}

double radial_weight_nodes(const std::vector<Panel>& panels, const std::vector<char>& use, double a, double r) {
  double nodes = 0.0;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    if (!use[p]) continue;
    nodes += kFineOrder * std::max(1.0, std::ceil((panels[p].hi - panels[p].lo) * (r + a) / kTheta));
  }
  return nodes;
}

void panel_radial_weights(const Panel& panel, double a, double r, int order, double* out) {
  const int n = order;
  const auto& fx = gauss_nodes(kFineOrder);
  const auto& fw = gauss_weights(kFineOrder);
  const auto& T = legendre_transform(n);
  const double lo = panel.lo, hi = panel.hi;
  const int pieces = std::max(1, static_cast<int>(std::ceil((hi - lo) * (r + a) / kTheta)));
  const double width = (hi - lo) / pieces;
  std::array<double, kKernelOrder> M0m{}, M1m{}, M0{}, M1{}, M2{};
  constexpr int nf = kFineOrder;
  for (int s = 0; s < pieces; ++s) {
    const double half = 0.5 * width, mid = lo + (s + 0.5) * width;
    // Bessel factors at the piece's nodes, then their Legendre moments (loops over the nodes
    // innermost so that they vectorise).
    alignas(32) double b0[nf], b1[nf], b2[nf], b0m[nf], b1m[nf], t[nf], P0[nf], P1[nf];
    for (int g = 0; g < nf; ++g) {
      const double m = mid + half * fx[g];
      double j0a, j1a;
      bessel_j01(m * a, j0a, j1a);
      const double f = half * fw[g] * j1a;
      double j0 = 1.0, j1 = 0.0, j2 = 0.0;
      if (r > 0.0) {
        const double x = m * r;
        bessel_j01(x, j0, j1);
        j2 = bessel_j2(x, j0, j1);
      }
      b0[g] = f * j0;
      b1[g] = f * j1;
      b2[g] = f * j2;
      b0m[g] = b0[g] / m;
      b1m[g] = b1[g] / m;
      t[g] = (2.0 * m - lo - hi) / (hi - lo);
      P0[g] = 1.0;
      P1[g] = t[g];
    }
    for (int kk = 0; kk < n; ++kk) {
      const double* P = kk == 0 ? P0 : P1;
      double s0m = 0, s1m = 0, s0 = 0, s1 = 0, s2 = 0;
      for (int g = 0; g < nf; ++g) {
        s0m += b0m[g] * P[g];
        s1m += b1m[g] * P[g];
        s0 += b0[g] * P[g];
        s1 += b1[g] * P[g];
        s2 += b2[g] * P[g];
      }
      M0m[kk] += s0m;
      M1m[kk] += s1m;
      M0[kk] += s0;
      M1[kk] += s1;
      M2[kk] += s2;
      if (kk >= 1) {
        const double c1 = (2.0 * kk + 1.0) / (kk + 1.0), c0 = kk / (kk + 1.0);
        for (int g = 0; g < nf; ++g) {
          const double p2 = c1 * t[g] * P1[g] - c0 * P0[g];
          P0[g] = P1[g];
          P1[g] = p2;
        }
      }
    }
  }
  for (int c = 0; c < n; ++c) {
    double s0m = 0, s1m = 0, s0 = 0, s1 = 0, s2 = 0;
    for (int kk = 0; kk < n; ++kk) {
      s0m += T[kk][c] * M0m[kk];
      s1m += T[kk][c] * M1m[kk];
      s0 += T[kk][c] * M0[kk];
      s1 += T[kk][c] * M1[kk];
      s2 += T[kk][c] * M2[kk];
    }
    out[0 * n + c] = s0m;
    out[1 * n + c] = s1m;
    out[2 * n + c] = s0;
    out[3 * n + c] = s1;
    out[4 * n + c] = s2;
  }
}

void scatter_panel_weights(const double* w, std::size_t panel, int order, RadialWeights& W) {
  const auto n = static_cast<std::size_t>(order);
  std::vector<double>* dst[5] = {&W.w0m, &W.w1m, &W.w0, &W.w1, &W.w2};
  for (std::size_t k = 0; k < 5; ++k)
    for (std::size_t c = 0; c < n; ++c) (*dst[k])[panel * n + c] = w[k * n + c];
}

RadialWeights zero_radial_weights(std::size_t panels, int order) {
  RadialWeights W;
  for (auto* v : {&W.w0m, &W.w1m, &W.w0, &W.w1, &W.w2}) v->assign(panels * static_cast<std::size_t>(order), 0.0);
  return W;
}

RadialWeights radial_weights(const std::vector<Panel>& panels, const std::vector<char>& use, double a,
                             double r, int order) {
  RadialWeights W = zero_radial_weights(panels.size(), order);
  double w[5 * kKernelOrder];
  for (std::size_t p = 0; p < panels.size(); ++p) {
    if (!use[p]) continue;
    panel_radial_weights(panels[p], a, r, order, w);
    scatter_panel_weights(w, p, order, W);
  }
  return W;
}

}  // namespace irme::response::detail
