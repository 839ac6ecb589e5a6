#include "irme/engine/temperatures.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace irme::engine {

double HourlyTemperatures::mean(std::int64_t first, int count, double depth_m) const {
  double s = 0.0;
  for (int i = 0; i < count; ++i) s += at(first + i, depth_m);
  return s / double(count);
}

void HourlyTemperatures::add_sums(const std::int64_t* hours, std::size_t count, const double* depths, std::size_t n_depths,
                                  double* sums) const {
  for (std::size_t k = 0; k < n_depths; ++k)
    for (std::size_t i = 0; i < count; ++i) sums[k] += at(hours[i], depths[k]);
}

HourlyTemperatures::YearSummary HourlyTemperatures::first_year(double depth_m) const {
  const std::int64_t n = std::min<std::int64_t>(8760, hours());
  double sum = 0.0, lowest = std::numeric_limits<double>::infinity();
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = at(k, depth_m);
    sum += t;
    lowest = std::min(lowest, t);
  }
  return {sum / double(n), lowest};
}

FunctionTemperatures::FunctionTemperatures(std::shared_ptr<const void> context, Fn fn, std::int64_t hours)
    : context_(std::move(context)), fn_(fn), hours_(hours) {}

}  // namespace irme::engine
