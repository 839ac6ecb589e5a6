#include "irme/simulate/climate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace irme::simulate {
namespace {

double profile_at(const std::vector<std::pair<double, double>>& prof, double z) {
  if (z <= prof.front().first) return prof.front().second;
  if (z >= prof.back().first) return prof.back().second;
  auto it = std::upper_bound(prof.begin(), prof.end(), z,
                             [](double d, const std::pair<double, double>& p) { return d < p.first; });
  const auto& hi = *it;
  const auto& lo = *(it - 1);
  const double t = (z - lo.first) / (hi.first - lo.first);
  return lo.second + t * (hi.second - lo.second);
}

}  // namespace

double temperature_C(const TemperatureSpec& s, double z, double t) {
  switch (s.kind) {
    case TemperatureSpec::Kind::constant: return s.constant_C;
    case TemperatureSpec::Kind::daily_cycle: {
      const double r = z / s.damping_depth_m;
      return s.mean_C + s.amplitude_C * std::exp(-r) * std::cos(2.0 * std::numbers::pi * (t - s.peak_hour) / 24.0 - r);
    }
    case TemperatureSpec::Kind::table: {
      const auto& h = s.table_hours;
      if (t <= h.front()) return profile_at(s.table_profiles.front(), z);
      if (t >= h.back()) return profile_at(s.table_profiles.back(), z);
      const std::size_t i = std::upper_bound(h.begin(), h.end(), t) - h.begin();
      const double w = (t - h[i - 1]) / (h[i] - h[i - 1]);
      return (1.0 - w) * profile_at(s.table_profiles[i - 1], z) + w * profile_at(s.table_profiles[i], z);
    }
  }
  return s.constant_C;
}

}  // namespace irme::simulate
