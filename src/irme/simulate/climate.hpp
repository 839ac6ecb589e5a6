// irme/simulate/climate.hpp — pavement temperature at a depth and time.
//
// Three sources (docs/project-file.md "temperature"): a constant; a daily cycle
//   T(z, t) = mean + amplitude·exp(−z/d)·cos(2π(t − peak_hour)/24 − z/d)
// (t in hours from the start of the test, z in m, d the damping depth); or a table of
// (hour, depth_m, temperature_C) rows, interpolated linearly in depth within each hour's profile
// (constant beyond its shallowest and deepest points) and then linearly in time between the two
// table hours around t (climate::DepthTemperatureTable::at, the climate module's one table). The simulation asks for the temperature at the start of each increment;
// a table must cover hours 0 … (test hours − 1) (checked when the project is read); later times
// take the last table hour.
#pragma once

#include "irme/simulate/project.hpp"

namespace irme::simulate {

double temperature_C(const TemperatureSpec& spec, double depth_m, double time_h);

}  // namespace irme::simulate
