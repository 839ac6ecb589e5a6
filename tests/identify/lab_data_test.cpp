// Lab CSV reading: units converted at the boundary, --column/--where, per-beam grouping, and
// errors that name file:line, the column and the value.
#include "irme/identify/lab_data.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "support/error_message.hpp"

namespace irme::identify {
namespace {

FrequencySweep sweep_of(const std::string& text, const LabCsvOptions& o = {}) {
  auto t = io::parse_csv(text, "sweep.csv");
  prepare_table(t, o);
  return frequency_sweep_from_table(t);
}
FatigueData beams_of(const std::string& text, const LabCsvOptions& o = {}) {
  auto t = io::parse_csv(text, "fatigue.csv");
  prepare_table(t, o);
  return fatigue_data_from_table(t);
}
std::string error_of(const std::function<void()>& f) { return irme::test::message_of(f); }

TEST(LabData, CanonicalSweep) {
  const auto s = sweep_of("specimen,temperature_C,frequency_Hz,modulus_MPa\nA,10,15,13102.2\nA,20,0.1,2000\n");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.specimen[0], "A");
  EXPECT_DOUBLE_EQ(s.temperature_C[1], 20.0);
  EXPECT_DOUBLE_EQ(s.frequency_Hz[1], 0.1);
  EXPECT_DOUBLE_EQ(s.modulus_MPa[0], 13102.2);
  EXPECT_EQ(s.location[1], "sweep.csv:3");
}

TEST(LabData, UnitVariantsAreConverted) {
  const auto s = sweep_of("temperature_F,angular_frequency_rad_s,modulus_psi\n68,62.83185307179586,1000000\n");
  EXPECT_NEAR(s.temperature_C[0], 20.0, 1e-12);
  EXPECT_NEAR(s.frequency_Hz[0], 10.0, 1e-12);
  EXPECT_NEAR(s.modulus_MPa[0], 6894.757293168361, 1e-9);
  EXPECT_NEAR(sweep_of("temperature_K,frequency_Hz,modulus_ksi\n293.15,1,1000\n").modulus_MPa[0], 6894.757293168361, 1e-9);
  EXPECT_NEAR(sweep_of("temperature_C,frequency_Hz,modulus_kPa\n20,1,5000\n").modulus_MPa[0], 5.0, 1e-12);
  EXPECT_NEAR(sweep_of("temperature_C,frequency_Hz,modulus_GPa\n20,1,5\n").modulus_MPa[0], 5000.0, 1e-9);
  const auto b = beams_of("temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_Pa\n20,10,200,10,9e9\n");
  EXPECT_NEAR(b.beams[0].stiffness_MPa[0], 9000.0, 1e-9);
}

TEST(LabData, ColumnMappingAndRowSelection) {
  const std::string text =
      "lane,condition,T,w,G_star_Pa\n"
      "Lane 1,\"aged, 0-Month\",10,0.1,5.41e6\n"
      "Lane 2,\"aged, 0-Month\",10,0.1,4e6\n"
      "Lane 1,\"aged, 0-Month\",22,0.1,1e6\n"
      "Lane 1,fresh,22,0.1,2e6\n";
  LabCsvOptions o;
  o.columns = {{"modulus_Pa", "G_star_Pa"}, {"temperature_C", "T"}, {"angular_frequency_rad_s", "w"}};
  o.where = {{"lane", "Lane 1"}, {"condition", "aged, 0-Month"}};
  const auto s = sweep_of(text, o);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s.modulus_MPa[0], 5.41, 1e-12);
  EXPECT_NEAR(s.frequency_Hz[0], 0.1 / (2 * std::numbers::pi), 1e-15);
  EXPECT_EQ(s.location[1], "sweep.csv:4");
  o.where = {{"lane", "Lane 3"}};
  EXPECT_NE(error_of([&] { sweep_of(text, o); }).find("Lane 3"), std::string::npos);
  o.where = {};
  o.columns = {{"modulus_Pa", "Gstar"}};
  EXPECT_NE(error_of([&] { sweep_of(text, o); }).find("Gstar"), std::string::npos);
}

