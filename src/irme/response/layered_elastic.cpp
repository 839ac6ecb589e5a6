// Layered elastic response: geometry caching (ResponseModel), Hankel integration and the
// superposition of circular loads in Cartesian coordinates. Method: docs/response.md.
#include "irme/response/layered_elastic.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include <Eigen/Eigenvalues>
#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/response/detail/grid.hpp"
#include "irme/response/detail/kernel.hpp"
#include "irme/response/detail/surface.hpp"

namespace irme::response {

using detail::KernelLayer;
using detail::KernelValues;
using detail::LayerAmplitudes;

namespace {

constexpr double kInterfaceTolerance_m = 1e-9;

// J2 without cancellation at small arguments.
inline double bessel_j2(double x, double j0x, double j1x) {
  if (x < 2.0) {
    const double h2 = 0.25 * x * x;
    double term = h2 / 2.0, sum = term;  // (x/2)^2 / (0! 2!)
    for (int k = 1; k < 30; ++k) {
      term *= -h2 / (k * (k + 2.0));
      sum += term;
      if (std::fabs(term) < 1e-17 * std::fabs(sum)) break;
    }
    return sum;
  }
  return 2.0 * j1x / x - j0x;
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
  double sigma_len = 0.0, t_len = 0.0;  // z − z_top, z_bottom − z (m)
};

}  // namespace

struct ResponseModel::Impl {
  std::vector<CircularLoad> loads;
  std::vector<EvaluationPoint> points;
  std::vector<double> thickness;  // finite layers
  std::size_t n_layers = 0;
  double cutoff_C = 32.0;

  std::vector<Station> stations;
  std::vector<std::size_t> point_station;

  struct Level {
    std::size_t group = 0;
    int k = 0;
    std::vector<double> m, w, j1a;
    std::vector<std::size_t> offsets;
    std::vector<double> exp_mh;  // [node * nfinite + i]
    // Stations used at this level and the number of nodes each needs.
    std::vector<std::size_t> station_ids, station_need;
    std::vector<double> es, et;           // per slot per node: e^{-mσ}, e^{-mt}
    mutable std::vector<KernelValues> values;  // per slot per node
  };
  struct Group {
    double a = 0.0;
    detail::BasePanels base;
    std::map<int, std::size_t> level_index;  // k -> index into levels
  };
  std::vector<Group> groups;
  std::vector<Level> levels;

  struct Pair {
    std::size_t point = 0, load = 0, level = 0, slot = 0, nodes = 0;
    double r = 0.0, c = 1.0, s = 0.0;
    std::vector<double> b0, b1, b2;  // w·J1(ma)·J0(mr), ·J1(mr), ·J2(mr)
  };
  std::vector<Pair> pairs;

  mutable std::vector<LayerAmplitudes> amps;
  mutable std::vector<double> work;
  mutable std::vector<KernelLayer> klayers;

