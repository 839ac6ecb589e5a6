// Layered elastic response: geometry caching (ResponseModel), Hankel integration and the
// superposition of circular loads in Cartesian coordinates. Method: docs/response.md.
#include "irme/response/layered_elastic.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include <Eigen/Eigenvalues>
#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/response/detail/grid.hpp"
#include "irme/response/detail/radial_weight_cache.hpp"
#include "irme/response/detail/half_space.hpp"
#include "irme/response/detail/kernel.hpp"
#include "irme/core/lanes.hpp"
#include "irme/response/detail/surface.hpp"

namespace irme::response {

using detail::KernelLayer;
using detail::KernelValues;
using detail::LayerAmplitudes;

namespace {

constexpr double kInterfaceTolerance_m = 1e-9;
// Bessel evaluation nodes allowed for one model (about 10 s of work).
constexpr double kMaxBesselNodes = 1e8;
// Extra cut-off margin for the residual kernels of split pairs (cheap: their cut-off is
// C/(2h1 - z), not C/z); brings them from ~1e-9 to ~1e-10 of the family scale.
constexpr double kResidualMargin = 4.0;

// Dot product with four accumulators (lets the compiler vectorise without -ffast-math).
inline double dot(const double* a, const double* b, std::size_t n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

// The stress integrals of two pairs A and B of one station over one node range in one pass:
// Σ v_S·w0, Σ v_T·w1, Σ v_Σ·w0, Σ v_D·w2 (vertical points: the first and third), each summed as
// dot() sums (accumulator k takes the nodes i ≡ k mod 4, then (s0 + s1) + (s2 + s3)), so each
// pair's results are dot()'s to the last bit whatever the other pair is. In the lanes of an
// eight-double vector (core/lanes.hpp): lanes 0–3 are A's accumulators, lanes 4–7 B's; a lone
// pair is computed as both A and B. n is a multiple of 4 (kKernelOrder or kCoarseKernelOrder
// nodes per panel).
[[gnu::always_inline]] inline v8d two(const double* a, const double* b) {
  v4d x, y;
  std::memcpy(&x, a, sizeof x);
  std::memcpy(&y, b, sizeof y);
  return __builtin_shufflevector(x, y, 0, 1, 2, 3, 4, 5, 6, 7);
}
[[gnu::always_inline]] inline void split(const v8d& a, double& A, double& B) {
  A = (a[0] + a[1]) + (a[2] + a[3]);
  B = (a[4] + a[5]) + (a[6] + a[7]);
}
IRME_LANE_CLONES void dot_vertical_two(const double* vS, const double* vSig, const double* wA, const double* wB, std::size_t n,
                                       double outA[2], double outB[2]) {
  static_assert(detail::kKernelOrder % 4 == 0 && detail::kCoarseKernelOrder % 4 == 0);
  v8d a = {}, c = {};
  for (std::size_t i = 0; i + 4 <= n; i += 4) {
    const v8d w = two(wA + i, wB + i), x = two(vS + i, vS + i), y = two(vSig + i, vSig + i);
    a += x * w;
    c += y * w;
  }
  split(a, outA[0], outB[0]);
  split(c, outA[1], outB[1]);
}
IRME_LANE_CLONES void dot_stress_two(const double* vS, const double* vT, const double* vSig, const double* vD, const double* w0A,
                                     const double* w1A, const double* w2A, const double* w0B, const double* w1B, const double* w2B,
                                     std::size_t n, double outA[4], double outB[4]) {
  v8d a = {}, b = {}, c = {}, d = {};
  for (std::size_t i = 0; i + 4 <= n; i += 4) {
    const v8d w = two(w0A + i, w0B + i), wT = two(w1A + i, w1B + i), wD = two(w2A + i, w2B + i);
    const v8d x = two(vS + i, vS + i), y = two(vSig + i, vSig + i), sT = two(vT + i, vT + i), sD = two(vD + i, vD + i);
    a += x * w;
    c += y * w;
    b += sT * wT;
    d += sD * wD;
  }
  split(a, outA[0], outB[0]);
  split(b, outA[1], outB[1]);
  split(c, outA[2], outB[2]);
  split(d, outA[3], outB[3]);
}

// One station's kernel values at wavenumber nodes (see ResponseModel::Impl::run): the
// amplitudes of its layer (minus the top layer's half-space for a residual station), the modes at
// its local coordinates, the surface's half-space subtracted, stored at out[q·N + j] for the
// quantities q some pair integrates. Eight (or four) nodes at a time in vector lanes, each lane
// doing the one-node operations in their order (the same values to the last bit).
struct StationNodes {
  const detail::KernelLayer* layer_material;
  const detail::LayerAmplitudes* amps;  // [node · n_layers + layer]
  std::size_t n_layers, layer;
  bool finite, residual, surface;
  double nu0;
  detail::KernelValues hs;  // the top layer's homogeneous half-space at the surface
  const double *km, *es, *et;  // es, et: this station's e^{-σ}, e^{-t} per node
  double sigma_len, t_len;
  std::size_t N;
  bool store_uv, store_tg;
  double* out;
};

template <class Lane>
[[gnu::always_inline]] inline void station_nodes(const StationNodes& s, std::size_t j) {
  constexpr std::size_t L = sizeof(Lane) / sizeof(double);
  Lane m, es, et, d1, d2, u1, u2;
  std::memcpy(&m, s.km + j, sizeof m);
  std::memcpy(&es, s.es + j, sizeof es);
  std::memcpy(&et, s.et + j, sizeof et);
  double a[4][L];
  for (std::size_t l = 0; l < L; ++l) {
    const detail::LayerAmplitudes& am = s.amps[(j + l) * s.n_layers + s.layer];
    a[0][l] = am.d1;
    a[1][l] = am.d2;
    a[2][l] = am.u1;
    a[3][l] = am.u2;
  }
  std::memcpy(&d1, a[0], sizeof d1);
  std::memcpy(&d2, a[1], sizeof d2);
  std::memcpy(&u1, a[2], sizeof u1);
  std::memcpy(&u2, a[3], sizeof u2);
  if (s.residual) {
    // Minus the homogeneous half-space of the top layer's material (d1 = −2ν, d2 = −1).
    d1 += 2.0 * s.nu0;
    d2 += 1.0;
  }
  auto v = detail::evaluate_modes<Lane>(*s.layer_material, d1, d2, u1, u2, s.finite, m * s.sigma_len, es, m * s.t_len, et);
  if (s.surface) {
    v.U -= s.hs.U;  // ρ_0 = 1
    v.V -= s.hs.V;
    v.S = Lane{};  // the boundary conditions S = −1, T = 0 hold exactly for both
    v.T = Lane{};
    v.Sigma -= s.hs.Sigma;
    v.gp -= s.hs.gp;
  }
  double* out = s.out + j;
  const std::size_t N = s.N;
  if (s.store_uv) {
    std::memcpy(out, &v.U, sizeof v.U);
    std::memcpy(out + N, &v.V, sizeof v.V);
  }
  std::memcpy(out + 2 * N, &v.S, sizeof v.S);
  std::memcpy(out + 4 * N, &v.Sigma, sizeof v.Sigma);
  if (s.store_tg) {
    std::memcpy(out + 3 * N, &v.T, sizeof v.T);
    std::memcpy(out + 5 * N, &v.gp, sizeof v.gp);
  }
}

IRME_LANE_CLONES void station_values(const StationNodes& s, std::size_t first, std::size_t count) {
  std::size_t j = first;
  for (; j + 8 <= first + count; j += 8) station_nodes<v8d>(s, j);
  for (; j + 4 <= first + count; j += 4) station_nodes<v4d>(s, j);
  for (; j < first + count; ++j) station_nodes<double>(s, j);
}

// Odemark equivalent depth of the structure on the half-space's modulus.
double equivalent_depth(const Structure& s) {
  const double En = s.layers.back().modulus_Pa;
  double H = 0.0;
  for (std::size_t i = 0; i + 1 < s.layers.size(); ++i) {
    H += s.layers[i].thickness_m * (1.0 + std::cbrt(s.layers[i].modulus_Pa / En));
  }
  return H;
}

void validate_loads(const std::vector<CircularLoad>& loads) {
  if (loads.empty()) throw InputError("/loads", "no loads given (need at least one)");
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const auto& l = loads[i];
    const std::string w = "/loads/" + std::to_string(i);
    if (!std::isfinite(l.x_m)) throw InputError(w + "/x", fmt::format("not finite: {}", l.x_m));
    if (!std::isfinite(l.y_m)) throw InputError(w + "/y", fmt::format("not finite: {}", l.y_m));
    if (!(std::isfinite(l.pressure_Pa) && l.pressure_Pa > 0.0)) {
      throw InputError(w + "/pressure",
                       fmt::format("pressure must be positive and finite (Pa), got {}", l.pressure_Pa));
    }
    if (!(std::isfinite(l.radius_m) && l.radius_m > 0.0)) {
      throw InputError(w + "/radius",
                       fmt::format("radius must be positive and finite (m), got {}", l.radius_m));
    }
  }
}

struct Station {
  std::size_t layer = 0;  // 0-based
  double z = 0.0;         // depth used (snapped to the interface / surface)
  bool surface = false;   // z == 0 in layer 0: the homogeneous half-space is subtracted
  bool residual = false;  // z > 0 in layer 0, the homogeneous half-space kernel subtracted
  double sigma_len = 0.0, t_len = 0.0;  // z − z_top, z_bottom − z (m)
  // Wavenumber panels (detail::KernelGrid), fixed by this station alone: first panel F_j, then
  // n_geo geometric panels G_j, G_{j+1}, ...; none at all when no integral is needed.
  int first_j = 0;
  std::size_t n_geo = 0;
  bool integrates = false;
  bool vertical_only = true;  // every point evaluated here is vertical-only: T and g' unused
  // Node ranges [f_node, f_node + f_nodes) and [g_node, g_node + g_nodes) in the model's node
  // layout (f_nodes: the kernel order).
  std::size_t f_node = 0, f_nodes = 0, g_node = 0, g_nodes = 0;
  bool needs(std::size_t j) const {
    return integrates && ((j >= f_node && j < f_node + f_nodes) || (j >= g_node && j < g_node + g_nodes));
  }
};

}  // namespace

struct ResponseModel::Impl {
  std::vector<CircularLoad> loads;
  std::vector<EvaluationPoint> points;
  std::vector<double> thickness;  // finite layers
  std::size_t n_layers = 0;
  double cutoff_C = 32.0;