TEST(LabData, ErrorsNameTheLineColumnAndValue) {
  EXPECT_EQ(error_of([] { sweep_of("temperature_C,frequency_Hz,modulus_MPa\n10,15,100\n10,1x,100\n"); }),
            "sweep.csv:3: column 'frequency_Hz': expected a number, got \"1x\"");
  const auto missing = error_of([] { sweep_of("temperature_C,frequency_Hz,stiffness\n10,15,100\n"); });
  EXPECT_NE(missing.find("missing modulus column"), std::string::npos) << missing;
  EXPECT_NE(missing.find("modulus_MPa"), std::string::npos) << missing;
  EXPECT_NE(missing.find("stiffness"), std::string::npos) << missing;  // lists the columns present
  EXPECT_EQ(error_of([] { sweep_of("temperature_C,frequency_Hz,modulus_MPa\n10,15,-100\n"); }),
            "sweep.csv:2: column 'modulus_MPa': must be positive, got -100");
  EXPECT_EQ(error_of([] { sweep_of("temperature_C,frequency_Hz,modulus_MPa\n10,0,100\n"); }),
            "sweep.csv:2: column 'frequency_Hz': must be positive, got 0");
  const std::string h = "specimen,temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa\n";
  EXPECT_EQ(error_of([&] { beams_of(h + "B1,20,10,200,10,9000\nB1,20,10,0,11,9000\n"); }),
            "fatigue.csv:3: column 'strain_microstrain': must be positive, got 0");
  EXPECT_EQ(error_of([&] { beams_of(h + "B1,20,10,200,-1,9000\n"); }),
            "fatigue.csv:2: column 'cycles': must be positive, got -1");
  EXPECT_EQ(error_of([&] { beams_of(h + "B1,20,10,200,10,0\n"); }),
            "fatigue.csv:2: column 'stiffness_MPa': must be positive, got 0");
  const auto mixed = error_of([&] { beams_of(h + "B1,20,10,200,10,9000\nB1,20,10,200,11,9000\nB1,30,10,200,12,9000\n"); });
  EXPECT_NE(mixed.find("fatigue.csv:4"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("B1"), std::string::npos) << mixed;
}

TEST(LabData, BeamsGroupedBySpecimenSortedByCycles) {
  const std::string h = "specimen,temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa\n";
  const auto d = beams_of(h + "B2,20,10,400,100,8000\nB1,20,10,205,10,9000\nB2,20,10,402,10,9100\nB1,20,10,203,20,8990\n");
  ASSERT_EQ(d.beams.size(), 2u);
  EXPECT_EQ(d.beams[0].specimen, "B2");
  EXPECT_EQ(d.beams[0].cycles, (std::vector<double>{10, 100}));
  EXPECT_EQ(d.beams[0].stiffness_MPa, (std::vector<double>{9100, 8000}));
  EXPECT_DOUBLE_EQ(d.beams[0].strain_microstrain, 401.0);
  EXPECT_EQ(d.beams[1].location, "fatigue.csv:3");
  // Without a specimen column: one beam per (temperature, frequency, strain).
  const auto n = beams_of(
      "temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa\n20,10,200,10,9000\n20,10,400,10,9000\n"
      "20,10,200,20,8000\n");
  ASSERT_EQ(n.beams.size(), 2u);
  EXPECT_EQ(n.beams[0].cycles.size(), 2u);
}

TEST(LabData, SharedFilesRead) {
  const std::string lab = std::string(IRME_TEST_DATA_DIR) + "/lab/";
  const auto s = read_frequency_sweep(lab + "top-lift/frequency_sweep.csv");
  EXPECT_EQ(s.size(), 33u);
  const auto d = read_fatigue_data(lab + "bottom-lift/fatigue.csv");
  ASSERT_EQ(d.beams.size(), 6u);
  EXPECT_EQ(d.beams[2].specimen, "L03");
  EXPECT_DOUBLE_EQ(d.beams[2].strain_microstrain, 300.0);
  EXPECT_EQ(d.beams[0].cycles.front(), 10.0);
}

}  // namespace
}  // namespace irme::identify
