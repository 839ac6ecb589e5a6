// The files `irme design` writes (docs/design-project.md "Outputs").
#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "irme/design/design.hpp"
#include "irme/io/csv.hpp"
#include "irme/io/json_output.hpp"
#include "irme/report/svg_plot.hpp"
#include "irme/simulate/outputs.hpp"

namespace irme::design {
namespace {

using io::format_number;
using simulate::column_label;

bool is_asphalt(const DesignLayer& l) { return l.spec.kind == simulate::LayerKind::asphalt; }
bool ruts(const DesignLayer& l) { return is_asphalt(l) ? l.asphalt_rutting.has_value() : l.unbound_rutting.has_value(); }

std::string num(double v) { return std::isfinite(v) ? format_number(v) : std::string(); }


std::string distress_csv(const DesignProject& p, const DesignResult& r) {
  std::vector<std::string> head = {"increment", "date", "age_years", "cumulative_trucks", "cumulative_esal", "pwc_percent", "rut_total_mm"};
  for (const auto& l : p.layers)
    if (is_asphalt(l)) head.push_back("damage_" + column_label(l.spec.name));
  for (const auto& l : p.layers)
    if (ruts(l)) head.push_back("rut_" + column_label(l.spec.name) + "_mm");
  for (const auto& l : p.layers) {
    head.push_back("E_min_" + column_label(l.spec.name) + "_MPa");
    head.push_back("E_max_" + column_label(l.spec.name) + "_MPa");
  }
  for (const auto& l : p.layers)
    if (is_asphalt(l)) head.push_back("aging_factor_" + column_label(l.spec.name));
  std::string out = io::csv_line(head);
  std::vector<std::string> row;
  for (const auto& x : r.increments) {
    row = {std::to_string(x.increment), format_date(x.date), num(x.age_years), num(x.cumulative_trucks), num(x.cumulative_esal),
           num(x.pwc_percent), num(x.rut_total_m * 1e3)};
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (is_asphalt(p.layers[i])) row.push_back(num(x.damage[i]));
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (ruts(p.layers[i])) row.push_back(num(x.rut_m[i] * 1e3));
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
      row.push_back(num(x.E_min_MPa[i]));
      row.push_back(num(x.E_max_MPa[i]));
    }
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (is_asphalt(p.layers[i])) row.push_back(num(x.aging_factor[i]));
    out += io::csv_line(row);
  }
  return out;
}

std::string periods_csv(const DesignProject& p, const DesignResult& r) {
  std::vector<std::string> head = {"increment", "period", "start_hour", "hours", "trucks"};
  for (const auto& l : p.layers)
    if (is_asphalt(l)) head.push_back("T_" + column_label(l.spec.name) + "_C");
  for (const auto& l : p.layers) head.push_back("E_" + column_label(l.spec.name) + "_MPa");
  for (const auto& l : p.layers)
    if (is_asphalt(l) || l.unbound_rutting)
      for (const auto& g : p.traffic.groups)
        head.push_back("strain_" + column_label(l.spec.name) + "_" + column_label(g.name) + "_microstrain");
  for (const auto& l : p.layers)
    if (is_asphalt(l)) head.push_back("d_damage_" + column_label(l.spec.name));
  for (const auto& l : p.layers)
    if (ruts(l)) head.push_back("d_rut_" + column_label(l.spec.name) + "_mm");
  std::string out = io::csv_line(head);
  std::vector<std::string> row;
  for (const auto& x : r.periods) {
    const auto& q = p.time.periods[x.period - 1];
    row = {std::to_string(x.increment), std::to_string(x.period), std::to_string(q.start_hour), std::to_string(q.hours), num(x.trucks)};
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (is_asphalt(p.layers[i])) row.push_back(num(x.temperature_C[i]));
    for (std::size_t i = 0; i < p.layers.size(); ++i) row.push_back(num(x.modulus_MPa[i]));
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (is_asphalt(p.layers[i]) || p.layers[i].unbound_rutting)
        for (std::size_t g = 0; g < p.traffic.groups.size(); ++g) row.push_back(num(x.critical_microstrain[i][g]));
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (is_asphalt(p.layers[i])) row.push_back(num(x.damage_increment[i]));
    for (std::size_t i = 0; i < p.layers.size(); ++i)
      if (ruts(p.layers[i])) row.push_back(num(x.rut_increment_m[i] * 1e3));
    out += io::csv_line(row);
  }
  return out;
}

json summary(const DesignProject& p, const DesignResult& r) {
  json s;
  s["name"] = p.name;
  s["usable"] = r.usable;
  s["message"] = r.message;
  json in;
  in["start_date"] = format_date(p.time.start);
  in["design_life_years"] = p.time.design_life_years;
  in["increment_days"] = p.time.increment_days;
  in["increments"] = p.increments();
  in["periods"] = json::array();
  for (const auto& q : p.time.periods) in["periods"].push_back({{"start_hour", q.start_hour}, {"hours", q.hours}});
  in["shift_factor"] = p.shift_factor;
  in["aging"] = p.aging.model == materials::AgingModelKind::none ? "none" : "mepdg_global";
  in["cracking"] = {{"omega50", p.cracking.omega50}, {"b", p.cracking.b}};
  in["limits"] = {{"pwc_percent", p.limits.pwc_percent}, {"rut_mm", p.limits.rut_m * 1e3}};
  in["exact"] = p.numerics.exact;
  in["reference_loads"] = p.numerics.reference_loads == 0 ? json("auto") : json(p.numerics.reference_loads);
  in["layers"] = json::array();
  for (const auto& l : p.layers) {
    json L = {{"name", l.spec.name}, {"type", is_asphalt(l) ? "asphalt" : "unbound"}};
    L["thickness_m"] = std::isfinite(l.spec.thickness_m) ? json(l.spec.thickness_m) : json(nullptr);
    if (is_asphalt(l)) L["modulus_factor"] = l.modulus_factor;
    else L["E0_MPa"] = l.spec.unbound.E0_Pa * 1e-6;
    L["ruts"] = ruts(l);
    in["layers"].push_back(L);
  }
  in["traffic"] = {{"first_year_daily_trucks", p.traffic.first_year_daily_trucks ? json(*p.traffic.first_year_daily_trucks) : json(nullptr)},
                   {"traffic_index", p.traffic.traffic_index ? json(*p.traffic.traffic_index) : json(nullptr)},
                   {"growth_rate", p.traffic.growth_rate},
                   {"esal_per_truck", p.traffic.esal_per_truck()},
                   {"groups", p.traffic.groups.size()}};
  s["inputs"] = in;
  json fin;
  if (!r.increments.empty()) {
    const auto& x = r.increments.back();
    fin["increment"] = x.increment;
    fin["date"] = format_date(x.date);
    fin["age_years"] = x.age_years;
    fin["cumulative_trucks"] = x.cumulative_trucks;
    fin["cumulative_esal"] = x.cumulative_esal;
    fin["traffic_index"] = traffic::traffic_index_from_esal(x.cumulative_esal);
    fin["pwc_percent"] = x.pwc_percent;
    fin["rut_total_mm"] = x.rut_total_m * 1e3;
    json layers = json::object();
    for (std::size_t i = 0; i < p.layers.size(); ++i) {
      json L;
      if (is_asphalt(p.layers[i])) {
        L["damage"] = x.damage[i];
        L["aging_factor"] = x.aging_factor[i];
      }
      if (ruts(p.layers[i])) L["rut_mm"] = x.rut_m[i] * 1e3;
      layers[p.layers[i].spec.name] = L;
    }
    fin["layers"] = layers;
  }
  s["final"] = fin;
  json f = json::object();
  for (const auto& x : r.failures) {
    json e;
    e["limit"] = x.criterion == "rutting" ? json(x.limit * 1e3) : json(x.limit);
    e["limit_unit"] = x.criterion == "rutting" ? "mm" : "percent";
    e["age_years"] = x.age_years ? json(*x.age_years) : json(nullptr);
    f[x.criterion] = e;
  }
  s["failure"] = f;
  s["warnings"] = r.warnings;
  s["solves"] = r.solves;
  s["reference_loads"] = r.reference_loads;
  s["seconds"] = r.seconds;
  return s;
}

std::vector<double> ages(const DesignResult& r) {
  std::vector<double> a;
  for (const auto& x : r.increments) a.push_back(x.age_years);
  return a;
}

std::string distress_plot(const DesignProject& p, const DesignResult& r) {
  const auto t = ages(r);
  const double life = p.time.design_life_years;
  report::Plot crack, rut;
  crack.title = "Cracking (top asphalt layer)";
  crack.x_label = "age (years)";
  crack.y_label = "wheelpath cracked (%)";
  crack.x_min = 0.0;
  crack.x_max = life;
  crack.y_min = 0.0;
  std::vector<double> pwc, rt;
  for (const auto& x : r.increments) {
    pwc.push_back(x.pwc_percent);
    rt.push_back(x.rut_total_m * 1e3);
  }
  crack.series.emplace_back("PWC", t, pwc, report::SeriesStyle::line);
  crack.series.emplace_back(fmt::format("limit {} %", format_number(p.limits.pwc_percent)), std::vector<double>{0.0, life},
                            std::vector<double>{p.limits.pwc_percent, p.limits.pwc_percent}, report::SeriesStyle::dashed_line);
  rut.title = "Rutting (sum of the layers)";
  rut.x_label = "age (years)";
  rut.y_label = "rut depth (mm)";
  rut.x_min = 0.0;
  rut.x_max = life;
  rut.y_min = 0.0;
  rut.series.emplace_back("total", t, rt, report::SeriesStyle::line);
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    if (!ruts(p.layers[i])) continue;
    std::vector<double> y;
    for (const auto& x : r.increments) y.push_back(x.rut_m[i] * 1e3);
    rut.series.emplace_back(p.layers[i].spec.name, t, y, report::SeriesStyle::line);
  }
  rut.series.emplace_back(fmt::format("limit {} mm", format_number(p.limits.rut_m * 1e3)), std::vector<double>{0.0, life},
                          std::vector<double>{p.limits.rut_m * 1e3, p.limits.rut_m * 1e3}, report::SeriesStyle::dashed_line);
  return report::render_svg_panels({crack, rut}, 2, p.name.empty() ? "Distress" : p.name);
}

