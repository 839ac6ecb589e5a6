// `irme fit master-curve` and `irme fit fatigue` end to end: outputs against the shared sets'
// truth, exit codes (0, 2 bad input, 3 no convergence) and no output left behind on failure.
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
using irme::test::slurp;
const std::string kLab = std::string(IRME_TEST_DATA_DIR) + "/lab/";

class FitCli : public irme::test::CliTest {};

TEST_F(FitCli, MasterCurveThenFatigueOnTopLift) {
  auto r = run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv -o " + path("top.json") + " --plot " +
               path("top.svg") + " --name 'top lift'");
  ASSERT_EQ(r.code, 0) << r.err;
  auto m = json_of("top.json");
  EXPECT_EQ(m["name"], "top lift");
  const auto& mc = m["master_curve"];
  // Against the generating parameters: E(20 °C, 0.015 s) = 9028 MPa (seed Table 2) within 3 %.
  const double lt = 0.015;
  const double lvisc = std::pow(10.0, 9.6307 - 3.5047 * std::log10(293.15));
  const double log_tr = std::log10(lt) - mc["aT"].get<double>() * (lvisc - lvisc);
  const double E = std::pow(10.0, mc["delta"].get<double>() +
                                      mc["alpha"].get<double>() /
                                          (1 + std::exp(mc["beta"].get<double>() + mc["gamma"].get<double>() * log_tr)));
  EXPECT_NEAR(E / 9028.0, 1.0, 0.03);
  EXPECT_EQ(mc["loading_time"], "1/(2*pi*f)");
  const auto& fit = m["fit"];
  EXPECT_EQ(fit["n"], 33);
  EXPECT_LT(fit["rmse_log10"].get<double>(), 0.02);
  EXPECT_GT(fit["r2"].get<double>(), 0.99);
  for (const char* p : {"delta", "alpha", "beta", "gamma", "aT"}) EXPECT_GT(fit["standard_errors"][p].get<double>(), 0);
  EXPECT_EQ(fit["covariance"]["matrix"].size(), 5u);
  EXPECT_EQ(slurp(path("top.svg")).find("<svg") != std::string::npos, true);
  EXPECT_NE(r.out.find("CONVERGENCE"), std::string::npos);

  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("top.json") + " -o " +
          path("top-fatigue.json") + " --plot " + path("fatigue.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  auto f = json_of("top-fatigue.json");
  EXPECT_EQ(f["name"], "top lift");
  EXPECT_EQ(f["master_curve"], m["master_curve"]);
  EXPECT_DOUBLE_EQ(f["fatigue"]["gamma"].get<double>(), 0.5 * f["fatigue"]["beta"].get<double>());
  EXPECT_EQ(f["fit"]["master_curve"]["n"], 33);  // the master curve's fit is kept
  std::ifstream in(kLab + "top-lift/parameters.json");
  const auto truth = nlohmann::json::parse(in);
  ASSERT_EQ(f["fit"]["beams"].size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& b = f["fit"]["beams"][k];
    const double nf = truth["beams"][k]["cycles_to_half_stiffness"];
    EXPECT_NEAR(b["fitted_cycles_to_half_stiffness"].get<double>() / nf, 1.0, 0.05);
    EXPECT_NEAR(b["measured_cycles_to_half_stiffness"].get<double>() / nf, 1.0, 0.10);
  }
  EXPECT_GT(f["fit"]["n"].get<int>(), 600);
  EXPECT_GT(f["fit"]["standard_errors"]["A"].get<double>(), 0);
  EXPECT_EQ(f["fit"]["covariance"]["parameters"], nlohmann::json({"A", "beta", "alpha0"}));
  EXPECT_NE(slurp(path("fatigue.svg")).find("<svg"), std::string::npos);

  // γ freed: reported among the fitted parameters, no longer β/2.
  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("top.json") + " --free gamma -o " +
          path("free.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto g = json_of("free.json");
  EXPECT_EQ(g["fit"]["fitted"], nlohmann::json({"A", "beta", "alpha0", "gamma"}));
  EXPECT_GT(g["fit"]["standard_errors"]["gamma"].get<double>(), 0);

  // -o may not be the --material input.
  const std::string before = slurp(path("top.json"));
  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("top.json") + " -o " + path("top.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error:"), std::string::npos);
  EXPECT_EQ(slurp(path("top.json")), before);
}

