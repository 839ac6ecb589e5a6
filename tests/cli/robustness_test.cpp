// Bad and edge-case input through the `irme` binary: every failure is exit 2 with
// "error: <where>: <what>" naming the field, option or file and the value; no crash, no hang,
// no non-finite number in an output.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSource = IRME_SOURCE_DIR;
const std::string kShortProject = kSource + "/tests/simulate/data/short-project.json";
const std::string kTopLift = kSource + "/data/materials/hvs-top-lift.json";

class Robustness : public irme::test::CliTest {};


TEST_F(Robustness, JsonNumberBeyondDoubleRangeIsExit2) {
  write("in.json", R"({"layers": [{"modulus": 1e400, "poisson": 0.4}],
 "loads": [{"force": 40000, "pressure": 690000}], "points": [{"z": 0.1}]})");
  const auto r = run("respond " + path("in.json"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + path("in.json") + ":1:25: number 1e400 is out of the range of a double (about 1.8e308)\n");
}

TEST_F(Robustness, SetValueBeyondDoubleRangeIsExit2) {
  const auto r = run("simulate " + kShortProject + " -q -o " + path("out") + " --set /shift_factor=1e400");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: --set: value for \"/shift_factor\" is out of the range of a double: 1e400\n");
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Robustness, DirectoryGivenAsInputIsExit2) {
  fs::create_directories(path("d"));
  for (const std::string& args : {"respond " + path("d"), "modulus " + path("d") + " --temperature 20 --frequency 10",
                                 "fit master-curve " + path("d") + " -o " + path("m.json")}) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err, "error: " + path("d") + ": is a directory, not a file\n") << args;
  }
}

