// The material file: the shipped HVS materials against the seed paper's Tables 2 and 3, exact
// round trips, strictness (unknown keys named by JSON pointer) and the Rankine conversion.
#include "irme/materials/material_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "irme/core/error.hpp"

namespace irme::materials {
namespace {

using nlohmann::json;

std::filesystem::path shipped(const std::string& name) {
  return std::filesystem::path(IRME_SOURCE_DIR) / "data" / "materials" / name;
}

json parse_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// The InputError's `where` for reading `j`, or "" if it reads.
std::string error_where(const json& j) {
  try {
    material_from_json(j, "");
  } catch (const InputError& e) {
    return e.where();
  }
  return "";
}

std::string error_what(const json& j) {
  try {
    material_from_json(j, "");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialFile, ShippedMaterialsAreTables2And3) {
  const AsphaltMaterial top = read_material_file(shipped("hvs-top-lift.json"));
  const AsphaltMaterial bottom = read_material_file(shipped("hvs-bottom-lift.json"));
  // Table 2 E_ref at 20 °C, 0.015 s (see master_curve_test for the tolerance).
  EXPECT_NEAR(top.master_curve.modulus_MPa(20.0, 0.015), 9028.0, 9028.0 * 5e-4);
  EXPECT_NEAR(bottom.master_curve.modulus_MPa(20.0, 0.015), 11168.0, 11168.0 * 5e-4);
  EXPECT_EQ(top.master_curve.loading_time, LoadingTimeConvention::inverse_angular_frequency);
  ASSERT_TRUE(top.fatigue && bottom.fatigue);
  // Table 3.
  EXPECT_EQ(top.fatigue->A, 14.47997);
  EXPECT_EQ(top.fatigue->alpha0, 0.09845);
  EXPECT_EQ(top.fatigue->beta, -3.75102);
  EXPECT_EQ(top.fatigue->gamma, -1.87551);
  EXPECT_EQ(bottom.fatigue->A, 13.69337);
  EXPECT_EQ(bottom.fatigue->alpha0, -0.0138);
  EXPECT_EQ(bottom.fatigue->beta, -4.10023);
  EXPECT_EQ(bottom.fatigue->gamma, -2.05012);
  for (const auto* m : {&top, &bottom}) {
    EXPECT_EQ(m->fatigue->alpha1, 0.0);
    EXPECT_EQ(m->fatigue->delta, 0.0);
    EXPECT_EQ(m->fatigue->strain_ref_microstrain, 200.0);
    EXPECT_EQ(m->fatigue->E_ref_MPa, 3000.0);
    EXPECT_TRUE(m->fit.is_null());
  }
}

TEST(MaterialFile, RoundTripsExactly) {
  // The shipped files spell every key, so writing what was read gives the same JSON value.
  for (const char* name : {"hvs-top-lift.json", "hvs-bottom-lift.json"}) {
    const json j = parse_file(shipped(name));
    EXPECT_EQ(material_to_json(read_material_file(shipped(name))), j) << name;
  }
  AsphaltMaterial m = read_material_file(shipped("hvs-top-lift.json"));
  m.master_curve.alpha = 1.0 / 3.0;  // not a short decimal
  m.master_curve.loading_time = LoadingTimeConvention::inverse_frequency;
  m.fatigue->delta = 0.1 + 0.2;
  m.fit = {{"method", "ceres"}, {"residuals", {0.1, -0.2}}, {"note", {{"nested", true}}}};
  const AsphaltMaterial back = material_from_json(json::parse(material_to_json(m).dump()), "");
  EXPECT_EQ(back, m);
  m.fatigue.reset();
  EXPECT_EQ(material_from_json(material_to_json(m), ""), m);
  EXPECT_FALSE(material_to_json(m).contains("fatigue"));
}

TEST(MaterialFile, DefaultsForOptionalKeys) {
  const json j = {{"name", "fresh fit"},
                  {"master_curve",
                   {{"delta", 2.3}, {"alpha", 1.8}, {"beta", -0.4}, {"gamma", 0.9}, {"aT", 1.3}, {"A", 9.6307},
                    {"VTS", -3.5047}}},
                  {"fatigue", {{"A", 10.0}, {"alpha0", 0.1}, {"beta", -4.0}, {"gamma", -2.0}}}};
  const AsphaltMaterial m = material_from_json(j, "");
  EXPECT_EQ(m.master_curve.reference_temperature_C, 20.0);
  EXPECT_EQ(m.master_curve.loading_time, LoadingTimeConvention::inverse_angular_frequency);
  EXPECT_EQ(m.fatigue->alpha1, 0.0);
  EXPECT_EQ(m.fatigue->delta, 0.0);
  EXPECT_EQ(m.fatigue->strain_ref_microstrain, 200.0);
  EXPECT_EQ(m.fatigue->E_ref_MPa, 3000.0);
}

TEST(MaterialFile, RankineParametersAreConverted) {
  json j = parse_file(shipped("hvs-top-lift.json"));
  const double A_K = j["master_curve"]["A"];
  const double VTS = j["master_curve"]["VTS"];
  // The same binder described in Rankine: log log η = A_R + VTS·log10(1.8·T_K).
  j["master_curve"]["A"] = A_K - VTS * std::log10(1.8);
  j["master_curve"]["temperature_scale"] = "R";
  const AsphaltMaterial m = material_from_json(j, "");
  EXPECT_NEAR(m.master_curve.A, A_K, 1e-13);
  EXPECT_NEAR(m.master_curve.modulus_MPa(10.0, 0.015),
              read_material_file(shipped("hvs-top-lift.json")).master_curve.modulus_MPa(10.0, 0.015), 1e-8);
  EXPECT_EQ(material_to_json(m)["master_curve"]["temperature_scale"], "K");
}

TEST(MaterialFile, StrictErrorsNameTheJsonPointer) {
  const json good = parse_file(shipped("hvs-top-lift.json"));
  EXPECT_EQ(error_where(good), "");
  json j = good;
  j["colour"] = "black";
  EXPECT_EQ(error_where(j), "/colour");
  j = good;
  j["master_curve"]["eta"] = 1;
  EXPECT_EQ(error_where(j), "/master_curve/eta");
  j = good;
  j["fatigue"]["alpha2"] = 1;
  EXPECT_EQ(error_where(j), "/fatigue/alpha2");
  j = good;
  j["master_curve"].erase("alpha");
  EXPECT_EQ(error_where(j), "/master_curve/alpha");
  j = good;
  j["master_curve"]["alpha"] = -1.0;
  EXPECT_EQ(error_where(j), "/master_curve/alpha");
  EXPECT_NE(error_what(j).find("-1"), std::string::npos) << error_what(j);
  j = good;
  j["master_curve"]["temperature_scale"] = "F";
  EXPECT_EQ(error_where(j), "/master_curve/temperature_scale");
  EXPECT_NE(error_what(j).find("\"F\""), std::string::npos);
  j = good;
  j["master_curve"]["loading_time"] = "1/(2f)";
  EXPECT_EQ(error_where(j), "/master_curve/loading_time");
  j = good;
  j["fatigue"]["A"] = "14";
  EXPECT_EQ(error_where(j), "/fatigue/A");
  j = good;
  j["fatigue"]["A"] = 0.0;
  EXPECT_EQ(error_where(j), "/fatigue/A");
  j = good;
  j.erase("master_curve");
  EXPECT_EQ(error_where(j), "/master_curve");
  j = good;
  j.erase("name");
  EXPECT_EQ(error_where(j), "/name");
  j = good;
  j["fit"] = 3;
  EXPECT_EQ(error_where(j), "/fit");
  EXPECT_EQ(error_where(json::array()), "/");
}

TEST(MaterialFile, FileErrorsNameTheFileAndPointer) {
  const auto dir = std::filesystem::temp_directory_path() / ("irme_material_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "bad.json";
  json j = parse_file(shipped("hvs-top-lift.json"));
  j["master_curve"]["VTS"] = nullptr;
  std::ofstream(path) << j.dump(1);
  try {
    read_material_file(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path.string() + ": /master_curve/VTS");
    EXPECT_NE(std::string(e.what()).find("missing required field"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_material_file(dir / "absent.json"), InputError);
  std::filesystem::remove_all(dir);
}

TEST(MaterialFile, RequireFatigue) {
  AsphaltMaterial m = read_material_file(shipped("hvs-top-lift.json"));
  EXPECT_EQ(&require_fatigue(m, "x"), &*m.fatigue);
  m.fatigue.reset();
  try {
    require_fatigue(m, "mix.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "mix.json");
    EXPECT_NE(std::string(e.what()).find("HVS top lift"), std::string::npos);
  }
}

}  // namespace
}  // namespace irme::materials
