// Project values that are well-formed JSON but physically impossible get an error naming their
// own pointer (not a downstream one such as "/layers/0/modulus: ... got nan").
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "irme/io/json_input.hpp"
#include "irme/simulate/hvs_simulation.hpp"
#include "irme/simulate/project.hpp"
#include "support/error_message.hpp"

namespace irme::simulate {
namespace {

using irme::test::message_of;
namespace fs = std::filesystem;

const fs::path kExample = fs::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json";

std::string error_with_temperature(const json& temperature) {
  json doc = io::read_json_file(kExample);
  doc["temperature"] = temperature;
  return message_of([&] { parse_project(doc, kExample.parent_path()); });
}

TEST(ProjectRobustness, TemperaturesAtOrBelowAbsoluteZeroNameTheirField) {
  EXPECT_EQ(error_with_temperature(-300.0),
            "/temperature: the temperature must be above absolute zero (-273.15 C), got -300");
  EXPECT_EQ(error_with_temperature({{"constant_C", -273.15}}),
            "/temperature/constant_C: the temperature must be above absolute zero (-273.15 C), got -273.15");
  EXPECT_EQ(error_with_temperature({{"daily_cycle", {{"mean_C", 20}, {"amplitude_C", -300}}}}),
            "/temperature/daily_cycle/amplitude_C: the coldest temperature of the cycle, mean_C - |amplitude_C| = "
            "20 - 300, must be above absolute zero (-273.15 C), got -280");
  EXPECT_EQ(error_with_temperature(-30.0), "(no exception)");
}

// 1e300 C was accepted (and gave a silent result); a pavement temperature is -100 C to 100 C.
TEST(ProjectRobustness, TemperaturesBeyondThePavementRangeNameTheirField) {
  EXPECT_EQ(error_with_temperature(1e300),
            "/temperature: the temperature must be between -100 C and 100 C (a pavement temperature), got 1e+300");
  EXPECT_EQ(error_with_temperature({{"constant_C", -150}}),
            "/temperature/constant_C: the temperature must be between -100 C and 100 C (a pavement temperature), got -150");
  EXPECT_EQ(error_with_temperature({{"daily_cycle", {{"mean_C", 90}, {"amplitude_C", 20}}}}),
            "/temperature/daily_cycle/amplitude_C: the hottest temperature of the cycle, mean_C + |amplitude_C| = 90 + 20, "
            "must be between -100 C and 100 C (a pavement temperature), got 110");
  EXPECT_EQ(error_with_temperature({{"daily_cycle", {{"mean_C", 40}, {"amplitude_C", 20}}}}), "(no exception)");
  EXPECT_EQ(error_with_temperature(100.0), "(no exception)");
}

TEST(ProjectRobustness, TemperatureTableBelowAbsoluteZeroNamesFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / ("irme_project_robustness_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "temps.csv") << "hour,depth_m,temperature_C\n0,0,20\n0,1,-300\n";
  EXPECT_EQ(error_with_temperature({{"file", (dir / "temps.csv").string()}}),
            (dir / "temps.csv").string() + ":3: column 'temperature_C': must be above absolute zero (-273.15), got -300");
  fs::remove_all(dir);
}

// --set /layers/99/E0=1 padded the layers with 95 nulls (reported as "/layers/4/thickness:
// missing required field"); an index must name an element, or "-" append.
TEST(ProjectRobustness, SetBeyondTheEndOfAnArrayIsRefused) {
  json doc = io::read_json_file(kExample);
  EXPECT_EQ(message_of([&] { apply_overrides(doc, {"/layers/99/E0=1"}); }),
            "--set: cannot set \"/layers/99/E0\": /layers is an array of 5 elements; name one of 0..4 or append "
            "with \"-\" at the end");
  EXPECT_EQ(message_of([&] { apply_overrides(doc, {"/layers/-/E0=1"}); }),
            "--set: cannot set \"/layers/-/E0\": /layers is an array of 5 elements; name one of 0..4 or append "
            "with \"-\" at the end");
  EXPECT_EQ(doc.at("layers").size(), 5u);
  // Through a string (a design's "traffic": "traffic.json"), a number or a boolean: nlohmann's
  // "[json.exception.out_of_range.404] unresolved reference token" before.
  json design = {{"traffic", "traffic.json"}, {"shift_factor", 3}};
  EXPECT_EQ(message_of([&] { apply_overrides(design, {"/traffic/volume/first_year_daily_trucks=5"}); }),
            "--set: cannot set \"/traffic/volume/first_year_daily_trucks\": /traffic is the string \"traffic.json\", not an "
            "object, so it has no \"volume\" (if it names a file, --set cannot reach into that file: set the whole value, "
            "or edit the file)");
  EXPECT_EQ(message_of([&] { apply_overrides(design, {"/shift_factor/x=1"}); }),
            "--set: cannot set \"/shift_factor/x\": /shift_factor is the value 3, not an object, so it has no \"x\"");
  apply_overrides(design, {"/traffic={\"volume\": {}}", "/traffic/volume/first_year_daily_trucks=5"});
  EXPECT_EQ(design.at("traffic").at("volume").at("first_year_daily_trucks"), 5);
  apply_overrides(doc, {"/layers/4/E0=8e7", "/measurements/depths/-=\"1 m\"", "/simulation/increments_per_hour=2"});
  EXPECT_EQ(doc.at("layers").at(4).at("E0"), 8e7);
  EXPECT_EQ(doc.at("measurements").at("depths").back(), "1 m");
  EXPECT_EQ(doc.at("simulation").at("increments_per_hour"), 2);
}

// A load_exponent of 1e6 makes the base modulus overflow; the engine's "/layers/2/modulus: ...
// got inf" now says it is a computed value, and when.
TEST(ProjectRobustness, ComputedModulusOutOfRangeSaysItIsComputed) {
  const Project p = load_project(kExample, {"/layers/2/load_exponent=1e6"});
  EXPECT_EQ(message_of([&] { HvsSimulation sim(p); }),
            "/layers/2/modulus: at the start of the test, in the strain model (the dual wheel and the bottom of "
            "each asphalt layer at each wander position), computed from the project: layer \"AB\": modulus must be "
            "between 1 kPa and 1e13 Pa, got inf Pa");
  // A floor of 1e-9 with a large stiffness factor put the base at 0.35 Pa (31 m deflections, "usable").
  const Project soft = load_project(kExample, {"/layers/2/stiffness_factor=5", "/layers/2/min_factor=1e-9"});
  EXPECT_EQ(message_of([&] { HvsSimulation sim(soft); }),
            "/layers/2/modulus: at the start of the test, in the strain model (the dual wheel and the bottom of "
            "each asphalt layer at each wander position), computed from the project: layer \"AB\": modulus must be "
            "between 1 kPa and 1e13 Pa, got 0.35 Pa");
  // A measurement position 100 km from the wheels (too costly for the engine): its "/points/1" is
  // MDD depth 1.
  const Project far = load_project(kExample, {"/measurements/position/x=1e5"});
  const std::string msg = message_of([&] { HvsSimulation sim(far); });
  EXPECT_EQ(msg.rfind("/measurements/depths/1: at the start of the test, in the MDD model (measurements.position and "
                      "depths, the dual wheel), computed from the project: ",
                      0),
            0u)
      << msg;
  // A dual spacing of 1 km under a 1 mm top lift (too costly for the engine): its "/points/0" is
  // the bottom of layer 0 at wander position 1, named by the layer's thickness.
  const Project wide = load_project(kExample, {"/layers/0/thickness=0.001", "/traffic/dual_spacing=1000"});
  const std::string w = message_of([&] { HvsSimulation sim(wide); });
  EXPECT_EQ(w.rfind("/layers/0/thickness: at the start of the test, in the strain model at the bottom of layer \"HMA top "
                    "lift\" (depth 0.001 m) under the dual wheel at wander position 1 (offset -0.05 m), computed from "
                    "the project: too costly to evaluate: ",
                    0),
            0u)
      << w;
}

// "HMA bottom,lift" next to "HMA bottom lift" gave history.csv two "E_HMA_bottom_lift_MPa"
// columns; an empty material name was "./: is a directory".
TEST(ProjectRobustness, LayerNamesMustGiveDistinctColumnsAndMaterialNamesMustNotBeEmpty) {
  json doc = io::read_json_file(kExample);
  doc["layers"][0]["name"] = "HMA bottom,lift";
  EXPECT_EQ(message_of([&] { parse_project(doc, kExample.parent_path()); }),
            "/layers/1/name: layer names \"HMA bottom,lift\" and \"HMA bottom lift\" give the same column label "
            "\"HMA_bottom_lift\" in history.csv");
  doc = io::read_json_file(kExample);
  doc["layers"][0]["material"] = "";
  EXPECT_EQ(message_of([&] { parse_project(doc, kExample.parent_path()); }),
            "/layers/0/material: the material file name is empty");
}

// Sizes that only cost: 1e9 wander positions ran out of memory, 1e5 increments per hour ran for
// minutes, and 9e8 repetitions at 1 per hour threw std::bad_alloc (exit 4) before the
// 10-million-hour check was reached.
TEST(ProjectRobustness, SizesThatCannotBeRunAreRefusedUpFront) {
  const auto error_with = [](const std::string& set) {
    return message_of([&] { load_project(kExample, {set}); });
  };
  EXPECT_EQ(error_with("/traffic/wander/positions=1000000000"),
            "/traffic/wander/positions: must be <= 1000 (the cost grows with the positions), got 1000000000");
  EXPECT_EQ(error_with("/simulation/increments_per_hour=100000"),
            "/simulation/increments_per_hour: must be <= 1000 (each increment is a full solve), got 100000");
  json doc = io::read_json_file(kExample);
  doc["traffic"]["phases"][0]["repetitions"] = 900000000;
  doc["traffic"]["phases"][0]["repetitions_per_hour"] = 1;
  EXPECT_EQ(message_of([&] { parse_project(doc, kExample.parent_path()); }),
            "/traffic/phases/0: this phase is 900000000 hours (900000000 repetitions at 1 per hour), and the test "
            "may have at most 10 million hours");
}

// A traffic row of 1e300 repetitions was cast to int64 (undefined; in practice -9.2e18
// repetitions, a negative ESAL and a "completed" run).
TEST(ProjectRobustness, TrafficFileRepetitionsAreBounded) {
  const fs::path dir = fs::temp_directory_path() / ("irme_traffic_robustness_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "traffic.csv") << "hour,repetitions,load_kN\n0,1000,40\n1,1e300,40\n";
  json doc = io::read_json_file(kExample);
  doc["traffic"] = {{"file", (dir / "traffic.csv").string()}};
  EXPECT_EQ(message_of([&] { parse_project(doc, kExample.parent_path()); }),
            (dir / "traffic.csv").string() + ":3: column 'repetitions': must be at most 1e12 in one hour, got 1e300");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace irme::simulate
