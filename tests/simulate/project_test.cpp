// The project file: the example parses to the paper's section (Table 1, test log, wander), and
// bad files get errors that name the field (missing material, negative thickness, a phase with
// no repetitions, a temperature file that does not cover the test, unknown keys).
#include "irme/simulate/project.hpp"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"

namespace irme::simulate {
namespace {

const std::filesystem::path kExample = std::filesystem::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json";

json example() { return io::read_json_file(kExample); }

std::string error_of(const json& doc) {
  try {
    parse_project(doc, kExample.parent_path());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Project, ExampleIsThePapersSection) {
  const Project p = load_project(kExample);
  ASSERT_EQ(p.layers.size(), 5u);
  EXPECT_DOUBLE_EQ(p.layers[0].thickness_m, 0.063);
  EXPECT_DOUBLE_EQ(p.layers[1].thickness_m, 0.084);
  EXPECT_DOUBLE_EQ(p.layers[2].thickness_m, 0.274);
  EXPECT_DOUBLE_EQ(p.layers[3].thickness_m, 0.215);
  EXPECT_TRUE(std::isinf(p.layers[4].thickness_m));
  for (const auto& l : p.layers) EXPECT_DOUBLE_EQ(l.poisson, 0.35);
  EXPECT_DOUBLE_EQ(p.layers[0].asphalt.master_curve.alpha, 1.855);   // Table 2
  EXPECT_DOUBLE_EQ(p.layers[1].asphalt.fatigue.A, 13.69337);         // Table 3
  EXPECT_EQ(p.shift_factor, 3.0);
  ASSERT_EQ(p.hours(), 2500u);
  EXPECT_EQ(p.traffic.hours[149].wheel_load_N, 40e3);
  EXPECT_EQ(p.traffic.hours[150].wheel_load_N, 80e3);
  EXPECT_EQ(p.traffic.hours[200].wheel_load_N, 100e3);
  EXPECT_EQ(p.traffic.hours[0].repetitions, 1000);
  ASSERT_EQ(p.traffic.wander.size(), 5u);
  EXPECT_NEAR(p.traffic.wander.front().offset_m, -0.05, 1e-15);
  EXPECT_NEAR(p.traffic.wander[2].offset_m, 0.0, 1e-15);
  EXPECT_NEAR(p.traffic.wander.back().offset_m, 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(p.traffic.wander[1].share, 0.2);
  EXPECT_NEAR(p.traffic.speed_m_per_s, 7.6 / 3.6, 1e-12);
  EXPECT_NEAR(p.measurements.speed_m_per_s, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.measurements.anchor_depth_m, 3.0);
  EXPECT_EQ(p.layers[0].interface_below.kind, InterfaceKind::slip_table);
  EXPECT_DOUBLE_EQ(p.layers[0].interface_below.table.back().second, 1e9);  // 1 MPa/mm
}

TEST(Project, PhasesSplitIntoHoursWithARemainder) {
  auto d = example();
  d["traffic"]["phases"] = json::array({{{"wheel_load", "40 kN"}, {"repetitions", 2500}, {"repetitions_per_hour", 1000}}});
  const Project p = parse_project(d, kExample.parent_path());
  ASSERT_EQ(p.hours(), 3u);
  EXPECT_EQ(p.traffic.hours[2].repetitions, 500);
}

TEST(Project, SetOverridesAnyValue) {
  auto d = example();
  apply_overrides(d, {"/shift_factor=2.5", "/layers/2/E0=400 MPa", "/measurements/stations/0=\"S4\""});
  const Project p = parse_project(d, kExample.parent_path());
  EXPECT_EQ(p.shift_factor, 2.5);
  EXPECT_DOUBLE_EQ(p.layers[2].unbound.E0_Pa, 400e6);  // not JSON, taken as a string with a unit
  EXPECT_EQ(p.measurements.stations[0], "S4");
  EXPECT_THROW(apply_overrides(d, {"shift_factor=2"}), InputError);
  apply_overrides(d, {"/layers/3/S_ref=1e9 N*mm"});
  EXPECT_DOUBLE_EQ(parse_project(d, kExample.parent_path()).layers[3].unbound.S_ref_Nmm, 1e9);
  EXPECT_DOUBLE_EQ(parse_project(d, kExample.parent_path()).layers[2].unbound.S_ref_Nmm, kDefaultSrefNmm);
}

TEST(Project, ErrorsNameTheField) {
  {
    auto d = example();
    d["layers"][0]["material"] = "no-such-material.json";
    EXPECT_NE(error_of(d).find("/layers/0/material: material file not found"), std::string::npos) << error_of(d);
  }
  {
    auto d = example();
    d["layers"][1].erase("material");
    EXPECT_NE(error_of(d).find("/layers/1/material: missing required field"), std::string::npos) << error_of(d);
  }
  {
    auto d = example();
    d["layers"][1]["thickness"] = "-84 mm";
    EXPECT_EQ(error_of(d), "/layers/1/thickness: must be > 0, got -0.084");
  }
  {
    auto d = example();
    d["traffic"]["phases"][1]["repetitions"] = 0;
    EXPECT_EQ(error_of(d), "/traffic/phases/1/repetitions: must be a whole number >= 1, got 0");
  }
  {
    auto d = example();
    d["layers"][2]["E0_typo"] = 1;
    EXPECT_NE(error_of(d).find("/layers/2/E0_typo: unknown key 'E0_typo'"), std::string::npos) << error_of(d);
  }
  {
    auto d = example();
    d["layers"][0]["interface_below"]["points"][1][0] = 0;
    EXPECT_EQ(error_of(d), "/layers/0/interface_below/points/1/0: ESAL values must increase, got 0");
  }
  {
    auto d = example();
    d["measurements"]["depths"][0] = "3.5 m";
    EXPECT_EQ(error_of(d), "/measurements/depths/0: must be above the anchor depth 3 m");
  }
  {
    // A station label is written into deflections.csv and the plots: no control characters.
    auto d = example();
    d["measurements"]["stations"][1] = "1\n2";
    EXPECT_EQ(error_of(d), "/measurements/stations/1: must not contain control characters (U+0000-U+001F, U+007F), got \"1\\n2\"");
  }
}

TEST(Project, TemperatureFileMustCoverTheTest) {
  const auto dir = std::filesystem::temp_directory_path() / "irme_project_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "temps.csv");
    f << "hour,depth_m,temperature_C\n0,0,20\n0,0.5,18\n1000,0,22\n1000,0.5,19\n";
  }
  auto d = example();
  for (auto& l : d["layers"])
    if (l.contains("material")) l["material"] = (kExample.parent_path() / l["material"].get<std::string>()).string();
  d["temperature"] = {{"file", "temps.csv"}};
  try {
    parse_project(d, dir);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/temperature/file");
    EXPECT_NE(std::string(e.what()).find("covers hours 0 to 1000 but the test runs from hour 0 to 2499"), std::string::npos)
        << e.what();
  }
  d["traffic"]["phases"] = json::array({{{"wheel_load", "40 kN"}, {"repetitions", 1000000}, {"repetitions_per_hour", 1000}}});
  const Project p = parse_project(d, dir);  // 1000 hours: covered
  EXPECT_EQ(p.temperature.table.hours.size(), 2u);
}

TEST(Project, TrafficAndTemperatureFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "irme_project_files_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "traffic.csv");
    f << "hour,repetitions,load_kN\n0,900,40\n1,0,40\n2,1100,100\n";
    std::ofstream t(dir / "temps.csv");
    t << "hour,depth_m,temperature_C\n0,0,20\n0,0.2,16\n2,0,24\n2,0.2,18\n";
  }
  auto d = example();
  for (auto& l : d["layers"])
    if (l.contains("material")) l["material"] = (kExample.parent_path() / l["material"].get<std::string>()).string();
  d["traffic"].erase("phases");
  d["traffic"]["file"] = "traffic.csv";
  d["temperature"] = {{"file", "temps.csv"}};
  const Project p = parse_project(d, dir);
  ASSERT_EQ(p.hours(), 3u);
  EXPECT_EQ(p.traffic.hours[0].repetitions, 900);
  EXPECT_EQ(p.traffic.hours[1].repetitions, 0);
  EXPECT_DOUBLE_EQ(p.traffic.hours[2].wheel_load_N, 100e3);
  ASSERT_EQ(p.temperature.table.hours.size(), 2u);
  EXPECT_EQ(p.temperature.table.profiles[1].back(), std::make_pair(0.2, 18.0));
  {
    std::ofstream f(dir / "traffic.csv");
    f << "hour,repetitions,load_kN\n0,900,40\n2,1100,100\n";
  }
  try {
    parse_project(d, dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("traffic.csv:3: column 'hour': expected hour 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace irme::simulate