  std::vector<Station> stations;
  std::vector<std::array<std::size_t, 2>> point_station;  // two stations when interpolated
  std::vector<double> point_lambda;                       // weight of the second station

  detail::KernelGrid grid;
  std::vector<detail::Panel> panels;  // first panels F_j (j descending), then G_e_min, G_e_min+1, ...
  std::vector<double> km;      // kernel nodes
  std::vector<double> exp_mh;  // [node * nfinite + i]
  std::vector<double> es, et;  // [station * N + node]

  std::vector<detail::RadialWeights> radial;  // per unique (load radius, distance)

  struct Pair {
    std::size_t point = 0, load = 0, station = 0, radial = 0;
    int side = 0;  // which of the point's stations
    int half_space = -1;  // index into half_space_coef when the station is a residual one
    double r = 0.0, c = 1.0, s = 0.0;
  };
  std::vector<Pair> pairs;
  std::vector<detail::HalfSpaceCoefficients> half_space_coef;
  // Each pair's operands for integrate(), laid out by build() (pointers into values and radial).
  struct PairPlan {
    const double* v = nullptr;  // the station's values; null when the station does not integrate
    const double *w0 = nullptr, *w1 = nullptr, *w2 = nullptr;  // the pair's radial weights
    std::size_t qf = 0, nf = 0, qg = 0, ng = 0;  // the station's node ranges
    std::size_t acc = 0;                          // 2·point + side
    double pa = 0.0, c = 1.0, s = 0.0;            // p·a of the load; the pair's direction
    bool vertical = false;
    bool with_next = false;  // the next pair is of the same station and kind
    bool plain = true;       // no surface or half-space term
  };
  std::vector<PairPlan> plan;
  void make_plan();

