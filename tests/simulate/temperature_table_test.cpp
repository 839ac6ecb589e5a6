// The one temperature-table reader (climate::read_depth_temperature_table): the HVS project's
// {"temperature": {"file": ...}} and the climate object's temperatures_at_depth read the same file
// into the same table and give the same temperatures, against hand-interpolated values; its
// messages name file:line, the column and the value.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "irme/climate/climate.hpp"
#include "irme/simulate/climate.hpp"
#include "irme/simulate/project.hpp"
#include "support/error_message.hpp"

namespace {

namespace fs = std::filesystem;
using irme::test::message_of;

class TemperatureTable : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("irme_temperature_table_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  irme::simulate::TemperatureSpec hvs(const fs::path& f) {
    std::vector<fs::path> inputs;
    return irme::simulate::parse_temperature({{"file", f.string()}}, "/temperature", dir, inputs);
  }
  irme::climate::ClimateSpec climate(const fs::path& f) {
    return irme::climate::read_climate({{"temperatures_at_depth", f.string()}}, dir, "/climate");
  }
};

TEST_F(TemperatureTable, HvsAndClimateReadOneTableAlike) {
  // Rows out of order; hour 10 has its own depths.
  const auto f = write("t.csv",
                       "hour,depth_m,temperature_C\n10,0.1,30\n0,0.2,10\n0,0,20\n10,0.3,26\n10,0.05,31\n");
  const auto a = hvs(f);
  const auto b = climate(f);
  ASSERT_EQ(a.kind, irme::simulate::TemperatureSpec::Kind::table);
  EXPECT_EQ(a.table.hours, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(a.table.hours, b.depth_table.hours);
  EXPECT_EQ(a.table.profiles, b.depth_table.profiles);
  EXPECT_EQ(a.table.profiles[1].front(), std::make_pair(0.05, 31.0));
  EXPECT_EQ(a.table.source, f.string());
  // By hand: hour 0 at 0.1 m is (20 + 10)/2 = 15; hour 10 at 0.1 m is 30; at hour 4, 0.6·15 + 0.4·30.
  EXPECT_DOUBLE_EQ(irme::simulate::temperature_C(a, 0.1, 0.0), 15.0);
  EXPECT_DOUBLE_EQ(irme::simulate::temperature_C(a, 0.1, 4.0), 0.6 * 15.0 + 0.4 * 30.0);
  EXPECT_DOUBLE_EQ(irme::simulate::temperature_C(a, 0.0, 10.0), 31.0);   // above the hour's shallowest depth
  EXPECT_DOUBLE_EQ(irme::simulate::temperature_C(a, 1.0, 25.0), 26.0);   // below its deepest, after the last hour
  // irme temperatures' table path: the same numbers hour by hour, with the run's 8 760 hours
  // (a table that is not whole years must cover them).
  const auto g = write("g.csv", "hour,depth_m,temperature_C\n0,0,20\n0,0.2,10\n9000,0,30\n9000,0.2,16\n");
  const auto ga = hvs(g);
  const auto gb = climate(g);
  const std::vector<irme::climate::ThermalLayer> layers{{"AC", 0.1, {}, irme::climate::LayerMaterial::asphalt},
                                                        {"SG", 0.0, {}, irme::climate::LayerMaterial::unbound}};
  const auto hist = irme::climate::compute_temperatures(layers, gb, 1, {0.0, 0.07, 0.2});
  for (std::size_t h : {0u, 1u, 4500u, 8759u})
    for (std::size_t d = 0; d < 3; ++d)
      EXPECT_EQ(hist.at(h, d), irme::simulate::temperature_C(ga, hist.depths_m()[d], double(h))) << h << " " << d;
  EXPECT_DOUBLE_EQ(hist.at(4500, 1), 0.5 * (20.0 - 3.5) + 0.5 * (30.0 - 0.35 * 14.0));
}

TEST_F(TemperatureTable, BadRowsNameFileLineColumnAndValue) {
  const auto at = [&](const std::string& text) {
    const auto f = write("bad.csv", text);
    const std::string hvs_message = message_of([&] { hvs(f); });
    // The climate object names its field in front of the same message.
    EXPECT_EQ(message_of([&] { climate(f); }), "/climate/temperatures_at_depth: " + hvs_message);
    return hvs_message;
  };
  const std::string f = (dir / "bad.csv").string();
  // A negative hour used to pass the HVS reader (only the climate copy refused it).
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,0,20\n-1,0,20\n"), f + ":3: column 'hour': must be >= 0, got -1");
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,-0.1,20\n"), f + ":2: column 'depth_m': must be >= 0, got -0.1");
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,0,-273.15\n"),
            f + ":2: column 'temperature_C': must be above absolute zero (-273.15), got -273.15");
  // 1e300 C was accepted and irme simulate exited 0 (issue 11: validate ranges where they are read).
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,0,20\n3,0,1e300\n"),
            f + ":3: column 'temperature_C': a pavement temperature must be -100 to 100 C, got 1e300");
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,0,-100.5\n"),
            f + ":2: column 'temperature_C': a pavement temperature must be -100 to 100 C, got -100.5");
  EXPECT_EQ(at("hour,depth_m,temperature_C\n0,0,20\n0,0,21\n"), f + ":3: duplicate hour and depth");
  EXPECT_EQ(at("hour,depth_m,temperature_C\n"), f + ": has no rows (expected hour,depth_m,temperature_C)");
  EXPECT_NE(at("hour,depth,temperature_C\n0,0,1\n").find("missing column 'depth_m'"), std::string::npos);
  EXPECT_NE(at("hour,depth_m,temperature_C\n0,0,nan\n").find(":2: column 'temperature_C'"), std::string::npos);
}

// A huge last hour (a finite number) must not reach an integer conversion (undefined behaviour):
// 8760·2^60 (+ 1 rounds to itself) passes the old whole-years test's first two clauses.
TEST_F(TemperatureTable, HugeLastHourIsInterpolatedNotConverted) {
  const auto f = write("h.csv", "hour,depth_m,temperature_C\n0,0,20\n10099592380355979509760,0,30\n");
  const auto b = climate(f);
  const std::vector<irme::climate::ThermalLayer> layers{{"SG", 0.0, {}, irme::climate::LayerMaterial::unbound}};
  const auto hist = irme::climate::compute_temperatures(layers, b, 1, {0.0});
  EXPECT_DOUBLE_EQ(hist.at(0, 0), 20.0);
  EXPECT_NEAR(hist.at(8759, 0), 20.0, 1e-12);
}

}  // namespace