  void build(const Structure& s, const SolverOptions& o);
  std::vector<PointResponse> run(const Structure& s) const;
};

void ResponseModel::Impl::build(const Structure& s, const SolverOptions& o) {
  s.validate();
  validate_loads(loads);
  n_layers = s.layers.size();
  thickness.clear();
  for (std::size_t i = 0; i + 1 < n_layers; ++i) thickness.push_back(s.layers[i].thickness_m);
  const double tol = std::clamp(o.relative_tolerance, 1e-14, 1e-2);
  cutoff_C = 1.3 * std::log(1.0 / tol) + 8.0;

  // Stations: unique (layer, depth).
  std::vector<double> z_top(n_layers, 0.0), z_bot(n_layers, kHalfSpace);
  for (std::size_t i = 0; i + 1 < n_layers; ++i) {
    z_bot[i] = z_top[i] + thickness[i];
    z_top[i + 1] = z_bot[i];
  }
  std::map<std::pair<std::size_t, double>, std::size_t> station_of;
  point_station.clear();
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto& pt = points[p];
    const std::string w = "/points/" + std::to_string(p);
    if (!std::isfinite(pt.x_m)) throw InputError(w + "/x", fmt::format("not finite: {}", pt.x_m));
    if (!std::isfinite(pt.y_m)) throw InputError(w + "/y", fmt::format("not finite: {}", pt.y_m));
    if (!std::isfinite(pt.z_m) || pt.z_m < 0.0) {
      throw InputError(w + "/z", fmt::format("depth must be >= 0 (below the surface), got {}", pt.z_m));
    }
    if (pt.layer < 0 || static_cast<std::size_t>(pt.layer) > n_layers) {
      throw InputError(w + "/layer", fmt::format("layer must be 1..{} (or 0 for automatic), got {}",
                                                 n_layers, pt.layer));
    }
    double z = pt.z_m;
    if (z <= kInterfaceTolerance_m) z = 0.0;
    // Layer containing z (upper one on an interface) and the interface, if any.
    std::size_t lay = 0;
    while (lay + 1 < n_layers && z > z_bot[lay] + kInterfaceTolerance_m) ++lay;
    const bool on_bottom = lay + 1 < n_layers && std::fabs(z - z_bot[lay]) <= kInterfaceTolerance_m;
    if (on_bottom) z = z_bot[lay];
    if (lay > 0 && std::fabs(z - z_top[lay]) <= kInterfaceTolerance_m) z = z_top[lay];
    std::size_t chosen = lay;
    if (pt.layer > 0) {
      const std::size_t want = static_cast<std::size_t>(pt.layer - 1);
      if (want == lay) {
        chosen = lay;
      } else if (on_bottom && want == lay + 1) {
        chosen = lay + 1;
      } else {
        throw InputError(w + "/layer",
                         fmt::format("point at z = {} m lies in layer {}{}, not in layer {}", pt.z_m,
                                     lay + 1, on_bottom ? fmt::format(" (or {} below the interface)", lay + 2) : "",
                                     pt.layer));
      }
    }
    const auto key = std::make_pair(chosen, z);
    auto it = station_of.find(key);
    if (it == station_of.end()) {
      Station st;
      st.layer = chosen;
      st.z = z;
      st.surface = (z == 0.0 && chosen == 0);
      st.sigma_len = z - z_top[chosen];
      st.t_len = chosen + 1 < n_layers ? z_bot[chosen] - z : 0.0;
      it = station_of.emplace(key, stations.size()).first;
      stations.push_back(st);
    }
    point_station.push_back(it->second);
  }

  // Groups of loads with the same radius.
  const double Heq = equivalent_depth(s);
  std::vector<std::size_t> load_group(loads.size());
  for (std::size_t l = 0; l < loads.size(); ++l) {
    std::size_t g = 0;
    while (g < groups.size() && groups[g].a != loads[l].radius_m) ++g;
    if (g == groups.size()) {
      Group G;
      G.a = loads[l].radius_m;
      // 2× margin on H_eq so that later moduli (ResponseModel) stay covered.
      G.base = detail::make_base_panels(G.a, 2.0 * Heq);
      groups.push_back(std::move(G));
    }
    load_group[l] = g;
  }

