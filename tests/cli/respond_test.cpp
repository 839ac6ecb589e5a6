// `irme respond` end to end: results against the shared references (tests/data/lea), inputs
// with units, batches, CSV, and bad input (exit 2, message naming the field and the value).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

#include "response/reference_cases.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fmt_mm(double metres) { return std::to_string(metres * 1e3) + " mm"; }

using irme::test::slurp;

class RespondCli : public irme::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const json all = irme::test::load_reference_json();
    for (const auto& c : all.at("cases")) cases_[c.at("id").get<std::string>()] = c;
  }

  // Worst normalised error of a {"points": [...]} result against a reference case.
  static double worst_error(const json& result, const json& reference) {
    const auto& pts = result.at("points");
    const auto& exp = reference.at("expected");
    EXPECT_EQ(pts.size(), exp.size());
    double worst = 0.0;
    for (int f = 0; f < 3; ++f) {
      const double scale = irme::test::family_scale(exp, f);
      for (std::size_t p = 0; p < exp.size() && p < pts.size(); ++p) {
        const auto ref = irme::test::family_values(exp[p], f), got = irme::test::family_values(pts[p], f);
        for (std::size_t k = 0; k < ref.size(); ++k) {
          worst = std::max(worst, std::fabs(got[k] - ref[k]) / std::max(std::fabs(ref[k]), 0.01 * scale));
        }
      }
    }
    return worst;
  }

  // Expects exit 2 and every fragment in the error message.
  void expect_error(const std::string& input, std::initializer_list<std::string> fragments) {
    write("bad.json", input);
    const auto r = run("respond " + path("bad.json"));
    EXPECT_EQ(r.code, 2) << input << "\n" << r.err;
    for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "'" << f << "' not in: " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  }

  std::map<std::string, json> cases_;
};

