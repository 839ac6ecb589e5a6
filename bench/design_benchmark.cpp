// Benchmarks of design mode (issue 8): the bundled Sacramento example's 20-year deterministic run
// (244 increments × 5 periods, 4 axle groups with 16–23 load brackets each, 5 wander positions),
// input to outputs in memory: reading the project, the climate model's temperatures, the run and
// the output files. Target <= 0.2 s. Counters: solves, and the seconds of each stage.
// First argument 1: the design's numerics (8 kernel nodes per wavenumber panel, converged climate
// years copied); 0: the baseline of the ratio in the same run, the numerics before those two
// changes (12 nodes, every climate hour stepped). Second argument: the run's threads
// (DesignRunOptions::threads; the outputs do not depend on it). Wall-clock time.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "irme/design/design.hpp"

namespace {

const std::filesystem::path kExample = std::filesystem::path(IRME_SOURCE_DIR) / "examples/design-sacramento/project.json";

void BM_Design20Years(benchmark::State& state) {
  std::size_t solves = 0;
  double read_s = 0.0, climate_s = 0.0, run_s = 0.0, outputs_s = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto project = irme::design::read_design_project(kExample);
    const auto t_read = std::chrono::steady_clock::now();
    irme::climate::SolverOptions climate;
    if (state.range(0) == 0) {
      project.numerics.kernel_order = 12;
      climate.periodic_tolerance_C = -1.0;
    }
    irme::design::DesignRunOptions o;
    o.threads = static_cast<unsigned>(state.range(1));
    o.temperatures = irme::design::precompute_temperatures(project, climate);
    const auto t1 = std::chrono::steady_clock::now();
    const auto result = irme::design::run_design(project, o);
    const auto t2 = std::chrono::steady_clock::now();
    const auto files = irme::design::design_outputs(project, result);
    outputs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    benchmark::DoNotOptimize(files.data());
    solves = result.solves;
    read_s = std::chrono::duration<double>(t_read - t0).count();
    climate_s = std::chrono::duration<double>(t1 - t_read).count();
    run_s = result.seconds;
  }
  state.counters["solves"] = double(solves);
  state.counters["read_s"] = read_s;
  state.counters["climate_s"] = climate_s;
  state.counters["run_s"] = run_s;
  state.counters["outputs_s"] = outputs_s;
  state.counters["us_per_solve"] = 1e6 * run_s / double(solves);
}
BENCHMARK(BM_Design20Years)->Args({1, 1})->Args({1, 2})->Args({0, 1})->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
