// irme/engine/driver.hpp — the one incremental-recursive driver of HVS tests and design lives.
//
// A run is a sequence of steps (an HVS hour, a design increment), each made of substeps (the
// hour's 1/m increments, the increment's periods of the day). The driver owns the sequence, for
// each step k = 0 … steps−1:
//   1. trial = committed state (a working copy; the committed state is not touched);
//      begin(k, trial, record) prepares the step's record from the state at its start;
//   2. advance(k, j, trial, record) for each substep j: computes from `trial`, which holds the
//      state at the substep's start, and leaves the state at its end in `trial`;
//   3. check(k, trial, record): the step's checks on the trial state;
//   4. commit: committed = trial; finish(k, committed, record) completes the record from the
//      committed state;
//   5. every recorder sees (k + 1, committed, record), in the order given; then progress(k+1, n).
// Before the first step every recorder sees initial(committed state 0). Recorders therefore see
// committed steps only: a step that fails leaves the committed state and the recorders as they
// were after the last committed step.
//
// Errors, with the location the driver keeps (steps done, step, substep, phase):
//   - a std::runtime_error (StepFailure, a non-finite quantity, …) thrown by a step or a
//     recorder stops the run: the outcome is unusable, message = where(location) + ": " + what();
//   - an irme::InputError (bad input only visible once the run computes, such as a computed
//     structure the response engine refuses) is rethrown as located(error, location), which a
//     mode may use to add the location to the message (structured: where() is kept);
//   - anything else propagates unchanged.
// The state and the record are the mode's types (each distress model extends its mode's state);
// the driver only copies and moves them. Not thread-safe for one Steps object; independent runs
// on separate objects may run concurrently.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "irme/core/error.hpp"

namespace irme::engine {

// Where the run is.
struct Location {
  enum class Phase { initial, substep, check, record };
  std::int64_t steps_done = 0;  // steps committed so far
  std::int64_t step = 0;        // the step being computed or recorded (0-based)
  int substep = -1;             // the substep being computed, −1 outside substeps
  Phase phase = Phase::initial;
};

// A numerical failure of a step (a quantity non-finite or out of its range). The message names
// the quantity and its value, not the location (the driver adds it).
class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Observes committed steps (OpenSees-style recorder, style.md §5.6).
template <class State, class Record>
class StepRecorder {
 public:
  virtual ~StepRecorder() = default;
  virtual void initial(const State&) {}
  virtual void committed(std::int64_t steps_done, const State& state, const Record& record) = 0;
};

// The step computations a mode supplies. `advance` and `where` are required.
template <class State, class Record>
struct Steps {
  std::int64_t count = 0;
  std::function<int(std::int64_t step)> substeps;  // empty: 1
  std::function<void(std::int64_t step, const State& start, Record&)> begin;
  std::function<void(std::int64_t step, int substep, State& trial, Record&)> advance;
  std::function<void(std::int64_t step, const State& trial, const Record&)> check;
  std::function<void(std::int64_t step, const State& committed, Record&)> finish;
  std::function<std::string(const Location&)> where;
  std::function<InputError(const InputError&, const Location&)> located;  // empty: unchanged
};

struct DriveOutcome {
  bool usable = true;
  std::string message;         // why the run stopped (where(location) + ": " + what)
  std::int64_t steps_done = 0;
};

using Progress = std::function<void(std::int64_t done, std::int64_t total)>;

// Runs steps 0 … steps.count−1 from `committed` (the initial state on entry, the last committed
// state on return).
template <class State, class Record>
DriveOutcome drive(const Steps<State, Record>& steps, State& committed,
                   const std::vector<StepRecorder<State, Record>*>& recorders, const Progress& progress = {}) {
  DriveOutcome out;
  Location loc;
  try {
    for (auto* r : recorders) r->initial(committed);
    for (std::int64_t k = 0; k < steps.count; ++k) {
      loc = {k, k, -1, Location::Phase::substep};
      State trial = committed;
      Record record{};
      if (steps.begin) steps.begin(k, trial, record);
      const int m = steps.substeps ? steps.substeps(k) : 1;
      for (int j = 0; j < m; ++j) {
        loc.substep = j;
        steps.advance(k, j, trial, record);
      }
      loc.substep = -1;
      loc.phase = Location::Phase::check;
      if (steps.check) steps.check(k, trial, record);
      committed = std::move(trial);  // commit
      out.steps_done = loc.steps_done = k + 1;
      loc.phase = Location::Phase::record;
      if (steps.finish) steps.finish(k, committed, record);
      for (auto* r : recorders) r->committed(k + 1, committed, record);
      if (progress) progress(k + 1, steps.count);
    }
  } catch (const InputError& e) {
    if (steps.located) throw steps.located(e, loc);
    throw;
  } catch (const std::runtime_error& e) {
    out.usable = false;
    out.message = steps.where(loc) + ": " + e.what();
  }
  return out;
}

}  // namespace irme::engine
