// The respond reader's checks of a structure, applied to a structure whose moduli or Poisson's
// ratios changed after it was read (response::validate_respond_structure, used by the Python
// ResponseModel.solve): the same field and message as the reader.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "irme/response/respond_io.hpp"
#include "support/error_message.hpp"

namespace {

using namespace irme::response;
using irme::test::message_of;

Structure two_layers(double E0, double E1, double nu1 = 0.35) {
  Structure s;
  s.layers = {{0.1, E0, 0.35}, {kHalfSpace, E1, nu1}};
  return s;
}

nlohmann::json case_json(double E0, double E1) {
  return {{"layers", {{{"thickness", 0.1}, {"modulus", E0}, {"poisson", 0.35}}, {{"modulus", E1}, {"poisson", 0.35}}}},
          {"loads", {{{"force", 40e3}, {"pressure", 700e3}}}},
          {"points", {{{"z", 0.0}}}}};
}

TEST(RespondStructure, ModulusRangeAsTheReader) {
  EXPECT_NO_THROW(validate_respond_structure(two_layers(5e9, 1e8)));
  EXPECT_NO_THROW(validate_respond_structure(two_layers(1e13, 1e3)));
  for (const auto& [E0, E1] : {std::pair{1e14, 1e8}, std::pair{1e3, 1e-3}, std::pair{-5e9, 1e8}, std::pair{5e9, 0.0}}) {
    const std::string model = message_of([&] { validate_respond_structure(two_layers(E0, E1)); });
    const std::string reader = message_of([&] { parse_respond_case(case_json(E0, E1), ""); });
    // the reader adds the value as written: "got 1e+14 (1e14)"
    EXPECT_EQ(reader.rfind(model + " (", 0), 0u) << model << " | " << reader;
  }
  EXPECT_EQ(message_of([&] { validate_respond_structure(two_layers(5e9, std::nan(""))); }),
            "/layers/1/modulus: modulus must be between 1 kPa and 1e13 Pa, got nan");
  EXPECT_EQ(message_of([&] { validate_respond_structure(two_layers(5e9, 1e8, 0.7), "/cases/2"); }),
            "/cases/2/layers/1/poisson: Poisson's ratio must be in (0, 0.5], got 0.7");
}

TEST(RespondStructure, NonFiniteResponsesAreANumericalError) {
  std::vector<PointResponse> r(2);
  EXPECT_NO_THROW(check_finite_responses(r));
  r[1].displacement_m[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(check_finite_responses(r, "/cases/1"), irme::NumericalError);
}

}  // namespace
