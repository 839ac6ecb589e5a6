#include "irme/engine/group_response.hpp"

#include <cmath>
#include <algorithm>
#include <map>
#include <numbers>
#include <tuple>

#include "irme/engine/largest_eigenvalue.hpp"

namespace irme::engine {

namespace {

response::ResponseModel make_model(const response::Structure& layout, double F, double p,
                                   const std::vector<response::EvaluationPoint>& pts, response::SolverOptions o) {
  o.principal_values = false;  // the groups' superposed tensors are solved below
  o.displacements = false;     // strains only
  return response::ResponseModel(layout, {response::CircularLoad::from_force_pressure(0.0, 0.0, F, p)}, pts, o);
}

using FarPoint = GroupResponder::FarPoint;

struct Plan {
  std::vector<response::EvaluationPoint> points;
  std::vector<FarPoint> far;  // sources points.size() + k
  std::vector<std::pair<std::size_t, double>> far_nodes;  // the far points' (axis point, weight)
  std::vector<GroupResponder::Term> terms;  // every output's terms, output by output
  std::vector<std::size_t> term_begin{0};   // per output (and one past the last): its first term
  std::vector<std::size_t> group_offset;
  std::size_t size = 0;
  std::vector<std::size_t> point_begin, far_begin;  // per station, and one past the last
};

// Chebyshev points of the first kind on [a, b] and the barycentric weights of x on them.
std::vector<double> chebyshev_points(double a, double b, int n) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) x[static_cast<std::size_t>(k)] = 0.5 * (a + b) - 0.5 * (b - a) * std::cos(std::numbers::pi * (k + 0.5) / n);
  return x;
}
std::vector<double> barycentric_weights(const std::vector<double>& nodes, double x) {
  const std::size_t n = nodes.size();
  std::vector<double> c(n, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    if (x == nodes[k]) {
      c[k] = 1.0;
      return c;
    }
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double w = ((k % 2) ? -1.0 : 1.0) * std::sin(std::numbers::pi * (double(k) + 0.5) / double(n));
    c[k] = w / (x - nodes[k]);
    sum += c[k];
  }
  for (double& v : c) v /= sum;
  return c;
}

