// The typed parameter mapping of `calibrate` (calibration_parameters.hpp) against the parser it
// replaces: for every calibratable pointer, a value applied to the typed project gives exactly
// the Project that parse_project() + project_for_measurements() give for the document with that
// value (every field compared), changes only the intended field(s), and a value the parser
// refuses is refused. Then a synthetic two-parameter round trip through the shared fitting
// layer (a log-fitted and a plain parameter, noise free) recovers the parameters it was made with.
#include "irme/simulate/calibration_parameters.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "irme/io/json_input.hpp"
#include "irme/simulate/calibration.hpp"

namespace irme::simulate {
namespace {

const std::filesystem::path kShort = std::filesystem::path(IRME_SOURCE_DIR) / "tests/simulate/data/short-project.json";

// Every field of a project as "name = value" lines (doubles to 17 digits), materials by ==.
std::map<std::string, std::string> fields(const Project& p) {
  std::map<std::string, std::string> f;
  const auto put = [&](const std::string& name, double v) { f[name] = fmt::format("{:.17g}", v); };
  f["name"] = p.name;
  f["directory"] = p.directory.string();
  put("shift_factor", p.shift_factor);
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    const auto& l = p.layers[i];
    const std::string w = fmt::format("layers[{}].", i);
    f[w + "name"] = l.name;
    put(w + "kind", double(l.kind));
    put(w + "thickness_m", l.thickness_m);
    put(w + "poisson", l.poisson);
    f[w + "asphalt.source"] = l.asphalt.source;
    const auto& mc = l.asphalt.master_curve;
    for (const auto& [k, x] : {std::pair{"delta", mc.delta}, {"alpha", mc.alpha}, {"beta", mc.beta}, {"gamma", mc.gamma},
                               {"aT", mc.aT}, {"A", mc.A}, {"VTS", mc.VTS}})
      put(w + "asphalt.master_curve." + k, x);
    put(w + "asphalt.fatigue.A", l.asphalt.fatigue.A);
    put(w + "unbound.E0_Pa", l.unbound.E0_Pa);
    put(w + "unbound.stiffness_factor", l.unbound.stiffness_factor);
    put(w + "unbound.S_ref_Nmm", l.unbound.S_ref_Nmm);
    put(w + "unbound.load_exponent", l.unbound.load_exponent);
    put(w + "unbound.P_ref_N", l.unbound.P_ref_N);
    put(w + "unbound.min_factor", l.unbound.min_factor);
    put(w + "interface.kind", double(l.interface_below.kind));
    put(w + "interface.k", l.interface_below.k_Pa_per_m);
    for (std::size_t j = 0; j < l.interface_below.table.size(); ++j) {
      put(w + fmt::format("interface.table[{}].esal", j), l.interface_below.table[j].first);
      put(w + fmt::format("interface.table[{}].k", j), l.interface_below.table[j].second);
    }
  }
  put("traffic.hours.size", double(p.traffic.hours.size()));
  for (std::size_t h = 0; h < p.traffic.hours.size(); ++h) {
    put(fmt::format("traffic.hours[{}].repetitions", h), double(p.traffic.hours[h].repetitions));
    put(fmt::format("traffic.hours[{}].load", h), p.traffic.hours[h].wheel_load_N);
  }
  put("traffic.dual_spacing", p.traffic.dual_spacing_m);
  put("traffic.tyre_pressure", p.traffic.tyre_pressure_Pa);
  put("traffic.speed", p.traffic.speed_m_per_s);
  put("traffic.wander.size", double(p.traffic.wander.size()));
  for (std::size_t i = 0; i < p.traffic.wander.size(); ++i) {
    put(fmt::format("traffic.wander[{}].offset", i), p.traffic.wander[i].offset_m);
    put(fmt::format("traffic.wander[{}].share", i), p.traffic.wander[i].share);
  }
  const auto& t = p.temperature;
  put("temperature.kind", double(t.kind));
  put("temperature.constant_C", t.constant_C);
  put("temperature.mean_C", t.mean_C);
  put("temperature.amplitude_C", t.amplitude_C);
  put("temperature.peak_hour", t.peak_hour);
  put("temperature.damping_depth", t.damping_depth_m);
  put("temperature.table.hours", double(t.table.hours.size()));
  const auto& m = p.measurements;
  for (std::size_t i = 0; i < m.depths_m.size(); ++i) put(fmt::format("measurements.depths[{}]", i), m.depths_m[i]);
  for (std::size_t i = 0; i < m.loads_N.size(); ++i) put(fmt::format("measurements.loads[{}]", i), m.loads_N[i]);
  for (std::size_t i = 0; i < m.at_repetitions.size(); ++i)
    put(fmt::format("measurements.at_repetitions[{}]", i), m.at_repetitions[i]);
  for (std::size_t i = 0; i < m.stations.size(); ++i) f[fmt::format("measurements.stations[{}]", i)] = m.stations[i];
  put("measurements.x", m.x_m);
  put("measurements.y", m.y_m);
  put("measurements.anchor_depth", m.anchor_depth_m);
  put("measurements.speed", m.speed_m_per_s);
  put("measurements.record_every_hours", m.record_every_hours);
  const auto& s = p.settings;
  put("settings.increments_per_hour", s.increments_per_hour);
  put("settings.slipped_below", s.slipped_below_Pa_per_m);
  put("settings.full_bond", s.full_bond_Pa_per_m);
  put("settings.full_slip", s.full_slip_Pa_per_m);
  put("settings.max_damage", s.max_damage);
  put("settings.strain_floor", s.strain_floor_microstrain);
  for (std::size_t i = 0; i < p.input_files.size(); ++i) f[fmt::format("input_files[{}]", i)] = p.input_files[i].string();
  return f;
}

bool same_materials(const Project& a, const Project& b) {
  if (a.layers.size() != b.layers.size()) return false;
  for (std::size_t i = 0; i < a.layers.size(); ++i)
    if (!(a.layers[i].asphalt.master_curve == b.layers[i].asphalt.master_curve) ||
        !(a.layers[i].asphalt.fatigue == b.layers[i].asphalt.fatigue))
      return false;
  return true;
}

// The short project with plain SI numbers at the calibratable places, and the rows it measures.
nlohmann::json document() {
  auto d = io::read_json_file(kShort);
  d["layers"][1]["thickness"] = 0.084;
  d["layers"][1]["interface_below"] = {{"shear_spring", 1e11}};
  d["layers"][0]["interface_below"]["points"][1][1] = 1e9;
  d["layers"][2]["S_ref"] = 4e7;  // N·m, near the default 3500³ N·mm (smaller made the base absurdly stiff)
  d["layers"][3]["S_ref_Nmm"] = 4e10;
  d["layers"][3]["min_factor"] = 0.5;
  d["layers"][4]["E0"] = 7e7;
  d["layers"][4]["P_ref"] = 40000.0;
  d["traffic"]["dual_spacing"] = 0.305;
  d["traffic"]["tyre_pressure"] = 690000.0;
  d["traffic"]["speed"] = 2.1;
  d["traffic"]["wander"]["half_width"] = 0.05;
  d["traffic"]["phases"][2]["wheel_load"] = 100000.0;
  d["temperature"]["daily_cycle"]["damping_depth"] = 0.15;
  d["measurements"]["anchor_depth"] = 3.0;
  d["measurements"]["speed"] = 0.5;
  d["measurements"]["position"] = {{"x", 0.0}, {"y", 0.1}};
  d["simulation"] = {{"slipped_below", 1e10}, {"full_bond", 1e14}, {"full_slip", 1e9}, {"max_damage", 0.999},
                     {"strain_floor_microstrain", 1.0}};
  return d;
}

std::vector<DeflectionRow> rows_of(const nlohmann::json& d) {
  const HvsSimulation sim(parse_project(d, kShort.parent_path()));
  MemoryRecorder rec;
  sim.run({&rec});
  return deflection_rows(sim, rec.deflections, {}, true, sim.project().measurements.loads_N);
}

struct Case {
  std::string pointer;
  std::vector<double> values;  // the parser accepts some, refuses others: apply() must agree
  std::string changes;         // prefix of the fields that a change of this value may change
};

void check_against_parser(const nlohmann::json& d, const std::vector<Case>& cases) {
  const auto measured = rows_of(d);
  const auto dir = kShort.parent_path();
  const Project base = project_for_measurements(d, dir, measured);
  const auto base_fields = fields(base);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.pointer);
    const ProjectParameters parameters(d, base, parse_project(d, dir).measurements.depths_m, measured, {c.pointer});
    // The start value reproduces the base project exactly.
    const double start = d.at(nlohmann::json::json_pointer(c.pointer)).get<double>();
    EXPECT_EQ(fields(parameters.apply({start})), base_fields);
    int accepted = 0, refused = 0;
    auto values = c.values;
    values.push_back(std::nan(""));  // the parser refuses non-finite numbers everywhere
    values.push_back(INFINITY);
    for (double v : values) {
      SCOPED_TRACE(fmt::format("value {}", v));
      auto e = d;
      e[nlohmann::json::json_pointer(c.pointer)] = v;
      std::optional<Project> parsed;
      try {
        parsed = project_for_measurements(e, dir, measured);
      } catch (const InputError&) {
      }
      if (!parsed) {
        ++refused;
        EXPECT_THROW(parameters.apply({v}), InputError);
        continue;
      }
      ++accepted;
      std::optional<Project> typed;
      EXPECT_NO_THROW(typed = parameters.apply({v}));
      if (!typed) continue;
      const auto tf = fields(*typed);
      EXPECT_EQ(tf, fields(*parsed));
      EXPECT_TRUE(same_materials(*typed, *parsed));
      // Exactly the intended field(s) changed, and something did.
      int changed = 0;
      for (const auto& [name, value] : tf) {
        const auto it = base_fields.find(name);
        if (it != base_fields.end() && it->second == value) continue;
        ++changed;
        EXPECT_EQ(name.rfind(c.changes, 0), 0u) << name << " changed";
      }
      EXPECT_GT(changed, 0);
    }
    EXPECT_GT(accepted, 0);
    EXPECT_GE(refused, 2);
  }
}

