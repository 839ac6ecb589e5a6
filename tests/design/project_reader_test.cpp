// The design project reader's own rules (docs/design-project.md): what a layer's place allows
// (the rutting kinds), the ranges of its factors and of the start date. Each bad value is an
// InputError naming its JSON pointer and the value.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/design/design.hpp"
#include "irme/io/json_input.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kDir = fs::path(IRME_TEST_DATA_DIR) / "design-mc";

// The Monte Carlo test section without its variability block: AC on AB on SG, a daily cycle.
json doc() {
  json d = irme::io::read_json_file(kDir / "project.json");
  d.erase("variability");
  return d;
}

// "<where>: <message>" of the error reading `d`, or "no error".
std::string error_of(const json& d) {
  try {
    irme::design::parse_design_project(d, kDir);
  } catch (const irme::InputError& e) {
    return e.what();
  }
  return "no error";
}

const json kGranular = {{"model", "tseng_lytton"}, {"kind", "granular"}, {"water_content_percent", 8}};
const json kSubgrade = {{"model", "tseng_lytton"}, {"kind", "subgrade"}, {"water_content_percent", 20}};

// A granular model on the half-space failed inside the run ("/points/260/z: ... got inf", its
// mid-depth); a subgrade model on a finite layer integrated over 6.096 m, through the layers
// below it (AB 2.49 mm instead of 1.76 mm granular).
TEST(DesignProjectReader, ARuttingKindMustSuitTheLayersPlace) {
  json d = doc();
  d["layers"][2]["rutting"] = kGranular;
  EXPECT_EQ(error_of(d), "/layers/2/rutting/kind: \"granular\" needs a finite layer (its rut is the strain at mid-depth "
                         "times the thickness), and the last layer is the half-space: use \"subgrade\" (the default there)");
  d = doc();
  d["layers"][1]["rutting"] = kSubgrade;
  EXPECT_EQ(error_of(d), "/layers/1/rutting/kind: \"subgrade\" integrates the strain down to integration_depth (6.096 m) "
                         "below the layer's top, through the layers below this 0.3 m layer; it is for the last layer (the "
                         "half-space): use \"granular\" (the default here)");
  // The right kinds, given or by default, are read.
  d = doc();
  d["layers"][1]["rutting"] = kGranular;
  d["layers"][2]["rutting"] = kSubgrade;
  EXPECT_EQ(error_of(d), "no error");
  d["layers"][1]["rutting"].erase("kind");
  d["layers"][2]["rutting"].erase("kind");
  const auto p = irme::design::parse_design_project(d, kDir);
  EXPECT_EQ(p.layers[1].unbound_rutting->kind, irme::materials::UnboundRutKind::granular);
  EXPECT_EQ(p.layers[2].unbound_rutting->kind, irme::materials::UnboundRutKind::subgrade);
}

// modulus_factor 1e-9 made a 0.6 Pa asphalt (a total rut of 2.7e11 mm, exit 0); the design's
// multiplicative factors are 0.01 .. 100.
TEST(DesignProjectReader, MultiplicativeFactorsAreWithinTwoOrdersOfMagnitude) {
  json d = doc();
  d["layers"][0]["modulus_factor"] = 1e-9;
  EXPECT_EQ(error_of(d), "/layers/0/modulus_factor: must be between 0.01 and 100, got 1e-09");
  d["layers"][0]["modulus_factor"] = 101;
  EXPECT_EQ(error_of(d), "/layers/0/modulus_factor: must be between 0.01 and 100, got 101");
  d["layers"][0]["modulus_factor"] = -1;
  EXPECT_EQ(error_of(d), "/layers/0/modulus_factor: must be between 0.01 and 100, got -1");
  d = doc();
  d["shift_factor"] = 1e-9;
  EXPECT_EQ(error_of(d), "/shift_factor: must be between 0.01 and 100, got 1e-09");
  d["shift_factor"] = 1e6;
  EXPECT_EQ(error_of(d), "/shift_factor: must be between 0.01 and 100, got 1000000");
  d = doc();
  d["shift_factor"] = 100;
  d["layers"][0]["modulus_factor"] = 0.01;
  EXPECT_EQ(error_of(d), "no error");
}

// 9999-12-31 wrote 5-digit years into distress.csv (start + 20 years): the start year is 1900 ..
// 2200, so that start + life (at most 100 years) keeps 4 digits.
TEST(DesignProjectReader, TheStartDateIsInTheYears1900To2200) {
  json d = doc();
  for (const char* bad : {"9999-12-31", "2201-01-01", "1899-12-31", "0000-03-01"}) {
    d["time"]["start_date"] = bad;
    EXPECT_EQ(error_of(d), std::string("/time/start_date: must be a date in the years 1900 to 2200 (the design life, at most "
                                       "100 years, then ends with a 4-digit year), got \"") +
                               bad + "\"");
  }
  for (const char* good : {"1900-01-01", "2200-12-31"}) {
    d["time"]["start_date"] = good;
    EXPECT_EQ(error_of(d), "no error") << good;
  }
}

// The aging block's fixed driving temperature: at most 100 C like every pavement temperature.
TEST(DesignProjectReader, AFixedAgingTemperatureIsAPavementTemperature) {
  json d = doc();
  d["distress"]["aging"] = {{"model", "mepdg_global"}, {"driving_temperature", 200}};
  EXPECT_EQ(error_of(d), "/distress/aging/driving_temperature: must be at most 100 C (a pavement temperature, between -100 C "
                         "and 100 C), got 200 C");
}

}  // namespace
