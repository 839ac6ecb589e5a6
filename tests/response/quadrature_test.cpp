// The production quadrature (geometric kernel panels + cached Bessel moments) against a
// brute-force integration of the same kernel on a dense uniform grid, for structures with
// extreme modulus ratios, thin layers and ν = 0.5 — checks that the panel layout resolves
// kernels far from the reference cases.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "irme/response/detail/kernel.hpp"
#include "irme/response/layered_elastic.hpp"

namespace {

namespace r = irme::response;
namespace d = irme::response::detail;

// u_z, σ_zz and σ_rr + σ_θθ under a single load on the axis (r = 0) at depth z in layer `lay`,
// by composite 20-point Gauss–Legendre on uniform panels up to m = 60/z (plus a fine first part).
struct Axis { double uz, szz, ssum; };
Axis brute_force(const r::Structure& s, double p, double a, double z, std::size_t lay) {
  const std::size_t n = s.layers.size();
  const auto G = [](const r::Layer& L) { return L.modulus_Pa / (2.0 * (1.0 + L.poisson)); };
  const double Gref = G(s.layers[0]);
  std::vector<d::KernelLayer> kl(n);
  std::vector<double> ztop(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    kl[i].rho = Gref / G(s.layers[i]);
    kl[i].nu = s.layers[i].poisson;
    kl[i].h = i + 1 < n ? s.layers[i].thickness_m : 0.0;
    kl[i].bonded = true;
    if (i + 1 < n) ztop[i + 1] = ztop[i] + s.layers[i].thickness_m;
  }
  // 20-point Gauss–Legendre nodes by Newton iteration.
  const int ng = 20;
  std::vector<double> gx(ng), gw(ng);
  for (int i = 0; i < ng; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (ng + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= ng; ++k) {
        const double p2 = ((2.0 * k - 1) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = ng * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) break;
    }
    gx[i] = x;
    gw[i] = 2.0 / ((1 - x * x) * dp * dp);
  }
  std::vector<d::LayerAmplitudes> amps;
  std::vector<double> work, e(n);
  Axis out{0, 0, 0};
  const double mmax = 60.0 / z, width = std::min(0.5 / a, 0.02 / s.layers[0].thickness_m * 10.0);
  std::vector<double> edges = {0.0};
  for (double m = 1e-4 / a; m < width; m *= 1.5) edges.push_back(m);
  for (double m = width; m < mmax + width; m += width) edges.push_back(m);
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
    const double lo = edges[k], hi = edges[k + 1];
    for (int g = 0; g < ng; ++g) {
      const double m = 0.5 * (lo + hi) + 0.5 * (hi - lo) * gx[g], w = 0.5 * (hi - lo) * gw[g];
      for (std::size_t i = 0; i + 1 < n; ++i) e[i] = std::exp(-m * kl[i].h);
      d::solve_kernel(m, kl, e.data(), amps, work);
      const bool finite = lay + 1 < n;
      const double sig = m * (z - ztop[lay]), t = finite ? m * (ztop[lay] + kl[lay].h - z) : 0.0;
      const auto v = d::evaluate_modes(kl[lay], amps[lay], finite, sig, std::exp(-sig), t, std::exp(-t));
      const double f = w * ::j1(m * a) * p * a;
      out.uz += f * v.U / (2.0 * Gref * m);
      out.szz += f * v.S;
      out.ssum += f * v.Sigma;
    }
  }
  return out;
}

TEST(Quadrature, MatchesBruteForceOnExtremeStructures) {
  const double p = 700e3, a = 0.1;
  struct Variant { std::vector<r::Layer> layers; };
  const std::vector<Variant> variants = {
      {{{0.2, 1e10, 0.35, {}}, {0.3, 1e7, 0.45, {}}, {r::kHalfSpace, 1e7, 0.45, {}}}},
      {{{0.05, 1e7, 0.5, {}}, {0.3, 1e10, 0.35, {}}, {r::kHalfSpace, 1e10, 0.35, {}}}},
      {{{0.02, 3e9, 0.35, {}}, {0.03, 6e9, 0.35, {}}, {0.5, 3e8, 0.5, {}}, {r::kHalfSpace, 3e7, 0.5, {}}}},
      {{{1.5, 5e9, 0.3, {}}, {r::kHalfSpace, 5e6, 0.5, {}}}}};
  for (const auto& v : variants) {
    r::Structure s;
    s.layers = v.layers;
    std::vector<r::EvaluationPoint> pts;
    std::vector<std::size_t> lay;
    double ztop = 0.0;
    for (std::size_t i = 0; i < s.layers.size(); ++i) {
      const double h = i + 1 < s.layers.size() ? s.layers[i].thickness_m : 1.0;
      for (double f : {0.3, 1.0}) {
        pts.push_back({0.0, 0.0, ztop + f * h, static_cast<int>(i + 1)});
        lay.push_back(i);
      }
      ztop += h;
    }
    const auto res = r::solve(s, {{0.0, 0.0, p, a}}, pts);
    double umax = 0;
    for (const auto& x : res) umax = std::max(umax, std::fabs(x.displacement_m[2]));
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Axis b = brute_force(s, p, a, pts[k].z_m, lay[k]);
      EXPECT_NEAR(res[k].displacement_m[2], b.uz, 1e-7 * umax) << "z " << pts[k].z_m;
      EXPECT_NEAR(res[k].stress_Pa.zz, b.szz, 1e-7 * p) << "z " << pts[k].z_m;
      EXPECT_NEAR(res[k].stress_Pa.xx + res[k].stress_Pa.yy, b.ssum, 1e-7 * p) << "z " << pts[k].z_m;
    }
  }
}

}  // namespace
