// irme/engine/group_response.hpp — strains under axle groups from one layered solve of one tyre.
//
// Every tyre of a group carries the same load on the same circle, so the strain field of a
// group is the superposition of one tyre's field translated to each tyre. One ResponseModel of a
// single tyre at the origin, evaluated at every relative position (point − tyre) the groups and
// wander positions need, gives all groups at once; positions mirrored in x or in y are computed
// once and reflected (x → −x flips xy and xz, y → −y flips xy and yz). The field is
// axisymmetric, so the response engine shares its radial weights between equal distances.
//
// Coordinates: x along the direction of travel, y lateral, z down (m). A group's tyres are given
// relative to the group's reference point; lateral offset o (wander) shifts every tyre by +o in
// y. The evaluation point is fixed at (x_app, 0, z) for each application position x_app of the
// group (e.g. under each axle, see docs/design-simulation.md). Strain components: the largest
// principal strain (tension positive) or the vertical compressive strain −ε_zz; microstrain.
//
// The far field (a station's positions at least max(kFarFieldMin_m, 5·a) from a tyre, a the
// contact radius: the tyres of the other axles) is smooth in r — the field's singularities lie
// within the contact circle and on the imaginary axis — so its positions are clustered in r
// (a cluster [r0, r1] no wider than kFarFieldWidth·(r0 − a)) and a cluster with more distinct
// distances than its n Chebyshev nodes is interpolated: ε_rr, ε_θθ, ε_zz, ε_rz from points on the
// x axis at the nodes, turned to each position's angle, with n such that (half-width/(r0 − a))^n
// ≤ kFarFieldTolerance (4 ≤ n ≤ 16). On the design example's structure, groups and wander this
// is within 1.3e-11 of evaluating every position, relative to the station's peak strain, at 12
// kernel nodes per panel (test GroupResponder.FarFieldInterpolationMatchesDirectEvaluation; at 8
// the difference, ~1e-8, is that quadrature's own noise between distances).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "irme/core/error.hpp"
#include "irme/response/layered_elastic.hpp"

namespace irme::engine {

enum class StrainComponent { max_principal, vertical_compression };

struct StrainStation {
  double z_m = 0.0;
  int layer = 0;  // 1-based layer whose material is used (response::EvaluationPoint::layer)
  StrainComponent component = StrainComponent::max_principal;
};

inline constexpr double kFarFieldMin_m = 0.75;
inline constexpr double kFarFieldWidth = 0.2;
inline constexpr double kFarFieldTolerance = 1e-8;

struct GroupGeometry {
  std::vector<std::array<double, 2>> tyres;  // (x, y) of every tyre centre, m
  std::vector<double> application_x_m;       // x of the evaluation point of each counted application
};

// The response engine refused an evaluation position of station `station()` (e.g. a point it
// cannot resolve): where() is "/stations/<i>", for the caller to name its own field.
class StationError : public InputError {
 public:
  StationError(std::size_t station, std::string message)
      : InputError("/stations/" + std::to_string(station), std::move(message)), station_(station) {}
  std::size_t station() const noexcept { return station_; }

 private:
  std::size_t station_;
};

class GroupResponder {
 public:
  // `layout` fixes the thicknesses (and the initial wavenumber grid); `options` are the response
  // engine's (kernel_order, the grid's reference depth, a shared radial weight cache, ...; the
  // engine's principal values and displacements are not computed); `interpolate_far_field` false
  // evaluates every position directly. Throws InputError as the response engine does, a
  // StationError for a position the engine refuses.
  GroupResponder(const response::Structure& layout, std::vector<StrainStation> stations, std::vector<GroupGeometry> groups,
                 std::vector<double> lateral_offsets_m, double tyre_load_N, double tyre_pressure_Pa,
                 const response::SolverOptions& options = {}, bool interpolate_far_field = true);

  // Solves `s` and fills out[index(station, group, wander, application)] in microstrain. Not
  // thread-safe for concurrent calls on one object (scratch buffers); use one object per thread.
  void solve(const response::Structure& s, std::vector<double>& out) const;
  // solve() in stages for threads, the same results to the last bit (response::ResponseModel's
  // stages): begin(s, out); nodes(part, parts) for every part; then, once all are done,
  // stations(part, parts, out) for every part (contiguous station ranges of about equal work).
  // The parts of one stage may run concurrently; `s` must outlive the stages.
  void begin(const response::Structure& s, std::vector<double>& out) const;
  void nodes(std::size_t part, std::size_t parts) const;
  void stations(std::size_t part, std::size_t parts, std::vector<double>& out) const;

  std::size_t index(std::size_t station, std::size_t group, std::size_t wander, std::size_t application) const {
    return group_offset_[station * groups_.size() + group] + wander * groups_[group].application_x_m.size() + application;
  }
  std::size_t size() const { return size_; }
  std::size_t stations() const { return stations_.size(); }
  std::size_t groups() const { return groups_.size(); }
  // Outputs of one station and group: wander positions × applications, from index(s, g, 0, 0).
  std::size_t block_size(std::size_t group) const { return offsets_.size() * groups_[group].application_x_m.size(); }
  double tyre_load_N() const { return tyre_load_N_; }
  // The reference depth of the response model's wavenumber grid, m (SolverOptions::reference_depth_m).
  double reference_depth_m() const { return model_->reference_depth_m(); }
  // Positions evaluated by the response engine (the far field's axis points included) and
  // positions interpolated.
  std::size_t engine_points() const { return n_points_; }
  std::size_t interpolated_points() const { return far_.size(); }

  // One tyre's term of an output: its source (an engine point, or engine_points() + a far point)
  // and the reflections that bring the source's position to the tyre's.
  struct Term {
    std::uint32_t point = 0;
    bool mirror_x = false, mirror_y = false;
  };
  // A far-field position: its strains from the axis points' (weights) at its angle (cos, sin);
  // its (engine point on the x axis, weight) pairs are node_count entries of the responder's
  // far-field nodes from first_node.
  struct FarPoint {
    std::size_t first_node = 0, node_count = 0;
    double c = 1.0, s = 0.0;
    bool vertical = false;
  };

 private:
  std::vector<StrainStation> stations_;
  std::vector<GroupGeometry> groups_;
  std::vector<double> offsets_;
  double tyre_load_N_ = 0.0;
  std::vector<std::size_t> group_offset_;
  std::size_t size_ = 0;
  std::vector<Term> terms_;               // every output's tyres' sources, output by output
  std::vector<std::size_t> term_begin_;   // per output (and one past the last): its first term
  std::unique_ptr<response::ResponseModel> model_;
  std::size_t n_points_ = 0;
  std::vector<FarPoint> far_;
  std::vector<std::pair<std::size_t, double>> far_nodes_;  // every far point's (axis point, weight), point by point
  std::vector<std::size_t> point_begin_, far_begin_;  // per station (and one past): its engine and far points
  std::vector<double> work_before_;                     // per station (and one past): the stations() work before it
  // The outputs [first, last) of a station (station-major: every group's block in turn).
  std::pair<std::size_t, std::size_t> outputs_of(std::size_t station) const {
    return {group_offset_[station * groups_.size()], station + 1 < stations_.size() ? group_offset_[(station + 1) * groups_.size()] : size_};
  }
  mutable std::vector<response::SymmetricTensor> tensors_;   // scratch: the sources' strains
  mutable std::array<std::vector<double>, 6> superposed_;     // scratch: the outputs' tensors (xx yy zz xy xz yz)
};

}  // namespace irme::engine