TEST(CalibrationParameters, EveryPointerMatchesTheParser) {
  check_against_parser(
      document(),
      {{"/shift_factor", {2.5, 0.0, -1.0}, "shift_factor"},
       {"/layers/1/thickness", {0.09, 0.0}, "layers[1].thickness_m"},
       {"/layers/2/poisson", {0.4, 0.5, 0.6, 0.0}, "layers[2].poisson"},
       {"/layers/4/E0", {6.5e7, 1e14, -5.0}, "layers[4].unbound.E0_Pa"},
       {"/layers/2/stiffness_factor", {0.7, 0.0, -0.1}, "layers[2].unbound.stiffness_factor"},
       {"/layers/2/S_ref", {5e7, 0.0}, "layers[2].unbound.S_ref_Nmm"},
       {"/layers/3/S_ref_Nmm", {5e10, -1.0}, "layers[3].unbound.S_ref_Nmm"},
       {"/layers/4/P_ref", {45000.0, 0.0}, "layers[4].unbound.P_ref_N"},
       {"/layers/3/min_factor", {0.6, 1.0, 1.5, 0.0}, "layers[3].unbound.min_factor"},
       {"/layers/1/interface_below/shear_spring", {2e11, 0.0, -1.0}, "layers[1].interface.k"},
       {"/layers/0/interface_below/points/1/1", {2e9, 0.0}, "layers[0].interface.table[1].k"},
       {"/layers/0/interface_below/points/1/0", {1.5e6, 0.0, -1.0}, "layers[0].interface.table[1].esal"},
       {"/traffic/dual_spacing", {0.3, 0.0}, "traffic.dual_spacing"},
       {"/traffic/tyre_pressure", {700000.0, -1.0}, "traffic.tyre_pressure"},
       {"/traffic/speed", {2.5, 0.0}, "traffic.speed"},
       {"/traffic/wander/half_width", {0.06, 0.0, -0.01}, "traffic.wander["},
       {"/traffic/phases/0/repetitions", {200000.0, 100000.0, 150000.5, 0.0}, "traffic.hours"},
       {"/traffic/phases/1/repetitions_per_hour", {25000.0, 0.5}, "traffic.hours"},
       {"/traffic/phases/2/wheel_load", {90000.0, 0.0}, "traffic.hours["},
       {"/temperature/daily_cycle/mean_C", {25.0, 99.0, -99.0}, "temperature.mean_C"},
       {"/temperature/daily_cycle/amplitude_C", {5.0, -6.0, 90.0}, "temperature.amplitude_C"},
       {"/temperature/daily_cycle/peak_hour", {14.0}, "temperature.peak_hour"},
       {"/temperature/daily_cycle/damping_depth", {0.2, 0.0}, "temperature.damping_depth"},
       {"/measurements/anchor_depth", {2.5, 0.6, 0.0}, "measurements.anchor_depth"},
       {"/measurements/speed", {0.6, 0.0}, "measurements.speed"},
       {"/measurements/position/x", {0.05}, "measurements.x"},
       {"/measurements/position/y", {0.2}, "measurements.y"},
       {"/simulation/slipped_below", {2e10, 0.0}, "settings.slipped_below"},
       {"/simulation/full_bond", {1e13, 1e9, 1e8}, "settings.full_bond"},
       {"/simulation/full_slip", {1e8, 1e14, 1e15}, "settings.full_slip"},
       {"/simulation/max_damage", {0.99, 1.0}, "settings.max_damage"},
       {"/simulation/strain_floor_microstrain", {2.0, 0.0}, "settings.strain_floor"}});
}