TEST_F(FitCli, RealBinderSweepWithColumnAndWhere) {
  // Repeatable options before the positional file must not swallow it.
  const auto r = run("fit master-curve --column modulus_Pa=G_star_Pa --where 'lane=Lane 4' " + kLab +
                     "binder-sweep-tfhrc/tfhrc_ptf_binder_frequency_sweep.csv "
                     "--where 'condition=recovered 0-Month, No Laboratory Aging' --where replicate=1 -o " +
                     path("binder.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto m = json_of("binder.json");
  EXPECT_EQ(m["fit"]["n"], 217);
  EXPECT_GT(m["fit"]["r2"].get<double>(), 0.99);
  EXPECT_EQ(m["fit"]["termination"], "CONVERGENCE");
}

TEST_F(FitCli, BadInputExitsTwoAndWritesNothing) {
  write("bad.csv", "temperature_C,frequency_Hz,modulus_MPa\n10,15,13000\n10,10,12000\n10,5,abc\n");
  auto r = run("fit master-curve " + path("bad.csv") + " -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.csv:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("abc"), std::string::npos) << r.err;

  write("missing.csv", "temperature_C,frequency_Hz,E\n10,15,13000\n");
  r = run("fit master-curve " + path("missing.csv") + " -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing modulus column"), std::string::npos) << r.err;

  write("neg.csv", "temperature_C,frequency_Hz,modulus_MPa\n10,15,13000\n20,-1,1000\n");
  r = run("fit master-curve " + path("neg.csv") + " -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("neg.csv:3"), std::string::npos) << r.err;

  write("few.csv", "temperature_C,frequency_Hz,modulus_MPa\n10,15,13000\n10,1,9000\n20,1,5000\n20,0.1,3000\n");
  r = run("fit master-curve " + path("few.csv") + " -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("too few points"), std::string::npos) << r.err;

  r = run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv --loading-time 2pi -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--loading-time"), std::string::npos) << r.err;

  r = run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv --column modulus_MPa -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  // A mapping to a name no lab file reads (it failed later as "missing modulus column").
  r = run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv --column bogus=modulus_MPa -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: --column: no lab column is called 'bogus' (mapped from 'modulus_MPa')"), std::string::npos) << r.err;

  // Fatigue: α1 with one temperature, an unknown --free name, strain not positive.
  ASSERT_EQ(run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv -o " + path("mc.json")).code, 0);
  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("mc.json") + " --free alpha1 -o " +
          path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("alpha1"), std::string::npos) << r.err;
  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("mc.json") + " --free beta -o " +
          path("out.json"));
  EXPECT_EQ(r.code, 2);
  write("beams.csv", "specimen,temperature_C,frequency_Hz,strain_microstrain,cycles,stiffness_MPa\n"
                     "B1,20,10,200,10,9000\nB1,20,10,-200,20,8900\n");
  r = run("fit fatigue " + path("beams.csv") + " --material " + path("mc.json") + " -o " + path("out.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("beams.csv:3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(FitCli, NonConvergenceExitsThreeAndWritesNothing) {
  auto r = run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv --max-iterations 1 -o " + path("out.json") +
               " --plot " + path("out.svg"));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.out.find("NO_CONVERGENCE"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.json")));
  EXPECT_FALSE(fs::exists(path("out.svg")));

  ASSERT_EQ(run("fit master-curve " + kLab + "top-lift/frequency_sweep.csv -o " + path("mc.json")).code, 0);
  r = run("fit fatigue " + kLab + "top-lift/fatigue.csv --material " + path("mc.json") + " --max-iterations 1 -o " +
          path("out.json"));
  EXPECT_EQ(r.code, 3);
  EXPECT_FALSE(fs::exists(path("out.json")));
}

TEST_F(FitCli, HelpStatesUnitsAndDefaults) {
  auto r = run("fit master-curve --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("9.6307"), std::string::npos);
  EXPECT_NE(r.out.find("1/(2*pi*f)"), std::string::npos);
  EXPECT_NE(r.out.find("MPa"), std::string::npos);
  r = run("fit fatigue --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("default 0.3"), std::string::npos);
  EXPECT_NE(r.out.find("default 50"), std::string::npos);
  EXPECT_NE(r.out.find("alpha1"), std::string::npos);
}

}  // namespace