  // Scratch (solve() is const but reuses these; one object per thread).
  mutable std::vector<LayerAmplitudes> all_amps;  // [node * n_layers + layer]
  mutable std::vector<double> work;
  mutable std::vector<std::array<double, 4>> integrals;  // per pair: S, T, Σ, D
  mutable std::vector<KernelLayer> klayers;
  mutable std::vector<std::array<double, 2>> strain_coef;  // per layer of the solve: (1 + ν)/E, ν/E
  mutable std::vector<double> values;  // [(station * 6 + q) * N + node]
  mutable std::vector<std::array<double, 9>> acc;  // per point and side: ux uy uz sxx syy szz sxy sxz syz

  SolverOptions options;
  double grid_heq = 0.0;  // equivalent depth the grid was laid out for

  std::vector<std::size_t> pair_begin;  // per point (and one past the last): its first pair

  void build(const Structure& s, const SolverOptions& o);
  void run(const Structure& s, std::vector<PointResponse>& out);
  // run() in stages (ResponseModel::begin/nodes/evaluate).
  void begin(const Structure& s);
  void nodes(std::size_t part, std::size_t parts);
  void evaluate(std::size_t first_point, std::size_t last_point, std::vector<PointResponse>& out);
  void evaluate_strains(std::size_t first_point, std::size_t last_point, SymmetricTensor* out);
  // evaluate()'s first stage: the points' integrals summed into acc.
  void integrate(std::size_t first_point, std::size_t last_point);
  // A point's summed field (displacements, stresses; between its two stations by λ).
  std::array<double, 9> field(std::size_t p) const {
    std::array<double, 9> a = acc[2 * p];
    if (const double lam = point_lambda[p]; lam > 0.0) {
      for (int k = 0; k < 9; ++k) a[k] = (1.0 - lam) * a[k] + lam * acc[2 * p + 1][k];
    }
    return a;
  }
  // The strain of a point from its field, with its layer's (1 + ν)/E and ν/E.
  SymmetricTensor strain_of(std::size_t p, const std::array<double, 9>& a) const {
    const auto [c1, c0] = strain_coef[stations[point_station[p][0]].layer];
    if (points[p].vertical_only) return {0.0, 0.0, c1 * a[5] - c0 * (a[3] + a[5]), 0.0, 0.0, 0.0};
    const double tr = a[3] + a[4] + a[5];
    return {c1 * a[3] - c0 * tr, c1 * a[4] - c0 * tr, c1 * a[5] - c0 * tr, c1 * a[6], c1 * a[7], c1 * a[8]};
  }
  const Structure* structure = nullptr;  // of the solve in stages
};

void ResponseModel::Impl::build(const Structure& s, const SolverOptions& o) {
  s.validate();
  options = o;
  stations.clear();
  point_station.clear();
  point_lambda.clear();
  radial.clear();
  pairs.clear();
  half_space_coef.clear();
  validate_loads(loads);
  n_layers = s.layers.size();
  thickness.clear();
  for (std::size_t i = 0; i + 1 < n_layers; ++i) thickness.push_back(s.layers[i].thickness_m);
  if (o.kernel_order != detail::kKernelOrder && o.kernel_order != detail::kCoarseKernelOrder)
    throw InputError("kernel_order", fmt::format("must be {} or {}, got {}", detail::kKernelOrder, detail::kCoarseKernelOrder, o.kernel_order));
  const double tol = std::clamp(o.relative_tolerance, 1e-14, 1e-2);
  cutoff_C = std::log(1.0 / tol) + 8.0;

  // Stations: unique (layer, depth).
  std::vector<double> z_top(n_layers, 0.0), z_bot(n_layers, kHalfSpace);
  for (std::size_t i = 0; i + 1 < n_layers; ++i) {
    z_bot[i] = z_top[i] + thickness[i];
    z_top[i + 1] = z_bot[i];
  }
  std::map<std::tuple<std::size_t, double, bool>, std::size_t> station_of;
  const auto station_for = [&](std::size_t layer, double z, bool residual = false) {
    auto it = station_of.find({layer, z, residual});
    if (it == station_of.end()) {
      Station st;
      st.layer = layer;
      st.z = z;
      st.surface = (z == 0.0 && layer == 0);
      st.residual = residual;
      st.sigma_len = z - z_top[layer];
      st.t_len = layer + 1 < n_layers ? z_bot[layer] - z : 0.0;
      it = station_of.emplace(std::make_tuple(layer, z, residual), stations.size()).first;
      stations.push_back(st);
    }
    return it->second;
  };
  double a_min = kHalfSpace;
  for (const auto& l : loads) a_min = std::min(a_min, l.radius_m);
  const double z_near = 1e-4 * std::min(a_min, n_layers > 1 ? thickness[0] : kHalfSpace);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto& pt = points[p];
    const std::string w = "/points/" + std::to_string(p);
    if (!std::isfinite(pt.x_m)) throw PointError(p, w + "/x", fmt::format("not finite: {}", pt.x_m));
    if (!std::isfinite(pt.y_m)) throw PointError(p, w + "/y", fmt::format("not finite: {}", pt.y_m));
    if (!std::isfinite(pt.z_m) || pt.z_m < 0.0) {
      throw PointError(p, w + "/z", fmt::format("depth must be >= 0 (below the surface), got {}", pt.z_m));
    }
    if (pt.layer < 0 || static_cast<std::size_t>(pt.layer) > n_layers) {
      throw PointError(p, w + "/layer", fmt::format("layer must be 1..{} (or 0 for automatic), got {}",
                                                 n_layers, pt.layer));
    }
    double z = pt.z_m;
    if (z <= kInterfaceTolerance_m) z = 0.0;
    // Layer containing z (the upper one on an interface).
    std::size_t lay = 0;
    while (lay + 1 < n_layers && z > z_bot[lay] + kInterfaceTolerance_m) ++lay;
    const bool on_bottom = lay + 1 < n_layers && std::fabs(z - z_bot[lay]) <= kInterfaceTolerance_m;
    if (on_bottom) z = z_bot[lay];
    std::size_t chosen = lay;
    if (pt.layer > 0) {
      const std::size_t want = static_cast<std::size_t>(pt.layer - 1);
      if (on_bottom && want == lay + 1) {
        chosen = lay + 1;
      } else if (want != lay) {
        throw PointError(p, w + "/layer",
                         fmt::format("point at z = {} m lies in layer {}{}, not in layer {}", pt.z_m, lay + 1,
                                     on_bottom ? fmt::format(" (or {} below the interface)", lay + 2) : "",
                                     pt.layer));
      }
    }
    // Points in the top layer closer to the surface than z_near are interpolated linearly
    // between the surface and z_near (error ~ (z/a)² ~ 1e-8; the direct integral would need
    // wavenumbers up to C/z).
    if (chosen == 0 && z > 0.0 && z < z_near) {
      point_station.push_back({station_for(0, 0.0), station_for(0, z_near)});
      point_lambda.push_back(z / z_near);
    } else {
      const std::size_t sid = station_for(chosen, z);
      point_station.push_back({sid, sid});
      point_lambda.push_back(0.0);
    }
  }