  // Pairs: level, number of base panels.
  const double h1 = n_layers > 1 ? thickness[0] : kHalfSpace;
  struct Need { std::size_t level, panels; };
  std::vector<Need> needs;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Station& st = stations[point_station[p]];
    double m_cut;
    if (st.surface) m_cut = n_layers > 1 ? cutoff_C / (2.0 * h1) : 0.0;
    else m_cut = cutoff_C / st.z;
    for (std::size_t l = 0; l < loads.size(); ++l) {
      Group& G = groups[load_group[l]];
      Pair pr;
      pr.point = p;
      pr.load = l;
      const double dx = points[p].x_m - loads[l].x_m, dy = points[p].y_m - loads[l].y_m;
      pr.r = std::hypot(dx, dy);
      if (pr.r > 0.0) {
        pr.c = dx / pr.r;
        pr.s = dy / pr.r;
      }
      int k = 0;
      while (std::ldexp(1.0, k) < (pr.r + G.a) / G.a && k < 40) ++k;
      auto it = G.level_index.find(k);
      if (it == G.level_index.end()) {
        Level L;
        L.group = load_group[l];
        L.k = k;
        it = G.level_index.emplace(k, levels.size()).first;
        levels.push_back(std::move(L));
      }
      pr.level = it->second;
      needs.push_back({pr.level, G.base.panels_below(m_cut)});
      pairs.push_back(std::move(pr));
    }
  }
  // Nodes of each level up to the largest need; stations and their needs.
  const std::size_t nf = thickness.size();
  for (std::size_t li = 0; li < levels.size(); ++li) {
    Level& L = levels[li];
    std::size_t panels = 0;
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      if (needs[q].level == li) panels = std::max(panels, needs[q].panels);
    }
    const Group& G = groups[L.group];
    detail::level_nodes(G.base, L.k, panels, L.m, L.w, L.offsets);
    const std::size_t N = L.m.size();
    L.j1a.resize(N);
    L.exp_mh.resize(N * nf);
    for (std::size_t j = 0; j < N; ++j) {
      L.j1a[j] = ::j1(L.m[j] * G.a);
      for (std::size_t i = 0; i < nf; ++i) L.exp_mh[j * nf + i] = std::exp(-L.m[j] * thickness[i]);
    }
  }
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    Pair& pr = pairs[q];
    Level& L = levels[pr.level];
    const std::size_t sid = point_station[pr.point];
    std::size_t slot = 0;
    while (slot < L.station_ids.size() && L.station_ids[slot] != sid) ++slot;
    if (slot == L.station_ids.size()) {
      L.station_ids.push_back(sid);
      L.station_need.push_back(0);
    }
    pr.slot = slot;
    pr.nodes = L.offsets[needs[q].panels];
    L.station_need[slot] = std::max(L.station_need[slot], pr.nodes);
    pr.b0.resize(pr.nodes);
    pr.b1.resize(pr.nodes);
    pr.b2.resize(pr.nodes);
    for (std::size_t j = 0; j < pr.nodes; ++j) {
      const double x = L.m[j] * pr.r;
      const double j0 = ::j0(x), j1 = ::j1(x);
      const double f = L.w[j] * L.j1a[j];
      pr.b0[j] = f * j0;
      pr.b1[j] = f * j1;
      pr.b2[j] = f * bessel_j2(x, j0, j1);
    }
  }
  for (Level& L : levels) {
    const std::size_t N = L.m.size(), ns = L.station_ids.size();
    L.es.assign(ns * N, 0.0);
    L.et.assign(ns * N, 0.0);
    L.values.assign(ns * N, KernelValues{});
    for (std::size_t sl = 0; sl < ns; ++sl) {
      const Station& st = stations[L.station_ids[sl]];
      for (std::size_t j = 0; j < L.station_need[sl]; ++j) {
        L.es[sl * N + j] = std::exp(-L.m[j] * st.sigma_len);
        L.et[sl * N + j] = std::exp(-L.m[j] * st.t_len);
      }
    }
  }
}

