// Traffic: wheel layouts (load sums, positions, contact radius), ESALs against hand values,
// the HDM Traffic Index and its inverse, compound growth (yearly steps and continuous) against
// closed sums, TI → daily trucks round trip, clock windows wrapping midnight, wander
// discretisations against normal moments and closed-form bin means, the reader's rules, and the
// Sacramento example's spectrum.
#include "irme/traffic/traffic.hpp"

#include <tuple>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>

#include "irme/core/error.hpp"

namespace irme::traffic {
namespace {

using nlohmann::json;

TEST(WheelLayout, GroupsSplitTheirLoadOverTheWheelPath) {
  const Geometry g;
  struct Case {
    GroupType type;
    std::size_t tyres;
  };
  for (const Case c : {Case{GroupType::steering, 1}, Case{GroupType::single, 2}, Case{GroupType::tandem, 4},
                       Case{GroupType::tridem, 6}}) {
    const double load = 120e3;
    const auto w = wheel_layout(c.type, load, g, 0.1);
    ASSERT_EQ(w.size(), c.tyres);
    double sum = 0.0, ysum = 0.0, xsum = 0.0;
    for (const Wheel& t : w) {
      sum += t.load_N;
      ysum += t.y_m;
      xsum += t.x_m;
      EXPECT_NEAR(std::numbers::pi * t.radius_m * t.radius_m * g.tyre_pressure_Pa, t.load_N, 1e-9 * t.load_N);
    }
    EXPECT_NEAR(sum, load / 2.0, 1e-9);  // one wheel path carries half the group
    EXPECT_NEAR(ysum / w.size(), 0.1, 1e-15);
    EXPECT_NEAR(xsum, 0.0, 1e-12);
  }
  const auto tridem = wheel_layout(GroupType::tridem, 210e3, g);
  EXPECT_NEAR(tridem.front().x_m, -1.25, 1e-15);
  EXPECT_NEAR(tridem.back().x_m, 1.25, 1e-15);
  EXPECT_NEAR(tridem[1].y_m - tridem[0].y_m, 0.305, 1e-15);
  const auto tandem = wheel_layout(GroupType::tandem, 160e3, g);
  EXPECT_NEAR(tandem[2].x_m - tandem[0].x_m, 1.31, 1e-15);
  // 20 kN per dual hub = 10 kN per tyre at 827 kPa: a = √(10 000/(π·827 000)) = 62.04 mm.
  EXPECT_NEAR(tandem[0].load_N, 20e3, 1e-9);
  EXPECT_NEAR(contact_radius_m(20e3, 690e3), std::sqrt(20e3 / (std::numbers::pi * 690e3)), 1e-15);
}

TEST(Esal, PerAxleFourPointTwoPowerLaw) {
  const EsalLaw law;
  EXPECT_NEAR(esal_per_group_pass(GroupType::single, 80e3, law), 1.0, 1e-15);
  EXPECT_NEAR(esal_per_group_pass(GroupType::tandem, 160e3, law), 2.0, 1e-15);
  EXPECT_NEAR(esal_per_group_pass(GroupType::tridem, 120e3, law), 3.0 * std::pow(0.5, 4.2), 1e-15);
  EXPECT_NEAR(esal_per_group_pass(GroupType::steering, 50e3, law), std::pow(50.0 / 80.0, 4.2), 1e-15);
}

TEST(TrafficIndex, HdmEquationAndInverse) {
  EXPECT_NEAR(traffic_index_from_esal(1e6), 9.0, 1e-14);
  // TI 12 ↔ 10^6·(12/9)^(1/0.119) ≈ 11.2 million ESAL.
  EXPECT_NEAR(esal_from_traffic_index(12.0), 1e6 * std::pow(12.0 / 9.0, 1.0 / 0.119), 1e-3);
  for (double ti : {7.0, 10.5, 14.0}) EXPECT_NEAR(traffic_index_from_esal(esal_from_traffic_index(ti)), ti, 1e-12);
}

TEST(Growth, YearlyStepsAndContinuous) {
  const double D0 = 1000.0, g = 0.03;
  // Yearly: whole years are geometric sums.
  double sum = 0.0;
  for (int k = 0; k < 20; ++k) sum += std::pow(1.03, k);
  EXPECT_NEAR(cumulative_trucks(D0, g, GrowthMode::yearly, 0.0, 20.0), 365.0 * D0 * sum, 1e-6);
  // A part year takes its share of that year's rate.
  EXPECT_NEAR(cumulative_trucks(D0, g, GrowthMode::yearly, 2.5, 3.25),
              365.0 * D0 * (0.5 * std::pow(1.03, 2) + 0.25 * std::pow(1.03, 3)), 1e-8);
  // Continuous: ∫ D0·(1+g)^t dt; additive over sub-intervals; g = 0 is linear.
  const double c = cumulative_trucks(D0, g, GrowthMode::continuous, 0.0, 20.0);
  EXPECT_NEAR(c, 365.0 * D0 * (std::pow(1.03, 20) - 1.0) / std::log(1.03), 1e-6);
  EXPECT_NEAR(cumulative_trucks(D0, g, GrowthMode::continuous, 0.0, 7.3) +
                  cumulative_trucks(D0, g, GrowthMode::continuous, 7.3, 20.0),
              c, 1e-6);
  EXPECT_NEAR(cumulative_trucks(D0, 0.0, GrowthMode::continuous, 1.0, 3.0), 730.0 * D0, 1e-9);
  EXPECT_NEAR(cumulative_trucks(D0, 0.0, GrowthMode::yearly, 1.0, 3.0), 730.0 * D0, 1e-9);
  EXPECT_EQ(cumulative_trucks(D0, g, GrowthMode::yearly, 3.0, 3.0), 0.0);
}

Traffic two_group_traffic() {
  Traffic t;
  t.hourly.fill(1.0 / 24.0);
  t.groups.push_back({"steering", GroupType::steering, 1.0, {{40e3, 0.5}, {60e3, 0.5}}, std::nullopt});
  t.groups.push_back({"tandem", GroupType::tandem, 2.0, {{60e3, 0.4}, {140e3, 0.6}}, std::nullopt});
  return t;
}

TEST(Volume, TrafficIndexGivesTheDailyTrucksThatReproduceIt) {
  Traffic t = two_group_traffic();
  t.traffic_index = 11.0;
  t.growth_rate = 0.02;
  const double life = 20.0;
  const double D0 = t.resolved_first_year_daily_trucks(life);
  // Round trip: the life's ESAL of those trucks gives the TI back.
  const double esal = t.trucks_between(0.0, life, D0) * t.esal_per_truck();
  EXPECT_NEAR(traffic_index_from_esal(esal), 11.0, 1e-12);
  // ESAL per truck by hand.
  const double per_truck = 0.5 * std::pow(0.5, 4.2) + 0.5 * std::pow(0.75, 4.2) +
                           2.0 * (0.4 * 2.0 * std::pow(30.0 / 80.0, 4.2) + 0.6 * 2.0 * std::pow(70.0 / 80.0, 4.2));
  EXPECT_NEAR(t.esal_per_truck(), per_truck, 1e-14);
  Traffic d = two_group_traffic();
  d.first_year_daily_trucks = 1500.0;
  EXPECT_EQ(d.resolved_first_year_daily_trucks(life), 1500.0);
}

TEST(HourlyDistribution, ClockWindowsIncludingMidnight) {
  Traffic t = two_group_traffic();
  for (int h = 0; h < 24; ++h) t.hourly[static_cast<std::size_t>(h)] = (h + 1) / 300.0;  // Σ(1..24) = 300
  const auto hours = [&](int a, int b) {
    double s = 0.0;
    for (int h = a; h < b; ++h) s += (h + 1) / 300.0;
    return s;
  };
  EXPECT_NEAR(t.share_in_window(13, 17), hours(13, 17), 1e-15);
  EXPECT_NEAR(t.share_in_window(21, 2), hours(21, 24) + hours(0, 2), 1e-15);
  // The five CalME periods cover the day exactly once.
  const double total = t.share_in_window(13, 17) + t.share_in_window(17, 21) + t.share_in_window(21, 2) +
                       t.share_in_window(2, 7) + t.share_in_window(7, 13);
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_NEAR(t.share_in_window(13.5, 14), 0.5 * 14 / 300.0, 1e-15);
  EXPECT_EQ(t.share_in_window(5, 5), 0.0);
  // A group's own distribution overrides the trucks'.
  std::array<double, 24> night{};
  night[1] = 1.0;
  t.groups[1].hourly = night;
  EXPECT_NEAR(t.share_in_window(21, 2, 1), 1.0, 1e-15);
  EXPECT_NEAR(t.share_in_window(21, 2, 0), hours(21, 24) + hours(0, 2), 1e-15);
}

TEST(Wander, EqualProbabilityBinsAreConditionalMeans) {
  const Wander w{0.254, 5, WanderMethod::equal_probability};
  const auto p = wander_points(w);
  ASSERT_EQ(p.size(), 5u);
  // Quantiles of the standard normal at 0.2, 0.4 (Φ⁻¹ = −0.8416212336, −0.2533471031).
  const double phi = [](double z) {
    return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
  }(0.8416212335729143);
  const double phi2 = std::exp(-0.5 * 0.2533471031357997 * 0.2533471031357997) / std::sqrt(2.0 * std::numbers::pi);
  EXPECT_NEAR(p[4].offset_m, 0.254 * phi / 0.2, 1e-12);
  EXPECT_NEAR(p[3].offset_m, 0.254 * (phi2 - phi) / 0.2, 1e-12);
  EXPECT_EQ(p[2].offset_m, 0.0);
  double wsum = 0.0, mean = 0.0, var = 0.0;
  for (const auto& q : p) {
    wsum += q.weight;
    mean += q.weight * q.offset_m;
    var += q.weight * q.offset_m * q.offset_m;
  }
  EXPECT_NEAR(wsum, 1.0, 1e-15);
  EXPECT_NEAR(mean, 0.0, 1e-15);
  EXPECT_LT(var, 0.254 * 0.254);  // conditional means lose the within-bin variance
  // ... which vanishes as the bins narrow.
  double var200 = 0.0;
  for (const auto& q : wander_points({0.254, 101, WanderMethod::equal_probability}))
    var200 += q.weight * q.offset_m * q.offset_m;
  EXPECT_NEAR(var200, 0.254 * 0.254, 0.01 * 0.254 * 0.254);
}

TEST(Wander, GaussHermiteIntegratesPolynomialsExactly) {
  for (int n : {1, 2, 3, 5, 8}) {
    const auto p = wander_points({0.2, n, WanderMethod::gauss_hermite});
    ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
    // E[y^(2j)] = σ^(2j)·(2j−1)!! for 2j ≤ 2n−1.
    for (int j = 0; 2 * j <= 2 * n - 1; ++j) {
      double m = 0.0;
      for (const auto& q : p) m += q.weight * std::pow(q.offset_m, 2 * j);
      double dfact = 1.0;
      for (int k = 2 * j - 1; k > 1; k -= 2) dfact *= k;
      EXPECT_NEAR(m, std::pow(0.2, 2 * j) * dfact, 1e-12 * std::max(1.0, std::pow(0.2, 2 * j) * dfact))
          << n << " " << j;
    }
  }
  // Five points: ±2.856970·σ, ±1.355626·σ, 0 (Abramowitz & Stegun 25.4.46 scaled by √2).
  const auto p = wander_points({1.0, 5, WanderMethod::gauss_hermite});
  EXPECT_NEAR(p[4].offset_m, 2.020182870456086 * std::numbers::sqrt2, 1e-12);
  EXPECT_NEAR(p[3].offset_m, 0.958572464613819 * std::numbers::sqrt2, 1e-12);
  EXPECT_EQ(wander_points({0.0, 5, WanderMethod::gauss_hermite}).size(), 1u);
}

// ---- reader ----------------------------------------------------------------------------------

json minimal() {
  return json::parse(R"({
    "volume": {"first_year_daily_trucks": 1200, "growth_rate": 0.02},
    "groups": [
      {"type": "steering", "per_truck": 1, "brackets": [{"load": "40 kN", "percent": 30}, {"load": "50 kN", "percent": 70}]},
      {"name": "drive", "type": "tandem", "per_truck": 2, "brackets": [{"load": "60 kN", "count": 3}, {"load": "140 kN", "count": 1}]}
    ]})");
}

std::string error_of(const json& j) {
  try {
    read_traffic(j, "/traffic");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadTraffic, DefaultsAndUnits) {
  const Traffic t = read_traffic(minimal(), "/traffic");
  EXPECT_EQ(*t.first_year_daily_trucks, 1200.0);
  EXPECT_EQ(t.growth, GrowthMode::yearly);
  EXPECT_EQ(t.geometry, Geometry{});
  EXPECT_NEAR(t.speed_m_per_s, 80.0 / 3.6, 1e-12);
  EXPECT_EQ(t.wander, Wander{});
  EXPECT_NEAR(t.share_in_window(0, 24), 1.0, 1e-15);
  ASSERT_EQ(t.groups.size(), 2u);
  EXPECT_EQ(t.groups[0].name, "steering");
  EXPECT_EQ(t.groups[1].brackets[0], (LoadBracket{60e3, 0.75}));
  EXPECT_NEAR(t.groups[0].brackets[1].share, 0.7, 1e-15);
  json j = minimal();
  j["tyre_pressure"] = "120 psi";
  j["dual_spacing"] = "12 in";
  j["tandem_axle_spacing"] = "51.6 in";
  j["speed"] = "55 mph";
  j["wander"] = json::parse(R"({"standard_deviation": "10 in", "positions": 7, "method": "gauss_hermite"})");
  j["esal"] = json::parse(R"({"reference_axle_load": "18 kip", "exponent": 4})");
  j["volume"] = json::parse(R"({"traffic_index": 12, "growth": "continuous", "growth_rate": "2.5 %"})");
  const Traffic u = read_traffic(j, "/traffic");
  EXPECT_NEAR(u.geometry.tyre_pressure_Pa, 827.37e3, 0.01e3);
  EXPECT_NEAR(u.geometry.dual_spacing_m, 0.3048, 1e-12);
  EXPECT_NEAR(u.geometry.tandem_axle_spacing_m, 1.31064, 1e-12);
  EXPECT_NEAR(u.wander.standard_deviation_m, 0.254, 1e-12);
  EXPECT_NEAR(u.speed_m_per_s, 55 * 1609.344 / 3600.0, 1e-12);
  EXPECT_EQ(u.wander.positions, 7);
  EXPECT_NEAR(u.esal.reference_axle_load_N, 80.068e3, 0.001e3);
  EXPECT_EQ(*u.traffic_index, 12.0);
  EXPECT_EQ(u.growth, GrowthMode::continuous);
  EXPECT_NEAR(u.growth_rate, 0.025, 1e-15);
}

TEST(ReadTraffic, RefusesBadInputNamingTheField) {
  const auto with = [](const std::function<void(json&)>& edit) {
    json j = minimal();
    edit(j);
    return error_of(j);
  };
  EXPECT_EQ(with([](json& j) { j["colour"] = "red"; }).rfind("/traffic/colour: unknown key", 0), 0u);
  const std::string sum = with([](json& j) { j["groups"][0]["brackets"][1]["percent"] = 60; });
  EXPECT_EQ(sum.rfind("/traffic/groups/0/brackets: ", 0), 0u) << sum;
  EXPECT_NE(sum.find("sum to 90 %"), std::string::npos) << sum;
  EXPECT_EQ(with([](json& j) {
              j["groups"][1]["brackets"][0]["count"] = -2;
            }).rfind("/traffic/groups/1/brackets/0/count: ", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["groups"][1]["brackets"] = json::array(); }).rfind("/traffic/groups/1/brackets: ", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["groups"][1].erase("brackets"); }).rfind("/traffic/groups/1/brackets: missing", 0),
            0u);
  EXPECT_EQ(with([](json& j) {
              j["groups"][1]["brackets"][1] = json::parse(R"({"load": "1 kN", "percent": 25})");
            }).rfind("/traffic/groups/1/brackets/1/percent: all brackets", 0),
            0u);
  EXPECT_EQ(with([](json& j) {
              j["groups"][0]["brackets"][0]["load"] = "20 MN";
            }).rfind("/traffic/groups/0/brackets/0/load: ", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["volume"]["growth_rate"] = 1.5; }).rfind("/traffic/volume/growth_rate: ", 0), 0u);
  // The truck's geometry and speed within plausible ranges (a 100 km axle spacing failed later in
  // the strain model with a message about a point's depth).
  for (const auto& [key, bad, text] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"tandem_axle_spacing", "100 km", "must be between 0.5 m and 5 m, got \"100 km\""},
           {"tridem_axle_spacing", "0.1 m", "must be between 0.5 m and 5 m"},
           {"dual_spacing", "3 m", "must be between 50 mm and 1 m"},
           {"tyre_pressure", "1 kPa", "must be between 100 kPa and 3 MPa"},
           {"speed", "1000 km/h", "must be between 0.1 km/h and 200 km/h"}}) {
    const std::string e = with([&, key = key, bad = bad](json& j) { j[key] = bad; });
    EXPECT_EQ(e.rfind("/traffic/" + key + ": " + text, 0), 0u) << e;
  }
  EXPECT_EQ(with([](json& j) { j["wander"] = {{"standard_deviation", "5 m"}}; }).rfind("/traffic/wander/standard_deviation: must be between 0 and 2 m", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["tandem_axle_spacing"] = "5 m"; j["dual_spacing"] = "50 mm"; }), "no error");
  EXPECT_EQ(with([](json& j) { j["groups"][0]["type"] = "quad"; }).rfind("/traffic/groups/0/type: ", 0), 0u);
  EXPECT_EQ(with([](json& j) {
              j["groups"][0]["brackets"][0]["load"] = "40 kPa";
            }).rfind("/traffic/groups/0/brackets/0/load", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["volume"]["traffic_index"] = 10; }).rfind("/traffic/volume: give exactly one", 0), 0u);
  EXPECT_EQ(with([](json& j) { j["volume"]["growth"] = "sometimes"; }).rfind("/traffic/volume/growth: ", 0), 0u);
  EXPECT_EQ(with([](json& j) {
              j["hourly_distribution"] = json::parse(R"({"percent": [1, 2]})");
            }).rfind("/traffic/hourly_distribution/percent: expected an array of 24", 0),
            0u);
  EXPECT_EQ(
      with([](json& j) { j["wander"] = json::parse(R"({"positions": 2.5})"); }).rfind("/traffic/wander/positions: ", 0),
      0u);
  EXPECT_EQ(with([](json& j) { j["groups"] = json::array(); }).rfind("/traffic/groups: ", 0), 0u);
  // A group's name labels periods.csv's columns: no control characters (a newline split the
  // header line), not empty.
  EXPECT_EQ(with([](json& j) { j["groups"][1]["name"] = "tan\ndem"; }),
            "/traffic/groups/1/name: must not contain control characters (U+0000-U+001F, U+007F), got \"tan\\ndem\"");
  EXPECT_EQ(with([](json& j) { j["groups"][0]["name"] = std::string("st\0eer", 6); }),
            "/traffic/groups/0/name: must not contain control characters (U+0000-U+001F, U+007F), got \"st\\u0000eer\"");
  EXPECT_EQ(with([](json& j) { j["groups"][0]["name"] = ""; }).rfind("/traffic/groups/0/name: must not be empty", 0), 0u);
  // Two groups of one name gave periods.csv two columns of one name: refused, naming both.
  EXPECT_EQ(with([](json& j) { j["groups"][1]["name"] = "steering"; }),
            "/traffic/groups/1/name: group name \"steering\" is also the name of /traffic/groups/0; each group's name "
            "labels its columns in periods.csv, give the groups different names");
  EXPECT_EQ(with([](json& j) {
              j["groups"][0]["name"] = "heavy tandem";
              j["groups"][1]["name"] = "heavy_tandem";
            }),
            "/traffic/groups/1/name: group names \"heavy tandem\" (/traffic/groups/0) and \"heavy_tandem\" give the same "
            "column label \"heavy_tandem\" in periods.csv; give the groups different names");
  // Two groups of one type without names both take the type's name.
  EXPECT_EQ(with([](json& j) {
              j["groups"][0].erase("name");
              j["groups"].push_back(j["groups"][0]);
            }),
            "/traffic/groups/2/name: group name \"steering\" (the type's name: the group has no \"name\") is also the "
            "name of /traffic/groups/0; each group's name labels its columns in periods.csv, give the groups different "
            "names");
  EXPECT_EQ(with([](json& j) {
              j["groups"].push_back(j["groups"][0]);
              j["groups"][2]["name"] = "steering 2";
            }),
            "no error");
}