  // Kernel panels on the structure's equivalent depth (3× margin for later moduli): the
  // reference depth H0 of the grid depends on the structure and the loads only. A station deeper
  // than H0 has a narrower first panel of its own (KernelGrid::first_exponent), so that e^{-m·z}
  // is resolved; it does not change the panels of the other stations.
  // A given H0 is taken where it resolves the structure (the re-layout rule of begin()).
  if (!(o.reference_depth_m >= 0.0) || !std::isfinite(o.reference_depth_m))
    throw InputError("reference_depth_m", fmt::format("must be >= 0 and finite, got {}", o.reference_depth_m));
  grid_heq = equivalent_depth(s);
  double H0 = 3.0 * grid_heq;
  if (o.reference_depth_m > 0.0 && grid_heq <= 1.25 * o.reference_depth_m / 3.0) {
    H0 = o.reference_depth_m;
    grid_heq = H0 / 3.0;
  }
  if (!(H0 > 0.0)) H0 = a_min;
  grid = detail::make_kernel_grid(H0);

  // Pairs; radial weight sets shared by every pair with the same (radius, distance).
  const double h1 = n_layers > 1 ? thickness[0] : kHalfSpace;
  const double split_ratio = o.near_surface_split_ratio;
  std::map<std::pair<double, double>, std::size_t> radial_of;
  for (std::size_t p = 0; p < points.size(); ++p) {
    for (int side = 0; side < (point_lambda[p] > 0.0 ? 2 : 1); ++side) {
      for (std::size_t l = 0; l < loads.size(); ++l) {
        Pair pr;
        pr.point = p;
        pr.load = l;
        pr.side = side;
        const double dx = points[p].x_m - loads[l].x_m, dy = points[p].y_m - loads[l].y_m;
        pr.r = std::hypot(dx, dy);
        if (pr.r > 0.0) {
          pr.c = dx / pr.r;
          pr.s = dy / pr.r;
        }
        std::size_t sid = point_station[p][side];
        {
          const Station& st = stations[sid];
          const double a = loads[l].radius_m, r = pr.r, z = st.z;
          // The split (see SolverOptions::near_surface_split_ratio): the homogeneous half-space
          // field (detail/half_space.hpp) plus the layered-minus-half-space residual, whose
          // kernel decays like e^{-m(2h1 - z)}. Only where the direct integral is costly (its
          // Bessel moments need about 22·(r + a)/z nodes) and the point is far enough outside
          // (or inside) the loaded circle's edge for the half-space quadrature.
          if (st.layer == 0 && !st.surface && (r + a) > split_ratio * z &&
              detail::half_space_field_applies(a, r, z)) {
            sid = station_for(0, z, true);
            pr.half_space = static_cast<int>(half_space_coef.size());
            half_space_coef.push_back(detail::half_space_coefficients(a, r, z));
          }
        }
        pr.station = sid;
        const auto key = std::make_pair(loads[l].radius_m, pr.r);
        auto it = radial_of.find(key);
        if (it == radial_of.end()) it = radial_of.emplace(key, radial_of.size()).first;
        pr.radial = it->second;
        pairs.push_back(pr);
      }
    }
  }
  pair_begin.assign(points.size() + 1, pairs.size());
  for (std::size_t k = pairs.size(); k-- > 0;) pair_begin[pairs[k].point] = k;
  // The panels of each station, from its own depth and cut-off.
  int e_min = 0, e_end = 0;  // geometric panels G_e for e_min <= e < e_end
  std::vector<int> first_exponents;
  std::vector<char> used(stations.size(), 0);
  for (const Pair& pr : pairs) {
    used[pr.station] = 1;
    if (!points[pr.point].vertical_only) stations[pr.station].vertical_only = false;
  }
  for (std::size_t sid = 0; sid < stations.size(); ++sid) {
    Station& st = stations[sid];
    if (!used[sid]) continue;  // every pair of the point went to its split (residual) station
    double m_cut;
    if (st.surface) m_cut = n_layers > 1 ? cutoff_C / (2.0 * h1) : 0.0;
    else if (st.residual) m_cut = n_layers > 1 ? (cutoff_C + kResidualMargin) / (2.0 * h1 - st.z) : 0.0;
    else m_cut = cutoff_C / st.z;
    st.integrates = m_cut > 0.0;
    if (!st.integrates) continue;
    st.first_j = grid.first_exponent(st.z);
    st.n_geo = grid.geometric_panels_below(st.first_j, m_cut);
    if (first_exponents.empty()) {
      e_min = st.first_j;
      e_end = st.first_j + static_cast<int>(st.n_geo);
    } else {
      e_min = std::min(e_min, st.first_j);
      e_end = std::max(e_end, st.first_j + static_cast<int>(st.n_geo));
    }
    first_exponents.push_back(st.first_j);
  }
  std::sort(first_exponents.begin(), first_exponents.end(), std::greater<>());
  first_exponents.erase(std::unique(first_exponents.begin(), first_exponents.end()), first_exponents.end());
  panels.clear();
  for (int j : first_exponents) panels.push_back(grid.first_panel(j));
  const std::size_t n_first = panels.size();
  for (int e = e_min; e < e_end; ++e) panels.push_back(grid.geometric_panel(e));
  const std::size_t K = static_cast<std::size_t>(o.kernel_order);
  for (Station& st : stations) {
    if (!st.integrates) continue;
    const auto f = std::find(first_exponents.begin(), first_exponents.end(), st.first_j);
    st.f_node = static_cast<std::size_t>(f - first_exponents.begin()) * K;
    st.f_nodes = K;
    st.g_node = (n_first + static_cast<std::size_t>(st.first_j - e_min)) * K;
    st.g_nodes = st.n_geo * K;
  }
  // Panels each (radius, distance) needs: the union over its pairs' stations.
  std::vector<std::vector<char>> radial_use(radial_of.size(), std::vector<char>(panels.size(), 0));
  std::vector<std::size_t> radial_panels(radial_of.size(), 0);
  std::vector<std::array<std::size_t, 3>> radial_first(radial_of.size());  // (point, load, station) needing the most panels
  for (const Pair& pr : pairs) {
    const Station& st = stations[pr.station];
    if (!st.integrates) continue;
    auto& use = radial_use[pr.radial];
    use[st.f_node / K] = 1;
    for (std::size_t q = 0; q < st.n_geo; ++q) use[st.g_node / K + q] = 1;
    if (1 + st.n_geo > radial_panels[pr.radial]) {
      radial_panels[pr.radial] = 1 + st.n_geo;
      radial_first[pr.radial] = {pr.point, pr.load, pr.station};
    }
  }
  // Cost guard: the Bessel moments of one (a, r) need about 16·m_cut·(r + a)/(6π) nodes. A
  // point micrometres deep (or under a top layer micrometres thin) metres from a load would
  // take minutes or never finish; refuse it with the reason instead of hanging.
  {
    double total = 0.0, worst = 0.0;
    std::size_t worst_idx = 0;
    for (const auto& [key, idx] : radial_of) {
      const double n = detail::radial_weight_nodes(panels, radial_use[idx], key.first, key.second);
      total += n;
      if (!(n <= worst)) {
        worst = n;
        worst_idx = idx;
      }
    }
    if (!(total <= kMaxBesselNodes)) {
      const auto [p, l, sid] = radial_first[worst_idx];
      const Station& st = stations[sid];
      const std::string why =
          st.surface ? fmt::format("a point at the surface (top layer {} m thick)", h1)
                     : fmt::format("a point evaluated at depth {} m", st.z);
      throw PointError(p, "/points/" + std::to_string(p),
                       fmt::format("too costly to evaluate: {} at {} m from load {} (radius {} m) needs "
                                   "about {:.3g} Bessel evaluations (limit {:.3g}; the count grows like "
                                   "distance/depth); give a deeper point, a thicker top layer or a "
                                   "nearer load",
                                   why, std::hypot(points[p].x_m - loads[l].x_m, points[p].y_m - loads[l].y_m),
                                   l, loads[l].radius_m, total, kMaxBesselNodes));
    }
  }
  radial.resize(radial_of.size());
  for (const auto& [key, idx] : radial_of) {
    radial[idx] = detail::radial_weights(o.radial_weight_cache.get(), panels, radial_use[idx], key.first, key.second, o.kernel_order);
  }

