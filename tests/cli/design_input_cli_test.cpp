// `irme design` refuses bad input up front, as a user runs it: exit 2, the field and the value
// named, nothing written (the QA sweep's defects on input magnitudes, names and options).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using irme::test::slurp;

const fs::path kExample = fs::path(IRME_SOURCE_DIR) / "examples/design-sacramento";

// The Sacramento example (climate from its TMY3 file, its traffic file) with absolute paths and a
// one-year life, so that it runs in a fraction of a second from the test's directory.
json sacramento() {
  json p = json::parse(slurp(kExample / "project.json"));
  for (auto& L : p["layers"])
    if (L.contains("material")) L["material"] = (kExample / L["material"].get<std::string>()).lexically_normal().string();
  p["climate"]["weather"] = (kExample / p["climate"]["weather"].get<std::string>()).lexically_normal().string();
  p["traffic"] = (kExample / p["traffic"].get<std::string>()).string();
  p["time"]["design_life_years"] = 1;
  return p;
}

class DesignInputCli : public irme::test::CliTest {
 protected:
  // Runs `irme design p.json -o out` on `p` and expects exit 2 with nothing written; returns stderr.
  std::string refused(const json& p, const std::string& options = "") {
    write("p.json", p.dump());
    const auto r = run("design '" + path("p.json") + "' -o '" + path("out") + "' " + options);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(fs::exists(path("out"))) << "nothing may be written: " << r.err;
    return r.err;
  }
};

// A thickness of 1e308 m (or 1e8 m) made the run allocate sublayers without bound (1 GB after
// 5 s, still growing); with a climate the error named /climate/deep_depth instead.
TEST_F(DesignInputCli, AHugeLayerThicknessIsRefusedNamingTheThickness) {
  for (const json& t : {json(1e308), json(1e8), json("1 km")}) {
    json p = sacramento();
    p["layers"][0]["thickness"] = t;
    const auto err = refused(p);
    EXPECT_NE(err.find("error: /layers/0/thickness: must be between 1 mm and 100 m (a pavement layer), got "), std::string::npos)
        << t.dump() << ": " << err;
    EXPECT_EQ(err.find("deep_depth"), std::string::npos) << err;
  }
  json p = sacramento();
  p.erase("climate");
  p["temperature"] = 20;
  p["layers"][2]["thickness"] = "1e9 m";
  EXPECT_NE(refused(p).find("/layers/2/thickness: must be between 1 mm and 100 m"), std::string::npos);
}

// The asphalt layers together at most 2 m: 50 m of asphalt under a climate ran for more than
// 10 minutes and took 2 GB (its temperatures every 5 mm through the asphalt).
TEST_F(DesignInputCli, AnAsphaltPackageThickerThanTwoMetresIsRefused) {
  json p = sacramento();
  p["layers"][0]["thickness"] = "1.5 m";
  p["layers"][1]["thickness"] = "0.6 m";
  p["climate"]["deep_depth"] = "10 m";
  EXPECT_NE(refused(p).find("error: /layers/1/thickness: the asphalt layers down to this one are 2.1 m thick; a design's "
                            "asphalt may be at most 2 m thick in all"),
            std::string::npos);
  // 2 m is allowed (and runs).
  p["layers"][1]["thickness"] = "0.5 m";
  write("p.json", p.dump());
  const auto r = run("design '" + path("p.json") + "' -o '" + path("ok") + "' -q");
  EXPECT_EQ(r.code, 0) << r.err;
}

// Control characters in a layer or group name went into the CSV headers (a NUL; a newline split
// the header line): refused when read, the value shown escaped.
TEST_F(DesignInputCli, ControlCharactersInNamesAreRefused) {
  json p = sacramento();
  p["layers"][0]["name"] = std::string("HMA \0 top lift", 14);
  EXPECT_NE(refused(p).find("error: /layers/0/name: must not contain control characters (U+0000-U+001F, U+007F), got "
                            "\"HMA \\u0000 top lift\""),
            std::string::npos);
  p = sacramento();
  p["layers"][2]["name"] = "A\nB";
  EXPECT_NE(refused(p).find("error: /layers/2/name: must not contain control characters"), std::string::npos);
  p = sacramento();
  json traffic = json::parse(slurp(kExample / "traffic.json"));
  traffic["groups"][0]["name"] = "steer\ring";
  write("traffic.json", traffic.dump());
  p["traffic"] = path("traffic.json");
  EXPECT_NE(refused(p).find("traffic.json:/groups/0/name: must not contain control characters (U+0000-U+001F, U+007F), "
                            "got \"steer\\ring\""),
            std::string::npos);
}

// Two traffic groups named "steering" gave periods.csv every strain_<layer>_steering column twice.
TEST_F(DesignInputCli, DuplicateTrafficGroupNamesAreRefusedNamingBoth) {
  json traffic = json::parse(slurp(kExample / "traffic.json"));
  traffic["groups"][1]["name"] = traffic["groups"][0]["name"];
  json p = sacramento();
  p["traffic"] = traffic;
  EXPECT_NE(refused(p).find("error: /traffic/groups/1/name: group name \"steering\" is also the name of /traffic/groups/0"),
            std::string::npos);
}

// A granular Tseng-Lytton model on the half-space stopped with the engine's "/points/260/z: ...
// got inf" (its mid-depth); a subgrade model on a finite layer integrated through the layers below.
TEST_F(DesignInputCli, ARuttingKindAgainstTheLayersPlaceIsRefusedNamingTheKind) {
  json p = sacramento();
  p["layers"][4]["rutting"]["kind"] = "granular";
  std::string err = refused(p);
  EXPECT_NE(err.find("error: /layers/4/rutting/kind: \"granular\" needs a finite layer"), std::string::npos) << err;
  EXPECT_EQ(err.find("/points/"), std::string::npos) << err;
  p = sacramento();
  p["layers"][2]["rutting"]["kind"] = "subgrade";
  err = refused(p);
  EXPECT_NE(err.find("error: /layers/2/rutting/kind: \"subgrade\" integrates the strain down to integration_depth"),
            std::string::npos)
      << err;
}

}  // namespace