TEST(CalibrationParameters, WanderTableAndConstantTemperatures) {
  auto d = document();
  d["traffic"]["wander"] = {{"offsets", {-0.05, 0.0, 0.05}}, {"shares", {0.25, 0.5, 0.25}}};
  d["temperature"] = 20.0;
  check_against_parser(d, {{"/traffic/wander/offsets/2", {0.04, -0.2}, "traffic.wander[2].offset"},
                           {"/traffic/wander/shares/1", {0.4, 0.0, -0.1}, "traffic.wander["},
                           {"/temperature", {25.0, 150.0, -300.0}, "temperature.constant_C"}});
  d["temperature"] = {{"constant_C", 20.0}};
  check_against_parser(d, {{"/temperature/constant_C", {-5.0, 101.0}, "temperature.constant_C"}});
}

TEST(CalibrationParameters, InlineMaterialValues) {
  auto d = document();
  d["layers"][0]["material"] = io::read_json_file(std::filesystem::path(IRME_SOURCE_DIR) / "data/materials/hvs-top-lift.json");
  d["layers"][0]["material"]["master_curve"]["temperature_scale"] = "R";  // A is converted on reading
  check_against_parser(d, {{"/layers/0/material/master_curve/delta", {2.0, 400.0}, "layers[0].asphalt"},
                           {"/layers/0/material/master_curve/A", {9.7}, "layers[0].asphalt"},
                           {"/layers/0/material/fatigue/A", {15.0, 0.0, -1.0}, "layers[0].asphalt"}});
}

