#include "irme/engine/temperatures.hpp"

#include <utility>

namespace irme::engine {

double HourlyTemperatures::mean(std::int64_t first, int count, double depth_m) const {
  double s = 0.0;
  for (int i = 0; i < count; ++i) s += at(first + i, depth_m);
  return s / double(count);
}

FunctionTemperatures::FunctionTemperatures(std::shared_ptr<const void> context, Fn fn, std::int64_t hours)
    : context_(std::move(context)), fn_(fn), hours_(hours) {}

}  // namespace irme::engine