std::string moduli_plot(const DesignProject& p, const DesignResult& r) {
  const auto t = ages(r);
  report::Plot m;
  m.title = "Layer moduli: minimum and maximum over each increment's periods";
  m.x_label = "age (years)";
  m.y_label = "modulus (MPa)";
  m.log_y = true;
  m.x_min = 0.0;
  m.x_max = p.time.design_life_years;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    std::vector<double> lo, hi;
    for (const auto& x : r.increments) {
      lo.push_back(x.E_min_MPa[i]);
      hi.push_back(x.E_max_MPa[i]);
    }
    m.series.emplace_back(p.layers[i].spec.name + " max", t, hi, report::SeriesStyle::line, int(i));
    m.series.emplace_back(p.layers[i].spec.name + " min", t, lo, report::SeriesStyle::dashed_line, int(i));
  }
  m.width_px = 760;
  m.height_px = 480;
  return report::render_svg(m);
}

std::string damage_plot(const DesignProject& p, const DesignResult& r) {
  const auto t = ages(r);
  report::Plot d;
  d.title = "Fatigue damage of the asphalt layers";
  d.x_label = "age (years)";
  d.y_label = "damage ω";
  d.x_min = 0.0;
  d.x_max = p.time.design_life_years;
  d.y_min = 0.0;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    if (!is_asphalt(p.layers[i])) continue;
    std::vector<double> y;
    for (const auto& x : r.increments) y.push_back(x.damage[i]);
    d.series.emplace_back(p.layers[i].spec.name, t, y, report::SeriesStyle::line);
  }
  return report::render_svg(d);
}