std::vector<PointResponse> ResponseModel::Impl::run(const Structure& s) const {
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
  const auto G_of = [](const Layer& L) { return L.modulus_Pa / (2.0 * (1.0 + L.poisson)); };
  const double Gref = G_of(s.layers[0]);
  klayers.resize(n_layers);
  for (std::size_t i = 0; i < n_layers; ++i) {
    const Layer& L = s.layers[i];
    KernelLayer& K = klayers[i];
    K.rho = Gref / G_of(L);
    K.nu = L.poisson;
    K.h = i + 1 < n_layers ? L.thickness_m : 0.0;
    K.bonded = i + 1 == n_layers || L.interface_below.type == InterfaceType::bonded;
    K.k_over_2Gref = L.interface_below.type == InterfaceType::shear_spring
                         ? L.interface_below.spring_stiffness_Pa_per_m / (2.0 * Gref)
                         : 0.0;
  }
  // Homogeneous half-space of the top layer at the surface (subtracted for surface stations).
  const double nu0 = s.layers[0].poisson, q0 = 1.0 - 2.0 * nu0;
  const KernelValues hs{2.0 * (1.0 - nu0), -q0, -1.0, 0.0, -(1.0 + 2.0 * nu0), -q0};
  const std::size_t nf = thickness.size();

  for (const Level& L : levels) {
    const std::size_t N = L.m.size(), ns = L.station_ids.size();
    std::size_t needed = 0;
    for (auto v : L.station_need) needed = std::max(needed, v);
    for (std::size_t j = 0; j < needed; ++j) {
      const double m = L.m[j];
      detail::solve_kernel(m, klayers, L.exp_mh.data() + j * nf, amps, work);
      for (std::size_t sl = 0; sl < ns; ++sl) {
        if (j >= L.station_need[sl]) continue;
        const Station& st = stations[L.station_ids[sl]];
        const bool finite = st.layer + 1 < n_layers;
        KernelValues v = detail::evaluate_modes(klayers[st.layer], amps[st.layer], finite,
                                                m * st.sigma_len, L.es[sl * N + j],
                                                m * st.t_len, L.et[sl * N + j]);
        if (st.surface) {
          v.U -= klayers[0].rho * hs.U;
          v.V -= klayers[0].rho * hs.V;
          v.S -= hs.S;
          v.T -= hs.T;
          v.Sigma -= hs.Sigma;
          v.gp -= hs.gp;
        }
        v.U /= m;
        v.V /= m;
        L.values[sl * N + j] = v;
      }
    }
  }

  std::vector<PointResponse> out(points.size());
  std::vector<std::array<double, 9>> acc(points.size());  // ux uy uz sxx syy szz sxy sxz syz
  for (auto& a : acc) a.fill(0.0);
  for (const Pair& pr : pairs) {
    const Level& L = levels[pr.level];
    const std::size_t N = L.m.size();
    const KernelValues* v = L.values.data() + pr.slot * N;
    double iU = 0, iV = 0, iS = 0, iT = 0, iSig = 0, iD = 0;
    for (std::size_t j = 0; j < pr.nodes; ++j) {
      iU += v[j].U * pr.b0[j];
      iV += v[j].V * pr.b1[j];
      iS += v[j].S * pr.b0[j];
      iT += v[j].T * pr.b1[j];
      iSig += v[j].Sigma * pr.b0[j];
      iD += v[j].gp * pr.b2[j];
    }
    const CircularLoad& ld = loads[pr.load];
    const double pa = ld.pressure_Pa * ld.radius_m;
    double uz = pa * iU / (2.0 * Gref), ur = pa * iV / (2.0 * Gref);
    double szz = pa * iS, srz = pa * iT, ssum = pa * iSig, sdiff = -pa * iD;
    const Station& st = stations[point_station[pr.point]];
    if (st.surface) {
      const auto c = detail::surface_half_space(s.layers[0].modulus_Pa, nu0, ld.pressure_Pa,
                                                ld.radius_m, pr.r);
      uz += c.uz;
      ur += c.ur;
      szz += c.szz;
      ssum += c.ssum;
      sdiff += c.sdiff;
    }
    const double c2 = pr.c * pr.c - pr.s * pr.s, s2 = 2.0 * pr.c * pr.s;
    auto& a = acc[pr.point];
    a[0] += ur * pr.c;
    a[1] += ur * pr.s;
    a[2] += uz;
    a[3] += 0.5 * (ssum + sdiff * c2);
    a[4] += 0.5 * (ssum - sdiff * c2);
    a[5] += szz;
    a[6] += 0.5 * sdiff * s2;
    a[7] += srz * pr.c;
    a[8] += srz * pr.s;
  }
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto& a = acc[p];
    PointResponse& R = out[p];
    const Station& st = stations[point_station[p]];
    R.layer = static_cast<int>(st.layer) + 1;
    R.displacement_m = {a[0], a[1], a[2]};
    R.stress_Pa = {a[3], a[4], a[5], a[6], a[7], a[8]};
    const double E = s.layers[st.layer].modulus_Pa, nu = s.layers[st.layer].poisson;
    const double tr = a[3] + a[4] + a[5];
    const double c1 = (1.0 + nu) / E, c0 = nu / E;
    R.strain = {c1 * a[3] - c0 * tr, c1 * a[4] - c0 * tr, c1 * a[5] - c0 * tr,
                c1 * a[6],           c1 * a[7],           c1 * a[8]};
    R.principal_stress_Pa = detail::principal_values(R.stress_Pa);
    R.principal_strain = detail::principal_values(R.strain);
  }
  return out;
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
  return impl_->run(structure);
}
const std::vector<CircularLoad>& ResponseModel::loads() const { return impl_->loads; }
const std::vector<EvaluationPoint>& ResponseModel::points() const { return impl_->points; }

std::vector<PointResponse> solve(const Structure& structure, const std::vector<CircularLoad>& loads,
                                 const std::vector<EvaluationPoint>& points,
                                 const SolverOptions& options) {
  ResponseModel model(structure, loads, points, options);
  return model.solve(structure);
}

}  // namespace irme::response