  km = detail::kernel_nodes(panels, o.kernel_order);
  const std::size_t N = km.size(), nf = thickness.size();
  exp_mh.resize(N * nf);
  for (std::size_t j = 0; j < N; ++j) {
    for (std::size_t i = 0; i < nf; ++i) exp_mh[j * nf + i] = std::exp(-km[j] * thickness[i]);
  }
  es.assign(stations.size() * N, 0.0);
  et.assign(stations.size() * N, 0.0);
  for (std::size_t sid = 0; sid < stations.size(); ++sid) {
    for (std::size_t j = 0; j < N; ++j) {
      if (!stations[sid].needs(j)) continue;
      es[sid * N + j] = std::exp(-km[j] * stations[sid].sigma_len);
      et[sid * N + j] = std::exp(-km[j] * stations[sid].t_len);
    }
  }
  values.assign(stations.size() * 6 * N, 0.0);
  make_plan();
}

void ResponseModel::Impl::make_plan() {
  const std::size_t N = km.size();
  plan.assign(pairs.size(), {});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Pair& pr = pairs[k];
    const Station& st = stations[pr.station];
    PairPlan& P = plan[k];
    P.vertical = points[pr.point].vertical_only;
    P.with_next = k + 1 < pairs.size() && pairs[k + 1].station == pr.station && points[pairs[k + 1].point].vertical_only == P.vertical;
    P.acc = 2 * pr.point + static_cast<std::size_t>(pr.side);
    P.pa = loads[pr.load].pressure_Pa * loads[pr.load].radius_m;
    P.c = pr.c;
    P.s = pr.s;
    P.plain = !st.surface && pr.half_space < 0;
    if (!st.integrates) continue;
    P.v = values.data() + pr.station * 6 * N;
    const detail::RadialWeights& W = radial[pr.radial];
    P.w0 = W.w0.data();
    P.w1 = W.w1.data();
    P.w2 = W.w2.data();
    P.qf = st.f_node;
    P.nf = st.f_nodes;
    P.qg = st.g_node;
    P.ng = st.g_nodes;
  }
}