TEST(CalibrationParameters, OtherValuesAreRefusedNamingWhatCanBeCalibrated) {
  const auto d = document();
  const auto measured = rows_of(d);
  const auto dir = kShort.parent_path();
  const Project base = project_for_measurements(d, dir, measured);
  for (const char* pointer : {"/measurements/depths/0", "/layers/0/material", "/traffic/phases/9/wheel_load",
                              "/layers/0/E0", "/bogus"}) {
    SCOPED_TRACE(pointer);
    try {
      const ProjectParameters p(d, base, {}, measured, {pointer});
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be calibrated; the values that can are: /shift_factor"), std::string::npos)
          << e.what();
    }
  }
  auto e = d;
  e["measurements"]["depths"][1] = 0.063;  // a number in the document, but replaced by the measured rows
  CalibrationOptions o;
  o.parameters = {"/measurements/depths/1"};
  try {
    calibrate(e, dir, measured, o);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& x) {
    EXPECT_EQ(std::string(x.what()).rfind("--parameter: \"/measurements/depths/1\" cannot be calibrated; the values", 0), 0u)
        << x.what();
  }
}

// Synthetic round trip through the shared fitting layer: deflections made with phi = 3 and a
// subgrade load exponent of -0.3 (plain parameter: its start is negative), noise free, fitted
// from phi = 1.5 and -0.2.
TEST(CalibrationParameters, TwoParameterRoundTripWithStatistics) {
  auto d = document();
  const auto measured = rows_of(d);
  ASSERT_EQ(d["shift_factor"], 3);
  d["shift_factor"] = 1.5;
  d["layers"][4]["load_exponent"] = -0.2;
  CalibrationOptions o;
  o.parameters = {"/shift_factor", "/layers/4/load_exponent"};
  const auto s = calibrate(d, kShort.parent_path(), measured, o);
  ASSERT_TRUE(s.usable) << s.message;
  EXPECT_EQ(s.termination, "CONVERGENCE");
  EXPECT_EQ(s.starts, 1);
  EXPECT_TRUE(s.parameters[0].log_transformed);
  EXPECT_FALSE(s.parameters[1].log_transformed);
  EXPECT_NEAR(s.parameters[0].value, 3.0, 3e-3);
  EXPECT_NEAR(s.parameters[1].value, -0.3, 1e-4);
  EXPECT_LT(s.rmse_log10, 1e-5);
  // The shared statistics: the same n, p, rmse and standard errors as the summary reports.
  const auto& st = s.statistics;
  EXPECT_EQ(st.n, s.n);
  EXPECT_EQ(s.n + s.skipped, measured.size());
  EXPECT_EQ(st.p, 2u);
  EXPECT_EQ(st.rmse, s.rmse_log10);
  ASSERT_TRUE(st.covariance_available);
  ASSERT_EQ(st.parameters.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(st.parameters[i].name, o.parameters[i]);
    EXPECT_EQ(st.parameters[i].standard_error, s.parameters[i].standard_error);
    EXPECT_GT(s.parameters[i].standard_error, 0.0);
    EXPECT_NEAR(std::sqrt(st.covariance[i][i]), s.parameters[i].standard_error, 1e-12 * s.parameters[i].standard_error);
  }
  // s = sqrt(SSR/(n - p)) and the rmse sqrt(SSR/n) of the same residuals.
  EXPECT_NEAR(st.residual_standard_error, st.rmse * std::sqrt(double(s.n) / double(s.n - 2)), 1e-15);
}

}  // namespace
}  // namespace irme::simulate
