// A project run from input to results in memory; see irme/simulate/run_project.hpp.
#include "irme/simulate/run_project.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "irme/io/json_output.hpp"
#include "irme/simulate/hvs_simulation.hpp"
#include "irme/simulate/outputs.hpp"

namespace irme::simulate {
namespace {

Table::Column numbers(std::string name) { return {std::move(name), false, {}, {}}; }
Table::Column text(std::string name) { return {std::move(name), true, {}, {}}; }

// The header of a CSV text's first line (the labels are column-safe: no quotes or commas).
std::vector<std::string> header_of(const std::string& csv) {
  std::vector<std::string> names;
  std::string line = csv.substr(0, csv.find('\n'));
  std::size_t start = 0;
  while (start <= line.size()) {
    const auto comma = line.find(',', start);
    names.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

nlohmann::json interface_json(const InterfaceSpec& i) {
  switch (i.kind) {
    case InterfaceKind::bonded: return "bonded";
    case InterfaceKind::frictionless: return "frictionless";
    case InterfaceKind::spring: return {{"shear_spring_MPa_per_mm", i.k_Pa_per_m * 1e-9}};
    case InterfaceKind::slip_table: {
      nlohmann::json pts = nlohmann::json::array();
      for (const auto& [esal, k] : i.table) pts.push_back({esal, k * 1e-9});
      return {{"slip_table_esal_MPa_per_mm", pts}};
    }
  }
  return nullptr;
}

}  // namespace

std::size_t Table::rows() const {
  if (columns.empty()) return 0;
  return columns.front().is_text ? columns.front().text.size() : columns.front().numbers.size();
}

const Table::Column& Table::column(const std::string& name) const {
  for (const auto& c : columns)
    if (c.name == name) return c;
  throw std::out_of_range("no column '" + name + "'");
}

Table history_table(const Project& p, const std::vector<HourRecord>& hours) {
  const auto& L = p.layers;
  const std::size_t W = p.traffic.wander.size();
  // The names come from history.csv's own header so that the two cannot drift apart; the
  // values are filled in the same order as history_csv() writes them.
  const auto names = header_of(history_csv(p, {}));
  Table t;
  for (const auto& n : names) t.columns.push_back(n.rfind("driving_layer_", 0) == 0 ? text(n) : numbers(n));
  for (const auto& h : hours) {
    const auto& c = h.conditions;
    std::size_t k = 0;
    auto put = [&](double v) { t.columns.at(k++).numbers.push_back(v); };
    put(double(h.hour));
    put(h.repetitions);
    put(h.cumulative_repetitions);
    put(h.esal);
    put(h.cumulative_esal);
    put(h.wheel_load_N * 1e-3);
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) put(c.temperature_C[i]);
    for (std::size_t i = 0; i < L.size(); ++i) put(c.modulus_MPa[i]);
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) put(c.intact_MPa[i]);
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) put(h.damage[i]);
    for (std::size_t i = 0; i + 1 < L.size(); ++i) put(c.k_Pa_per_m[i] * 1e-9);
    for (std::size_t i = 0; i + 1 < L.size(); ++i) put(c.bond_degree[i]);
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt)
        for (std::size_t w = 0; w < W; ++w) put(h.strain_microstrain[i][w]);
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt)
        t.columns.at(k++).text.push_back(column_label(L[static_cast<std::size_t>(h.driving_layer[i])].name));
    if (k != t.columns.size()) throw std::logic_error("history_table: columns out of step with history_csv");
  }
  return t;
}

Table deflections_table(const std::vector<DeflectionRow>& rows) {
  Table t;
  t.columns = {numbers("repetitions"), numbers("load_kN"), text("station"), numbers("depth_m"), numbers("deflection_m")};
  for (const auto& r : rows) {
    t.columns[0].numbers.push_back(r.repetitions);
    t.columns[1].numbers.push_back(r.load_N * 1e-3);
    t.columns[2].text.push_back(r.station);
    t.columns[3].numbers.push_back(r.depth_m);
    t.columns[4].numbers.push_back(r.deflection_m);
  }
  return t;
}