Plan make_plan(const std::vector<StrainStation>& stations, const std::vector<GroupGeometry>& groups,
               const std::vector<double>& offsets, double contact_radius_m, bool interpolate_far_field) {
  Plan plan;
  // Every output's terms as positions of its station (mirrored into dx, dy >= 0).
  std::vector<std::map<std::pair<double, double>, std::size_t>> position_of(stations.size());
  std::vector<std::vector<std::pair<double, double>>> positions(stations.size());
  std::vector<std::vector<std::tuple<std::size_t, bool, bool>>> terms;  // (position, mirrors)
  std::vector<std::size_t> term_station;
  for (std::size_t s = 0; s < stations.size(); ++s) {
    for (std::size_t g = 0; g < groups.size(); ++g) {
      plan.group_offset.push_back(plan.size);
      const auto& G = groups[g];
      for (double o : offsets) {
        for (double xa : G.application_x_m) {
          std::vector<std::tuple<std::size_t, bool, bool>> t;
          for (const auto& tyre : G.tyres) {
            double dx = xa - tyre[0];
            double dy = 0.0 - (tyre[1] + o);
            const bool mirror_x = dx < 0.0, mirror_y = dy < 0.0;
            if (mirror_x) dx = -dx;
            if (mirror_y) dy = -dy;
            auto it = position_of[s].find({dx, dy});
            if (it == position_of[s].end()) {
              it = position_of[s].emplace(std::make_pair(dx, dy), positions[s].size()).first;
              positions[s].push_back({dx, dy});
            }
            t.push_back({it->second, mirror_x, mirror_y});
          }
          terms.push_back(std::move(t));
          term_station.push_back(s);
          ++plan.size;
        }
      }
    }
  }
  // Each position's source: an engine point, or a far-field interpolation.
  std::vector<std::vector<std::size_t>> source(stations.size());  // far: kFar + index into plan.far
  constexpr std::size_t kFar = std::size_t(1) << 62;
  const double a = contact_radius_m;
  const double r_far = std::max(kFarFieldMin_m, 5.0 * a);
  for (std::size_t s = 0; s < stations.size(); ++s) {
    plan.point_begin.push_back(plan.points.size());
    plan.far_begin.push_back(plan.far.size());
    const auto& st = stations[s];
    const bool vertical = st.component == StrainComponent::vertical_compression;
    std::map<std::pair<double, double>, std::size_t> point_of;
    const auto engine_point = [&](double x, double y) {
      auto it = point_of.find({x, y});
      if (it == point_of.end()) {
        it = point_of.emplace(std::make_pair(x, y), plan.points.size()).first;
        response::EvaluationPoint pt{x, y, st.z_m, st.layer};
        pt.vertical_only = vertical;
        plan.points.push_back(pt);
      }
      return it->second;
    };
    const auto& pos = positions[s];
    source[s].assign(pos.size(), 0);
    std::vector<std::size_t> far;  // positions in the far field, by distance
    for (std::size_t k = 0; k < pos.size(); ++k) {
      if (interpolate_far_field && std::hypot(pos[k].first, pos[k].second) >= r_far) far.push_back(k);
      else source[s][k] = engine_point(pos[k].first, pos[k].second);
    }
    const auto r_of = [&](std::size_t k) { return std::hypot(pos[k].first, pos[k].second); };
    std::sort(far.begin(), far.end(), [&](std::size_t x, std::size_t y) { return r_of(x) < r_of(y) || (r_of(x) == r_of(y) && x < y); });
    for (std::size_t i = 0; i < far.size();) {
      // A cluster [r0, r1] no wider than kFarFieldWidth·(r0 − a); nodes for a relative error of
      // about (half-width/(r0 − a))^n ≤ kFarFieldTolerance.
      const double r0 = r_of(far[i]);
      std::size_t j = i;
      while (j + 1 < far.size() && r_of(far[j + 1]) <= r0 + kFarFieldWidth * (r0 - a)) ++j;
      const double r1 = r_of(far[j]);
      std::size_t distinct = 1;  // distances in the cluster (sorted)
      for (std::size_t k = i + 1; k <= j; ++k) distinct += r_of(far[k]) != r_of(far[k - 1]);
      const double ratio = 0.5 * (r1 - r0) / (r0 - a);
      const int n = ratio > 0.0 ? std::clamp(static_cast<int>(std::ceil(std::log(kFarFieldTolerance) / std::log(ratio))), 4, 16) : 1;
      if (static_cast<std::size_t>(n) >= distinct) {
        for (std::size_t k = i; k <= j; ++k) source[s][far[k]] = engine_point(pos[far[k]].first, pos[far[k]].second);
      } else {
        const auto nodes = chebyshev_points(r0, r1, n);
        std::vector<std::size_t> node_point;
        for (double x : nodes) node_point.push_back(engine_point(x, 0.0));
        for (std::size_t k = i; k <= j; ++k) {
          const double r = r_of(far[k]);
          FarPoint fp;
          fp.c = pos[far[k]].first / r;
          fp.s = pos[far[k]].second / r;
          fp.vertical = vertical;
          const auto w = barycentric_weights(nodes, r);
          fp.first_node = plan.far_nodes.size();
          fp.node_count = nodes.size();
          for (std::size_t q = 0; q < nodes.size(); ++q) plan.far_nodes.push_back({node_point[q], w[q]});
          source[s][far[k]] = kFar + plan.far.size();
          plan.far.push_back(std::move(fp));
        }
      }
      i = j + 1;
    }
  }
  plan.point_begin.push_back(plan.points.size());
  plan.far_begin.push_back(plan.far.size());
  for (std::size_t i = 0; i < terms.size(); ++i) {
    for (const auto& [k, mx, my] : terms[i]) {
      const std::size_t src = source[term_station[i]][k];
      plan.terms.push_back({static_cast<std::uint32_t>(src >= kFar ? plan.points.size() + (src - kFar) : src), mx, my});
    }
    plan.term_begin.push_back(plan.terms.size());
  }
  return plan;
}

}  // namespace

GroupResponder::GroupResponder(const response::Structure& layout, std::vector<StrainStation> stations,
                               std::vector<GroupGeometry> groups, std::vector<double> offsets, double F, double p,
                               const response::SolverOptions& options, bool interpolate_far_field)
    : stations_(std::move(stations)), groups_(std::move(groups)), offsets_(std::move(offsets)), tyre_load_N_(F) {
  const double a = response::CircularLoad::from_force_pressure(0.0, 0.0, F, p).radius_m;
  Plan plan = make_plan(stations_, groups_, offsets_, a, interpolate_far_field);
  try {
    model_ = std::make_unique<response::ResponseModel>(make_model(layout, F, p, plan.points, options));
  } catch (const response::PointError& e) {  // an engine point is a position of one station: name the station
    const auto st = static_cast<std::size_t>(std::upper_bound(plan.point_begin.begin(), plan.point_begin.end(), e.point()) -
                                             plan.point_begin.begin()) - 1;
    throw StationError(st, e.message());
  }
  n_points_ = plan.points.size();
  far_ = std::move(plan.far);
  far_nodes_ = std::move(plan.far_nodes);
  point_begin_ = std::move(plan.point_begin);
  far_begin_ = std::move(plan.far_begin);
  group_offset_ = std::move(plan.group_offset);
  size_ = plan.size;
  terms_ = std::move(plan.terms);
  term_begin_ = std::move(plan.term_begin);
  // The work of each station in stations(): its points' integrals, and its outputs' sums (with a
  // 3×3 eigenvalue problem, weighed as 50 products, for the largest principal strain).
  work_before_.assign(1, 0.0);
  for (std::size_t st = 0; st < stations_.size(); ++st) {
    double w = 0.0;
    for (std::size_t p = point_begin_[st]; p < point_begin_[st + 1]; ++p) w += double(model_->evaluation_work(p));
    const bool principal = stations_[st].component == StrainComponent::max_principal;
    const auto [first, last] = outputs_of(st);
    for (std::size_t i = first; i < last; ++i)
      w += double(term_begin_[i + 1] - term_begin_[i]) * (principal ? 6.0 : 1.0) + (principal ? 50.0 : 0.0);
    work_before_.push_back(work_before_.back() + w);
  }
}

