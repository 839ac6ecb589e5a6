// irme/response/detail/radial_weight_cache.hpp — radial_weights through a RadialWeightCache.
#pragma once

#include "irme/response/detail/grid.hpp"
#include "irme/response/radial_weight_cache.hpp"

namespace irme::response::detail {

// radial_weights(panels, use, a, r, order), each used panel's weights taken from `cache` when it
// holds them and added to it otherwise (cache == nullptr: computed). The same values either way.
RadialWeights radial_weights(RadialWeightCache* cache, const std::vector<Panel>& panels, const std::vector<char>& use,
                             double a, double r, int order);

}  // namespace irme::response::detail
