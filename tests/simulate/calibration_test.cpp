// Calibration round trip (issue 4): deflections made by the simulation with φ = 3, with 10 %
// lognormal noise from a fixed seed, calibrated from φ = 1, come back to φ within 10 %; and
// without noise to φ within 0.1 % with a near-zero residual. Uses the 50-hour shortened project
// (same load sequence as the example, 50 000 repetitions an hour) to keep the suite fast.
#include "irme/simulate/calibration.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"

namespace irme::simulate {
namespace {

const std::filesystem::path kShort = std::filesystem::path(IRME_SOURCE_DIR) / "tests/simulate/data/short-project.json";

// Deterministic standard normal numbers (xorshift64* + Box–Muller), the same on every platform.
struct Normal {
  std::uint64_t s;
  double uniform() {
    s ^= s >> 12;
    s ^= s << 25;
    s ^= s >> 27;
    return (double((s * 2685821657736338717ULL) >> 11) + 0.5) / 9007199254740992.0;
  }
  double operator()() {
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

std::vector<DeflectionRow> synthetic(double phi, double noise, std::uint64_t seed) {
  auto d = io::read_json_file(kShort);
  d["shift_factor"] = phi;
  const HvsSimulation sim(parse_project(d, kShort.parent_path()));
  MemoryRecorder rec;
  sim.run({&rec});
  auto rows = deflection_rows(sim, rec.deflections, {}, true, sim.project().measurements.loads_N);
  Normal n{seed};
  for (auto& r : rows) r.deflection_m *= std::exp(noise * n());
  return rows;
}

TEST(Calibration, RoundTripWithTenPercentNoise) {
  const auto measured = synthetic(3.0, 0.10, 20240601);
  ASSERT_EQ(measured.size(), 110u);  // 11 records × 2 loads × 5 depths
  auto d = io::read_json_file(kShort);
  d["shift_factor"] = 1.0;
  const auto s = calibrate(d, kShort.parent_path(), measured);
  ASSERT_TRUE(s.usable) << s.message;
  ASSERT_EQ(s.parameters.size(), 1u);
  const auto& phi = s.parameters[0];
  std::printf("[ round trip ] phi = %.4f +- %.4f (true 3, start 1), rmse_log10 = %.4f, n = %zu, %d simulations\n", phi.value,
              phi.standard_error, s.rmse_log10, s.n, s.simulations);
  EXPECT_EQ(phi.pointer, "/shift_factor");
  EXPECT_NEAR(phi.value, 3.0, 0.3);
  // The standard error is consistent with the actual error and the noise level.
  EXPECT_GT(phi.standard_error, 0.0);
  EXPECT_LT(std::fabs(phi.value - 3.0), 3.0 * phi.standard_error);
  EXPECT_NEAR(s.rmse_log10, 0.1 / std::log(10.0), 0.01);  // 10 % lognormal noise is 0.043 in log10
  EXPECT_EQ(s.n, 110u);
  ASSERT_EQ(s.calculated.size(), measured.size());
}

TEST(Calibration, NoiseFreeRecoversPhiExactly) {
  const auto measured = synthetic(3.0, 0.0, 1);
  auto d = io::read_json_file(kShort);
  d["shift_factor"] = 1.5;
  const auto s = calibrate(d, kShort.parent_path(), measured);
  ASSERT_TRUE(s.usable) << s.message;
  EXPECT_NEAR(s.parameters[0].value, 3.0, 3e-3);
  EXPECT_LT(s.rmse_log10, 1e-4);
}

TEST(Calibration, BadParameterPointerIsAnInputError) {
  const auto measured = synthetic(3.0, 0.0, 1);
  auto d = io::read_json_file(kShort);
  CalibrationOptions o;
  o.parameters = {"/layers/0/name"};
  EXPECT_THROW(calibrate(d, kShort.parent_path(), measured, o), InputError);
  auto late = measured;
  late[0].repetitions = 9e6;
  EXPECT_THROW(calibrate(d, kShort.parent_path(), late), InputError);
}

}  // namespace
}  // namespace irme::simulate
