// Benchmarks of one calibration trial's project (issue 8): what `calibrate` did per residual
// evaluation before (copy the JSON document, write the value, parse the whole project and its
// material files again) against what it does now (apply the value to a copy of the typed
// project, ProjectParameters::apply), on the example with its synthetic measurements. The
// simulation that follows either (BM_SimulateHvsSection, about 0.1 s) is the same.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "irme/io/json_input.hpp"
#include "irme/simulate/calibration.hpp"
#include "irme/simulate/calibration_parameters.hpp"
#include "irme/simulate/outputs.hpp"
#include "irme/simulate/project.hpp"

namespace {

using namespace irme::simulate;

const std::filesystem::path kDir = std::filesystem::path(IRME_SOURCE_DIR) / "examples/hvs-section";

void BM_CalibrationTrialReparse(benchmark::State& state) {
  const auto document = irme::io::read_json_file(kDir / "project.json");
  const auto measured = read_deflections_csv(kDir / "measured-synthetic.csv");
  double phi = 1.0;
  for (auto _ : state) {
    nlohmann::json d = document;
    d[nlohmann::json::json_pointer("/shift_factor")] = (phi += 1e-6);
    const Project p = project_for_measurements(d, kDir, measured);
    benchmark::DoNotOptimize(p.shift_factor);
  }
}
BENCHMARK(BM_CalibrationTrialReparse)->Unit(benchmark::kMicrosecond);

void BM_CalibrationTrialTyped(benchmark::State& state) {
  const auto document = irme::io::read_json_file(kDir / "project.json");
  const auto measured = read_deflections_csv(kDir / "measured-synthetic.csv");
  const Project base = project_for_measurements(document, kDir, measured);
  const ProjectParameters parameters(document, base, parse_project(document, kDir).measurements.depths_m, measured,
                                     {"/shift_factor"});
  double phi = 1.0;
  for (auto _ : state) {
    const Project p = parameters.apply({phi += 1e-6});
    benchmark::DoNotOptimize(p.shift_factor);
  }
}
BENCHMARK(BM_CalibrationTrialTyped)->Unit(benchmark::kMicrosecond);

}  // namespace
