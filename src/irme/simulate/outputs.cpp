#include "irme/simulate/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_output.hpp"
#include "irme/report/svg_plot.hpp"
#include "irme/simulate/interface_slip.hpp"

namespace irme::simulate {
namespace {

using io::format_number;

std::string interface_label(const Project& p, std::size_t i) {
  return column_label(p.layers[i].name) + "__" + column_label(p.layers[i + 1].name);
}

std::string fmt_kN(double N) { return format_number(N * 1e-3); }

std::string fmt_reps(double r) {
  if (r == std::floor(r) && std::fabs(r) < 9e15) return std::to_string(static_cast<long long>(r));
  return format_number(r);
}

}  // namespace

std::string column_label(const std::string& name) { return io::column_label(name); }

std::string history_csv(const Project& p, const std::vector<HourRecord>& hours) {
  const auto& L = p.layers;
  std::vector<std::string> head = {"hour", "repetitions", "cumulative_repetitions", "esal", "cumulative_esal", "wheel_load_kN"};
  for (const auto& l : L)
    if (l.kind == LayerKind::asphalt) head.push_back("T_" + column_label(l.name) + "_C");
  for (const auto& l : L) head.push_back("E_" + column_label(l.name) + "_MPa");
  for (const auto& l : L)
    if (l.kind == LayerKind::asphalt) head.push_back("Ei_" + column_label(l.name) + "_MPa");
  for (const auto& l : L)
    if (l.kind == LayerKind::asphalt) head.push_back("damage_" + column_label(l.name));
  for (std::size_t i = 0; i + 1 < L.size(); ++i) head.push_back("k_" + interface_label(p, i) + "_MPa_per_mm");
  for (std::size_t i = 0; i + 1 < L.size(); ++i) head.push_back("bond_" + interface_label(p, i));
  const std::size_t W = p.traffic.wander.size();
  for (const auto& l : L)
    if (l.kind == LayerKind::asphalt)
      for (std::size_t w = 0; w < W; ++w) head.push_back("strain_" + column_label(l.name) + "_w" + std::to_string(w + 1) + "_microstrain");
  for (const auto& l : L)
    if (l.kind == LayerKind::asphalt) head.push_back("driving_layer_" + column_label(l.name));
  std::string out = io::csv_line(head);
  std::vector<std::string> row;
  for (const auto& h : hours) {
    row.clear();
    const auto& c = h.conditions;
    row.push_back(std::to_string(h.hour));
    row.push_back(fmt_reps(h.repetitions));
    row.push_back(fmt_reps(h.cumulative_repetitions));
    row.push_back(format_number(h.esal));
    row.push_back(format_number(h.cumulative_esal));
    row.push_back(fmt_kN(h.wheel_load_N));
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) row.push_back(format_number(c.temperature_C[i]));
    for (std::size_t i = 0; i < L.size(); ++i) row.push_back(format_number(c.modulus_MPa[i]));
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) row.push_back(format_number(c.intact_MPa[i]));
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) row.push_back(format_number(h.damage[i]));
    // A bonded interface has k = +inf: an empty cell, so that no file holds a non-finite number.
    for (std::size_t i = 0; i + 1 < L.size(); ++i)
      row.push_back(std::isinf(c.k_Pa_per_m[i]) ? std::string() : format_number(c.k_Pa_per_m[i] * 1e-9));
    for (std::size_t i = 0; i + 1 < L.size(); ++i) row.push_back(format_number(c.bond_degree[i]));
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt)
        for (std::size_t w = 0; w < W; ++w) row.push_back(format_number(h.strain_microstrain[i][w]));
    for (std::size_t i = 0; i < L.size(); ++i)
      if (L[i].kind == LayerKind::asphalt) row.push_back(column_label(L[static_cast<std::size_t>(h.driving_layer[i])].name));
    out += io::csv_line(row);
  }
  return out;
}

std::string deflections_csv(const std::vector<DeflectionRow>& rows) {
  std::string out = "repetitions,load_kN,station,depth_m,deflection_m\n";
  for (const auto& r : rows)
    out += io::csv_line({fmt_reps(r.repetitions), fmt_kN(r.load_N), r.station, format_number(r.depth_m), format_number(r.deflection_m)});
  return out;
}