// Issue 11 (fuzzing): values that are each finite but whose totals overflow (found with
// fuzz_traffic_json: a Traffic Index of 1e300 gave infinitely many trucks a day) are refused when
// read, naming the value, so that a design run never meets an infinite count.
TEST(ReadTraffic, RefusesValuesWhoseTotalsAreNotFinite) {
  const auto with = [](const std::function<void(json&)>& edit) {
    json j = minimal();
    edit(j);
    return error_of(j);
  };
  EXPECT_EQ(with([](json& j) { j["volume"] = json::parse(R"({"traffic_index": 1e300})"); }),
            "/traffic/volume/traffic_index: 1e+300 gives inf ESALs, 0.7330442945840965 per truck: not a finite "
            "number of trucks per day");
  // ESAL per truck 0.733 (by hand: 0.3·0.5^4.2 + 0.7·0.625^4.2 + 2·2·(0.75·0.375^4.2 + 0.25·0.875^4.2)).
  // A tiny ESAL per truck (loads below the reference, a large exponent: 0.875^5300 ≈ 1e-307)
  // asks for infinitely many trucks.
  EXPECT_EQ(with([](json& j) {
              j["volume"] = json::parse(R"({"traffic_index": 12})");
              j["esal"] = json::parse(R"({"exponent": 5300})");
            }).rfind("/traffic/volume/traffic_index: 12 gives ", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["esal"] = json::parse(R"({"reference_axle_load": "1 N", "exponent": 100})"); }),
            "/traffic/groups/0: per_truck 1 x ESAL per pass inf is not a finite number of ESALs per truck (ESAL "
            "law: reference_axle_load 1 N, exponent 100)");
  // Each group finite (1.3e308 and 1.4e308 ESALs per truck), their sum not.
  EXPECT_EQ(with([](json& j) {
              j["esal"] = json::parse(R"({"reference_axle_load": "45 kN"})");
              j["groups"][0]["per_truck"] = 1e308;
              j["groups"][1]["per_truck"] = 4e307;
            })
                .rfind("/traffic/groups: the groups' ESALs per truck add up to inf", 0),
            0u);
  EXPECT_EQ(with([](json& j) { j["volume"]["first_year_daily_trucks"] = 1e306; }),
            "/traffic/volume/first_year_daily_trucks: 1e+306 trucks a day (growth 0.02) do not give a finite number "
            "of trucks, axle groups and ESALs over 100 years");
  EXPECT_EQ(with([](json& j) { j["groups"][1]["per_truck"] = 1e301; }).rfind("/traffic/volume/first_year_daily_trucks: ", 0),
            0u);
  // Large but finite totals stay accepted.
  EXPECT_EQ(with([](json& j) { j["volume"]["first_year_daily_trucks"] = 1e9; }), "no error");
}

