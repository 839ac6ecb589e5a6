#include "irme/simulate/hvs_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include <fmt/core.h>

#include "irme/core/error.hpp"
#include "irme/core/ranges.hpp"
#include "irme/engine/driver.hpp"
#include "irme/io/csv.hpp"
#include "irme/materials/time_hardening.hpp"
#include "irme/simulate/climate.hpp"
#include "irme/simulate/interface_slip.hpp"
#include "irme/simulate/unbound.hpp"

namespace irme::simulate {

namespace {

using response::CircularLoad;
using response::EvaluationPoint;
using response::ResponseModel;

std::vector<CircularLoad> dual_wheel(const Traffic& t, double wheel_load_N) {
  const double half = 0.5 * t.dual_spacing_m;
  return {CircularLoad::from_force_pressure(-half, 0.0, 0.5 * wheel_load_N, t.tyre_pressure_Pa),
          CircularLoad::from_force_pressure(+half, 0.0, 0.5 * wheel_load_N, t.tyre_pressure_Pa)};
}

bool is_asphalt(const LayerSpec& l) { return l.kind == LayerKind::asphalt; }

}  // namespace

struct HvsSimulation::Models {
  // Traffic: per distinct wheel load, points at the bottom of every asphalt layer (index a) for
  // every wander position w: point index a·W + w. Translation invariance: shifting the duals by
  // +offset is the same as shifting the fixed evaluation point by −offset.
  std::map<double, ResponseModel> traffic;
  // Measurement: per load, the MDD depths then the anchor.
  std::map<double, ResponseModel> measurement;
  std::size_t asphalt_count = 0;
};

HvsSimulation::~HvsSimulation() = default;

namespace {

// The response engine refused a structure that the simulation computed from valid-looking project
// values (an unbound modulus that overflows under a huge load_exponent, say). Its pointer names a
// computed value ("/layers/2/modulus"), not a key of the project file: say so, and when.
InputError computed_error(const InputError& e, const std::string& when, const std::string& where = "") {
  return InputError(where.empty() ? e.where() : where, when + ", computed from the project: " + e.message());
}
[[noreturn]] void rethrow_computed(const InputError& e, const std::string& when, const std::string& where = "") {
  throw computed_error(e, when, where);
}

}  // namespace

HvsSimulation::HvsSimulation(Project project) : project_(std::move(project)), models_(std::make_unique<Models>()) {
  const auto& layers = project_.layers;
  const auto& t = project_.traffic;
  // Asphalt layers form the top of the structure.
  bool below_unbound = false;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    if (is_asphalt(layers[i]) && below_unbound)
      throw InputError("/layers/" + std::to_string(i) + "/type", "asphalt layers must be above every unbound layer");
    if (!is_asphalt(layers[i])) below_unbound = true;
    if (is_asphalt(layers[i])) ++models_->asphalt_count;
  }
  if (t.hours.empty()) throw InputError("/traffic", "the test log has no hours");
  boundary_reps_.assign(t.hours.size() + 1, 0.0);
  boundary_esal_.assign(t.hours.size() + 1, 0.0);
  for (std::size_t h = 0; h < t.hours.size(); ++h) {
    boundary_reps_[h + 1] = boundary_reps_[h] + double(t.hours[h].repetitions);
    boundary_esal_[h + 1] = boundary_esal_[h] + double(t.hours[h].repetitions) * esal_per_pass(t.hours[h].wheel_load_N);
  }
  const auto& m = project_.measurements;
  for (std::size_t i = 0; i < m.at_repetitions.size(); ++i)
    if (m.at_repetitions[i] > boundary_reps_.back())
      throw InputError("/measurements/at_repetitions/" + std::to_string(i),
                       "is beyond the end of the test (" + io::format_number(boundary_reps_.back()) + " repetitions), got " +
                           io::format_number(m.at_repetitions[i]));

