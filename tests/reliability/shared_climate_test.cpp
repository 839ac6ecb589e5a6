// The climate shared by every Monte Carlo realisation (docs/reliability.md §6): the history of the
// mean structure on a depth grid, interpolated in depth. Two error bounds stated there are checked
// against the climate model itself, run for each case with the depths kept exactly:
//   - interpolation between grid depths: worst error below 0.01 °C over a whole TMY3 year (and
//     below 0.05 °C with the difference between the shared run's mesh and a finer one);
//   - the mean structure's thermal layering for a realisation with both asphalt lifts 20 % thicker
//     (two standard deviations at CoV 0.10): worst difference below 0.05 °C, mean below 0.01 °C.
// The shared history is compared at the hours it keeps, those its runs read (every period of
// every increment).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "irme/climate/climate.hpp"
#include "irme/design/design.hpp"

namespace cl = irme::climate;
namespace ds = irme::design;

namespace {

const std::string kExample = std::string(IRME_SOURCE_DIR) + "/examples/design-sacramento/project.json";

bool is_asphalt(const ds::DesignLayer& l) { return l.spec.kind == irme::simulate::LayerKind::asphalt; }

// The project's layers for the climate model, the asphalt ones scaled by `asphalt_scale`.
std::vector<cl::ThermalLayer> thermal_layers(const ds::DesignProject& p, double asphalt_scale, double* asphalt_bottom) {
  std::vector<cl::ThermalLayer> layers;
  *asphalt_bottom = 0.0;
  for (const auto& l : p.layers) {
    cl::ThermalLayer t;
    t.name = l.spec.name;
    t.thickness_m = l.spec.thickness_m * (is_asphalt(l) ? asphalt_scale : 1.0);
    t.thermal = l.thermal;
    t.material = is_asphalt(l) ? cl::LayerMaterial::asphalt : cl::LayerMaterial::unbound;
    if (is_asphalt(l)) *asphalt_bottom += t.thickness_m;
    layers.push_back(t);
  }
  return layers;
}

struct Case {
  ds::DesignProject project = ds::read_design_project(kExample, {"/time/design_life_years=1"});
  std::int64_t offset = std::int64_t(ds::day_of_year(project.time.start) - 1) * 24;
  std::int64_t hours = 365 * 24;  // one whole weather year of the life
};

}  // namespace

TEST(SharedClimate, DepthInterpolationErrorIsBelowOneHundredthOfADegree) {
  const Case c;
  double bottom = 0.0;
  const auto layers = thermal_layers(c.project, 1.0, &bottom);
  // One run keeping the 5 mm grid through the asphalt and its midpoints (where the interpolation
  // error is largest): the grid values, interpolated in depth, against the midpoint values.
  std::vector<double> grid, mids, both;
  for (double z = 0.0; z < bottom; z += 0.005) grid.push_back(z);
  for (double z : grid) {
    both.push_back(z);
    if (z + 0.0025 < bottom) {
      mids.push_back(z + 0.0025);
      both.push_back(z + 0.0025);
    }
  }
  ASSERT_GT(mids.size(), 20u);
  const int years = static_cast<int>((c.offset + c.hours + cl::kHoursPerYear - 1) / cl::kHoursPerYear);
  const auto run = cl::compute_temperatures(layers, c.project.temperature.climate, years, both);
  std::vector<double> grid_values;
  for (std::size_t h = 0; h < run.hours(); ++h)
    for (std::size_t d = 0; d < both.size(); d += 2) grid_values.push_back(run.at(h, d));
  // The grid values as a history of their own, interpolated in depth by the climate module's
  // TemperatureHistory::at_depth (the interpolation the shared history uses).
  std::vector<cl::CalendarHour> calendar;
  for (std::size_t h = 0; h < std::size_t(cl::kHoursPerYear); ++h) calendar.push_back(run.calendar(h));
  const cl::TemperatureHistory interpolated(grid, run.hours(), grid_values, calendar);
  double worst = 0.0, sum = 0.0;
  for (std::int64_t h = c.offset; h < c.offset + c.hours; ++h)
    for (std::size_t m = 0; m < mids.size(); ++m) {
      const double e = std::fabs(interpolated.at_depth(static_cast<std::size_t>(h), mids[m]) -
                                 run.at(static_cast<std::size_t>(h), 2 * m + 1));
      worst = std::max(worst, e);
      sum += e;
    }
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(sum / double(c.hours * std::int64_t(mids.size())), 0.002);
  EXPECT_GT(worst, 1e-4);  // the midpoints are not on the grid

  // The shared history itself (its own mesh, with nodes on the grid only) against that run: the
  // interpolation plus the difference of two meshes, at the level of the mesh's own convergence
  // error (docs/climate.md: 0.022 °C when the mesh and the step are halved).
  // The shared history keeps the hours the run reads (those of its periods).
  const auto shared = ds::precompute_temperatures(c.project);
  double worst_shared = 0.0;
  std::int64_t compared = 0;
  for (std::int64_t h = 0; h < c.hours; ++h) {
    if (!shared->has(h)) continue;
    ++compared;
    for (std::size_t m = 0; m < mids.size(); ++m)
      worst_shared = std::max(
          worst_shared, std::fabs(shared->at(h, mids[m]) - run.at(static_cast<std::size_t>(h + c.offset), 2 * m + 1)));
  }
  EXPECT_GE(compared, 12 * 24);  // every period of the year's increments
  EXPECT_LT(worst_shared, 0.05);
}

TEST(SharedClimate, ThickerAsphaltChangesTemperaturesAtTheSameDepthsByLessThanFiveHundredths) {
  const Case c;
  const auto shared = ds::precompute_temperatures(c.project);
  double bottom = 0.0, thick_bottom = 0.0;
  thermal_layers(c.project, 1.0, &bottom);
  const auto thick = thermal_layers(c.project, 1.2, &thick_bottom);
  ASSERT_NEAR(thick_bottom, 1.2 * bottom, 1e-12);
  std::vector<double> depths;  // the shared grid through the mean asphalt
  for (double z = 0.0; z < bottom; z += 0.005) depths.push_back(z);
  const int years = static_cast<int>((c.offset + c.hours + cl::kHoursPerYear - 1) / cl::kHoursPerYear);
  const auto own = cl::compute_temperatures(thick, c.project.temperature.climate, years, depths);
  double worst = 0.0, sum = 0.0;
  std::int64_t compared = 0;  // the hours the shared history keeps (its run's periods)
  for (std::int64_t h = 0; h < c.hours; ++h) {
    if (!shared->has(h)) continue;
    ++compared;
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const double e = std::fabs(shared->at(h, depths[d]) - own.at(static_cast<std::size_t>(h + c.offset), d));
      worst = std::max(worst, e);
      sum += e;
    }
  }
  EXPECT_GE(compared, 12 * 24);
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(sum / double(compared * std::int64_t(depths.size())), 0.01);
  EXPECT_GT(worst, 0.005);  // the layering does matter: the bound is not met trivially
}
