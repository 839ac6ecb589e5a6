// Identification speed: the master-curve fit of the top-lift sweep (33 points, 15 starts) and
// the fatigue fit of the top-lift beams (6 beams, ~670 points, 3 starts). Target: fatigue ≤ 2 s.
// Reading the CSV files is outside the timed loop.
#include <string>

#include <benchmark/benchmark.h>

#include "irme/identify/fatigue_fit.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/identify/master_curve_fit.hpp"

namespace {

const std::string kLab = std::string(IRME_TEST_DATA_DIR) + "/lab/";

void BM_FitMasterCurveTopLift(benchmark::State& state) {
  const auto sweep = irme::identify::read_frequency_sweep(kLab + "top-lift/frequency_sweep.csv");
  for (auto _ : state) {
    auto fit = irme::identify::fit_master_curve(sweep);
    if (!fit.usable) state.SkipWithError("master-curve fit did not converge");
    benchmark::DoNotOptimize(fit.curve.alpha);
  }
}
BENCHMARK(BM_FitMasterCurveTopLift)->Unit(benchmark::kMillisecond);

void BM_FitFatigueTopLift(benchmark::State& state) {
  const auto sweep = irme::identify::read_frequency_sweep(kLab + "top-lift/frequency_sweep.csv");
  const auto curve = irme::identify::fit_master_curve(sweep).curve;
  const auto data = irme::identify::read_fatigue_data(kLab + "top-lift/fatigue.csv");
  for (auto _ : state) {
    auto fit = irme::identify::fit_fatigue(data, curve);
    if (!fit.usable) state.SkipWithError("fatigue fit did not converge");
    benchmark::DoNotOptimize(fit.fatigue.A);
  }
}
BENCHMARK(BM_FitFatigueTopLift)->Unit(benchmark::kMillisecond);

}  // namespace
