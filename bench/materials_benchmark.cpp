// Speed of the constant-strain beam (closed-form continuous time hardening) as a fatigue fit
// uses it: 6 beams x 120 logged cycle counts, in double and with Ceres Jets (3 parameters), and
// the explicit block stepping it replaces.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include "irme/materials/material_file.hpp"
#include "irme/materials/time_hardening.hpp"

namespace {

using namespace irme::materials;

// The seed paper's top lift (Tables 2-3), as shipped in data/materials.
const AsphaltMaterial& top_lift_material() {
  static const AsphaltMaterial m = read_material_file(IRME_SOURCE_DIR "/data/materials/hvs-top-lift.json");
  return m;
}
MasterCurve top_lift() { return top_lift_material().master_curve; }
const FatigueModel kTop = *top_lift_material().fatigue;

std::vector<double> grid() {
  std::vector<double> c;
  for (int k = 0; k < 120; ++k) c.push_back(10.0 * std::pow(10.0, k / 20.0));
  return c;
}

const double kStrains[6] = {205, 210, 198, 411, 405, 395};

void BM_BeamSixBeamsDouble(benchmark::State& state) {
  const MasterCurve m = top_lift();
  const auto cycles = grid();
  std::vector<double> out(cycles.size());
  for (auto _ : state) {
    for (double e : kStrains) {
      const BeamTest b{20.0, 10.0, e, 1.0};
      beam_damages_at_cycles(beam_condition(m, b), fatigue_parameters(kTop), b, cycles, std::span<double>(out));
      benchmark::DoNotOptimize(out.data());
    }
  }
}
BENCHMARK(BM_BeamSixBeamsDouble);

void BM_BeamSixBeamsJet3(benchmark::State& state) {
  using J = ceres::Jet<double, 3>;
  const MasterCurve m = top_lift();
  const auto cycles = grid();
  std::vector<J> out(cycles.size());
  const FatigueParameters<J> f{J(kTop.A, 0), J(kTop.alpha0, 1), J(0.0), J(kTop.beta, 2), J(kTop.gamma), J(0.0)};
  for (auto _ : state) {
    for (double e : kStrains) {
      const BeamTest b{20.0, 10.0, e, 1.0};
      beam_damages_at_cycles(beam_condition(m, b), f, b, cycles, std::span<J>(out));
      benchmark::DoNotOptimize(out.data());
    }
  }
}
BENCHMARK(BM_BeamSixBeamsJet3);

void BM_BeamSteppedOneBeam(benchmark::State& state) {
  const MasterCurve m = top_lift();
  const auto cycles = grid();
  const BeamTest b{20.0, 10.0, 205.0, 1.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(beam_response_stepped(m, kTop, b, cycles, double(state.range(0))));
  }
}
BENCHMARK(BM_BeamSteppedOneBeam)->Arg(100)->Arg(1000);

}  // namespace
