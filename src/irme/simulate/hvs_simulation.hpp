// irme/simulate/hvs_simulation.hpp — incremental-recursive (IRME) simulation of an HVS test.
//
// Method: seed paper §3.4, CalME framework notes §1.4–1.6, shared decisions "HVS simulation";
// every choice is written out in docs/simulation.md. Per increment (one hour, or 1/m hour with
// `simulation.increments_per_hour` = m), from the committed state only:
//   1. temperatures at one third of each asphalt layer's depth (climate.hpp);
//   2. intact and damaged asphalt moduli from the master curve, loading time (0.2 m + z)/v;
//   3. interface k from cumulative ESAL, bond degrees (interface_slip.hpp);
//   4. unbound moduli top down from the bending stiffness above and the load level (unbound.hpp);
//   5. one layered-elastic solve: the maximum principal strain at the bottom of each asphalt
//      layer under the centre of one tyre's zero-wander position, for every wander position;
//   6. trial damage: time hardening, each asphalt layer driven by the strain at the bottom of its
//      bonded asphalt group, each wander position with its share of the increment's repetitions;
//   7. checks (finite, in [0, max_damage]); commit; the recorders see the committed increment.
// Responses and moduli inside an increment are those at its start (non-iterative). Time is
// derived from the integer increment index, never accumulated. MDD deflections are computed on
// committed states (hour boundaries) at the measurement loads and speed, relative to the anchor.
// run() drives the hours on the engine's one driver (engine/driver.hpp, shared with the design
// life): an hour is a step of m increments (trial_step), checked after its last increment, then
// committed; the hour records and the MDD deflections are recorders of committed states.
//
// Units: SI at the interfaces (m, N, Pa), except names carrying a unit (modulus_MPa,
// temperature_C, microstrain). Not thread-safe for concurrent run() calls on one object.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "irme/response/layered_elastic.hpp"
#include "irme/simulate/project.hpp"

namespace irme::simulate {

// Moduli and interface state of the structure at one condition (time, load, speed, state).
struct Conditions {
  std::vector<double> temperature_C;  // per layer: asphalt at 1/3 depth; NaN for unbound
  std::vector<double> intact_MPa;     // asphalt: intact Ei; unbound: same as modulus_MPa
  std::vector<double> modulus_MPa;    // current (damaged) moduli
  std::vector<double> k_Pa_per_m;     // per interface i (below layer i), size layers − 1; inf bonded
  std::vector<double> bond_degree;    // per interface, [0, 1]
  std::vector<double> bending_stiffness_Nmm;  // per layer: S of the layers above (0 for layer 0)
};

// The committed state after `increments` increments.
struct State {
  std::int64_t increments = 0;
  double repetitions = 0.0;          // cumulative
  double esal = 0.0;                 // cumulative
  std::vector<double> damage;        // per layer, 0 for unbound layers
};

// One hour of the test, as recorded after it was committed.
struct HourRecord {
  std::int64_t hour = 0;
  double repetitions = 0.0;               // in this hour
  double cumulative_repetitions = 0.0;    // at the end of the hour
  double esal = 0.0;                      // in this hour
  double cumulative_esal = 0.0;           // at the end of the hour
  double wheel_load_N = 0.0;
  Conditions conditions;                  // trafficking conditions at the start of the hour
  std::vector<std::vector<double>> strain_microstrain;  // [layer][wander]: damage-driving strain (asphalt)
  std::vector<int> driving_layer;         // per layer: 0-based layer whose bottom drives it (asphalt)
  std::vector<double> damage;             // per layer, at the end of the hour
};

// MDD deflections on a committed state (an hour boundary).
struct DeflectionRecord {
  std::int64_t boundary = 0;              // hours done
  double repetitions = 0.0;
  double load_N = 0.0;
  std::vector<double> deflection_m;       // per measurement depth, relative to the anchor
  std::vector<double> modulus_MPa;        // moduli at the measurement load and speed
};

// Observes committed increments (OpenSees-style recorder, style.md §5.6).
class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void record_hour(const HourRecord&) {}
  virtual void record_deflections(const DeflectionRecord&) {}
};

