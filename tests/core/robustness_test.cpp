// Quantity strings at the edges: a leading '+', and numbers beyond the double range, which were
// "expected a number with an optional unit" as if "1e400 Pa" were not a number at all.
#include <gtest/gtest.h>

#include "irme/core/units.hpp"
#include "support/error_message.hpp"

namespace irme {
namespace {

using irme::test::message_of;

TEST(UnitsRobustness, LeadingPlusIsAccepted) {
  EXPECT_DOUBLE_EQ(parse_quantity("+63 mm", Dimension::length_m, "/t"), 0.063);
  EXPECT_DOUBLE_EQ(parse_quantity("+6e+9", Dimension::stress_Pa, "/E"), 6e9);
  EXPECT_EQ(message_of([] { parse_quantity("+-1 m", Dimension::length_m, "/t"); }),
            "/t: expected a number with an optional unit, got \"+-1 m\"");
}

TEST(UnitsRobustness, NumbersBeyondTheDoubleRangeSaySo) {
  EXPECT_EQ(message_of([] { parse_quantity("1e400 Pa", Dimension::stress_Pa, "/layers/0/modulus"); }),
            "/layers/0/modulus: number out of the range of a double in \"1e400 Pa\"");
  EXPECT_EQ(message_of([] { parse_quantity("1e-400 m", Dimension::length_m, "/z"); }),
            "/z: number out of the range of a double in \"1e-400 m\"");
}

// "1e300 GPa" parsed to +inf Pa: respond said "got inf", and a slip table with "1e300 MPa/mm"
// made the interpolated spring stiffness NaN at hour 1 of a simulation.
TEST(UnitsRobustness, ConversionThatLeavesTheDoublesIsRefused) {
  EXPECT_EQ(message_of([] { parse_quantity("1e300 GPa", Dimension::stress_Pa, "/E"); }),
            "/E: \"1e300 GPa\" is out of the range of a double in Pa");
  EXPECT_EQ(message_of([] { parse_quantity("1e-322 ms", Dimension::time_s, "--loading-time"); }),
            "--loading-time: \"1e-322 ms\" is out of the range of a double in s");
  EXPECT_DOUBLE_EQ(parse_quantity("0 mm", Dimension::length_m, "/t"), 0.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e290 MPa/mm", Dimension::spring_Pa_per_m, "/k"), 1e299);
}

}  // namespace
}  // namespace irme
