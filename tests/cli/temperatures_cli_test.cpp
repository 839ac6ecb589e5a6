// `irme temperatures` end to end: the output table (exact header, one row per hour and depth, 10
// significant digits, hour-end values), --depths, --years, --set, --plot, weather_columns, and
// every bad input of issue 7 (exit 2, the field or file:line and the value named, nothing
// written).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_fixture.hpp"
#include "support/synthetic_weather.hpp"

namespace {

namespace fs = std::filesystem;
using irme::test::slurp;

const std::string kProject = R"json({
  "name": "cli test",
  "layers": [
    {"name": "HMA", "type": "asphalt", "thickness": "100 mm",
     "thermal": {"conductivity": "1.4 W/(m*K)", "heat_capacity": "2.1 MJ/(m^3*K)"}},
    {"name": "AB", "type": "unbound", "thickness": 0.3, "poisson": 0.35, "E0": "300 MPa"},
    {"name": "SG", "thermal": {"conductivity": 1.3, "heat_capacity": 2.4e6}}
  ],
  "climate": {"weather": "weather.csv", "spin_up_years": 1}
})json";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

irme::test::WeatherRow daily(int r) {
  const double phase = 2.0 * 3.14159265358979 * ((r % 24) - 9) / 24.0;
  return {15.0 + 8.0 * std::sin(phase), 2.0 + (r % 5) * 0.5, std::max(0.0, 800.0 * std::sin(phase)), double(r % 11)};
}

// The synthetic weather with line `line` (1 = header) replaced.
std::string weather_with_line(int line, const std::string& text) {
  std::istringstream in(irme::test::synthetic_weather(daily));
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) out += (n == line ? text : l) + "\n";
  return out;
}

class TemperaturesCli : public irme::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    write("project.json", kProject);
    write("weather.csv", irme::test::synthetic_weather(daily));
  }
  std::vector<std::string> lines(const std::string& name) const {
    std::istringstream in(slurp(path(name)));
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // Runs with `args`; expects exit 2, every piece in the message, and no output written.
  void expect_bad(const std::string& args, const std::vector<std::string>& pieces) {
    const auto r =
        run("temperatures " + path("project.json") + " -o " + path("t.csv") + " --plot " + path("t.svg") + " " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    for (const auto& p : pieces) EXPECT_NE(r.err.find(p), std::string::npos) << "missing '" << p << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(path("t.csv")));
    EXPECT_FALSE(fs::exists(path("t.svg")));
  }
};