  // A structure with the initial conditions lays out the wavenumber grids.
  const State s0 = initial_state();
  std::vector<EvaluationPoint> strain_points;
  for (std::size_t a = 0; a < models_->asphalt_count; ++a) {
    const double z = project_.depth_of_top_m(a) + layers[a].thickness_m;
    for (const auto& w : t.wander)
      strain_points.push_back({0.5 * t.dual_spacing_m - w.offset_m, 0.0, z, static_cast<int>(a) + 1});
  }
  std::set<double> traffic_loads;
  for (const auto& h : t.hours) traffic_loads.insert(h.wheel_load_N);
  try {
    for (double P : traffic_loads) {
      const auto st = structure(conditions(s0, 0.0, P, t.speed_m_per_s));
      models_->traffic.emplace(P, ResponseModel(st, dual_wheel(t, P), strain_points));
    }
  } catch (const response::PointError& e) {
    // Point i of the strain model is asphalt layer i / W's bottom at wander position i % W: name
    // that layer (its thickness sets the depth), not the computed point ("/points/0").
    const std::size_t W = t.wander.size(), a = e.point() / W, w = e.point() % W;
    rethrow_computed(e,
                     fmt::format("at the start of the test, in the strain model at the bottom of layer \"{}\" (depth {} "
                                 "m) under the dual wheel at wander position {} (offset {} m)",
                                 layers[a].name, io::format_number(project_.depth_of_top_m(a) + layers[a].thickness_m), w + 1,
                                 io::format_number(t.wander[w].offset_m)),
                     "/layers/" + std::to_string(a) + "/thickness");
  } catch (const InputError& e) {
    rethrow_computed(e, "at the start of the test, in the strain model (the dual wheel and the bottom of each "
                        "asphalt layer at each wander position)");
  }
  std::vector<EvaluationPoint> mdd;
  for (double z : m.depths_m) mdd.push_back({m.x_m, m.y_m, z, 0});
  mdd.push_back({m.x_m, m.y_m, m.anchor_depth_m, 0});
  try {
    for (double P : m.loads_N) {
      if (models_->measurement.count(P)) continue;
      const auto st = structure(conditions(s0, 0.0, P, m.speed_m_per_s));
      models_->measurement.emplace(P, ResponseModel(st, dual_wheel(t, P), mdd));
    }
  } catch (const response::PointError& e) {
    // Point i of the MDD model is the i-th MDD depth (the last one the anchor).
    const std::size_t i = e.point();
    const std::string what = i < m.depths_m.size() ? "/measurements/depths/" + std::to_string(i) : "/measurements/anchor_depth";
    rethrow_computed(e, "at the start of the test, in the MDD model (measurements.position and depths, the dual wheel)", what);
  } catch (const InputError& e) {
    rethrow_computed(e, "at the start of the test, in the MDD model");
  }
}

State HvsSimulation::initial_state() const {
  State s;
  s.damage.assign(project_.layers.size(), 0.0);
  return s;
}

Conditions HvsSimulation::conditions(const State& s, double time_h, double P, double v) const {
  const auto& layers = project_.layers;
  const std::size_t n = layers.size();
  Conditions c;
  c.temperature_C.assign(n, std::numeric_limits<double>::quiet_NaN());
  c.intact_MPa.assign(n, 0.0);
  c.modulus_MPa.assign(n, 0.0);
  c.k_Pa_per_m.assign(n - 1, 0.0);
  c.bond_degree.assign(n - 1, 0.0);
  c.bending_stiffness_Nmm.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    c.k_Pa_per_m[i] = interface_k(layers[i].interface_below, s.esal);
    c.bond_degree[i] = bond_degree(c.k_Pa_per_m[i], project_.settings);
  }
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = layers[i].thickness_m;
  double top = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& L = layers[i];
    c.bending_stiffness_Nmm[i] = bending_stiffness_Nmm(h, c.modulus_MPa, c.bond_degree, i);
    if (is_asphalt(L)) {
      const double z = materials::layer_evaluation_depth_m(top, L.thickness_m);
      const double T = temperature_C(project_.temperature, z, time_h);
      const double lt = materials::pavement_loading_time_s(z, v);
      c.temperature_C[i] = T;
      c.intact_MPa[i] = L.asphalt.master_curve.modulus_MPa(T, lt, 0.0);
      c.modulus_MPa[i] = L.asphalt.master_curve.modulus_MPa(T, lt, s.damage[i]);
    } else {
      c.modulus_MPa[i] = unbound_modulus_MPa(L.unbound, c.bending_stiffness_Nmm[i], P);
      c.intact_MPa[i] = c.modulus_MPa[i];
    }
    top += L.thickness_m;
  }
  return c;
}

