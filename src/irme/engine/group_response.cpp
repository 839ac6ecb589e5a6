#include "irme/engine/group_response.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include <Eigen/Eigenvalues>

namespace irme::engine {

namespace {

// Largest eigenvalue of a symmetric 3×3 tensor (Eigen's closed-form solver).
double largest_eigenvalue(const response::SymmetricTensor& t) {
  Eigen::Matrix3d M;
  M << t.xx, t.xy, t.xz, t.xy, t.yy, t.yz, t.xz, t.yz, t.zz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(M, Eigen::EigenvaluesOnly);
  return es.eigenvalues()[2];
}

response::ResponseModel make_model(const response::Structure& layout, double F, double p,
                                   const std::vector<response::EvaluationPoint>& pts, int kernel_order) {
  response::SolverOptions o;
  o.kernel_order = kernel_order;
  o.principal_values = false;  // the groups' superposed tensors are solved below
  o.displacements = false;     // strains only
  return response::ResponseModel(layout, {response::CircularLoad::from_force_pressure(0.0, 0.0, F, p)}, pts, o);
}

struct Plan {
  std::vector<response::EvaluationPoint> points;
  std::vector<std::vector<std::tuple<std::size_t, bool, bool>>> terms;
  std::vector<std::size_t> group_offset;
  std::size_t size = 0;
};

Plan make_plan(const std::vector<StrainStation>& stations, const std::vector<GroupGeometry>& groups,
               const std::vector<double>& offsets) {
  Plan plan;
  std::map<std::tuple<std::size_t, double, double>, std::size_t> point_of;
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
            const auto key = std::make_tuple(s, dx, dy);
            auto it = point_of.find(key);
            if (it == point_of.end()) {
              it = point_of.emplace(key, plan.points.size()).first;
              response::EvaluationPoint pt{dx, dy, stations[s].z_m, stations[s].layer};
              pt.vertical_only = stations[s].component == StrainComponent::vertical_compression;
              plan.points.push_back(pt);
            }
            t.push_back({it->second, mirror_x, mirror_y});
          }
          plan.terms.push_back(std::move(t));
          ++plan.size;
        }
      }
    }
  }
  return plan;
}

}  // namespace

GroupResponder::GroupResponder(const response::Structure& layout, std::vector<StrainStation> stations,
                               std::vector<GroupGeometry> groups, std::vector<double> offsets, double F, double p,
                               int kernel_order)
    : stations_(std::move(stations)),
      groups_(std::move(groups)),
      offsets_(std::move(offsets)),
      tyre_load_N_(F),
      model_([&] {
        const Plan plan = make_plan(stations_, groups_, offsets_);
        return make_model(layout, F, p, plan.points, kernel_order);
      }()) {
  Plan plan = make_plan(stations_, groups_, offsets_);
  group_offset_ = std::move(plan.group_offset);
  size_ = plan.size;
  terms_.resize(plan.terms.size());
  for (std::size_t i = 0; i < plan.terms.size(); ++i)
    for (const auto& [pt, mx, my] : plan.terms[i]) terms_[i].push_back({pt, mx, my});
}

void GroupResponder::solve(const response::Structure& s, std::vector<double>& out) const {
  model_.solve(s, responses_);
  const auto& r = responses_;
  out.resize(size_);
  for (std::size_t st = 0; st < stations_.size(); ++st) {
    const bool principal = stations_[st].component == StrainComponent::max_principal;
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const std::size_t n = offsets_.size() * groups_[g].application_x_m.size();
      const std::size_t first = group_offset_[st * groups_.size() + g];
      if (!principal) {  // the vertical compressive strain needs ε_zz only
        for (std::size_t i = first; i < first + n; ++i) {
          double zz = 0.0;
          for (const Term& t : terms_[i]) zz += r[t.point].strain.zz;
          out[i] = 1e6 * -zz;
        }
        continue;
      }
      for (std::size_t i = first; i < first + n; ++i) {
        response::SymmetricTensor e;
        for (const Term& t : terms_[i]) {
          const auto& x = r[t.point].strain;
          // Reflections: x → −x flips xy and xz, y → −y flips xy and yz.
          const double sx = t.mirror_x ? -1.0 : 1.0, sy = t.mirror_y ? -1.0 : 1.0;
          e.xx += x.xx;
          e.yy += x.yy;
          e.zz += x.zz;
          e.xy += sx * sy * x.xy;
          e.xz += sx * x.xz;
          e.yz += sy * x.yz;
        }
        out[i] = 1e6 * largest_eigenvalue(e);
      }
    }
  }
}

}  // namespace irme::engine
