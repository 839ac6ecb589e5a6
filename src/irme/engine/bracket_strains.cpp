// Bracket strains from the reference loads' solves (irme/engine/bracket_strains.hpp).
#include "irme/engine/bracket_strains.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "irme/core/fast_math.hpp"
#include "irme/core/lanes.hpp"

namespace irme::engine {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Lagrange weights of the nodes x at t.
std::vector<double> lagrange(const std::vector<double>& x, double t) {
  std::vector<double> w(x.size(), 1.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i) w[i] *= (t - x[j]) / (x[i] - x[j]);
  return w;
}

// The indices (in the given order) of the m nodes of x nearest to t: grown from the nearest node
// one neighbour at a time towards the nearer side (the lower on a tie); every node if m >= x.size().
std::vector<std::size_t> nearest_nodes(const std::vector<double>& x, double t, std::size_t m) {
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) order[i] = i;
  if (m >= x.size()) return order;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::size_t hi = static_cast<std::size_t>(std::lower_bound(order.begin(), order.end(), t, [&](std::size_t i, double v) { return x[i] < v; }) - order.begin());
  std::size_t lo = hi;  // the window is order[lo, hi)
  while (hi - lo < m) {
    if (lo == 0) ++hi;
    else if (hi == order.size()) --lo;
    else if (t - x[order[lo - 1]] <= x[order[hi]] - t) --lo;
    else ++hi;
  }
  std::vector<std::size_t> w(order.begin() + static_cast<std::ptrdiff_t>(lo), order.begin() + static_cast<std::ptrdiff_t>(hi));
  std::sort(w.begin(), w.end());
  return w;
}

void check_load(double F, const char* what) {
  if (!(F > 0.0) || !std::isfinite(F)) throw std::invalid_argument(std::string(what) + " must be positive and finite");
}

// out[c·B + b] = Σ_r W[r·B + b]·L[c·R + r] for the C columns of L (R × C) and the B rows of W
// (B × R), both column-major: every output is (((W0·L0 + W1·L1) + W2·L2) + …), the order of the
// scalar sum (no multiply-add fused: -ffp-contract=off), vectorised over b.
IRME_LANE_CLONES void interpolate_columns(const double* W, std::size_t B, std::size_t R, const double* L, std::size_t C,
                                          double* out) {
  for (std::size_t c = 0; c < C; ++c) {
    const double* l = L + c * R;
    double* o = out + c * B;
    std::size_t b = 0;
    for (; b + 8 <= B; b += 8) {  // eight brackets in the lanes, the sum over r in registers
      v8d w, acc;
      __builtin_memcpy(&w, W + b, sizeof w);
      acc = w * l[0];
      for (std::size_t r = 1; r < R; ++r) {
        __builtin_memcpy(&w, W + r * B + b, sizeof w);
        acc += w * l[r];
      }
      __builtin_memcpy(o + b, &acc, sizeof acc);
    }
    for (; b < B; ++b) {
      double acc = W[b] * l[0];
      for (std::size_t r = 1; r < R; ++r) acc += W[r * B + b] * l[r];
      o[b] = acc;
    }
  }
}

}  // namespace

BracketStrains::BracketStrains(std::vector<double> reference_loads_N, std::vector<std::vector<double>> bracket_loads_N)
    : refs_(std::move(reference_loads_N)), groups_(bracket_loads_N.size()) {
  if (refs_.empty()) throw std::invalid_argument("BracketStrains: no reference load");
  std::vector<double> log_refs;
  for (double F : refs_) {
    check_load(F, "a reference tyre load");
    log_refs.push_back(std::log(F));
  }
  for (std::size_t i = 0; i < refs_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (refs_[i] == refs_[j]) throw std::invalid_argument("BracketStrains: two equal reference loads");
  const std::size_t R = refs_.size();
  for (const auto& loads : bracket_loads_N) {
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(loads.size()), static_cast<Eigen::Index>(R));
    std::vector<int> exact;
    for (std::size_t b = 0; b < loads.size(); ++b) {
      check_load(loads[b], "a bracket's tyre load");
      const auto it = std::find(refs_.begin(), refs_.end(), loads[b]);
      exact.push_back(it == refs_.end() ? -1 : static_cast<int>(it - refs_.begin()));
      const auto bi = static_cast<Eigen::Index>(b);
      if (exact.back() >= 0) {
        W(bi, exact.back()) = 1.0;
        continue;
      }
      const auto nodes = nearest_nodes(log_refs, std::log(loads[b]), kInterpolationNodes);
      std::vector<double> x;
      for (const std::size_t r : nodes) x.push_back(log_refs[r]);
      const auto w = lagrange(x, std::log(loads[b]));
      for (std::size_t k = 0; k < nodes.size(); ++k) W(bi, static_cast<Eigen::Index>(nodes[k])) = w[k];
    }
    weights_.push_back(std::move(W));
    exact_.push_back(std::move(exact));
  }
}

