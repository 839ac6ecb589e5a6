// Wavenumber quadrature for the Hankel integrals; see irme/response/detail/grid.hpp.
#include "irme/response/detail/grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace irme::response::detail {
namespace {

struct GaussRule {
  std::vector<double> x, w;
  explicit GaussRule(int n) : x(n), w(n) {
    // Newton iteration on P_n from Chebyshev-like starting values (Numerical Recipes gauleg).
    for (int i = 0; i < n; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
      double pp = 0.0;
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
      x[n - 1 - i] = z;   // ascending
      w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
    }
  }
};

const GaussRule& rule() {
  static const GaussRule r(kGaussOrder);
  return r;
}

// Θ: radians of the fastest oscillation allowed across one piece.
constexpr double kTheta = 0.8 * 2.0 * std::numbers::pi;
// β: the geometric refinement reaches down to m = β / H_eq.
constexpr double kBeta = 0.05;

}  // namespace

const std::vector<double>& gauss_nodes() { return rule().x; }
const std::vector<double>& gauss_weights() { return rule().w; }

double BasePanels::lower(std::size_t p) const {
  if (p == 0) return 0.0;
  if (p <= breaks.size()) return breaks[p - 1];
  return delta0 * static_cast<double>(p - breaks.size());
}

std::size_t BasePanels::panels_below(double m_cut) const {
  if (!(m_cut > 0.0)) return 0;
  std::size_t p = 0;
  while (p <= breaks.size() && lower(p) < m_cut) ++p;
  if (p <= breaks.size()) return p;
  // Regular panels: lower(p) = Δ0·(p − J) for p > J = breaks.size().
  // Their count is ceil(m_cut/Δ0) − 1.
  const double extra = std::max(0.0, std::ceil(m_cut / delta0) - 1.0);
  return breaks.size() + 1 + static_cast<std::size_t>(extra);
}

BasePanels make_base_panels(double radius_m, double equivalent_depth_m) {
  BasePanels b;
  b.delta0 = kTheta / radius_m;
  const double m_low = kBeta / std::max(equivalent_depth_m, radius_m);
  int J = 0;
  while (b.delta0 * std::ldexp(1.0, -J) > m_low && J < 60) ++J;
  // breaks = b_J, ..., b_1 with b_j = Δ0·2^-j: base panel 0 is [0, b_J], panel J is [b_1, Δ0],
  // panel J + i is [i·Δ0, (i + 1)·Δ0].
  for (int j = J; j >= 1; --j) b.breaks.push_back(b.delta0 * std::ldexp(1.0, -j));
  return b;
}

void level_nodes(const BasePanels& base, int level, std::size_t panels, std::vector<double>& m,
                 std::vector<double>& w, std::vector<std::size_t>& offsets) {
  const auto& gx = gauss_nodes();
  const auto& gw = gauss_weights();
  m.clear();
  w.clear();
  offsets.assign(1, 0);
  const double max_width = base.delta0 * std::ldexp(1.0, -level);
  for (std::size_t p = 0; p < panels; ++p) {
    const double lo = base.lower(p), hi = base.upper(p);
    const int pieces = std::max(1, static_cast<int>(std::ceil((hi - lo) / max_width - 1e-9)));
    const double width = (hi - lo) / pieces;
    for (int s = 0; s < pieces; ++s) {
      const double a = lo + s * width;
      const double half = 0.5 * width, mid = a + half;
      for (int g = 0; g < kGaussOrder; ++g) {
        m.push_back(mid + half * gx[g]);
        w.push_back(half * gw[g]);
      }
    }
    offsets.push_back(m.size());
  }
}

}  // namespace irme::response::detail
