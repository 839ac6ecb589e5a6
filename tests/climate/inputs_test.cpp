// Readers of the climate inputs (thermal properties with units and defaults, the layers' thermal
// view, weather files with column mapping, the climate object) and the TemperatureHistory
// lookups, against values written into the inputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "irme/climate/climate.hpp"
#include "irme/io/json_input.hpp"
#include "support/error_message.hpp"
#include "support/synthetic_weather.hpp"

namespace {

using namespace irme::climate;
using irme::test::message_of;
namespace fs = std::filesystem;

const fs::path kData = fs::path(IRME_SOURCE_DIR) / "data/climate";

TEST(ClimateInputs, ThermalWithUnitsAndDefaults) {
  const auto p = read_thermal(json::parse(R"j({"conductivity": "1.2 W/(m*K)", "heat_capacity": "2.3 MJ/(m^3*K)"})j"),
                              "/t", std::nullopt);
  EXPECT_DOUBLE_EQ(p.conductivity_W_per_mK, 1.2);
  EXPECT_DOUBLE_EQ(p.heat_capacity_J_per_m3K, 2.3e6);
  const auto q = read_thermal(json::parse(R"j({"conductivity": 1.1})j"), "/t", default_thermal(LayerMaterial::unbound));
  EXPECT_DOUBLE_EQ(q.conductivity_W_per_mK, 1.1);
  EXPECT_DOUBLE_EQ(q.heat_capacity_J_per_m3K, 2.0e6);
  EXPECT_EQ(message_of([] { read_thermal(json::parse(R"j({"conductivity": 1.1})j"), "/t", std::nullopt); }),
            "/t/heat_capacity: missing required field (the layer has no type to take a default from)");
  EXPECT_EQ(message_of(
                [] { read_thermal(json::parse(R"j({"conductivity": -1, "heat_capacity": 1})j"), "/t", std::nullopt); }),
            "/t/conductivity: must be > 0, got -1");
  EXPECT_DOUBLE_EQ(default_thermal(LayerMaterial::asphalt).conductivity_W_per_mK, 1.5);
  EXPECT_DOUBLE_EQ(default_thermal(LayerMaterial::asphalt).heat_capacity_J_per_m3K, 2.1e6);
  EXPECT_DOUBLE_EQ(default_thermal(LayerMaterial::unbound).conductivity_W_per_mK, 1.6);
  EXPECT_DOUBLE_EQ(default_thermal(LayerMaterial::unbound).heat_capacity_J_per_m3K, 2.0e6);
}

TEST(ClimateInputs, LayersOfTheHvsProject) {
  // The HVS example's layers (with their simulation-only keys) are a valid thermal view.
  const auto doc = irme::io::read_json_file(fs::path(IRME_SOURCE_DIR) / "examples/hvs-section/project.json");
  const auto layers = read_thermal_layers(doc["layers"], "/layers");
  ASSERT_EQ(layers.size(), 5u);
  EXPECT_EQ(layers[0].name, "HMA top lift");
  EXPECT_DOUBLE_EQ(layers[0].thickness_m, 0.063);
  EXPECT_EQ(layers[0].material, LayerMaterial::asphalt);
  EXPECT_DOUBLE_EQ(layers[2].thermal.conductivity_W_per_mK, 1.6);
  EXPECT_TRUE(std::isinf(layers[4].thickness_m));
  EXPECT_EQ(message_of([] {
              read_thermal_layers(json::parse(R"j([{"name": "a", "type": "asphalt"}, {"type": "unbound"}])j"),
                                  "/layers");
            }),
            "/layers/0/thickness: missing required field");
  EXPECT_EQ(message_of([] { read_thermal_layers(json::parse(R"j([{"name": "a"}])j"), "/layers"); }),
            "/layers/0/thermal: missing required field (give thermal properties or a type)");
}

TEST(ClimateInputs, SacramentoWeather) {
  const Weather w = read_weather(kData / "tmy3_724839_sacramento_hourly.csv");
  ASSERT_EQ(w.hours.size(), 8760u);
  // First row of the file: 1,1,1,1994,6.6,6.1,97,3.0,140,0,0,0,10,10,1020
  EXPECT_EQ(w.hours[0].month, 1);
  EXPECT_EQ(w.hours[0].hour_ending, 1);
  EXPECT_DOUBLE_EQ(w.hours[0].air_C, 6.6);
  EXPECT_DOUBLE_EQ(w.hours[0].wind_m_per_s, 3.0);
  EXPECT_DOUBLE_EQ(w.hours[0].cloud_tenths, 10.0);
  EXPECT_EQ(w.hours[8759].month, 12);
  EXPECT_EQ(w.hours[8759].day, 31);
  EXPECT_EQ(w.hours[8759].hour_ending, 24);
  EXPECT_NEAR(w.mean_air_C(), 15.9, 0.05);  // the shared README: mean 15.9 C
}

TEST(ClimateInputs, ClimateObjectAndColumnMapping) {
  const fs::path dir = fs::temp_directory_path() / ("irme_climate_inputs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = irme::test::synthetic_weather([](int r) {
    return irme::test::WeatherRow{10.0 + r % 3, 1.0, 0.0, 5.0};
  });
  text.replace(text.find("dry_bulb_C"), 10, "T");
  std::ofstream(dir / "w.csv") << text;
  const auto spec = read_climate(
      json::parse(
          R"j({"weather": "w.csv", "weather_columns": {"dry_bulb_C": "T"}, "deep_depth": "3 m", "spin_up_years": 2,
                      "absorptivity": 0.9, "emissivity": 0.95})j"),
      dir, "/climate");
  EXPECT_EQ(spec.source, ClimateSpec::Source::weather);
  EXPECT_DOUBLE_EQ(spec.deep_depth_m, 3.0);
  EXPECT_EQ(spec.spin_up_years, 2);
  EXPECT_DOUBLE_EQ(spec.absorptivity, 0.9);
  EXPECT_DOUBLE_EQ(spec.weather.hours[1].air_C, 11.0);
  EXPECT_NEAR(spec.deep_temperature(), (10.0 + 11.0 + 12.0) / 3.0, 1e-3);
  EXPECT_NE(message_of([&] {
              read_climate(json::parse(R"j({"weather": "w.csv"})j"), dir, "/climate");
            }).find("/climate/weather: " + (dir / "w.csv").string() + ": missing column 'dry_bulb_C'"),
            std::string::npos);
  EXPECT_EQ(message_of([&] {
              read_climate(
                  json::parse(R"j({"weather": "w.csv", "weather_columns": {"dry_bulb_C": "T"}, "absorptivity": 2})j"),
                  dir, "/climate");
            }),
            "/climate/absorptivity: must be in 0..1, got 2");
  fs::remove_all(dir);
}