response::Structure HvsSimulation::structure(const Conditions& c) const {
  response::Structure st;
  const auto& layers = project_.layers;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    response::Layer L;
    L.thickness_m = i + 1 == layers.size() ? response::kHalfSpace : layers[i].thickness_m;
    L.modulus_Pa = c.modulus_MPa[i] * 1e6;
    // A computed modulus outside the materials' range (an unbound layer's floor at a factor 1e-9
    // gave 0.35 Pa and 31 m of deflection) is refused as the reader refuses it (the engine's
    // rethrow says it was computed, and when).
    if (!kModulusRange_Pa.contains(L.modulus_Pa))
      throw InputError(fmt::format("/layers/{}/modulus", i),
                       fmt::format("layer \"{}\": modulus must be {}, got {:.6g} Pa", layers[i].name, kModulusRange_Pa.text, L.modulus_Pa));
    L.poisson = layers[i].poisson;
    if (i + 1 < layers.size()) {
      const double k = c.k_Pa_per_m[i];
      if (layers[i].interface_below.kind == InterfaceKind::bonded || k >= project_.settings.full_bond_Pa_per_m)
        L.interface_below = response::Interface::bonded();
      else if (k <= 0.0)
        L.interface_below = response::Interface::frictionless();
      else
        L.interface_below = response::Interface::shear_spring(k);
    }
    st.layers.push_back(L);
  }
  return st;
}

State HvsSimulation::trial_step(const State& s, std::int64_t increment, HourRecord* rec, double* response_seconds) const {
  const auto& t = project_.traffic;
  const auto& set = project_.settings;
  const auto& layers = project_.layers;
  const int m = set.increments_per_hour;
  const auto hour = increment / m;
  const auto& th = t.hours[static_cast<std::size_t>(hour)];
  const double time_h = double(hour) + double(increment % m) / double(m);
  const double reps = double(th.repetitions) / double(m);

  const Conditions c = conditions(s, time_h, th.wheel_load_N, t.speed_m_per_s);
  const auto& model = models_->traffic.at(th.wheel_load_N);
  const auto st = structure(c);
  const auto t0 = std::chrono::steady_clock::now();
  const auto resp = model.solve(st);
  if (response_seconds) *response_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t W = t.wander.size(), A = models_->asphalt_count;

  State next = s;
  next.increments = increment + 1;
  next.repetitions = boundary_reps_[static_cast<std::size_t>(hour)] +
                     double(th.repetitions) * double(increment % m + 1) / double(m);
  next.esal = boundary_esal_[static_cast<std::size_t>(hour)] +
              double(th.repetitions) * esal_per_pass(th.wheel_load_N) * double(increment % m + 1) / double(m);
  if (rec) {
    rec->strain_microstrain.assign(layers.size(), {});
    rec->driving_layer.assign(layers.size(), -1);
  }
  for (std::size_t a = 0; a < A; ++a) {
    // Bottom of the bonded asphalt group that contains layer a.
    std::size_t g = a;
    while (g + 1 < A && !(c.k_Pa_per_m[g] < set.slipped_below_Pa_per_m)) ++g;
    const auto& fat = layers[a].asphalt.fatigue;
    double w = s.damage[a];
    std::vector<double> strains(W);
    for (std::size_t k = 0; k < W; ++k) {
      const double e = resp[g * W + k].principal_strain[2] * 1e6;
      strains[k] = std::isfinite(e) ? std::max(e, set.strain_floor_microstrain) : e;
      const double dMN = reps * t.wander[k].share * 1e-6;
      w = materials::damage_after_block(fat, w, dMN, strains[k], c.modulus_MPa[a], c.intact_MPa[a], c.temperature_C[a],
                                        project_.shift_factor, set.max_damage);
    }
    next.damage[a] = w;
    if (rec) {
      rec->strain_microstrain[a] = std::move(strains);
      rec->driving_layer[a] = static_cast<int>(g);
    }
  }
  if (rec) {
    rec->hour = hour;
    rec->wheel_load_N = th.wheel_load_N;
    rec->repetitions = double(th.repetitions);
    rec->esal = double(th.repetitions) * esal_per_pass(th.wheel_load_N);
    rec->conditions = c;
  }
  return next;
}

