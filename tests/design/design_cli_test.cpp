// `irme design` end to end: the output files and distress.csv's exact leading columns, and every
// bad-input case of issue 8 (exit 2, the field and the value named, nothing written).
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using irme::test::slurp;

const std::string kMaterials = std::string(IRME_SOURCE_DIR) + "/data/materials/";

json project() {
  return {{"name", "cli"},
          {"shift_factor", 3},
          {"layers",
           {{{"name", "HMA"}, {"type", "asphalt"}, {"thickness", "150 mm"}, {"material", kMaterials + "hvs-top-lift.json"}},
            {{"name", "AB"}, {"type", "unbound"}, {"thickness", "300 mm"}, {"E0", "300 MPa"}, {"stiffness_factor", 0.5}, {"load_exponent", 0.3},
             {"rutting", {{"model", "tseng_lytton"}, {"water_content_percent", 8}}}},
            {{"name", "SG"}, {"type", "unbound"}, {"E0", "80 MPa"}, {"rutting", {{"model", "tseng_lytton"}, {"water_content_percent", 20}}}}}},
          {"temperature", {{"daily_cycle", {{"mean_C", 20}, {"amplitude_C", 6}}}}},
          {"traffic",
           {{"volume", {{"first_year_daily_trucks", 500}}},
            {"groups",
             {{{"type", "steering"}, {"per_truck", 1}, {"brackets", {{{"load", "50 kN"}, {"percent", 100}}}}},
              {{"type", "tandem"}, {"per_truck", 2}, {"brackets", {{{"load", "100 kN"}, {"percent", 60}}, {{"load", "150 kN"}, {"percent", 40}}}}}}}}},
          {"time", {{"start_date", "2027-01-01"}, {"design_life_years", 0.5}, {"increment_days", 30}}}};
}

class DesignCli : public irme::test::CliTest {
 protected:
  irme::test::CliRun bad(const json& p) {
    write("p.json", p.dump());
    const auto r = run("design " + path("p.json") + " -o " + path("out"));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(fs::exists(path("out"))) << "nothing may be written";
    return r;
  }
};

TEST_F(DesignCli, WritesAllOutputs) {
  write("p.json", project().dump());
  const auto r = run("design " + path("p.json") + " -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"distress.csv", "periods.csv", "summary.json", "distress.svg", "moduli.svg", "damage.svg", "temperatures.svg"})
    EXPECT_TRUE(fs::exists(path("out/") + f)) << f;
  const auto d = slurp(path("out/distress.csv"));
  EXPECT_EQ(d.rfind("increment,date,age_years,cumulative_trucks,cumulative_esal,pwc_percent,rut_total_mm,damage_HMA,rut_HMA_mm,"
                    "rut_AB_mm,rut_SG_mm,E_min_HMA_MPa,E_max_HMA_MPa,E_min_AB_MPa,",
                    0),
            0u);
  EXPECT_NE(d.find("\n1,2027-01-30,"), std::string::npos);
  const auto s = json_of("out/summary.json");
  EXPECT_TRUE(s["failure"]["cracking"]["age_years"].is_null());
  EXPECT_EQ(s["failure"]["rutting"]["limit"], 12.5);
  EXPECT_EQ(s["inputs"]["increments"], 7);  // 182.5 -> 183 days in 30-day increments
}

TEST_F(DesignCli, BadInputNamesTheFieldAndTheValue) {
  auto p = project();
  p["traffic"]["groups"][1]["brackets"][1]["percent"] = 30;
  EXPECT_NE(bad(p).err.find("sum to 90"), std::string::npos);
  p = project();
  p["traffic"]["groups"][1]["brackets"] = {{{"load", "100 kN"}, {"count", 5}}, {{"load", "150 kN"}, {"count", -1}}};
  EXPECT_NE(bad(p).err.find("/traffic/groups/1/brackets/1/count"), std::string::npos);
  p = project();
  p["traffic"]["groups"][0]["brackets"] = json::array();
  EXPECT_NE(bad(p).err.find("/traffic/groups/0/brackets"), std::string::npos);
  p = project();
  p["time"]["design_life_years"] = 0;
  EXPECT_NE(bad(p).err.find("/time/design_life_years"), std::string::npos);
  p = project();
  p["time"]["increment_days"] = 400;
  EXPECT_NE(bad(p).err.find("/time/increment_days: is longer than the design life (183 days), got 400"), std::string::npos);
  p = project();
  p["time"]["period_temperatures"] = {{"classes", 9}};
  EXPECT_NE(bad(p).err.find("/time/period_temperatures/classes: must be an integer in [1, 8], got 9"), std::string::npos);
  p = project();
  p["time"]["period_temperatures"] = "weekly";
  EXPECT_NE(bad(p).err.find("/time/period_temperatures: expected \"middle_day\", \"increment_mean\", {\"classes\": 1..8} or "
                            "{\"days_per_class\": 1..366}, got \"weekly\""),
            std::string::npos);
  p = project();
  p["time"]["period_temperatures"] = {{"days_per_class", 0}};
  EXPECT_NE(bad(p).err.find("/time/period_temperatures/days_per_class: must be an integer in [1, 366], got 0"), std::string::npos);
  p = project();
  p["time"]["period_temperatures"] = {{"classes", 4}, {"days_per_class", 3}};
  EXPECT_NE(bad(p).err.find("/time/period_temperatures: give one of \"classes\" and \"days_per_class\", not both"), std::string::npos);

  p = project();
  p["time"]["start_date"] = "2027-02-30";
  EXPECT_NE(bad(p).err.find("/time/start_date: expected a date YYYY-MM-DD, got \"2027-02-30\""), std::string::npos);
  p = project();
  p["layers"][1]["rutting"] = {{"model", "tseng_lytton"}};
  EXPECT_NE(bad(p).err.find("/layers/1/rutting"), std::string::npos);
  p = project();
  p["layers"][0]["colour"] = "black";
  EXPECT_NE(bad(p).err.find("/layers/0/colour"), std::string::npos);
  p = project();
  p["time"]["periods"] = {{{"start_hour", 13}, {"hours", 12}}, {{"start_hour", 1}, {"hours", 11}}};
  EXPECT_NE(bad(p).err.find("cover 23"), std::string::npos);
  p = project();
  p["numerics"] = {{"interface_esal", "end"}};
  EXPECT_NE(bad(p).err.find("/numerics/interface_esal: expected \"middle\" or \"start\", got \"end\""), std::string::npos);
  // A hand-given temperature table that does not cover the life.
  write("t.csv", "hour,depth_m,temperature_C\n0,0,20\n100,0,20\n");
  p = project();
  p["temperature"] = {{"file", path("t.csv")}};
  const auto r = bad(p);
  EXPECT_NE(r.err.find("/temperature/file"), std::string::npos);
  EXPECT_NE(r.err.find("covers hours 0 to 100"), std::string::npos);
}

TEST_F(DesignCli, NonFiniteValueStopsWithExit3AndSaysWhere) {
  auto p = project();
  p["layers"][1]["load_exponent"] = 4000;  // (P/40 kN)^4000 overflows (50 kN) or underflows (25 kN)
  write("p.json", p.dump());
  const auto r = run("design " + path("p.json") + " -o " + path("out"));
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("increment 1 (2027-01-16), period 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("layer \"AB\""), std::string::npos) << r.err;
}

}  // namespace