TEST(SacramentoExample, SpectrumHasTheIssueShape) {
  const auto path = std::filesystem::path(IRME_SOURCE_DIR) / "examples" / "design-sacramento" / "traffic.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  const json file = json::parse(in);
  const Traffic t = read_traffic(file, "");
  EXPECT_NE(file.at("notes").get<std::string>().find("MADE-UP"), std::string::npos);
  ASSERT_GE(t.groups.size(), 4u);
  for (const auto& g : t.groups) EXPECT_GE(g.brackets.size(), 15u) << g.name;
  // Steering loads peak between 40 and 60 kN; tandems have two modes, near 60 and 140 kN.
  for (const auto& g : t.groups) {
    std::size_t peak = 0;
    for (std::size_t i = 0; i < g.brackets.size(); ++i)
      if (g.brackets[i].share > g.brackets[peak].share) peak = i;
    if (g.type == GroupType::steering) {
      EXPECT_GE(g.brackets[peak].load_N, 40e3);
      EXPECT_LE(g.brackets[peak].load_N, 60e3);
    }
    if (g.type == GroupType::tandem) {
      double lo = 0.0, hi = 0.0;  // the largest share in 40–90 kN and in 110–170 kN, and the trough between
      double trough = 1.0;
      for (const auto& b : g.brackets) {
        if (b.load_N >= 40e3 && b.load_N <= 90e3) lo = std::max(lo, b.share);
        if (b.load_N >= 110e3 && b.load_N <= 170e3) hi = std::max(hi, b.share);
        if (b.load_N > 90e3 && b.load_N < 110e3) trough = std::min(trough, b.share);
      }
      EXPECT_LT(trough, lo);
      EXPECT_LT(trough, hi);
    }
  }
  EXPECT_NEAR(t.share_in_window(0, 24), 1.0, 1e-12);
}

}  // namespace
}  // namespace irme::traffic