void ResponseModel::Impl::run(const Structure& s, std::vector<PointResponse>& out) {
  begin(s);
  out.resize(points.size());
  nodes(0, 1);
  evaluate(0, points.size(), out);
}

void ResponseModel::Impl::begin(const Structure& s) {
  s.validate();
  if (s.layers.size() != n_layers) {
    throw InputError("/layers", fmt::format("ResponseModel was built for {} layers, got {}", n_layers,
                                            s.layers.size()));
  }
  for (std::size_t i = 0; i + 1 < n_layers; ++i) {
    if (s.layers[i].thickness_m != thickness[i]) {
      throw InputError("/layers/" + std::to_string(i) + "/thickness",
                       fmt::format("ResponseModel was built for thickness {} m, got {}", thickness[i],
                                   s.layers[i].thickness_m));
    }
  }
  // The grid resolves kernels up to an equivalent depth of 3·grid_heq. Much stiffer upper
  // layers than at construction (H_eq > 1.25·grid_heq, asphalt moduli about × 3) would make the
  // first panel too wide: lay the grid out again for the new structure (what solve() does).
  if (equivalent_depth(s) > 1.25 * grid_heq) build(s, options);
  structure = &s;
  const auto G_of = [](const Layer& L) { return L.modulus_Pa / (2.0 * (1.0 + L.poisson)); };
  const double Gref = G_of(s.layers[0]);
  klayers.resize(n_layers);
  strain_coef.resize(n_layers);
  for (std::size_t i = 0; i < n_layers; ++i) {
    const Layer& L = s.layers[i];
    strain_coef[i] = {(1.0 + L.poisson) / L.modulus_Pa, L.poisson / L.modulus_Pa};
    KernelLayer& K = klayers[i];
    K.rho = Gref / G_of(L);
    K.nu = L.poisson;
    K.h = i + 1 < n_layers ? L.thickness_m : 0.0;
    // An infinitely stiff spring is a bonded interface.
    K.bonded = i + 1 == n_layers || L.interface_below.type == InterfaceType::bonded ||
               !std::isfinite(L.interface_below.spring_stiffness_Pa_per_m);
    K.k_over_2Gref = L.interface_below.type == InterfaceType::shear_spring
                         ? L.interface_below.spring_stiffness_Pa_per_m / (2.0 * Gref)
                         : 0.0;
  }
  all_amps.resize(km.size() * n_layers);
  acc.resize(2 * points.size());
  integrals.resize(pairs.size());
}

void ResponseModel::Impl::nodes(std::size_t part, std::size_t parts) {
  const Structure& s = *structure;
  // Homogeneous half-space of the top layer at the surface (subtracted for surface stations).
  const double nu0 = s.layers[0].poisson, q0 = 1.0 - 2.0 * nu0;
  const KernelValues hs{2.0 * (1.0 - nu0), -q0, -1.0, 0.0, -(1.0 + 2.0 * nu0), -q0};
  const std::size_t N = km.size(), ns = stations.size();
  // This part's nodes [lo, hi), cut at multiples of 8 (the kernel's lane blocks: its one-node
  // tail, which uses the scratch `work`, is in the last part only).
  const auto cut = [&](std::size_t k) { return k == parts ? N : std::min(N, (N * k / parts) / 8 * 8); };
  const std::size_t lo = cut(part), hi = cut(part + 1);
  if (hi <= lo) return;
  // The kernel's amplitudes at the nodes, then each station's values over its own node ranges
  // (station-major: no per-node test of which stations need the node).
  const std::size_t nf = thickness.size();
  detail::solve_kernels(km.data() + lo, hi - lo, klayers, exp_mh.data() + lo * nf, all_amps.data() + lo * n_layers, work);
  for (std::size_t sid = 0; sid < ns; ++sid) {
    const Station& st = stations[sid];
    if (!st.integrates) continue;
    const bool finite = st.layer + 1 < n_layers;
    const KernelLayer& kl = klayers[st.layer];
    // Only the values some pair integrates are stored (U, V: displacements; T, g': not for
    // vertical-only stations).
    const bool store_uv = options.displacements, store_tg = !st.vertical_only;
    const StationNodes sn{&kl, all_amps.data(), n_layers, st.layer, finite, st.residual, st.surface, nu0, hs,
                          km.data(), es.data() + sid * N, et.data() + sid * N, st.sigma_len, st.t_len, N,
                          store_uv, store_tg, values.data() + sid * 6 * N};
    for (const auto& [first, count] : {std::pair{st.f_node, st.f_nodes}, std::pair{st.g_node, st.g_nodes}}) {
      const std::size_t a = std::max(first, lo), b = std::min(first + count, hi);
      if (a < b) station_values(sn, a, b - a);
    }
  }
}