TEST(ClimateInputs, CalendarAndDepthInterpolation) {
  const auto c = standard_calendar(8759);
  EXPECT_EQ(c.month, 12);
  EXPECT_EQ(c.day, 31);
  EXPECT_EQ(c.hour_ending, 24);
  const auto feb = standard_calendar(31 * 24 + 27 * 24 + 5);  // 28 Feb, hour ending 06:00
  EXPECT_EQ(feb.month, 2);
  EXPECT_EQ(feb.day, 28);
  EXPECT_EQ(feb.hour_ending, 6);
  EXPECT_EQ(standard_calendar(8760).month, 1);  // the next year
  std::vector<CalendarHour> cal;
  for (std::size_t h = 0; h < 8760; ++h) cal.push_back(standard_calendar(h));
  const TemperatureHistory hist({0.0, 0.1, 0.3}, 2, {30, 20, 10, 31, 21, 11}, cal);
  EXPECT_DOUBLE_EQ(hist.at(1, 2), 11.0);
  EXPECT_DOUBLE_EQ(hist.at_depth(0, 0.05), 25.0);
  EXPECT_DOUBLE_EQ(hist.at_depth(1, 0.2), 16.0);
  EXPECT_DOUBLE_EQ(hist.at_depth(1, 0.5), 11.0);  // constant below the deepest kept depth
  // The batched sums add at_depth's values hour by hour, to the last bit (above, inside and below
  // the kept depths; hours in any order; an offset).
  const std::vector<std::int64_t> hours{1, 0, 1};
  const std::vector<double> z{0.0, 0.05, 0.17, 0.3, 0.5};
  std::vector<double> sums(z.size(), 0.5);
  hist.add_at_depths(hours.data(), hours.size(), 0, z.data(), z.size(), sums.data());
  for (std::size_t k = 0; k < z.size(); ++k) {
    double s = 0.5;
    for (const auto h : hours) s += hist.at_depth(static_cast<std::size_t>(h), z[k]);
    EXPECT_EQ(sums[k], s) << z[k];
  }
  std::vector<double> shifted(1, 0.0);
  const std::int64_t minus_one[] = {-1};
  hist.add_at_depths(minus_one, 1, 1, &z[2], 1, shifted.data());
  EXPECT_EQ(shifted[0], hist.at_depth(0, z[2]));
}

}  // namespace