TEST_F(RespondCli, SeedSectionWithUnitsMatchesReference) {
  // C03 with every quantity written with a unit, as the brief's example does.
  json in = cases_.at("C03_hvs_5layer_dual").at("input");
  for (auto& L : in["layers"]) {
    if (L.contains("thickness")) L["thickness"] = fmt_mm(L["thickness"].get<double>());
    L["modulus"] = std::to_string(L["modulus"].get<double>() / 1e6) + " MPa";
  }
  for (auto& l : in["loads"]) {
    l["force"] = std::to_string(l["force"].get<double>() / 1e3) + " kN";
    l["pressure"] = std::to_string(l["pressure"].get<double>() / 1e3) + " kPa";
  }
  write("c03.json", in.dump(1));
  const auto r = run("respond " + path("c03.json") + " -o " + path("out.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json out = json::parse(slurp(path("out.json")));
  EXPECT_LE(worst_error(out, cases_.at("C03_hvs_5layer_dual")), 1e-5);
  EXPECT_EQ(out.at("points").at(3).at("layer").get<int>(), 2);
  EXPECT_EQ(out.at("points").at(3).at("z").get<double>(), 0.063);
}

TEST_F(RespondCli, BatchKeepsOrderAndSpringInMPaPerMm) {
  json c1 = cases_.at("C10a_partial_slip_k1e9").at("input");
  c1["layers"][0]["interface_below"] = {{"shear_spring", "1 MPa/mm"}};
  json batch = {{"cases", {c1, cases_.at("C01_boussinesq").at("input"), cases_.at("C02_two_layer_nu05").at("input")}}};
  write("batch.json", batch.dump());
  const auto r = run("respond " + path("batch.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out.at("cases").size(), 3u);
  EXPECT_LE(worst_error(out["cases"][0], cases_.at("C10a_partial_slip_k1e9")), 1e-5);
  EXPECT_LE(worst_error(out["cases"][1], cases_.at("C01_boussinesq")), 1e-5);
  EXPECT_LE(worst_error(out["cases"][2], cases_.at("C02_two_layer_nu05")), 1e-5);
}

TEST_F(RespondCli, CsvHasOneRowPerPointWithDocumentedColumns) {
  write("c05.json", cases_.at("C05_3layer_dual").at("input").dump());
  const auto r = run("respond " + path("c05.json") + " --format csv -o " + path("out.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream csv(slurp(path("out.csv")));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("case,point,x,y,z,layer,displacement_x,displacement_y,displacement_z,stress_xx", 0), 0u);
  const auto& exp = cases_.at("C05_3layer_dual").at("expected");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 27u) << line;
    const double uz = std::stod(cells[8]), ref = exp.at(rows).at("displacement").at("z").get<double>();
    EXPECT_NEAR(uz, ref, 1e-8 * std::fabs(ref));  // 10 significant digits
    ++rows;
  }
  EXPECT_EQ(rows, exp.size());
}

TEST_F(RespondCli, BadInputIsAnErrorNamingTheFieldAndValue) {
  const std::string L = R"("layers": [{"thickness": 0.1, "modulus": 3e9, "poisson": 0.35}, {"modulus": 1e8, "poisson": 0.4}])";
  const std::string P = R"("loads": [{"x": 0, "y": 0, "force": 40000, "pressure": 700000}])";
  const std::string Q = R"("points": [{"x": 0, "y": 0, "z": 0.1}])";
  expect_error("{" + L + "," + P + "," + Q, {"bad.json:"});  // malformed JSON
  expect_error(R"({"layers": [{"thickness": -0.1, "modulus": 3e9, "poisson": 0.35}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/thickness", "-0.1"});
  expect_error(R"({"layers": [{"modulus": 3e9, "poisson": 0.35}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/thickness", "missing"});
  expect_error(R"({"layers": [{"thickness": 0.1, "modulus": 3e9, "poisson": 0.55}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/poisson", "0.55"});
  expect_error(R"({"layers": [{"thickness": 0.1, "modulus": 3e9, "poisson": 0}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/poisson", "0"});
  expect_error("{" + L + R"(, "loads": [],)" + Q + "}", {"/loads", "no loads"});
  expect_error("{" + L + "," + P + R"(, "points": [{"x": 0, "y": 0, "z": -0.01}]})", {"/points/0/z", "-0.01", "above the surface"});
  expect_error("{" + L + "," + P + "," + Q + R"(, "colour": 3})", {"/colour", "unknown key"});
  expect_error(R"({"layers": [{"thickness": "6 furlongs", "modulus": 3e9, "poisson": 0.35}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/thickness", "furlongs"});
  expect_error(R"({"layers": [{"thickness": 0.1, "modulus": 3e9, "poisson": 0.35, "interface_below": "glued"}, {"modulus": 1e8, "poisson": 0.4}],)" + P + "," + Q + "}",
               {"/layers/0/interface_below", "glued"});
  expect_error("{" + L + R"(, "loads": [{"x": 0, "y": 0, "force": 40000}],)" + Q + "}", {"/loads/0", "two of force, pressure and radius"});
  expect_error("{" + L + "," + P + R"(, "points": [{"x": 0, "y": 0, "z": 0.05, "layer": 2}]})", {"/points/0/layer", "2"});
  // A reference case object keeps its extra keys (id, title, expected): not valid CLI input.
  expect_error(json{{"cases", {cases_.at("C01_boussinesq")}}}.dump(), {"/cases/0/expected", "unknown key"});
  // Engine errors in a batch carry the case's pointer.
  expect_error(R"({"cases": [{)" + L + "," + P + "," + Q + R"(}, {)" + L + "," + P +
                   R"(, "points": [{"x": 0, "y": 0, "z": 0.05, "layer": 2}]}]})",
               {"/cases/1/points/0/layer"});
}

TEST_F(RespondCli, RefusesToOverwriteItsInputAndRejectsUnknownFormat) {
  write("c01.json", cases_.at("C01_boussinesq").at("input").dump());
  auto r = run("respond " + path("c01.json") + " -o " + path("c01.json"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NO_THROW(json::parse(slurp(path("c01.json"))));
  r = run("respond " + path("c01.json") + " --format xml");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r.err;
}

}  // namespace
