// Shared radial weights (irme/response/radial_weight_cache.hpp, detail/radial_weight_cache.hpp).
#include "irme/response/radial_weight_cache.hpp"

#include <bit>
#include <cstdint>
#include <mutex>
#include <unordered_map>

#include "irme/response/detail/radial_weight_cache.hpp"

namespace irme::response {

namespace {

struct Key {
  double lo, hi, a, r;
  int order;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::uint64_t h = 1469598103934665603ull;
    for (const double v : {k.lo, k.hi, k.a, k.r}) h = (h ^ std::bit_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>((h ^ static_cast<std::uint64_t>(k.order)) * 1099511628211ull);
  }
};

}  // namespace

struct RadialWeightCache::Impl {
  mutable std::mutex mutex;
  std::unordered_map<Key, std::vector<double>, KeyHash> weights;
  std::size_t hits = 0;
};

RadialWeightCache::RadialWeightCache() : impl_(std::make_unique<Impl>()) {}
RadialWeightCache::~RadialWeightCache() = default;
std::size_t RadialWeightCache::size() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->weights.size();
}
std::size_t RadialWeightCache::hits() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->hits;
}

namespace detail {

RadialWeights radial_weights(RadialWeightCache* cache, const std::vector<Panel>& panels, const std::vector<char>& use,
                             double a, double r, int order) {
  if (!cache) return radial_weights(panels, use, a, r, order);
  auto& c = cache->impl();
  const auto n = static_cast<std::size_t>(order);
  RadialWeights W = zero_radial_weights(panels.size(), order);
  std::vector<std::size_t> missing;
  {
    std::lock_guard lock(c.mutex);
    for (std::size_t p = 0; p < panels.size(); ++p) {
      if (!use[p]) continue;
      const auto it = c.weights.find(Key{panels[p].lo, panels[p].hi, a, r, order});
      if (it == c.weights.end()) {
        missing.push_back(p);
        continue;
      }
      scatter_panel_weights(it->second.data(), p, order, W);
      ++c.hits;
    }
  }
  if (missing.empty()) return W;
  // Computed outside the lock (other runs go on looking up); a panel another run added meanwhile
  // has the same values.
  std::vector<std::vector<double>> computed;
  for (const std::size_t p : missing) {
    std::vector<double> w(5 * n);
    panel_radial_weights(panels[p], a, r, order, w.data());
    scatter_panel_weights(w.data(), p, order, W);
    computed.push_back(std::move(w));
  }
  std::lock_guard lock(c.mutex);
  for (std::size_t i = 0; i < missing.size(); ++i)
    c.weights.try_emplace(Key{panels[missing[i]].lo, panels[missing[i]].hi, a, r, order}, std::move(computed[i]));
  return W;
}

}  // namespace detail

}  // namespace irme::response