namespace {

// Issue 11 (fuzz_weather_csv): a finite value far outside the physical range (an air temperature
// of 1e300 C: T^4 overflows; GHI 1e300) passed the reader and made the surface balance non-finite;
// a deep temperature of 1e300 C did the same. Each is refused naming file:line, column and value.
TEST(ClimateInputs, ValuesOutsideThePhysicalRangesAreRefusedNamingFileLine) {
  const fs::path dir = fs::temp_directory_path() / ("irme_climate_ranges_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto weather_error = [&](int bad_row, irme::test::WeatherRow bad) {
    std::ofstream(dir / "w.csv") << irme::test::synthetic_weather([&](int r) {
      return r == bad_row ? bad : irme::test::WeatherRow{15.0, 2.0, 300.0, 5.0};
    });
    return message_of([&] { read_climate(json::parse(R"j({"weather": "w.csv"})j"), dir, "/climate"); });
  };
  const std::string w = "/climate/weather: " + (dir / "w.csv").string();
  EXPECT_EQ(weather_error(3, {1e300, 2.0, 300.0, 5.0}),
            w + ":5: column 'dry_bulb_C': an air temperature must be -100 to 70 C, got \"1.0000000000000001e+300\"");
  EXPECT_EQ(weather_error(0, {70.5, 2.0, 300.0, 5.0}),
            w + ":2: column 'dry_bulb_C': an air temperature must be -100 to 70 C, got \"70.5\"");
  EXPECT_EQ(weather_error(8759, {15.0, 1e300, 300.0, 5.0}),
            w + ":8761: column 'wind_speed_mps': wind speed must be 0 to 100 m/s, got \"1.0000000000000001e+300\"");
  EXPECT_EQ(weather_error(1, {15.0, 2.0, 3600.0, 5.0}),
            w + ":3: column 'ghi_Wm2': irradiance must be 0 to 2000 W/m^2, got \"3600\"");
  EXPECT_EQ(weather_error(-1, {}), "(no exception)");  // the limits themselves are accepted
  EXPECT_EQ(weather_error(7, {-100.0, 100.0, 2000.0, 10.0}), "(no exception)");
  EXPECT_EQ(message_of([&] {
              read_climate(json::parse(R"j({"weather": "w.csv", "deep_temperature_C": 1e300})j"), dir, "/climate");
            }),
            "/climate/deep_temperature_C: must be -100 to 70 C (a ground temperature), got 1e+300");
  EXPECT_EQ(message_of([&] { read_climate(json::parse(R"j({"weather": "w.csv", "deep_depth": 1e300})j"), dir, "/climate"); }),
            "/climate/deep_depth: must be at most 100 m, got 1e+300");
  EXPECT_EQ(message_of([&] { read_climate(json::parse(R"j({"weather": "w.csv", "deep_depth": "100 m"})j"), dir, "/climate"); }),
            "(no exception)");
  std::string surface = "hour,temperature_C\n";
  for (int h = 0; h < 8760; ++h) surface += std::to_string(h) + (h == 4 ? ",1e300\n" : ",20\n");
  std::ofstream(dir / "s.csv") << surface;
  EXPECT_EQ(message_of([&] { read_climate(json::parse(R"j({"surface_temperatures": "s.csv"})j"), dir, "/climate"); }),
            "/climate/surface_temperatures: " + (dir / "s.csv").string() +
                ":6: column 'temperature_C': a pavement surface temperature must be -100 to 100 C, got \"1e300\"");
  fs::remove_all(dir);
}

}  // namespace