void ResponseModel::Impl::evaluate(std::size_t first_point, std::size_t last_point, std::vector<PointResponse>& out) {
  integrate(first_point, last_point);
  for (std::size_t p = first_point; p < last_point; ++p) {
    const std::array<double, 9> a = field(p);
    PointResponse& R = out[p];
    R.layer = static_cast<int>(stations[point_station[p][0]].layer) + 1;
    R.displacement_m = {a[0], a[1], a[2]};
    R.strain = strain_of(p, a);
    if (points[p].vertical_only) {
      R.stress_Pa = {0.0, 0.0, a[5], 0.0, 0.0, 0.0};
      R.principal_stress_Pa = {};
      R.principal_strain = {};
      continue;
    }
    R.stress_Pa = {a[3], a[4], a[5], a[6], a[7], a[8]};
    if (options.principal_values) {
      R.principal_stress_Pa = detail::principal_values(R.stress_Pa);
      R.principal_strain = detail::principal_values(R.strain);
    } else {
      R.principal_stress_Pa = {};
      R.principal_strain = {};
    }
  }
}

void ResponseModel::Impl::evaluate_strains(std::size_t first_point, std::size_t last_point, SymmetricTensor* out) {
  integrate(first_point, last_point);
  for (std::size_t p = first_point; p < last_point; ++p) out[p] = strain_of(p, field(p));
}

namespace {
// Adds a pair's stresses (σ_zz, σ_rz, σ_rr + σ_θθ, σ_rr − σ_θθ in its own r–θ frame, at direction
// (c, s) from its load) to its point's field a (ux uy uz, then σ xx yy zz xy xz yz); a vertical-only
// point keeps the in-plane sum in a[3].
inline void add_stresses(std::array<double, 9>& a, bool vertical, double szz, double srz, double ssum, double sdiff,
                         double c, double s) {
  if (vertical) {
    a[3] += ssum;
    a[5] += szz;
    return;
  }
  const double c2 = c * c - s * s, s2 = 2.0 * c * s;
  a[3] += 0.5 * (ssum + sdiff * c2);
  a[4] += 0.5 * (ssum - sdiff * c2);
  a[5] += szz;
  a[6] += 0.5 * sdiff * s2;
  a[7] += srz * c;
  a[8] += srz * s;
}
}  // namespace