DeflectionRecord HvsSimulation::deflections(const State& s, std::int64_t boundary, double P) const {
  const auto& m = project_.measurements;
  DeflectionRecord d;
  d.boundary = boundary;
  d.repetitions = s.repetitions;
  d.load_N = P;
  auto it = models_->measurement.find(P);
  if (it == models_->measurement.end())
    throw InputError("/measurements/loads", "no measurement model for load " + io::format_number(P) + " N");
  const auto c = conditions(s, double(boundary), P, m.speed_m_per_s);
  const auto r = it->second.solve(structure(c));
  const double anchor = r.back().displacement_m[2];
  for (std::size_t j = 0; j < m.depths_m.size(); ++j) d.deflection_m.push_back(r[j].displacement_m[2] - anchor);
  d.modulus_MPa = c.modulus_MPa;
  return d;
}

namespace {

// Hour boundaries needed: the regular schedule and the two boundaries around each extra target.
std::set<std::int64_t> record_boundaries(const std::vector<double>& reps, const Measurements& m,
                                         const std::vector<double>& extra, bool regular) {
  const auto N = static_cast<std::int64_t>(reps.size()) - 1;
  std::set<std::int64_t> out;
  if (regular) {
    for (std::int64_t k = 0; k <= N; k += m.record_every_hours) out.insert(k);
    out.insert(N);
  }
  auto add = [&](double r) {
    auto k = static_cast<std::int64_t>(std::upper_bound(reps.begin(), reps.end(), r) - reps.begin()) - 1;
    k = std::clamp<std::int64_t>(k, 0, N);
    out.insert(k);
    if (k < N) out.insert(k + 1);
  };
  if (regular)
    for (double r : m.at_repetitions) add(r);
  for (double r : extra) add(r);
  return out;
}

bool finite_state(const State& s) {
  for (double w : s.damage)
    if (!std::isfinite(w) || w < 0.0 || w >= 1.0) return false;
  return std::isfinite(s.esal) && std::isfinite(s.repetitions);
}

}  // namespace

namespace {

using HvsRecorder = engine::StepRecorder<State, HourRecord>;

// Passes each committed hour on to the run's recorders.
class HourForwarder : public HvsRecorder {
 public:
  explicit HourForwarder(const std::vector<Recorder*>& r) : recorders_(r) {}
  void committed(std::int64_t, const State&, const HourRecord& h) override {
    for (auto* r : recorders_) r->record_hour(h);
  }

 private:
  const std::vector<Recorder*>& recorders_;
};

// The MDD: deflections of the committed state at the scheduled hour boundaries, at every
// measurement load, passed on to the run's recorders.
class MddRecorder : public HvsRecorder {
 public:
  MddRecorder(const HvsSimulation& sim, std::set<std::int64_t> boundaries, const std::vector<Recorder*>& r,
              SimulationTimings& tm)
      : sim_(sim), boundaries_(std::move(boundaries)), recorders_(r), tm_(tm) {}
  void initial(const State& s) override { record(0, s); }
  void committed(std::int64_t done, const State& s, const HourRecord&) override { record(done, s); }

 private:
  void record(std::int64_t k, const State& s) {
    if (!boundaries_.count(k)) return;
    for (double P : sim_.project().measurements.loads_N) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto d = sim_.deflections(s, k, P);
      tm_.measurement_response_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++tm_.measurement_solves;
      for (double x : d.deflection_m)
        if (!std::isfinite(x)) throw engine::StepFailure("non-finite deflection");
      for (auto* r : recorders_) r->record_deflections(d);
    }
  }
  const HvsSimulation& sim_;
  std::set<std::int64_t> boundaries_;
  const std::vector<Recorder*>& recorders_;
  SimulationTimings& tm_;
};

}  // namespace

