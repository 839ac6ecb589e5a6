// Output paths of the commands that write a folder (design, simulate, calibrate), as a user gives
// them: a bad --report is exit 2 before anything runs or is written.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "irme/design/design.hpp"
#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using irme::test::slurp;

const std::string kDesign = "'" + std::string(IRME_TEST_DATA_DIR) + "/design-mc/project.json' --set /time/design_life_years=1";
const std::string kShort = "'" + std::string(IRME_SOURCE_DIR) + "/tests/simulate/data/short-project.json'";

// The files of a folder, sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(dir)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

class OutputsCli : public irme::test::CliTest {
 protected:
  // `irme <command> -o out --report <report>` is refused naming --report, with nothing written.
  void report_refused(const std::string& command, const std::string& report, const std::string& says) {
    const auto r = run(command + " -o '" + path("out") + "' --report '" + report + "'");
    EXPECT_EQ(r.code, 2) << report << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: --report: '" + report + "' " + says, 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(path("out"))) << report << ": nothing may be written";
  }
};

// `--report out/distress.csv` (or `--report out`) exited 2 only after the whole folder had been
// written ("refusing to overwrite input file 'out/distress.csv'").
TEST_F(OutputsCli, AReportPathInTheWayOfTheOutputsIsRefusedBeforeTheRun) {
  const std::string design = "design " + kDesign + " --realisations 0 -q";
  report_refused(design, path("out/distress.csv"), "is one of the files this run writes in");
  report_refused(design, path("out/provenance.json"), "is one of the files this run writes in");
  report_refused(design, path("out"), "is the output folder (-o ");
  report_refused(design, path("out") + "/", "is the output folder (-o ");
  report_refused(design, path("out/../out"), "is the output folder (-o ");
  report_refused(design, path("."), "is a directory");
  report_refused(design, path("out/distress.csv/report.html"), "lies inside ");
  report_refused(design, path("out/notes.csv"), "is in the output folder, and the report reads every .json, .svg and .csv file there");
  // A Monte Carlo run's own files.
  report_refused("design " + kDesign + " --realisations 2 -q", path("out/bands.svg"), "is one of the files this run writes in");
  // A folder above the output folder would be a directory after the run.
  {
    const auto r = run("design " + kDesign + " --realisations 0 -o '" + path("out/run") + "' --report '" + path("out") + "' -q");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("is a folder holding the output folder"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out")));
  }
  // simulate and calibrate go through the same check.
  report_refused("simulate " + kShort + " -q", path("out/history.csv"), "is one of the files this run writes in");
  report_refused("simulate " + kShort + " -q", path("out"), "is the output folder (-o ");
  ASSERT_EQ(run("simulate " + kShort + " -o '" + path("m") + "' -q").code, 0);
  report_refused("calibrate " + kShort + " --measured '" + path("m/deflections.csv") + "'", path("out/calibration.json"),
                 "is one of the files this run writes in");
  // A report beside the outputs, under another name, is written.
  const auto ok = run(design + " -o '" + path("out") + "' --report '" + path("out/report.html") + "'");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(slurp(path("out/report.html")).find("distress.csv"), std::string::npos);
}

// `-o ""` wrote a design's files into the current folder: every option naming a file or folder
// to write refuses an empty name (one check, cli::kOutputPath).
TEST_F(OutputsCli, AnEmptyOutputPathIsRefused) {
  const std::string top = "'" + std::string(IRME_SOURCE_DIR) + "/data/materials/hvs-top-lift.json'";
  const std::string lab = "'" + std::string(IRME_SOURCE_DIR) + "/tests/data/lab/top-lift/frequency_sweep.csv'";
  const std::string climate = "'" + std::string(IRME_SOURCE_DIR) + "/examples/climate-sacramento/project.json'";
  for (const auto& [command, option] : std::vector<std::pair<std::string, std::string>>{
           {"design " + kDesign + " --realisations 0 -q -o ''", "--output"},
           {"design " + kDesign + " --realisations 0 -q -o '" + path("d") + "' --report ''", "--report"},
           {"simulate " + kShort + " -q -o ''", "--output"},
           {"calibrate " + kShort + " --measured m.csv -o ''", "--output"},
           {"batch m.csv -o ''", "--output"},
           {"respond x.json -o ''", "--output"},
           {"fatigue-test " + top + " --temperature 20 --frequency 10 --strain 400 -o ''", "--output"},
           {"fit master-curve " + lab + " -o ''", "--output"},
           {"fit master-curve " + lab + " -o '" + path("m.json") + "' --plot ''", "--plot"},
           {"temperatures " + climate + " -o ''", "--output"},
           {"temperatures " + climate + " -o '" + path("t.csv") + "' --plot ''", "--plot"},
           {"report '" + path("d") + "' -o ''", "--output"}}) {
    const auto r = run(command);
    EXPECT_EQ(r.code, 2) << command << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: " + option + ": an empty file name; give the file or folder to write", 0), 0u)
        << command << ": " << r.err;
  }
  EXPECT_TRUE(names_in(dir_).size() <= 2u);  // .stdout, .stderr: nothing else written
}


// A deterministic run into the folder of a Monte Carlo run left the old reliability.csv,
// realisations.csv, reliability.svg and bands.svg, and `irme report` showed them.
TEST_F(OutputsCli, ARunRemovesTheOtherModesOutputsFromTheFolder) {
  const std::vector<std::string> mc = {"bands.svg",       "damage.svg",      "distress.csv",     "distress.svg",
                                       "moduli.svg",      "periods.csv",     "provenance.json",  "realisations.csv",
                                       "reliability.csv", "reliability.svg", "summary.json",     "temperatures.svg"};
  std::vector<std::string> deterministic = irme::design::kDesignOutputFiles;
  deterministic.push_back("provenance.json");
  std::sort(deterministic.begin(), deterministic.end());
  ASSERT_EQ(run("design " + kDesign + " --realisations 2 -q -o '" + path("out") + "'").code, 0);
  EXPECT_EQ(names_in(path("out")), mc);
  write("out/notes.txt", "mine\n");  // not an output: stays
  auto r = run("design " + kDesign + " --realisations 0 -q -o '" + path("out") + "' --report '" + path("r.html") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> expected = deterministic;
  expected.push_back("notes.txt");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names_in(path("out")), expected);
  EXPECT_EQ(slurp(path("r.html")).find("reliability.csv"), std::string::npos);
  // And back: the Monte Carlo run writes every file of the deterministic one.
  ASSERT_EQ(run("design " + kDesign + " --realisations 2 -q -o '" + path("out") + "'").code, 0);
  expected = mc;
  expected.push_back("notes.txt");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names_in(path("out")), expected);
  // Never an input: a file of one of those names that the project reads stays.
  auto doc = nlohmann::json::parse(slurp(std::string(IRME_TEST_DATA_DIR) + "/design-mc/project.json"));
  doc["layers"][0]["material"] = std::string(IRME_TEST_DATA_DIR) + "/design-mc/asphalt.json";
  write("out/realisations.csv", doc["traffic"].dump());
  doc["traffic"] = path("out/realisations.csv");
  write("p.json", doc.dump());
  r = run("design '" + path("p.json") + "' --set /time/design_life_years=1 --realisations 0 -q -o '" + path("out") + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("out/realisations.csv")));
  EXPECT_FALSE(fs::exists(path("out/reliability.csv")));
}

}  // namespace