void ResponseModel::Impl::integrate(std::size_t first_point, std::size_t last_point) {
  const Structure& s = *structure;
  const auto G_of = [](const Layer& L) { return L.modulus_Pa / (2.0 * (1.0 + L.poisson)); };
  const double Gref = G_of(s.layers[0]);
  const double nu0 = s.layers[0].poisson, q0 = 1.0 - 2.0 * nu0;
  const std::size_t N = km.size();
  const std::size_t k0 = pair_begin[first_point], k1 = pair_begin[last_point];
  for (std::size_t p = 2 * first_point; p < 2 * last_point; ++p) acc[p].fill(0.0);
  const bool displacements = options.displacements;
  // The stress integrals of every pair (first panel f and geometric panels g summed apart, then
  // added), two consecutive pairs of one station at once.
  for (std::size_t k = k0; k < k1;) {
    const PairPlan& A = plan[k];
    auto& I = integrals[k];
    if (!A.v) {
      I = {};
      ++k;
      continue;
    }
    // The next pair goes along when it is of the same station and kind; a lone pair is its own B.
    const bool both = A.with_next && k + 1 < k1;
    const PairPlan& B = both ? plan[k + 1] : A;
    const double* v = A.v;
    const bool vertical = A.vertical;
    const std::size_t o[2] = {A.qf, A.qg}, len[2] = {A.nf, A.ng};
    double fA[4] = {}, gA[4] = {}, fB[4] = {}, gB[4] = {};
    double* resA[2] = {fA, gA};
    double* resB[2] = {fB, gB};
    for (int seg = 0; seg < 2; ++seg) {
      const std::size_t q = o[seg];
      if (vertical) {
        dot_vertical_two(v + 2 * N + q, v + 4 * N + q, A.w0 + q, B.w0 + q, len[seg], resA[seg], resB[seg]);
      } else {
        dot_stress_two(v + 2 * N + q, v + 3 * N + q, v + 4 * N + q, v + 5 * N + q, A.w0 + q, A.w1 + q, A.w2 + q, B.w0 + q,
                       B.w1 + q, B.w2 + q, len[seg], resA[seg], resB[seg]);
      }
    }
    const auto sums = [&](const double* f, const double* g) -> std::array<double, 4> {
      if (vertical) return {f[0] + g[0], 0.0, f[1] + g[1], 0.0};
      return {f[0] + g[0], f[1] + g[1], f[2] + g[2], f[3] + g[3]};
    };
    I = sums(fA, gA);
    if (both) integrals[k + 1] = sums(fB, gB);
    k += both ? 2 : 1;
  }
  for (std::size_t k = k0; k < k1; ++k) {
    const PairPlan& P = plan[k];
    if (!displacements && P.plain) {  // the stresses alone, as below
      const auto [iS, iT, iSig, iD] = integrals[k];
      const double szz = P.pa * iS, srz = P.pa * iT, ssum = P.pa * iSig, sdiff = -P.pa * iD;
      add_stresses(acc[P.acc], P.vertical, szz, srz, ssum, sdiff, P.c, P.s);
      continue;
    }
    const Pair& pr = pairs[k];
    const detail::RadialWeights& W = radial[pr.radial];
    const Station& pst = stations[pr.station];
    const double* v = values.data() + pr.station * 6 * N;
    // The first panel, then the geometric ones: two sums fixed by the station alone.
    const auto integral = [&](std::size_t q, const std::vector<double>& w) {
      if (!pst.integrates) return 0.0;
      const double* vq = v + q * N;
      return dot(vq + pst.f_node, w.data() + pst.f_node, pst.f_nodes) +
             dot(vq + pst.g_node, w.data() + pst.g_node, pst.g_nodes);
    };
    const double iU = displacements ? integral(0, W.w0m) : 0.0;
    const double iV = displacements ? integral(1, W.w1m) : 0.0;
    const bool vertical = points[pr.point].vertical_only;
    const auto [iS, iT, iSig, iD] = integrals[k];
    const CircularLoad& ld = loads[pr.load];
    const double pa = ld.pressure_Pa * ld.radius_m;
    double uz = pa * iU / (2.0 * Gref), ur = pa * iV / (2.0 * Gref);
    double szz = pa * iS, srz = pa * iT, ssum = pa * iSig, sdiff = -pa * iD;
    if (stations[pr.station].surface) {
      const auto c = detail::surface_half_space(s.layers[0].modulus_Pa, nu0, ld.pressure_Pa, ld.radius_m, pr.r);
      uz += c.uz;
      ur += c.ur;
      szz += c.szz;
      ssum += c.ssum;
      sdiff += c.sdiff;
    } else if (pr.half_space >= 0) {
      const detail::HalfSpaceCoefficients& h = half_space_coef[static_cast<std::size_t>(pr.half_space)];
      const double p = ld.pressure_Pa, cE = p * (1.0 + nu0) / s.layers[0].modulus_Pa;
      const double srr = p * (h.rr_a + q0 * h.rr_b), stt = p * (h.tt_a + q0 * h.tt_b);
      uz += cE * (2.0 * (1.0 - nu0) * h.uz_a + h.uz_b);
      ur += cE * (2.0 * (1.0 - nu0) * h.ur_a + h.ur_b + q0 * h.ur_c);
      szz += p * h.zz;
      srz += p * h.rz;
      ssum += srr + stt;
      sdiff += srr - stt;
    }
    if (!displacements) uz = ur = 0.0;
    auto& a = acc[2 * pr.point + pr.side];
    a[0] += ur * pr.c;
    a[1] += ur * pr.s;
    a[2] += uz;
    add_stresses(a, vertical, szz, srz, ssum, sdiff, pr.c, pr.s);
  }
}

ResponseModel::ResponseModel(const Structure& structure, std::vector<CircularLoad> loads,
                             std::vector<EvaluationPoint> points, const SolverOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->loads = std::move(loads);
  impl_->points = std::move(points);
  impl_->build(structure, options);
}
ResponseModel::~ResponseModel() = default;
ResponseModel::ResponseModel(ResponseModel&&) noexcept = default;
ResponseModel& ResponseModel::operator=(ResponseModel&&) noexcept = default;

std::vector<PointResponse> ResponseModel::solve(const Structure& structure) const {
  std::vector<PointResponse> out;
  impl_->run(structure, out);
  return out;
}
void ResponseModel::solve(const Structure& structure, std::vector<PointResponse>& out) const {
  impl_->run(structure, out);
}
void ResponseModel::begin(const Structure& structure, std::vector<PointResponse>& out) const {
  impl_->begin(structure);
  out.resize(impl_->points.size());
}
void ResponseModel::begin(const Structure& structure) const { impl_->begin(structure); }
void ResponseModel::nodes(std::size_t part, std::size_t parts) const { impl_->nodes(part, parts); }
std::size_t ResponseModel::evaluation_work(std::size_t point) const {
  const Impl& m = *impl_;
  std::size_t w = 0;
  for (std::size_t k = m.pair_begin[point]; k < m.pair_begin[point + 1]; ++k) {
    const auto& st = m.stations[m.pairs[k].station];
    if (st.integrates) w += (st.f_nodes + st.g_nodes) * (m.points[point].vertical_only ? 2 : 4);
  }
  return w;
}
void ResponseModel::evaluate(std::size_t first_point, std::size_t last_point, std::vector<PointResponse>& out) const {
  impl_->evaluate(first_point, last_point, out);
}
void ResponseModel::evaluate_strains(std::size_t first_point, std::size_t last_point, std::vector<SymmetricTensor>& out) const {
  if (out.size() < impl_->points.size()) out.resize(impl_->points.size());
  impl_->evaluate_strains(first_point, last_point, out.data());
}
const std::vector<CircularLoad>& ResponseModel::loads() const { return impl_->loads; }
const std::vector<EvaluationPoint>& ResponseModel::points() const { return impl_->points; }
double ResponseModel::reference_depth_m() const { return impl_->grid.H0; }

std::vector<PointResponse> solve(const Structure& structure, const std::vector<CircularLoad>& loads,
                                 const std::vector<EvaluationPoint>& points,
                                 const SolverOptions& options) {
  ResponseModel model(structure, loads, points, options);
  return model.solve(structure);
}

}  // namespace irme::response