// Period temperatures of the asphalt layers over the first year (one series per layer and period).
std::string temperature_plot(const DesignProject& p, const DesignResult& r) {
  report::Plot T;
  T.title = "Period temperatures at one third of each asphalt layer, first year";
  T.x_label = "days since opening (representative day of each increment)";
  T.y_label = "temperature (°C)";
  const std::size_t per_year = static_cast<std::size_t>(std::ceil(365.0 / p.time.increment_days));
  int color = 0;
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    if (!is_asphalt(p.layers[i])) continue;
    for (std::size_t q = 0; q < p.time.periods.size(); ++q) {
      std::vector<double> x, y;
      for (const auto& pr : r.periods) {
        if (pr.period != q + 1 || pr.increment > per_year) continue;
        const double d0 = double((pr.increment - 1) * static_cast<std::size_t>(p.time.increment_days));
        x.push_back(d0 + std::floor(p.time.increment_days / 2.0) + 1.0);
        y.push_back(pr.temperature_C[i]);
      }
      const auto& per = p.time.periods[q];
      T.series.emplace_back(fmt::format("{} P{} {:02d}-{:02d}h", p.layers[i].spec.name, q + 1, per.start_hour, (per.start_hour + per.hours) % 24),
                            x, y, i == 0 ? report::SeriesStyle::line_and_markers : report::SeriesStyle::dashed_line, color++);
    }
  }
  T.width_px = 800;
  T.height_px = 500;
  return report::render_svg(T);
}

}  // namespace

std::vector<io::OutputFile> design_outputs(const DesignProject& p, const DesignResult& r) {
  return {{"distress.csv", distress_csv(p, r)},
          {"periods.csv", periods_csv(p, r)},
          {"summary.json", io::json_text(summary(p, r))},
          {"distress.svg", distress_plot(p, r)},
          {"moduli.svg", moduli_plot(p, r)},
          {"damage.svg", damage_plot(p, r)},
          {"temperatures.svg", temperature_plot(p, r)}};
}

void write_design_outputs(const DesignProject& p, const DesignResult& r, const std::filesystem::path& outdir) {
  const auto files = design_outputs(p, r);
  for (const auto& f : files) io::ensure_not_input(outdir / f.name, p.input_files);
  io::write_files_atomically(outdir, files);
}

}  // namespace irme::design