nlohmann::ordered_json project_inputs_json(const Project& p) {
  nlohmann::ordered_json structure = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    const auto& l = p.layers[i];
    nlohmann::ordered_json j;
    j["name"] = l.name;
    j["type"] = l.kind == LayerKind::asphalt ? "asphalt" : "unbound";
    j["thickness_mm"] = std::isfinite(l.thickness_m) ? nlohmann::ordered_json(l.thickness_m * 1e3) : nullptr;
    j["poisson"] = l.poisson;
    if (l.kind == LayerKind::asphalt) {
      j["material"] = l.asphalt.source == "inline" ? l.asphalt.source
                                                   : std::filesystem::path(l.asphalt.source).lexically_normal().generic_string();
    } else {
      j["E0_MPa"] = l.unbound.E0_Pa * 1e-6;
      j["stiffness_factor"] = l.unbound.stiffness_factor;
      j["load_exponent"] = l.unbound.load_exponent;
    }
    if (i + 1 < p.layers.size()) j["interface_below"] = interface_json(l.interface_below);
    structure.push_back(j);
  }
  nlohmann::ordered_json traffic;
  double reps = 0.0;
  std::map<double, double> by_load;
  for (const auto& h : p.traffic.hours) {
    reps += double(h.repetitions);
    if (h.repetitions > 0) by_load[h.wheel_load_N * 1e-3] += double(h.repetitions);
  }
  traffic["hours"] = p.traffic.hours.size();
  traffic["repetitions"] = reps;
  nlohmann::ordered_json loads = nlohmann::ordered_json::array();
  for (const auto& [kN, n] : by_load) loads.push_back({{"wheel_load_kN", kN}, {"repetitions", n}});
  traffic["loads"] = loads;
  traffic["dual_spacing_mm"] = p.traffic.dual_spacing_m * 1e3;
  traffic["tyre_pressure_kPa"] = p.traffic.tyre_pressure_Pa * 1e-3;
  traffic["speed_km_per_h"] = p.traffic.speed_m_per_s * 3.6;
  traffic["wander_positions"] = p.traffic.wander.size();
  nlohmann::ordered_json climate;
  const auto& t = p.temperature;
  switch (t.kind) {
    case TemperatureSpec::Kind::constant:
      climate["temperature"] = "constant";
      climate["temperature_C"] = t.constant_C;
      break;
    case TemperatureSpec::Kind::daily_cycle:
      climate["temperature"] = "daily cycle";
      climate["mean_C"] = t.mean_C;
      climate["amplitude_C"] = t.amplitude_C;
      climate["peak_hour"] = t.peak_hour;
      climate["damping_depth_m"] = t.damping_depth_m;
      break;
    case TemperatureSpec::Kind::table:
      climate["temperature"] = "table";
      climate["file"] = t.table.source;
      climate["hours"] = t.table.hours.size();
      break;
  }
  nlohmann::ordered_json j;
  j["project"] = p.name;
  j["shift_factor"] = p.shift_factor;
  j["structure"] = structure;
  j["traffic"] = traffic;
  j["climate"] = climate;
  return j;
}

ProjectRun run_project(const nlohmann::json& document, const std::filesystem::path& directory,
                       const ProjectRunOptions& options) {
  const Project project = parse_project(document, directory);
  const HvsSimulation sim(project);
  MemoryRecorder rec;
  RunOptions ro;
  ro.progress = options.progress;
  const auto summary = sim.run({&rec}, ro);
  ProjectRun run;
  run.usable = summary.usable;
  run.message = summary.message.empty() ? "completed" : summary.message;
  run.hours_done = summary.hours_done;
  run.files = simulation_outputs(sim, summary, rec, summary.timings.total_s);
  for (const auto& f : run.files)
    if (f.name == "summary.json") run.summary = nlohmann::json::parse(f.content);
  run.history = history_table(project, rec.hours);
  run.deflections = deflections_table(deflection_rows(sim, rec.deflections, {}, true, project.measurements.loads_N));
  run.inputs = project_inputs_json(project);
  return run;
}

CalibrationRun calibrate_project(const nlohmann::json& document, const std::filesystem::path& directory,
                                 const std::vector<DeflectionRow>& measured, const CalibrationOptions& options) {
  const Project p = parse_project(document, directory);  // validates first, as the CLI does
  CalibrationRun run;
  run.summary = calibrate(document, directory, measured, options);
  run.json = calibration_json(run.summary);
  run.calculated = deflections_table(run.summary.calculated);
  run.curves = deflections_table(run.summary.curves);
  run.inputs = project_inputs_json(p);
  run.files.push_back({"calibration.json", io::json_text(run.json)});
  run.files.push_back({"deflections.csv", deflections_csv(run.summary.calculated)});
  run.files.push_back({"calibration.svg", deflection_plot(p, run.summary.curves, measured)});
  return run;
}

}  // namespace irme::simulate
