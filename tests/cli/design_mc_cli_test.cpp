// irme design --realisations / --seed / --threads as a user runs them.
#include <string>

#include "support/cli_fixture.hpp"

using irme::test::CliTest;
using irme::test::slurp;

namespace {
const std::string kProject = std::string(IRME_TEST_DATA_DIR) + "/design-mc/project.json";
const std::string kShort = " --set /time/design_life_years=2 ";
}  // namespace

TEST_F(CliTest, DesignMonteCarloIsTheSameForAnyThreadCount) {
  const auto a = run("design '" + kProject + "'" + kShort + "-o '" + path("a") + "' --realisations 5 --seed 9 --threads 1 -q");
  ASSERT_EQ(a.code, 0) << a.err;
  const auto b = run("design '" + kProject + "'" + kShort + "-o '" + path("b") + "' --realisations 5 --seed 9 --threads 2 -q");
  ASSERT_EQ(b.code, 0) << b.err;
  for (const char* f : {"reliability.csv", "realisations.csv", "summary.json", "reliability.svg", "bands.svg", "distress.csv"}) {
    EXPECT_FALSE(slurp(path(std::string("a/") + f)).empty()) << f;
    EXPECT_EQ(slurp(path(std::string("a/") + f)), slurp(path(std::string("b/") + f))) << f;
  }
  EXPECT_EQ(json_of("a/summary.json").at("reliability").at("realisations"), 5);
  EXPECT_EQ(json_of("a/summary.json").at("reliability").at("seed"), 9);
}

TEST_F(CliTest, DesignRealisationsZeroIsDeterministic) {
  const auto r = run("design '" + kProject + "'" + kShort + "-o '" + path("d") + "' --realisations 0 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("d/distress.csv")));
  EXPECT_FALSE(std::filesystem::exists(path("d/reliability.csv")));
  EXPECT_FALSE(json_of("d/summary.json").contains("reliability"));
}

TEST_F(CliTest, DesignMonteCarloBadInputExitsTwo) {
  auto r = run("design '" + kProject + "' -o '" + path("x") + "' --realisations -2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--realisations"), std::string::npos) << r.err;
  // --seed and --realisations follow the variability block's rules (they wrapped to 2^64 - 1 and
  // ran 2e7 realisations).
  for (const char* bad : {"-1", "1e23", "18446744073709551616"}) {
    r = run("design '" + kProject + "' -o '" + path("x") + "' --seed " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find(std::string("error: --seed: expected a whole number 0 .. 18446744073709551615, got ") + bad),
              std::string::npos)
        << r.err;
  }
  r = run("design '" + kProject + "' -o '" + path("x") + "' --realisations 20000000");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("error: --realisations: must be 0 (deterministic) or a positive number up to 10000000, got 20000000"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("x")));
  r = run("design '" + kProject + "' -o '" + path("x") + "' --set /variability/layers/AB/modulus_sdf=0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/variability/layers/AB/modulus_sdf"), std::string::npos) << r.err;
  // --realisations on a project without a variability block.
  auto doc = nlohmann::json::parse(slurp(kProject));
  doc.erase("variability");
  std::filesystem::copy_file(std::string(IRME_TEST_DATA_DIR) + "/design-mc/asphalt.json", path("asphalt.json"));
  write("plain.json", doc.dump());
  r = run("design '" + path("plain.json") + "' -o '" + path("x") + "' --realisations 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no \"variability\" block"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("x")));
}
