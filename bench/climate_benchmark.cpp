// Benchmarks of the pavement temperature model (issue 7): 30 reported years (plus the one-year
// spin-up) hourly for the seed section (5 layers) under the Sacramento TMY3 year, all default
// depths kept in memory (target <= 1 s; the design run needs ~21 years within its 0.2 s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "irme/climate/climate.hpp"
#include "irme/io/json_input.hpp"

namespace {

using namespace irme::climate;

const std::filesystem::path kExample =
    std::filesystem::path(IRME_SOURCE_DIR) / "examples/climate-sacramento/project.json";

// 30 reported years; Arg(1): converged repeated years copied (the default), Arg(0): every hour
// stepped (the baseline of the ratio).
void BM_Temperatures30Years(benchmark::State& state) {
  const auto doc = irme::io::read_json_file(kExample);
  const auto layers = read_thermal_layers(doc["layers"], "/layers");
  const auto spec = read_climate(doc["climate"], kExample.parent_path(), "/climate");
  const auto depths = default_depths(layers, {0, 1}, spec.deep_depth_m);
  SolverOptions options;
  if (state.range(0) == 0) options.periodic_tolerance_C = -1.0;
  std::size_t stepped = 0;
  for (auto _ : state) {
    const auto h = compute_temperatures(layers, spec, 30, depths, options);
    benchmark::DoNotOptimize(h.profile(h.hours() - 1));
    stepped = h.stepped_hours();
  }
  state.counters["depths"] = double(depths.size());
  state.counters["stepped_hours_incl_spin_up"] = double(stepped + std::size_t(spec.spin_up_years) * kHoursPerYear);
}
BENCHMARK(BM_Temperatures30Years)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