struct RunOptions {
  // Extra repetition counts at which deflections are wanted (besides the project's own
  // schedule); the two hour boundaries around each are computed, see deflection_rows().
  std::vector<double> extra_repetitions;
  bool regular_records = true;           // the project's record_every_hours schedule
  // Called after each committed hour with (hours done, total hours); may be empty.
  std::function<void(std::int64_t, std::int64_t)> progress;
};

// Where the run time went (wall clock, s).
struct SimulationTimings {
  double total_s = 0.0;
  double traffic_response_s = 0.0;      // layered-elastic solves for the damage strains
  double measurement_response_s = 0.0;  // layered-elastic solves for the MDD deflections
  std::int64_t traffic_solves = 0;
  std::int64_t measurement_solves = 0;
};

struct SimulationSummary {
  bool usable = true;                    // false if the run stopped on a numerical failure
  std::string message;                   // why it stopped, naming the hour
  std::int64_t hours_done = 0;
  State final_state;
  SimulationTimings timings;
};

class HvsSimulation {
 public:
  // Validates what parsing could not (asphalt layers on top, records within the test) and
  // builds one cached ResponseModel per distinct traffic load and per measurement load.
  explicit HvsSimulation(Project project);
  ~HvsSimulation();

  const Project& project() const { return project_; }
  State initial_state() const;

  // Cumulative repetitions at hour boundary k (0 … hours).
  double repetitions_at_boundary(std::int64_t k) const { return boundary_reps_[static_cast<std::size_t>(k)]; }

  // Conditions of state `s` at time `time_h`, under dual-wheel load P and speed v.
  Conditions conditions(const State& s, double time_h, double wheel_load_N, double speed_m_per_s) const;

  // Trial state after increment `increment` (0-based) from the committed `s`; fills `hour` (if
  // not null) with the start-of-increment conditions and strains. Pure: `s` is not changed.
  // `response_seconds` (if not null) is incremented by the time spent in the response solve.
  State trial_step(const State& s, std::int64_t increment, HourRecord* hour, double* response_seconds = nullptr) const;

  // MDD deflections (per depth, m, relative to the anchor) of a committed state at hour boundary
  // k under measurement load P (must be one of the project's measurement loads or a traffic load).
  DeflectionRecord deflections(const State& s, std::int64_t boundary, double load_N) const;

  // Runs the whole test; recorders are called after each commit.
  SimulationSummary run(const std::vector<Recorder*>& recorders, const RunOptions& options = {}) const;

  // Structure for the response engine from conditions.
  response::Structure structure(const Conditions& c) const;

 private:
  struct Models;
  Project project_;
  std::vector<double> boundary_reps_;
  std::vector<double> boundary_esal_;
  std::unique_ptr<Models> models_;
};

// Collects everything in memory.
class MemoryRecorder : public Recorder {
 public:
  void record_hour(const HourRecord& h) override { hours.push_back(h); }
  void record_deflections(const DeflectionRecord& d) override { deflections.push_back(d); }
  std::vector<HourRecord> hours;
  std::vector<DeflectionRecord> deflections;
};

// One row of deflections.csv.
struct DeflectionRow {
  double repetitions = 0.0;
  double load_N = 0.0;
  std::string station;
  double depth_m = 0.0;
  double deflection_m = 0.0;
};

// The rows at the regular boundary records (if `regular`) and at each of `extra_repetitions`
// (interpolated linearly in repetitions between the two hour boundaries around it), for every
// measurement load, station and depth; sorted by repetitions, load, station, depth order.
std::vector<DeflectionRow> deflection_rows(const HvsSimulation& sim, const std::vector<DeflectionRecord>& records,
                                           const std::vector<double>& extra_repetitions, bool regular,
                                           const std::vector<double>& loads_N);

}  // namespace irme::simulate