std::vector<DeflectionRow> read_deflections_csv(const std::filesystem::path& path, std::vector<std::string>* locations) {
  return read_deflections(io::read_csv(path), locations);
}

std::vector<DeflectionRow> read_deflections(const io::CsvTable& t, std::vector<std::string>* locations) {
  const auto cr = t.require_column("repetitions"), cl = t.require_column("load_kN"), cs = t.require_column("station"),
             cd = t.require_column("depth_m"), cv = t.require_column("deflection_m");
  std::vector<DeflectionRow> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    DeflectionRow d;
    d.repetitions = t.number(r, cr);
    d.load_N = t.number(r, cl) * 1e3;
    d.station = t.cell(r, cs);
    d.depth_m = t.number(r, cd);
    d.deflection_m = t.number(r, cv);
    if (locations) locations->push_back(t.where(r));
    if (d.repetitions < 0.0) throw InputError(t.where(r), "column 'repetitions': must be >= 0, got " + t.cell(r, cr));
    if (!(d.load_N > 0.0)) throw InputError(t.where(r), "column 'load_kN': must be > 0, got " + t.cell(r, cl));
    if (d.depth_m < 0.0) throw InputError(t.where(r), "column 'depth_m': must be >= 0, got " + t.cell(r, cd));
    if (d.deflection_m > 0.0 && !(d.deflection_m >= kMinMeasuredDeflection_m && d.deflection_m <= kMaxMeasuredDeflection_m))
      throw InputError(t.where(r), fmt::format("column 'deflection_m': a deflection must lie between {:g} and {:g} m (a larger or "
                                               "smaller one is a typo, not a reading), got {}",
                                               kMinMeasuredDeflection_m, kMaxMeasuredDeflection_m, t.cell(r, cv)));
    rows.push_back(std::move(d));
  }
  if (rows.empty()) throw InputError(t.source, "no deflection rows");
  return rows;
}

std::vector<SlipEvent> slip_events(const Project& p, const std::vector<HourRecord>& hours) {
  std::vector<SlipEvent> out;
  for (std::size_t i = 0; i + 1 < p.layers.size(); ++i) {
    for (const auto& h : hours) {
      if (h.conditions.k_Pa_per_m[i] < p.settings.slipped_below_Pa_per_m) {
        out.push_back({i, h.hour, h.cumulative_repetitions - h.repetitions, h.cumulative_esal - h.esal});
        break;
      }
    }
  }
  return out;
}

