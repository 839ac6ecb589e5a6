// `irme simulate` and `irme calibrate` end to end on the shortened HVS project: output files and
// their exact headers, --set, exit status 2 with the field named for bad input, and the
// calibration round trip through the measured-file format.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kShort = std::string(IRME_SOURCE_DIR) + "/tests/simulate/data/short-project.json";

using irme::test::slurp;

class SimulateCli : public irme::test::CliTest {};

TEST_F(SimulateCli, WritesAllOutputs) {
  const auto r = run("simulate " + kShort + " -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("simulate: hour 50/50"), std::string::npos) << r.err;
  for (const char* f : {"history.csv", "deflections.csv", "summary.json", "deflections.svg", "moduli.svg", "damage.svg"})
    EXPECT_TRUE(fs::exists(path("out/") + f)) << f;
  const auto defl = slurp(path("out/deflections.csv"));
  EXPECT_EQ(defl.substr(0, defl.find('\n')), "repetitions,load_kN,station,depth_m,deflection_m");
  EXPECT_NE(defl.find("\n0,40,4,0,"), std::string::npos);
  EXPECT_NE(defl.find("\n2500000,100,4,0.636,"), std::string::npos);
  const auto hist = slurp(path("out/history.csv"));
  EXPECT_EQ(hist.substr(0, 81), "hour,repetitions,cumulative_repetitions,esal,cumulative_esal,wheel_load_kN,T_HMA_");
  EXPECT_NE(hist.find("damage_HMA_bottom_lift"), std::string::npos);
  EXPECT_NE(hist.find("k_HMA_top_lift__HMA_bottom_lift_MPa_per_mm"), std::string::npos);
  EXPECT_NE(hist.find("strain_HMA_bottom_lift_w5_microstrain"), std::string::npos);
  const auto s = nlohmann::json::parse(slurp(path("out/summary.json")));
  EXPECT_EQ(s["hours"], 50);
  EXPECT_TRUE(s["usable"].get<bool>());
  EXPECT_EQ(s["slipped"].size(), 1u);
  EXPECT_NE(slurp(path("out/deflections.svg")).find("<svg"), std::string::npos);
}

TEST_F(SimulateCli, SetChangesTheRun) {
  ASSERT_EQ(run("simulate " + kShort + " -o " + path("a") + " -q").code, 0);
  const auto r = run("simulate " + kShort + " -o " + path("b") + " --set /shift_factor=1 --set /temperature=25 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto a = nlohmann::json::parse(slurp(path("a/summary.json")));
  const auto b = nlohmann::json::parse(slurp(path("b/summary.json")));
  EXPECT_EQ(b["shift_factor"], 1.0);
  EXPECT_GT(b["layers"][1]["final_damage"].get<double>(), a["layers"][1]["final_damage"].get<double>());
}

TEST_F(SimulateCli, BadInputExitsTwoNamingTheField) {
  auto r = run("simulate " + kShort + " -o " + path("x") + " --set /layers/1/thickness=-0.084");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: /layers/1/thickness: must be > 0"), std::string::npos) << r.err;
  r = run("simulate " + kShort + " -o " + path("x") + " --set /traffic/phases/2/repetitions=0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/traffic/phases/2/repetitions"), std::string::npos) << r.err;
  r = run("simulate " + kShort + " -o " + path("x") + " --set /layers/0/material=missing.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/layers/0/material: material file not found"), std::string::npos) << r.err;
  r = run("simulate " + kShort + " -o " + path("x") + " --set /bogus=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/bogus: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x/history.csv")));
}

TEST_F(SimulateCli, CalibrateRecoversTheShiftFactor) {
  ASSERT_EQ(run("simulate " + kShort + " -o " + path("m") + " -q").code, 0);  // φ = 3, noise free
  const auto r = run("calibrate " + kShort + " --measured " + path("m/deflections.csv") + " -o " + path("c") +
                     " --set /shift_factor=1");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto c = nlohmann::json::parse(slurp(path("c/calibration.json")));
  EXPECT_NEAR(c["parameters"]["/shift_factor"]["value"].get<double>(), 3.0, 0.01);
  EXPECT_TRUE(c["parameters"]["/shift_factor"].contains("standard_error"));
  EXPECT_LT(c["rmse_log10"].get<double>(), 1e-4);
  EXPECT_EQ(c["n"], 110);
  EXPECT_TRUE(fs::exists(path("c/deflections.csv")));
  EXPECT_TRUE(fs::exists(path("c/calibration.svg")));
  const auto bad = run("calibrate " + kShort + " --measured " + path("m/deflections.csv") + " -o " + path("d") +
                       " --parameter /layers/0/name");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--parameter"), std::string::npos) << bad.err;
  // A measured deflection of 1e300 m or 1e-300 m is a typo: exit 2 naming the line, the column and
  // the value, nothing written (it had moved the fit's rmse(log10) from 0.04 to 14, "usable").
  for (const char* typo : {"1e300", "1e-300", "2.5"}) {
    std::string text = slurp(path("m/deflections.csv"));
    const auto line3 = text.find('\n', text.find('\n', text.find('\n') + 1) + 1);  // the end of line 3
    const auto comma = text.rfind(',', line3);
    text.replace(comma + 1, line3 - comma - 1, typo);
    const auto typo_csv = path(std::string("typo-") + typo + ".csv");
    std::ofstream(typo_csv) << text;
    const auto t = run("calibrate " + kShort + " --measured " + typo_csv + " -o " + path("t"));
    EXPECT_EQ(t.code, 2) << typo;
    EXPECT_NE(t.err.find(":3: column 'deflection_m': a deflection must lie between 1e-09 and 1 m"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find(std::string("got ") + typo), std::string::npos) << t.err;
    EXPECT_FALSE(fs::exists(path("t")));
  }
}

}  // namespace
