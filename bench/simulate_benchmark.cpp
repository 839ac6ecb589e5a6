// Benchmarks of the HVS simulation (issue 4): the whole example (2 500 one-hour increments,
// 2.5 million repetitions; target <= 5 s) with counters for the time per hour of test and where
// it goes (layered-elastic solves for the damage strains, for the MDD deflections, the rest:
// moduli, damage updates, recording); and one hour's pieces on their own.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "irme/simulate/hvs_simulation.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"

namespace {

using namespace irme::simulate;

const std::filesystem::path kExample = std::filesystem::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json";

void BM_SimulateHvsSection(benchmark::State& state) {
  const Project project = load_project(kExample);
  SimulationTimings last;
  std::int64_t hours = 0;
  for (auto _ : state) {
    const HvsSimulation sim(project);  // includes building the cached response models
    MemoryRecorder rec;
    const auto summary = sim.run({&rec});
    benchmark::DoNotOptimize(summary.final_state.damage.data());
    last = summary.timings;
    hours = summary.hours_done;
  }
  const double h = double(hours);
  state.counters["hours"] = h;
  state.counters["ms_per_hour"] = 1e3 * last.total_s / h;
  state.counters["traffic_solve_share"] = last.traffic_response_s / last.total_s;
  state.counters["mdd_solve_share"] = last.measurement_response_s / last.total_s;
  state.counters["rest_share"] = 1.0 - (last.traffic_response_s + last.measurement_response_s) / last.total_s;
  state.counters["us_per_traffic_solve"] = 1e6 * last.traffic_response_s / double(last.traffic_solves);
  state.counters["us_per_mdd_solve"] = 1e6 * last.measurement_response_s / double(last.measurement_solves);
}
BENCHMARK(BM_SimulateHvsSection)->Unit(benchmark::kMillisecond)->Iterations(3);

// One increment (moduli, one response solve for 2 lifts × 5 wander positions, damage update).
void BM_SimulateOneHour(benchmark::State& state) {
  const HvsSimulation sim(load_project(kExample));
  const State s0 = sim.initial_state();
  std::int64_t k = 0;
  for (auto _ : state) {
    auto s = sim.trial_step(s0, 200 + (k++ % 100), nullptr);
    benchmark::DoNotOptimize(s.damage.data());
  }
}
BENCHMARK(BM_SimulateOneHour)->Unit(benchmark::kMicrosecond);

// The MDD deflections at one measurement load (6 points, one response solve).
void BM_MddDeflections(benchmark::State& state) {
  const HvsSimulation sim(load_project(kExample));
  const State s0 = sim.initial_state();
  for (auto _ : state) {
    auto d = sim.deflections(s0, 0, 40e3);
    benchmark::DoNotOptimize(d.deflection_m.data());
  }
}
BENCHMARK(BM_MddDeflections)->Unit(benchmark::kMicrosecond);

// Writing the outputs of a full run (CSV, JSON, three SVG plots), without the file system.
void BM_SimulationOutputs(benchmark::State& state) {
  const HvsSimulation sim(load_project(kExample));
  MemoryRecorder rec;
  const auto summary = sim.run({&rec});
  for (auto _ : state) {
    auto files = simulation_outputs(sim, summary, rec, 0.0);
    benchmark::DoNotOptimize(files.data());
  }
}
BENCHMARK(BM_SimulationOutputs)->Unit(benchmark::kMillisecond);

}  // namespace