nlohmann::json summary_json(const HvsSimulation& sim, const SimulationSummary& s, const std::vector<HourRecord>& hours,
                            const std::vector<DeflectionRow>& rows, double seconds) {
  const auto& p = sim.project();
  nlohmann::json j;
  j["project"] = p.name;
  j["usable"] = s.usable;
  j["message"] = s.message.empty() ? "completed" : s.message;
  j["hours"] = s.hours_done;
  j["repetitions"] = s.final_state.repetitions;
  j["esal"] = s.final_state.esal;
  j["shift_factor"] = p.shift_factor;
  j["increments_per_hour"] = p.settings.increments_per_hour;
  // Final values are the state at the end of the last hour done (its final damage, the
  // temperatures at its end, its wheel load), not the conditions at its start.
  std::optional<Conditions> final_conditions;
  if (!hours.empty())
    final_conditions = sim.conditions(s.final_state, double(hours.back().hour + 1), hours.back().wheel_load_N,
                                      p.traffic.speed_m_per_s);
  nlohmann::json layers = nlohmann::json::array();
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    nlohmann::json l;
    l["name"] = p.layers[i].name;
    l["type"] = p.layers[i].kind == LayerKind::asphalt ? "asphalt" : "unbound";
    if (!hours.empty()) {
      l["initial_modulus_MPa"] = hours.front().conditions.modulus_MPa[i];
      l["final_modulus_MPa"] = final_conditions->modulus_MPa[i];
    }
    if (p.layers[i].kind == LayerKind::asphalt) l["final_damage"] = s.final_state.damage[i];
    layers.push_back(l);
  }
  j["layers"] = layers;
  nlohmann::json slips = nlohmann::json::array();
  for (const auto& e : slip_events(p, hours))
    slips.push_back({{"interface", p.layers[e.interface].name + " / " + p.layers[e.interface + 1].name},
                     {"hour", e.hour},
                     {"repetitions", e.repetitions},
                     {"esal", e.esal}});
  j["slipped"] = slips;
  // First and last deflections per load and depth (first station).
  nlohmann::json defl = nlohmann::json::array();
  if (!rows.empty()) {
    const std::string st = rows.front().station;
    std::map<std::pair<double, double>, std::pair<const DeflectionRow*, const DeflectionRow*>> ends;
    for (const auto& r : rows) {
      if (r.station != st) continue;
      auto& e = ends[{r.load_N, r.depth_m}];
      if (!e.first || r.repetitions < e.first->repetitions) e.first = &r;
      if (!e.second || r.repetitions >= e.second->repetitions) e.second = &r;
    }
    for (const auto& [key, e] : ends)
      defl.push_back({{"load_kN", key.first * 1e-3},
                      {"depth_m", key.second},
                      {"initial_m", e.first->deflection_m},
                      {"final_m", e.second->deflection_m},
                      {"ratio", e.second->deflection_m / e.first->deflection_m}});
  }
  j["deflections"] = defl;
  j["seconds"] = seconds;
  j["timings"] = {{"simulation_s", s.timings.total_s},
                  {"traffic_response_s", s.timings.traffic_response_s},
                  {"traffic_solves", s.timings.traffic_solves},
                  {"measurement_response_s", s.timings.measurement_response_s},
                  {"measurement_solves", s.timings.measurement_solves}};
  j["seconds_per_hour"] = s.hours_done > 0 ? seconds / double(s.hours_done) : 0.0;
  return j;
}

std::string deflection_plot(const Project& p, const std::vector<DeflectionRow>& calc, const std::vector<DeflectionRow>& meas) {
  // One panel per (station, load); one colour per depth: calculated line, measured markers.
  std::vector<std::pair<std::string, double>> keys;
  auto add_key = [&](const DeflectionRow& r) {
    std::pair<std::string, double> k{r.station, r.load_N};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  };
  for (const auto& r : meas) add_key(r);
  if (meas.empty())
    for (const auto& r : calc) add_key(r);
  // Calculated values are the same at every station (one MDD position): a panel whose station
  // has no calculated rows of its own shows those of the first calculated station.
  auto calc_station_for = [&](const std::string& st) {
    for (const auto& r : calc)
      if (r.station == st) return st;
    return calc.empty() ? st : calc.front().station;
  };
  std::vector<double> depths;
  for (const auto* v : {&calc, &meas})
    for (const auto& r : *v)
      if (std::find(depths.begin(), depths.end(), r.depth_m) == depths.end()) depths.push_back(r.depth_m);
  std::sort(depths.begin(), depths.end());
  std::vector<report::Plot> panels;
  for (const auto& [st, P] : keys) {
    report::Plot plot;
    plot.title = std::string(st.find(',') == std::string::npos ? "MDD station " : "MDD stations ") + st + ", " + fmt_kN(P) + " kN";
    plot.x_label = "repetitions";
    plot.y_label = "deflection (micrometres)";
    const std::string calc_st = calc_station_for(st);
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const std::string dl = format_number(depths[d] * 1e3);
      report::Series c{"C" + dl, {}, {}, report::SeriesStyle::line, static_cast<int>(d)};
      report::Series m{"M" + dl, {}, {}, report::SeriesStyle::markers, static_cast<int>(d)};
      for (const auto& r : calc)
        if (r.station == calc_st && r.load_N == P && r.depth_m == depths[d]) {
          c.x.push_back(r.repetitions);
          c.y.push_back(r.deflection_m * 1e6);
        }
      for (const auto& r : meas)
        if (r.station == st && r.load_N == P && r.depth_m == depths[d]) {
          m.x.push_back(r.repetitions);
          m.y.push_back(r.deflection_m * 1e6);
        }
      if (!c.x.empty()) plot.series.push_back(std::move(c));
      if (!m.x.empty()) plot.series.push_back(std::move(m));
    }
    panels.push_back(std::move(plot));
  }
  std::string title = "MDD deflections (C = calculated, M = measured, depth in mm)";
  if (!p.name.empty() && p.name.size() <= 40) title = p.name + ": " + title;
  return report::render_svg_panels(panels, panels.size() > 1 ? 2 : 1, title);
}

