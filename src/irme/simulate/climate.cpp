#include "irme/simulate/climate.hpp"

#include <cmath>
#include <numbers>

namespace irme::simulate {

double temperature_C(const TemperatureSpec& s, double z, double t) {
  switch (s.kind) {
    case TemperatureSpec::Kind::constant: return s.constant_C;
    case TemperatureSpec::Kind::daily_cycle: {
      const double r = z / s.damping_depth_m;
      return s.mean_C + s.amplitude_C * std::exp(-r) * std::cos(2.0 * std::numbers::pi * (t - s.peak_hour) / 24.0 - r);
    }
    case TemperatureSpec::Kind::table: return s.table.at(t, z);
  }
  return s.constant_C;
}

}  // namespace irme::simulate