// A vanishing strain gave "after inf cycles" and a last CSV row "inf,nan,nan,nan" (exit 0); a
// shift factor of 1e300, 5e306 cycles. Both are held to their ranges (a lab file's strain, a
// design file's shift factor) before the law is evaluated.
TEST_F(Robustness, FatigueTestThatNeverEndsIsExit2AndWritesNothing) {
  auto r = run("fatigue-test " + kTopLift + " --temperature 20 --frequency 10 --strain 1e-300 -o " + path("b.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: --strain: strain must be between 0.001 and 1e6 microstrain, got 1e-300\n");
  r = run("fatigue-test " + kTopLift + " --temperature 20 --frequency 10 --strain 200 --shift-factor 1e300 -o " + path("b.csv"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: --shift-factor: shift factor must be between 0.01 and 100, got 1e+300\n");
  EXPECT_FALSE(fs::exists(path("b.csv")));
}

// delta = 400 made `irme modulus` print "inf" with exit 0.
TEST_F(Robustness, MaterialWithOverflowingModulusIsExit2) {
  auto m = nlohmann::json::parse(irme::test::slurp(kTopLift));
  m["master_curve"]["delta"] = 400;
  write("m.json", m.dump());
  const auto r = run("modulus " + path("m.json") + " --temperature 20 --frequency 10");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + path("m.json") +
                       ": /master_curve/alpha: delta + alpha (log10 of the largest modulus in MPa) must be <= 100, "
                       "got 400.0 + 1.855\n");
  EXPECT_EQ(r.out, "");
}

// A measured row at the anchor depth was reported as "measured row 1", after a progress line;
// now it names file:line and nothing precedes the error.
TEST_F(Robustness, CalibrateMeasuredRowErrorsNameFileAndLine) {
  write("mdd.csv", "repetitions,load_kN,station,depth_m,deflection_m\n# comment\n100000,40,4,0.063,2e-4\n"
                   "100000,40,4,3,1e-4\n");
  auto r = run("calibrate " + kShortProject + " --measured " + path("mdd.csv") + " -o " + path("out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + path("mdd.csv") + ":4: column 'depth_m': 3 m is not above the anchor depth 3 m\n");
  write("mdd.csv", "repetitions,load_kN,station,depth_m,deflection_m\n9e9,40,4,0.063,2e-4\n100000,40,4,0.147,1e-4\n");
  r = run("calibrate " + kShortProject + " --measured " + path("mdd.csv") + " -o " + path("out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + path("mdd.csv") +
                       ":2: column 'repetitions': 9000000000 is beyond the end of the test (2500000 repetitions)\n");
  EXPECT_FALSE(fs::exists(path("out")));
}

// A sweep with no spread (every modulus equal) printed "R² = nan" and Ceres/glog's "WARNING:
// Logging before InitGoogleLogging() ... Covariance matrix is near rank deficient" on stderr.
TEST_F(Robustness, FitWithoutSpreadHasNoNanAndNoCeresLog) {
  std::string csv = "temperature_C,frequency_Hz,modulus_MPa\n";
  for (const char* f : {"0.1", "1", "10", "25", "5", "2"}) csv += std::string("10,") + f + ",1000\n20," + f + ",1000\n";
  write("flat.csv", csv);
  const auto r = run("fit master-curve " + path("flat.csv") + " -o " + path("m.json"));
  EXPECT_NE(r.out.find("R² = undefined (the data have no spread)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  // The flat data do not determine the curve: that was exit 0 with arbitrary parameters.
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.err.rfind("error: the master-curve fit is not usable: the data do not determine the parameters: J^T J "
                        "is singular at the optimum (no covariance; ",
                        0),
            0u)
      << r.err;
  EXPECT_FALSE(fs::exists(path("m.json")));
}

// Beams whose every used point is at E/Ei = 1 (the stiffness falls below the cutoff right after
// the initial cycles) gave "usable" A, beta, alpha0 with exit 0: Nf50 fitted 9e6 for measured 10.
TEST_F(Robustness, FatigueFitWithoutDamageInformationIsNotUsable) {
  std::string csv = "specimen,temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa\n";
  for (int b = 0; b < 4; ++b) {
    const std::string row = "B" + std::to_string(b) + ",20,10," + std::to_string(200 + 200 * (b % 2)) + ",";
    csv += row + "10,9000\n";
    for (int n : {100, 1000, 10000, 100000}) csv += row + std::to_string(n) + ",100\n";
  }
  write("beams.csv", csv);
  const auto r = run("fit fatigue " + path("beams.csv") + " --material " + kTopLift + " --initial-cycle 10 -o " +
                     path("f.json"));
  EXPECT_EQ(r.code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("error: the fatigue fit is not usable: the data do not determine the parameters"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("f.json")));
}

// Usage errors exited with CLI11's own codes (105-114) and no "error: " prefix, and an unknown
// command was "A subcommand is required".
TEST_F(Robustness, UsageErrorsAreExit2WithErrorPrefix) {
  auto r = run("frobnicate x");
  EXPECT_EQ(r.code, 2);
  // Every command is listed, in `irme --help` order (commands added later come after these).
  EXPECT_EQ(r.err.rfind("error: unknown command 'frobnicate'; expected one of: respond, modulus, fatigue-test, fit, "
                        "simulate", 0), 0u) << r.err;
  for (const char* command : {", design", ", batch", ", calibrate", ", temperatures", ", report"})
    EXPECT_NE(r.err.find(command), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\nRun with --help for more information.\n"), std::string::npos) << r.err;
  r = run("fit foo");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: unknown command 'foo'; expected one of: master-curve, fatigue\n"
                   "Run with --help for more information.\n");
  r = run("modulus " + kTopLift + " --temperature 20 --frequency 10 --loading-time 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: --frequency excludes --loading-time\nRun with --help for more information.\n");
  r = run("respond");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("error: input is required", 0), 0u) << r.err;
  EXPECT_EQ(run("--version").code, 0);
  EXPECT_EQ(run("respond --help").code, 0);
}

// -o naming a directory failed only after the fit, when --plot had already been written.
TEST_F(Robustness, FitOutputThatIsADirectoryIsRefusedBeforeAnythingIsWritten) {
  fs::create_directories(path("d"));
  const std::string sweep = kSource + "/tests/data/lab/top-lift/frequency_sweep.csv";
  auto r = run("fit master-curve " + sweep + " -o " + path("d") + " --plot " + path("p.svg"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: -o: '" + path("d") + "' is a directory; give a file name\n");
  EXPECT_FALSE(fs::exists(path("p.svg")));
  r = run("fit master-curve " + sweep + " -o " + path("m.json") + " --plot " + path("d"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "error: --plot: '" + path("d") + "' is a directory; give a file name\n");
  EXPECT_FALSE(fs::exists(path("m.json")));
}

// A whole-number parameter: exp(log(150000)) = 149999.99999999994 made the valid start an input
// error ("must be a whole number"); once past the start, a failed Jacobian gave rmse 0 and
// standard error 0, and Ceres's glog line "Terminating: Residual and Jacobian evaluation failed".
TEST_F(Robustness, CalibrateParameterThatCannotBeVariedIsNotUsableNotGarbage) {
  ASSERT_EQ(run("simulate " + kShortProject + " -q -o " + path("sim")).code, 0);
  const auto r = run("calibrate " + kShortProject + " --measured " + path("sim/deflections.csv") + " -o " +
                     path("cal") + " --parameter /traffic/phases/0/repetitions --max-iterations 5");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.find("149999.99"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Residual and Jacobian evaluation failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("calibrate: /traffic/phases/0/repetitions = 150000 (standard error n/a; start 150000)"),
            std::string::npos)
      << r.err;
  const auto j = json_of("cal/calibration.json");
  EXPECT_TRUE(j.at("parameters").at("/traffic/phases/0/repetitions").at("standard_error").is_null());
  EXPECT_LT(j.at("rmse_log10").get<double>(), 1e-6);  // the start reproduces the synthetic data
  EXPECT_FALSE(j.at("usable").get<bool>());
}

// --A 250 (log10 of the viscosity about 1e241) gave a non-finite Jacobian, on which the dense SVD
// of ceres::Covariance crashed: segmentation fault. --A 400 overflows the viscosity itself and
// is bad input.
TEST_F(Robustness, FitWithAbsurdViscosityDoesNotCrash) {
  const std::string sweep = kSource + "/tests/data/lab/top-lift/frequency_sweep.csv";
  auto r = run("fit master-curve " + sweep + " -o " + path("m.json") + " --A 250");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("error: the master-curve fit did not converge: ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(path("m.json")));
  r = run("fit master-curve " + sweep + " -o " + path("m.json") + " --A 400");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "error: --A: the viscosity at the reference temperature overflows: A + VTS*log10(T_ref in K) = "
                   "391.3535900326541 must be <= 300 (log10 log10 of the viscosity in cP)\n");
}

}  // namespace