std::string moduli_plot(const Project& p, const std::vector<DeflectionRecord>& records) {
  report::Plot plot;
  const double P = p.measurements.loads_N.front();
  plot.title = "Layer moduli at " + fmt_kN(P) + " kN and " + format_number(p.measurements.speed_m_per_s * 3.6) + " km/h";
  plot.x_label = "repetitions";
  plot.y_label = "modulus (MPa)";
  plot.log_y = true;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    report::Series s{p.layers[i].name, {}, {}, report::SeriesStyle::line, static_cast<int>(i)};
    for (const auto& r : records)
      if (r.load_N == P) {
        s.x.push_back(r.repetitions);
        s.y.push_back(r.modulus_MPa[i]);
      }
    plot.series.push_back(std::move(s));
  }
  return report::render_svg(plot);
}

std::string damage_plot(const Project& p, const std::vector<HourRecord>& hours) {
  report::Plot plot;
  plot.title = "Asphalt damage and interface bond";
  plot.x_label = "repetitions";
  plot.y_label = "damage / bond degree";
  plot.y_min = 0.0;
  plot.y_max = 1.0;
  int color = 0;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    if (p.layers[i].kind != LayerKind::asphalt) continue;
    report::Series s{"damage " + p.layers[i].name, {}, {}, report::SeriesStyle::line, color++};
    s.x.push_back(0.0);
    s.y.push_back(0.0);
    for (const auto& h : hours) {
      s.x.push_back(h.cumulative_repetitions);
      s.y.push_back(h.damage[i]);
    }
    plot.series.push_back(std::move(s));
  }
  for (std::size_t i = 0; i + 1 < p.layers.size(); ++i) {
    if (p.layers[i].interface_below.kind != InterfaceKind::slip_table && p.layers[i].interface_below.kind != InterfaceKind::spring)
      continue;
    report::Series s{"bond " + p.layers[i].name + "/" + p.layers[i + 1].name, {}, {}, report::SeriesStyle::dashed_line, color++};
    for (const auto& h : hours) {
      s.x.push_back(h.cumulative_repetitions - h.repetitions);
      s.y.push_back(h.conditions.bond_degree[i]);
    }
    plot.series.push_back(std::move(s));
  }
  return report::render_svg(plot);
}

std::vector<io::OutputFile> simulation_outputs(const HvsSimulation& sim, const SimulationSummary& s, const MemoryRecorder& rec,
                                               double seconds) {
  const auto& p = sim.project();
  const auto rows = deflection_rows(sim, rec.deflections, {}, true, p.measurements.loads_N);
  std::vector<io::OutputFile> files;
  files.push_back({"history.csv", history_csv(p, rec.hours)});
  files.push_back({"deflections.csv", deflections_csv(rows)});
  files.push_back({"summary.json", io::json_text(summary_json(sim, s, rec.hours, rows, seconds))});
  std::vector<DeflectionRow> first_station;  // every station has the same calculated values
  std::string all;
  for (const auto& st : p.measurements.stations) all += (all.empty() ? "" : ", ") + st;
  for (const auto& r : rows)
    if (r.station == p.measurements.stations.front()) {
      first_station.push_back(r);
      first_station.back().station = all;
    }
  files.push_back({"deflections.svg", deflection_plot(p, first_station)});
  files.push_back({"moduli.svg", moduli_plot(p, rec.deflections)});
  files.push_back({"damage.svg", damage_plot(p, rec.hours)});
  return files;
}

}  // namespace irme::simulate