void GroupResponder::solve(const response::Structure& s, std::vector<double>& out) const {
  begin(s, out);
  nodes(0, 1);
  stations(0, 1, out);
}

void GroupResponder::begin(const response::Structure& s, std::vector<double>& out) const {
  model_->begin(s);
  tensors_.resize(n_points_ + far_.size());
  for (auto& v : superposed_) v.resize(size_);
  out.resize(size_);
}

void GroupResponder::nodes(std::size_t part, std::size_t parts) const { model_->nodes(part, parts); }

void GroupResponder::stations(std::size_t part, std::size_t parts, std::vector<double>& out) const {
  // Stations [s0, s1): cut at the station boundary nearest to part/parts of the work.
  const std::size_t S = stations_.size();
  const auto cut = [&](std::size_t k) {
    if (k == 0) return std::size_t(0);
    if (k >= parts) return S;
    const double target = work_before_[S] * double(k) / double(parts);
    std::size_t st = 0;
    while (st < S && std::fabs(work_before_[st + 1] - target) < std::fabs(work_before_[st] - target)) ++st;
    return st;
  };
  const std::size_t s0 = cut(part), s1 = cut(part + 1);
  if (s1 <= s0) return;
  // The strains of every source: the engine's points, then the far field from the points on the
  // axis (ε_rr = ε_xx, ε_θθ = ε_yy, ε_rz = ε_xz there), turned to the position's angle.
  model_->evaluate_strains(point_begin_[s0], point_begin_[s1], tensors_);
  for (std::size_t k = far_begin_[s0]; k < far_begin_[s1]; ++k) {
    const FarPoint& f = far_[k];
    double rr = 0.0, tt = 0.0, zz = 0.0, rz = 0.0;
    const auto* nodes = far_nodes_.data();
    const std::size_t q0 = f.first_node, q1 = f.first_node + f.node_count;
    if (f.vertical) {
      for (std::size_t q = q0; q < q1; ++q) zz += nodes[q].second * tensors_[nodes[q].first].zz;
    } else {
      for (std::size_t q = q0; q < q1; ++q) {
        const double w = nodes[q].second;
        const auto& e = tensors_[nodes[q].first];
        zz += w * e.zz;
        rr += w * e.xx;
        tt += w * e.yy;
        rz += w * e.xz;
      }
    }
    auto& t = tensors_[n_points_ + k];
    t.zz = zz;
    t.xx = rr * f.c * f.c + tt * f.s * f.s;
    t.yy = rr * f.s * f.s + tt * f.c * f.c;
    t.xy = (rr - tt) * f.c * f.s;
    t.xz = rz * f.c;
    t.yz = rz * f.s;
  }
  const auto& r = tensors_;
  for (std::size_t st = s0; st < s1; ++st) {
    const bool principal = stations_[st].component == StrainComponent::max_principal;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::size_t n = block_size(g);
      const std::size_t first = group_offset_[st * groups_.size() + g];
      if (!principal) {  // the vertical compressive strain needs ε_zz only
        for (std::size_t i = first; i < first + n; ++i) {
          double zz = 0.0;
          for (std::size_t q = term_begin_[i]; q < term_begin_[i + 1]; ++q) zz += r[terms_[q].point].zz;
          out[i] = 1e6 * -zz;
        }
        continue;
      }
      // The superposed tensors (their largest eigenvalues below, the station's at once).
      for (std::size_t i = first; i < first + n; ++i) {
        double a[6] = {};
        for (std::size_t q = term_begin_[i]; q < term_begin_[i + 1]; ++q) {
          const Term& t = terms_[q];
          const auto& x = r[t.point];
          // Reflections: x → −x flips xy and xz, y → −y flips xy and yz.
          const double sx = t.mirror_x ? -1.0 : 1.0, sy = t.mirror_y ? -1.0 : 1.0;
          a[0] += x.xx;
          a[1] += x.yy;
          a[2] += x.zz;
          a[3] += sx * sy * x.xy;
          a[4] += sx * x.xz;
          a[5] += sy * x.yz;
        }
        for (int c = 0; c < 6; ++c) superposed_[c][i] = a[c];
      }
    }
    if (principal) {
      const auto [first, last] = outputs_of(st);
      const auto& e = superposed_;
      largest_eigenvalues(e[0].data() + first, e[1].data() + first, e[2].data() + first, e[3].data() + first,
                          e[4].data() + first, e[5].data() + first, out.data() + first, last - first);
      for (std::size_t i = first; i < last; ++i) out[i] *= 1e6;
    }
  }
}

}  // namespace irme::engine
