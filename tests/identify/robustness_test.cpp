// Lab CSV files that are ambiguous: two columns for one quantity used to pick the first silently.
#include <string>

#include <gtest/gtest.h>

#include "irme/identify/lab_data.hpp"
#include "irme/io/csv.hpp"
#include "support/error_message.hpp"

namespace irme::identify {
namespace {

using irme::test::message_of;

TEST(LabDataRobustness, TwoColumnsForOneQuantityAreRefused) {
  // temperature_F disagrees with temperature_C (10 °C is 50 °F, not 60 °F).
  const auto t = io::parse_csv("temperature_C,temperature_F,frequency_Hz,modulus_MPa\n10,60,1,100\n", "s.csv");
  EXPECT_EQ(message_of([&] { frequency_sweep_from_table(t); }),
            "s.csv: two temperature columns, 'temperature_C' and 'temperature_F': keep only one of them");
  const auto f = io::parse_csv("temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa,stiffness_Pa\n"
                               "20,10,200,1,9000,9e9\n",
                               "b.csv");
  EXPECT_EQ(message_of([&] { fatigue_data_from_table(f); }),
            "b.csv: two stiffness columns, 'stiffness_MPa' and 'stiffness_Pa': keep only one of them");
}

TEST(LabDataRobustness, NumbersWithAPlusSignAndOutOfRange) {
  const auto t = io::parse_csv("temperature_C,frequency_Hz,modulus_MPa\n+10,1e+1,+1.5E+3\n1,1,1e400\n", "s.csv");
  EXPECT_EQ(t.number(0, 0), 10.0);
  EXPECT_EQ(t.number(0, 2), 1500.0);
  EXPECT_EQ(message_of([&] { t.number(1, 2); }),
            "s.csv:3: column 'modulus_MPa': number out of the range of a double, got \"1e400\"");
}

}  // namespace
}  // namespace irme::identify