TEST_F(TemperaturesCli, WritesTheHourlyTable) {
  const auto r = run("temperatures " + path("project.json") + " -o " + path("t.csv") + " --plot " + path("t.svg"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = lines("t.csv");
  ASSERT_EQ(rows[0], "hour,month,day,hour_ending,depth_m,temperature_C");
  // Default depths: surface, one third of the asphalt, the two layer boundaries.
  ASSERT_EQ(rows.size(), 1u + 8760u * 4u);
  EXPECT_EQ(rows[1].substr(0, 10), "0,1,1,1,0,");
  EXPECT_EQ(rows[2].rfind("0,1,1,1,0.03333333333,", 0), 0u) << rows[2];
  EXPECT_EQ(rows[3].rfind("0,1,1,1,0.1,", 0), 0u) << rows[3];
  EXPECT_EQ(rows[4].rfind("0,1,1,1,0.4,", 0), 0u) << rows[4];
  EXPECT_EQ(rows.back().rfind("8759,12,31,24,0.4,", 0), 0u) << rows.back();
  // 10 significant digits.
  const std::string value = rows[1].substr(rows[1].rfind(',') + 1);
  std::string digits;
  for (char c : value)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  EXPECT_EQ(digits.erase(0, digits.find_first_not_of('0')).size(), 10u) << value;
  EXPECT_NE(slurp(path("t.svg")).find("<svg"), std::string::npos);
  EXPECT_NE(slurp(path("t.svg")).find("Hottest week"), std::string::npos);
}

TEST_F(TemperaturesCli, DepthsYearsAndSet) {
  auto r =
      run("temperatures " + path("project.json") + " -o " + path("a.csv") + " --depths \"0,21 mm,0.05\" --years 2 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  auto a = lines("a.csv");
  ASSERT_EQ(a.size(), 1u + 2u * 8760u * 3u);
  EXPECT_EQ(a[2].rfind("0,1,1,1,0.021,", 0), 0u) << a[2];
  EXPECT_EQ(a.back().rfind("17519,12,31,24,0.05,", 0), 0u) << a.back();
  // The second reported year repeats the weather; after spin-up the ground is nearly periodic.
  const double y1 = std::stod(a[1 + 3 * 4000].substr(a[1 + 3 * 4000].rfind(',') + 1));
  const double y2 = std::stod(a[1 + 3 * (8760 + 4000)].substr(a[1 + 3 * (8760 + 4000)].rfind(',') + 1));
  EXPECT_NEAR(y1, y2, 0.3);
  // Less absorbed sun, cooler summer surface.
  r = run("temperatures " + path("project.json") + " -o " + path("b.csv") +
          " --depths 0 --set /climate/absorptivity=0.5 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  auto b = lines("b.csv");
  const double ta = std::stod(a[1 + 3 * 4500].substr(a[1 + 3 * 4500].rfind(',') + 1));
  const double tb = std::stod(b[1 + 4500].substr(b[1 + 4500].rfind(',') + 1));
  EXPECT_LT(tb, ta - 1.0);
}

TEST_F(TemperaturesCli, WeatherColumnsMapHeaders) {
  write("renamed.csv",
        weather_with_line(1, "month,day,hour_ending_lst,source_year,Tair,wind_speed_mps,GHI,total_cloud_tenths"));
  write(
      "mapped.json",
      replaced(kProject, "\"weather\": \"weather.csv\"",
               "\"weather\": \"renamed.csv\", \"weather_columns\": {\"dry_bulb_C\": \"Tair\", \"ghi_Wm2\": \"GHI\"}"));
  ASSERT_EQ(run("temperatures " + path("mapped.json") + " -o " + path("m.csv") + " -q").code, 0);
  ASSERT_EQ(run("temperatures " + path("project.json") + " -o " + path("t.csv") + " -q").code, 0);
  EXPECT_EQ(slurp(path("m.csv")), slurp(path("t.csv")));
}

TEST_F(TemperaturesCli, Help) {
  const auto r = run("temperatures --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("hour,month,day,hour_ending,depth_m,temperature_C"), std::string::npos);
  EXPECT_NE(r.out.find("--depths"), std::string::npos);
}

TEST_F(TemperaturesCli, MissingOrUnreadableWeather) {
  expect_bad("--set /climate/weather=nowhere.csv", {"/climate/weather", "file not found", "nowhere.csv"});
  fs::create_directories(path("adir"));
  expect_bad("--set /climate/weather=adir", {"/climate/weather", "directory", "adir"});
}

TEST_F(TemperaturesCli, MissingColumn) {
  write("weather.csv",
        weather_with_line(1, "month,day,hour_ending_lst,source_year,dry_bulb_C,wind_speed_mps,ghi,total_cloud_tenths"));
  expect_bad("", {"/climate/weather", "weather.csv", "missing column 'ghi_Wm2'"});
}

TEST_F(TemperaturesCli, BadRows) {
  struct Case {
    std::string row, pieces[3];
  };
  const Case cases[] = {
      {"1,1,4,1999,warm,2,0,0", {"weather.csv:5", "dry_bulb_C", "\"warm\""}},
      {"1,1,4,1999,nan,2,0,0", {"weather.csv:5", "dry_bulb_C", "\"nan\""}},
      {"1,1,4,1999,10,-0.5,0,0", {"weather.csv:5", "wind_speed_mps", "\"-0.5\""}},
      {"1,1,4,1999,10,2,0,11", {"weather.csv:5", "total_cloud_tenths", "\"11\""}},
      {"1,1,4,1999,10,2,-3,0", {"weather.csv:5", "ghi_Wm2", "\"-3\""}},
      {"13,1,4,1999,10,2,0,0", {"weather.csv:5", "month", "\"13\""}},
      {"1,1,5,1999,10,2,0,0", {"weather.csv:5", "hour after the previous row", "hour_ending 5"}},
  };
  for (const auto& c : cases) {
    write("weather.csv", weather_with_line(5, c.row));
    expect_bad("", {c.pieces[0], c.pieces[1], c.pieces[2]});
  }
}

TEST_F(TemperaturesCli, AYearIsNot8760Rows) {
  write("weather.csv", irme::test::synthetic_weather(daily, 8759));
  expect_bad("", {"weather.csv", "has 8759 hourly rows", "8760"});
  write("weather.csv", irme::test::synthetic_weather(daily, 8784));
  expect_bad("", {"weather.csv", "has 8784 hourly rows"});
}

TEST_F(TemperaturesCli, DeepDepthAboveTheLastLayer) {
  expect_bad("--set /climate/deep_depth=\"0.3 m\"", {"/climate/deep_depth", "0.3 m", "top of the last layer (0.4 m)"});
  expect_bad("--set /climate/deep_depth=-1", {"/climate/deep_depth", "must be > 0", "-1"});
}

TEST_F(TemperaturesCli, BadThermalProperties) {
  expect_bad("--set /layers/0/thermal/conductivity=0", {"/layers/0/thermal/conductivity", "must be > 0", "0"});
  expect_bad("--set /layers/2/thermal/heat_capacity=\"-2 MJ/(m^3*K)\"",
             {"/layers/2/thermal/heat_capacity", "must be > 0", "-2 MJ/(m^3*K)"});
  expect_bad("--set /layers/0/thermal/conductivity=\"1.5 W/(m*furlong)\"",
             {"/layers/0/thermal/conductivity", "unknown unit", "furlong"});
  expect_bad("--set /layers/0/thermal/conductivity=\"1.5 MPa\"",
             {"/layers/0/thermal/conductivity", "not a unit of W/(m*K)"});
  expect_bad("--set /layers/2/thermal/heat_capacity=null", {"/layers/2/thermal/heat_capacity"});
}

TEST_F(TemperaturesCli, StrictKeysAndOptions) {
  expect_bad("--set /layers/1/colour=1", {"/layers/1/colour", "unknown key"});
  expect_bad("--set /layers/0/thermal/density=1", {"/layers/0/thermal/density", "unknown key"});
  expect_bad("--set /climate/albedo=0.2", {"/climate/albedo", "unknown key"});
  expect_bad("--set /climate/surface_temperatures=s.csv", {"/climate", "exactly one of"});
  expect_bad("--set /climate/emissivity=1.2", {"/climate/emissivity", "1.2"});
  expect_bad("--set /climate/spin_up_years=1.5", {"/climate/spin_up_years", "1.5"});
  expect_bad("--set /climate/weather_columns/wind=W", {"/climate/weather_columns/wind", "unknown weather column"});
  expect_bad("--depths \"0,5 furlongs\"", {"--depths", "furlongs"});
  expect_bad("--depths 9", {"--depths", "9", "deep depth"});
  expect_bad("--depths \"0,0,0.1\"", {"--depths", "\"0\" is given twice"});
  expect_bad("--years 0", {"--years", "0"});
  expect_bad("--set /layers/2/type=concrete", {"/layers/2/type", "concrete"});
}

TEST_F(TemperaturesCli, AlternativeSources) {
  // Surface temperatures: the surface takes the file's values at the hour ends.
  std::string s = "hour,temperature_C\n";
  for (int h = 0; h < 8760; ++h) s += std::to_string(h) + "," + std::to_string(10.0 + (h % 24)) + "\n";
  write("surface.csv", s);
  write("surface.json",
        replaced(kProject, "\"weather\": \"weather.csv\"", "\"surface_temperatures\": \"surface.csv\""));
  auto r = run("temperatures " + path("surface.json") + " -o " + path("s.csv") + " --depths 0,0.1 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = lines("s.csv");
  EXPECT_EQ(rows[1 + 2 * 30], "30,1,2,7,0,16");
  // A depth table is used as is (linear in depth).
  write("depth.csv", "hour,depth_m,temperature_C\n0,0,20\n0,0.2,10\n8759,0,30\n8759,0.2,10\n");
  write("table.json", replaced(kProject, "\"weather\": \"weather.csv\", \"spin_up_years\": 1",
                               "\"temperatures_at_depth\": \"depth.csv\""));
  r = run("temperatures " + path("table.json") + " -o " + path("d.csv") + " --depths 0.05 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  rows = lines("d.csv");
  EXPECT_EQ(rows[1], "0,1,1,1,0.05,17.5");
  EXPECT_EQ(rows.back(), "8759,12,31,24,0.05,25");
  // A surface file that is not whole years.
  write("surface.csv", "hour,temperature_C\n0,10\n1,11\n");
  r = run("temperatures " + path("surface.json") + " -o " + path("x.csv"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has 2 hourly rows"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("x.csv")));
}

}  // namespace