SimulationSummary HvsSimulation::run(const std::vector<Recorder*>& recorders, const RunOptions& options) const {
  const int m = project_.settings.increments_per_hour;
  SimulationSummary summary;
  const auto start = std::chrono::steady_clock::now();
  auto& tm = summary.timings;

  // The HVS steps: hour h is m increments of one dual-wheel single-axle load (trial_step).
  engine::Steps<State, HourRecord> steps;
  steps.count = static_cast<std::int64_t>(project_.hours());
  steps.substeps = [m](std::int64_t) { return m; };
  steps.advance = [&](std::int64_t h, int j, State& trial, HourRecord& rec) {
    trial = trial_step(trial, h * m + j, j == 0 ? &rec : nullptr, &tm.traffic_response_s);
    ++tm.traffic_solves;
  };
  steps.check = [](std::int64_t, const State& trial, const HourRecord& rec) {
    if (!finite_state(trial)) throw engine::StepFailure("damage or traffic became non-finite or left [0, 1)");
    for (double E : rec.conditions.modulus_MPa)
      if (!std::isfinite(E) || E <= 0.0) throw engine::StepFailure("a layer modulus is not a positive finite number");
  };
  steps.finish = [](std::int64_t, const State& committed, HourRecord& rec) {
    rec.damage = committed.damage;
    rec.cumulative_repetitions = committed.repetitions;
    rec.cumulative_esal = committed.esal;
  };
  steps.where = [](const engine::Location& loc) { return "hour " + std::to_string(loc.steps_done); };
  steps.located = [](const InputError& e, const engine::Location& loc) {
    return computed_error(e, "at hour " + std::to_string(loc.steps_done));
  };

  HourForwarder hours(recorders);
  MddRecorder mdd(*this,
                  record_boundaries(boundary_reps_, project_.measurements, options.extra_repetitions, options.regular_records),
                  recorders, tm);
  State committed = initial_state();
  const auto outcome = engine::drive<State, HourRecord>(steps, committed, {&hours, &mdd}, options.progress);
  summary.usable = outcome.usable;
  summary.message = outcome.message;
  summary.hours_done = outcome.steps_done;
  summary.final_state = std::move(committed);
  tm.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::vector<DeflectionRow> deflection_rows(const HvsSimulation& sim, const std::vector<DeflectionRecord>& records,
                                           const std::vector<double>& extra, bool regular,
                                           const std::vector<double>& loads_N) {
  const auto& m = sim.project().measurements;
  const auto N = static_cast<std::int64_t>(sim.project().hours());
  // Index records by (load, boundary).
  std::map<std::pair<double, std::int64_t>, const DeflectionRecord*> index;
  for (const auto& r : records) index[{r.load_N, r.boundary}] = &r;
  struct Entry {
    double reps;
    double load;
    std::vector<double> values;
  };
  std::vector<Entry> entries;
  std::set<std::int64_t> regular_k;
  if (regular) {
    for (std::int64_t k = 0; k <= N; k += m.record_every_hours) regular_k.insert(k);
    regular_k.insert(N);
  }
  std::vector<double> targets = extra;
  if (regular) targets.insert(targets.end(), m.at_repetitions.begin(), m.at_repetitions.end());
  for (double P : loads_N) {
    std::set<double> done;
    for (auto k : regular_k) {
      auto it = index.find({P, k});
      if (it == index.end()) continue;
      entries.push_back({it->second->repetitions, P, it->second->deflection_m});
      done.insert(it->second->repetitions);
    }
    for (double r : targets) {
      if (done.count(r)) continue;
      done.insert(r);
      // Largest boundary k with reps(k) <= r.
      std::int64_t k = 0;
      {
        std::int64_t lo = 0, hi = N;
        while (lo < hi) {
          const auto mid = (lo + hi + 1) / 2;
          if (sim.repetitions_at_boundary(mid) <= r) lo = mid;
          else hi = mid - 1;
        }
        k = lo;
      }
      auto a = index.find({P, k});
      if (a == index.end()) continue;
      if (k == N || sim.repetitions_at_boundary(k) == r) {
        entries.push_back({r, P, a->second->deflection_m});
        continue;
      }
      auto b = index.find({P, k + 1});
      if (b == index.end()) continue;
      const double r0 = sim.repetitions_at_boundary(k), r1 = sim.repetitions_at_boundary(k + 1);
      const double w = r1 > r0 ? (r - r0) / (r1 - r0) : 0.0;
      std::vector<double> v(a->second->deflection_m.size());
      for (std::size_t j = 0; j < v.size(); ++j)
        v[j] = (1.0 - w) * a->second->deflection_m[j] + w * b->second->deflection_m[j];
      entries.push_back({r, P, std::move(v)});
    }
  }
  std::stable_sort(entries.begin(), entries.end(), [&](const Entry& x, const Entry& y) {
    if (x.reps != y.reps) return x.reps < y.reps;
    return std::find(loads_N.begin(), loads_N.end(), x.load) < std::find(loads_N.begin(), loads_N.end(), y.load);
  });
  std::vector<DeflectionRow> rows;
  for (const auto& e : entries)
    for (const auto& st : m.stations)
      for (std::size_t j = 0; j < m.depths_m.size(); ++j) rows.push_back({e.reps, e.load, st, m.depths_m[j], e.values[j]});
  return rows;
}

}  // namespace irme::simulate
