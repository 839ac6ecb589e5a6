// irme/engine/bracket_strains.hpp — strains of every load bracket of every axle group,
// interpolated from GroupResponder solves at a few reference tyre loads.
//
// The unbound moduli depend on the load, so every tyre load is a different structure; a design
// period solves R reference loads and interpolates the brackets between them
// (docs/design-simulation.md "Strains"):
//   * a bracket whose load is a reference load takes that solve's strain;
//   * otherwise, where the R reference strains at an output are all positive, the log strain is
//     the Lagrange interpolation in log tyre load of the reference log strains at the
//     kInterpolationNodes reference loads nearest to the bracket's (all of them when R is no more:
//     a local polynomial of degree ≤ 4, which a wide spectrum's many references cannot make
//     oscillate as one polynomial through all of them would);
//   * where one is not positive (far from the tyres, where the strain changes sign), the strain
//     itself is interpolated (the same Lagrange weights) — a log strain of −inf if that is ≤ 0.
// Strains in microstrain. For a station s and group g, the outputs of GroupResponder::index(s, g,
// w, a) are one block, column c = w·A_g + a (A_g applications per pass); the arrays below have one
// row per bracket of the group and one column per output of that block (per group, the stations'
// blocks side by side in one array: one matrix product per group and update).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "irme/engine/group_response.hpp"

namespace irme::engine {

// The reference loads one bracket is interpolated from (at most).
inline constexpr std::size_t kInterpolationNodes = 5;

class BracketStrains {
 public:
  // reference_loads_N: the tyre loads of the R solves (distinct, any order);
  // bracket_loads_N[g][b]: the tyre load of bracket b of group g (N). Throws std::invalid_argument
  // when a load is not positive and finite or the reference loads are not distinct.
  BracketStrains(std::vector<double> reference_loads_N, std::vector<std::vector<double>> bracket_loads_N);

  // Interpolates every bracket from solved[r] = GroupResponder::solve's output at reference load
  // r; `layout` is one of those responders (they share stations, groups and wander positions).
  void update(const std::vector<std::vector<double>>& solved, const GroupResponder& layout);
  // update() in two parts, for groups on separate threads: prepare() once, then update_group(g)
  // for every group (each writes only its own group's arrays; any order, concurrently).
  void prepare(const std::vector<std::vector<double>>& solved, const GroupResponder& layout);
  void update_group(std::size_t group);

  // After update(): natural log of the strain (−inf where not positive), brackets × outputs (a
  // view, valid until the next update()).
  auto log_strain(std::size_t station, std::size_t group) const {
    return log_[group].middleCols(static_cast<Eigen::Index>(station * width_[group]), static_cast<Eigen::Index>(width_[group]));
  }
  // After update(): the strain itself (microstrain, any sign), brackets × outputs (into `out`,
  // whose storage is reused).
  Eigen::ArrayXXd strain(std::size_t station, std::size_t group) const;
  void strain(std::size_t station, std::size_t group, Eigen::ArrayXXd& out) const;

  std::size_t references() const { return refs_.size(); }

 private:
  struct Block {
    std::size_t offset = 0;           // in the responders' output
    std::vector<std::size_t> linear;  // outputs where some reference strain is not positive
  };
  std::vector<double> refs_;
  std::size_t groups_ = 0;
  std::vector<Eigen::MatrixXd> weights_;  // per group: brackets × R Lagrange weights in log load
  std::vector<std::vector<int>> exact_;   // per group and bracket: the reference it equals, or −1
  std::vector<std::size_t> width_;        // per group: outputs per station (wander × applications)
  std::vector<Block> blocks_;             // per station × group
  std::vector<Eigen::MatrixXd> L_;        // per group: reference log strains, R × (stations · width)
  std::vector<Eigen::ArrayXXd> log_;      // per group: brackets × (stations · width)
  std::size_t stations_ = 0;
  const std::vector<std::vector<double>>* solved_ = nullptr;
};

}  // namespace irme::engine
