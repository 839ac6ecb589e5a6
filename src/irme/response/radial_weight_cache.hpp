// irme/response/radial_weight_cache.hpp — the Bessel product-integration weights of response
// models, shared between models whose wavenumber grids coincide.
//
// A model's weights for one (load radius a, horizontal distance r) are computed panel by panel,
// and a panel's weights depend on that panel, a, r and the kernel order only (detail/grid.hpp).
// Models given the same SolverOptions::reference_depth_m lay out the same panels, so the runs of
// one Monte Carlo design (same loads and distances, structures that differ) can look them up
// instead of recomputing them: computing a structure's weights costs as much as 5–10 solves.
// The values are those the model computes itself, bit for bit, whichever model asked first.
// Thread-safe; entries are kept for the cache's life (about 0.4 KB each).
#pragma once

#include <cstddef>
#include <memory>

namespace irme::response {

class RadialWeightCache {
 public:
  RadialWeightCache();
  ~RadialWeightCache();
  RadialWeightCache(const RadialWeightCache&) = delete;
  RadialWeightCache& operator=(const RadialWeightCache&) = delete;

  // Panels' weight sets held, and lookups answered from the cache so far.
  std::size_t size() const;
  std::size_t hits() const;

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace irme::response
