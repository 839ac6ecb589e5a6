// Material files whose numbers are valid JSON but put the master curve outside the doubles:
// they were read, and `irme modulus` printed inf, 0 or nan with exit 0.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/materials/material_file.hpp"
#include "support/error_message.hpp"

namespace {

using irme::test::message_of;
using nlohmann::json;

json top_lift() {
  return json::parse(R"({"name": "t", "master_curve": {"delta": 2.301, "alpha": 1.855, "beta": -0.3984,
      "gamma": 0.938905, "aT": 1.354133, "A": 9.6307, "VTS": -3.5047}})");
}

std::string error_with(const char* key, double value) {
  json j = top_lift();
  j["master_curve"][key] = value;
  return message_of([&] { irme::materials::material_from_json(j, ""); });
}

TEST(MaterialRobustness, ModulusRangeMustBeFinite) {
  EXPECT_EQ(error_with("delta", 400.0),
            "/master_curve/alpha: delta + alpha (log10 of the largest modulus in MPa) must be <= 100, got 400.0 + 1.855");
  EXPECT_EQ(error_with("alpha", 1e300),
            "/master_curve/alpha: delta + alpha (log10 of the largest modulus in MPa) must be <= 100, got 2.301 + 1e+300");
  EXPECT_EQ(error_with("delta", -400.0),
            "/master_curve/delta: must be >= -100 (log10 of the smallest modulus in MPa), got -400.0");
}

TEST(MaterialRobustness, ViscosityAtTheReferenceTemperatureMustBeFinite) {
  EXPECT_EQ(error_with("A", 1e300),
            "/master_curve/A: the viscosity at the reference temperature overflows: A + VTS*log10(T_ref in K) = "
            "1e+300 must be <= 300 (log10 log10 of the viscosity in cP)");
}

TEST(MaterialRobustness, OrdinaryExtremesStillRead) {
  // A binder-like curve (delta below 0, i.e. under 1 MPa) and a large but finite range are fine.
  EXPECT_EQ(error_with("delta", -3.0), "(no exception)");
  EXPECT_EQ(error_with("alpha", 90.0), "(no exception)");
}

}  // namespace
