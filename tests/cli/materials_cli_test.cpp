// irme modulus and irme fatigue-test, run as the user runs them. References: the seed paper's
// Table 2 (E_ref) and the noise-free cycles_to_half_stiffness of tests/data/lab/*/parameters.json.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

using irme::test::CliRun;
using irme::test::slurp;

class MaterialsCli : public irme::test::CliTest {
 protected:
  static std::string material(const std::string& name) {
    return "'" + (fs::path(IRME_SOURCE_DIR) / "data" / "materials" / name).string() + "'";
  }

};

std::vector<std::vector<double>> read_numbers(const fs::path& csv, std::string* header) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST_F(MaterialsCli, ModulusReproducesTable2) {
  // Table 2: E_ref = 9028 and 11168 MPa at 20 °C, 0.015 s (parameters rounded: 0.05 %).
  CliRun r = run("modulus " + material("hvs-top-lift.json") + " --temperature 20 --loading-time 0.015");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(r.out), 9028.0, 9028.0 * 5e-4);
  r = run("modulus " + material("hvs-bottom-lift.json") + " --temperature 20 --loading-time '15 ms'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(r.out), 11168.0, 11168.0 * 5e-4);
}

TEST_F(MaterialsCli, ModulusFrequencyAndDamage) {
  // parameters.json: the top lift's intact modulus at 20 °C and 10 Hz (lt = 1/(2π·10) s).
  CliRun r = run("modulus " + material("hvs-top-lift.json") + " --temperature 20 --frequency 10");
  ASSERT_EQ(r.code, 0) << r.err;
  const double Ei = std::stod(r.out);
  EXPECT_NEAR(Ei, 8937.552734928975, 1e-5);
  // Damage scales the log span above 10^δ: log10 E = δ + (1 − ω)(log10 Ei − δ).
  r = run("modulus " + material("hvs-top-lift.json") + " --temperature 20 --frequency '10 Hz' --damage 0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::log10(std::stod(r.out)), 2.301 + 0.75 * (std::log10(Ei) - 2.301), 1e-9);
  // Temperatures with units: 68 °F = 20 °C.
  r = run("modulus " + material("hvs-top-lift.json") + " --temperature '68 F' --frequency 10");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(r.out), Ei, 1e-5);
}

TEST_F(MaterialsCli, ModulusRejectsBadOptions) {
  const std::string m = material("hvs-top-lift.json");
  struct Case {
    std::string args, where, value;
  };
  for (const Case& c : {Case{"--temperature 20 --frequency 0", "--frequency", "0"},
                        Case{"--temperature 20 --frequency -5", "--frequency", "-5"},
                        Case{"--temperature 20 --loading-time -0.1", "--loading-time", "-0.1"},
                        Case{"--temperature 20 --frequency 10 --damage 1", "--damage", "1"},
                        Case{"--temperature 20 --frequency 10 --damage -0.1", "--damage", "-0.1"},
                        Case{"--temperature 20", "--frequency", "--loading-time"},
                        Case{"--temperature -300 --frequency 10", "--temperature", "-300"},
                        Case{"--temperature -200 --frequency 10", "--temperature", "between -100 C and 300 C, got -200"},
                        Case{"--temperature 1000 --frequency 10", "--temperature", "1000"}}) {
    const CliRun r = run("modulus " + m + " " + c.args);
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE(r.err.find("error: " + c.where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.value), std::string::npos) << r.err;
  }
  const CliRun r = run("modulus '" + (dir_ / "absent.json").string() + "' --temperature 20 --frequency 10");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("absent.json"), std::string::npos) << r.err;
  // fatigue-test's strain within a lab file's range (1e-9 and 1e7 microstrain were simulated).
  for (const char* strain : {"1e-9", "1e7"}) {
    const CliRun f = run("fatigue-test " + m + " --temperature 20 --frequency 10 --strain " + strain + " -o '" + (dir_ / "f.csv").string() + "'");
    EXPECT_EQ(f.code, 2) << strain;
    EXPECT_NE(f.err.find("error: --strain: strain must be between 0.001 and 1e6 microstrain"), std::string::npos) << f.err;
  }
}