void BracketStrains::update(const std::vector<std::vector<double>>& solved, const GroupResponder& layout) {
  prepare(solved, layout);
  for (std::size_t g = 0; g < groups_; ++g) update_group(g);
}

void BracketStrains::prepare(const std::vector<std::vector<double>>& solved, const GroupResponder& layout) {
  const std::size_t R = refs_.size();
  if (solved.size() != R || layout.groups() != groups_) throw std::invalid_argument("BracketStrains::update: solves and layout do not match");
  for (const auto& v : solved)
    if (v.size() != layout.size()) throw std::invalid_argument("BracketStrains::update: a solve has the wrong size");
  const std::size_t S = layout.stations();
  if (blocks_.empty()) {
    for (std::size_t g = 0; g < groups_; ++g) width_.push_back(layout.block_size(g));
    for (std::size_t s = 0; s < S; ++s)
      for (std::size_t g = 0; g < groups_; ++g) blocks_.push_back({layout.index(s, g, 0, 0), {}});
    L_.resize(groups_);
    log_.resize(groups_);
  }
  solved_ = &solved;
  stations_ = S;
}

void BracketStrains::update_group(std::size_t g) {
  const std::size_t R = refs_.size(), S = stations_;
  const auto& solved = *solved_;
  const std::size_t M = width_[g];
  // The reference log strains, the stations side by side (0 where a strain is not positive:
  // those outputs are redone below); the logs at once (core/fast_math).
  Eigen::MatrixXd& L = L_[g];
  L.resize(static_cast<Eigen::Index>(R), static_cast<Eigen::Index>(S * M));
  double* Ld = L.data();
  for (std::size_t s = 0; s < S; ++s) {
    Block& blk = blocks_[s * groups_ + g];
    blk.linear.clear();
    for (std::size_t c = 0; c < M; ++c) {
      bool positive = true;
      double* col = Ld + (s * M + c) * R;
      for (std::size_t r = 0; r < R; ++r) {
        const double e = solved[r][blk.offset + c];
        positive = positive && e > 0.0;
        col[r] = e > 0.0 ? e : 1.0;
      }
      if (!positive) blk.linear.push_back(c);
    }
  }
  log_in_place(Ld, static_cast<std::size_t>(L.size()));
  // Where a reference strain is not positive the strains themselves are interpolated: their
  // columns of L hold the strains, and their products are turned to logs below.
  for (std::size_t s = 0; s < S; ++s) {
    const Block& blk = blocks_[s * groups_ + g];
    for (const std::size_t c : blk.linear)
      for (std::size_t r = 0; r < R; ++r) Ld[(s * M + c) * R + r] = solved[r][blk.offset + c];
  }
  // A bracket at a reference load has a unit row of weights: its row is that reference's, exactly.
  Eigen::ArrayXXd& out = log_[g];
  const auto B = static_cast<std::size_t>(weights_[g].rows());
  out.resize(weights_[g].rows(), L.cols());
  interpolate_columns(weights_[g].data(), B, R, Ld, S * M, out.data());
  for (std::size_t s = 0; s < S; ++s) {
    const Block& blk = blocks_[s * groups_ + g];
    for (const std::size_t c : blk.linear) {
      double* o = out.data() + (s * M + c) * B;
      for (std::size_t b = 0; b < B; ++b) o[b] = o[b] > 0.0 ? std::log(o[b]) : -kInf;
    }
  }
}

Eigen::ArrayXXd BracketStrains::strain(std::size_t station, std::size_t group) const {
  Eigen::ArrayXXd out;
  strain(station, group, out);
  return out;
}

void BracketStrains::strain(std::size_t station, std::size_t group, Eigen::ArrayXXd& out) const {
  const Block& blk = blocks_[station * groups_ + group];
  const std::size_t M = width_[group];
  const auto& solved = *solved_;
  const auto& exact = exact_[group];
  const auto& W = weights_[group];
  out = log_strain(station, group);
  exp_in_place(out.data(), static_cast<std::size_t>(out.size()));
  for (std::size_t b = 0; b < exact.size(); ++b)
    if (exact[b] >= 0)
      out.row(static_cast<Eigen::Index>(b)) =
          Eigen::Map<const Eigen::ArrayXd>(solved[static_cast<std::size_t>(exact[b])].data() + blk.offset, static_cast<Eigen::Index>(M)).transpose();
  for (const std::size_t c : blk.linear)
    for (std::size_t b = 0; b < exact.size(); ++b) {
      if (exact[b] >= 0) continue;
      double e = 0.0;
      for (std::size_t r = 0; r < refs_.size(); ++r) e += W(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(r)) * solved[r][blk.offset + c];
      out(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(c)) = e;
    }
}

}  // namespace irme::engine
