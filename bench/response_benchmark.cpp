// Benchmarks of the layered elastic engine on the seed HVS section (reference case
// C03_hvs_5layer_dual: 5 layers, dual 2 × 20 kN wheels, 28 points).
//   BM_RespondHvsSection          one-shot solve() from the input structs to the results
//   BM_RespondHvsSectionJson      the same from the JSON input text to the JSON output text
//   BM_RespondHvsSectionNewModuli ResponseModel (geometry cached), new moduli every iteration
//   BM_RespondNearSurfaceFar      solve() of one point 10 µm deep at 1 m or 10 m from the wheels
//                                 (the cost used to grow like distance/depth)
#include <fstream>
#include <sstream>
#include <vector>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "irme/response/layered_elastic.hpp"
#include "irme/response/respond_io.hpp"

namespace {

using namespace irme::response;

nlohmann::json hvs_input() {
  std::ifstream in(std::string(IRME_TEST_DATA_DIR) + "/lea/cases.json");
  const auto all = nlohmann::json::parse(in);
  for (const auto& c : all.at("cases")) {
    if (c.at("id") == "C03_hvs_5layer_dual") return c.at("input");
  }
  throw std::runtime_error("C03_hvs_5layer_dual not in cases.json");
}

void BM_RespondHvsSection(benchmark::State& state) {
  const RespondCase c = parse_respond_case(hvs_input(), "");
  for (auto _ : state) {
    auto r = solve(c.structure, c.loads, c.points);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_RespondHvsSection)->Unit(benchmark::kMicrosecond);

void BM_RespondHvsSectionJson(benchmark::State& state) {
  const std::string text = hvs_input().dump();
  for (auto _ : state) {
    const RespondCase c = parse_respond_case(nlohmann::json::parse(text), "");
    auto r = solve(c.structure, c.loads, c.points);
    std::string out = respond_results_to_json(c, r).dump();
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_RespondHvsSectionJson)->Unit(benchmark::kMicrosecond);

void BM_RespondHvsSectionNewModuli(benchmark::State& state) {
  const RespondCase c = parse_respond_case(hvs_input(), "");
  const ResponseModel model(c.structure, c.loads, c.points);
  Structure s = c.structure;
  const Structure base = c.structure;
  std::size_t it = 0;
  for (auto _ : state) {
    // A new set of moduli each increment (asphalt stiffness varies with temperature, damage).
    const double f = 0.5 + 0.01 * static_cast<double>(it++ % 100);
    s.layers[0].modulus_Pa = base.layers[0].modulus_Pa * f;
    s.layers[1].modulus_Pa = base.layers[1].modulus_Pa * (1.5 - 0.5 * f);
    s.layers[2].modulus_Pa = base.layers[2].modulus_Pa * (0.9 + 0.1 * f);
    auto r = model.solve(s);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_RespondHvsSectionNewModuli)->Unit(benchmark::kMicrosecond);

void BM_RespondNearSurfaceFar(benchmark::State& state) {
  const RespondCase c = parse_respond_case(hvs_input(), "");
  const double x = static_cast<double>(state.range(0));
  const std::vector<EvaluationPoint> pts = {{x, 0.0, 1e-5, 0}};
  for (auto _ : state) {
    auto r = solve(c.structure, c.loads, pts);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_RespondNearSurfaceFar)->Arg(1)->Arg(10)->Unit(benchmark::kMicrosecond);

}  // namespace