TEST_F(MaterialsCli, FatigueTestReachesHalfStiffnessAtTheReferenceCycles) {
  // parameters.json (top lift = hvs-top-lift.json): noise-free cycles to E/Ei = 0.5.
  std::ifstream in(fs::path(IRME_TEST_DATA_DIR) / "lab" / "top-lift" / "parameters.json");
  const auto p = nlohmann::json::parse(in);
  for (const auto& beam : p["beams"]) {
    const auto out = dir_ / "beam.csv";
    const CliRun r = run("fatigue-test " + material("hvs-top-lift.json") + " --temperature 20 --frequency 10 --strain " +
                      std::to_string(beam["strain_microstrain"].get<int>()) + " --until-stiffness-ratio 0.5 -o '" +
                      out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    std::string header;
    const auto rows = read_numbers(out, &header);
    EXPECT_EQ(header, "cycles,stiffness_MPa,stiffness_ratio,damage");
    const double expected = beam["cycles_to_half_stiffness"];
    // 10^(k/20) for k = 0 .. ceil(20·log10 N) − 1, then N.
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::ceil(20.0 * std::log10(expected))) + 1);
    EXPECT_NEAR(rows.back()[0] / expected, 1.0, 1e-8) << beam["specimen"];
    EXPECT_NEAR(rows.back()[2], 0.5, 1e-9);
    // The grid: 20 rows per decade from 1 cycle; stiffness = ratio·Ei; falling stiffness.
    EXPECT_DOUBLE_EQ(rows[0][0], 1.0);
    EXPECT_NEAR(rows[20][0], 10.0, 1e-8);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EXPECT_NEAR(rows[i][1], rows[i][2] * beam["initial_modulus_MPa"].get<double>(), 1e-5 * rows[i][1]);
      if (i > 0) {
        EXPECT_LT(rows[i][2], rows[i - 1][2]);
        EXPECT_GT(rows[i][3], rows[i - 1][3]);
      }
    }
  }
}

TEST_F(MaterialsCli, FatigueTestShiftFactorScalesCycles) {
  // ω depends on MN/φ only: φ = 3 triples the cycles to any ratio.
  const auto a = dir_ / "a.csv", b = dir_ / "b.csv";
  const std::string common = "fatigue-test " + material("hvs-bottom-lift.json") + " --temperature 15 --frequency 10 --strain 300";
  ASSERT_EQ(run(common + " -o '" + a.string() + "'").code, 0);
  ASSERT_EQ(run(common + " --shift-factor 3 -o '" + b.string() + "'").code, 0);
  std::string h;
  const auto ra = read_numbers(a, &h), rb = read_numbers(b, &h);
  EXPECT_NEAR(rb.back()[0] / ra.back()[0], 3.0, 1e-9);
  EXPECT_NEAR(ra.back()[2], 0.2, 1e-9);  // default --until-stiffness-ratio
}

TEST_F(MaterialsCli, FatigueTestRejectsBadInputWithoutWritingAFile) {
  const std::string m = material("hvs-top-lift.json");
  const auto out = dir_ / "curve.csv";
  const std::string base = "fatigue-test " + m + " --temperature 20";
  struct Case {
    std::string args, where, value;
  };
  for (const Case& c : {Case{"--frequency 0 --strain 200", "--frequency", "0"},
                        Case{"--frequency 10 --strain -200", "--strain", "-200"},
                        Case{"--frequency 10 --strain 200 --shift-factor 0", "--shift-factor", "0"},
                        Case{"--frequency 10 --strain 200 --until-stiffness-ratio 1", "--until-stiffness-ratio", "1"},
                        Case{"--frequency 10 --strain 200 --until-stiffness-ratio 0", "--until-stiffness-ratio", "0"},
                        Case{"--frequency 10 --strain 200 --until-stiffness-ratio 0.01", "--until-stiffness-ratio",
                             "0.01"}}) {
    const CliRun r = run(base + " " + c.args + " -o '" + out.string() + "'");
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE(r.err.find("error: " + c.where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.value), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // No fatigue block.
  auto j = nlohmann::json::parse(std::ifstream(fs::path(IRME_SOURCE_DIR) / "data" / "materials" / "hvs-top-lift.json"));
  j.erase("fatigue");
  const auto fresh = dir_ / "fresh.json";
  std::ofstream(fresh) << j.dump(1);
  CliRun r = run("fatigue-test '" + fresh.string() + "' --temperature 20 --frequency 10 --strain 200 -o '" +
              out.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no fatigue block"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fresh.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // Never over an input.
  const std::string before = slurp(fresh);
  r = run("fatigue-test '" + fresh.string() + "' --temperature 20 --frequency 10 --strain 200 -o '" +
          fresh.string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(fresh), before);
}

}  // namespace
