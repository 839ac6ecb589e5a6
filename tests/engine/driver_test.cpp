// The incremental-recursive driver (engine/driver.hpp) on a toy mode whose committed history is
// known in closed form: x_{k+1} = x_k·(1 + r)^m after step k of m substeps, each substep
// multiplying by (1 + r) the value at its start; a counter of substeps done rides along.
#include "irme/engine/driver.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using irme::engine::Location;
using irme::engine::StepFailure;

struct ToyState {
  double x = 1.0;
  std::int64_t substeps = 0;
};

struct ToyRecord {
  double start = 0.0;          // x at the start of the step (begin)
  std::vector<double> values;  // x after each substep
  double end = 0.0;            // x of the committed state (finish)
};

struct Seen {
  std::int64_t steps_done;
  ToyState state;
  ToyRecord record;
};

class MemoryRecorder : public irme::engine::StepRecorder<ToyState, ToyRecord> {
 public:
  void initial(const ToyState& s) override { initial_states.push_back(s); }
  void committed(std::int64_t done, const ToyState& s, const ToyRecord& r) override { seen.push_back({done, s, r}); }
  std::vector<ToyState> initial_states;
  std::vector<Seen> seen;
};

constexpr double kRate = 0.1;

irme::engine::Steps<ToyState, ToyRecord> toy(std::int64_t steps, int substeps) {
  irme::engine::Steps<ToyState, ToyRecord> s;
  s.count = steps;
  s.substeps = [substeps](std::int64_t) { return substeps; };
  s.begin = [](std::int64_t, const ToyState& start, ToyRecord& r) { r.start = start.x; };
  s.advance = [](std::int64_t, int, ToyState& t, ToyRecord& r) {
    t.x *= 1.0 + kRate;
    ++t.substeps;
    r.values.push_back(t.x);
  };
  s.finish = [](std::int64_t, const ToyState& c, ToyRecord& r) { r.end = c.x; };
  s.where = [](const Location& loc) {
    return "step " + std::to_string(loc.step) + " substep " + std::to_string(loc.substep) + " done " +
           std::to_string(loc.steps_done);
  };
  return s;
}

TEST(Driver, CommittedHistoryIsTheClosedForm) {
  const int m = 3;
  auto steps = toy(5, m);
  MemoryRecorder rec;
  std::vector<std::pair<std::int64_t, std::int64_t>> progress;
  ToyState state;
  const auto out = irme::engine::drive<ToyState, ToyRecord>(
      steps, state, {&rec}, [&](std::int64_t done, std::int64_t total) { progress.push_back({done, total}); });
  ASSERT_TRUE(out.usable) << out.message;
  EXPECT_EQ(out.steps_done, 5);
  ASSERT_EQ(rec.initial_states.size(), 1u);
  EXPECT_EQ(rec.initial_states[0].x, 1.0);
  ASSERT_EQ(rec.seen.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const auto& s = rec.seen[k];
    EXPECT_EQ(s.steps_done, std::int64_t(k) + 1);
    EXPECT_NEAR(s.state.x, std::pow(1.0 + kRate, double(m) * double(k + 1)), 1e-12);
    EXPECT_EQ(s.state.substeps, std::int64_t(m) * std::int64_t(k + 1));
    // begin saw the state at the step's start, each substep the one at its own start.
    EXPECT_NEAR(s.record.start, std::pow(1.0 + kRate, double(m) * double(k)), 1e-12);
    ASSERT_EQ(s.record.values.size(), std::size_t(m));
    for (int j = 0; j < m; ++j) EXPECT_NEAR(s.record.values[std::size_t(j)], std::pow(1.0 + kRate, double(m) * double(k) + j + 1), 1e-12);
    EXPECT_EQ(s.record.end, s.state.x);  // finish saw the committed state
    EXPECT_EQ(progress[k], (std::pair<std::int64_t, std::int64_t>{std::int64_t(k) + 1, 5}));
  }
  EXPECT_EQ(state.x, rec.seen.back().state.x);  // the last committed state is returned
}

TEST(Driver, AFailingSubstepLeavesTheCommittedStateAndTheRecordersUntouched) {
  auto steps = toy(6, 2);
  const auto advance = steps.advance;
  steps.advance = [advance](std::int64_t k, int j, ToyState& t, ToyRecord& r) {
    advance(k, j, t, r);  // the trial state changes before the failure
    if (k == 3 && j == 1) throw StepFailure("x is " + std::to_string(t.x));
  };
  MemoryRecorder rec;
  ToyState state;
  const auto out = irme::engine::drive<ToyState, ToyRecord>(steps, state, {&rec});
  EXPECT_FALSE(out.usable);
  EXPECT_EQ(out.steps_done, 3);
  EXPECT_EQ(out.message, "step 3 substep 1 done 3: x is " + std::to_string(std::pow(1.1, 8)));
  ASSERT_EQ(rec.seen.size(), 3u);  // steps 0, 1, 2 only
  EXPECT_NEAR(state.x, std::pow(1.0 + kRate, 6.0), 1e-12);
  EXPECT_EQ(state.substeps, 6);
  EXPECT_EQ(state.x, rec.seen.back().state.x);
}

TEST(Driver, AFailedCheckIsNotCommittedAndARecorderFailureIsLocatedAfterTheCommit) {
  auto steps = toy(6, 1);
  steps.check = [](std::int64_t, const ToyState& t, const ToyRecord&) {
    if (t.x > 1.3) throw StepFailure("x above 1.3");
  };
  MemoryRecorder rec;
  ToyState state;
  auto out = irme::engine::drive<ToyState, ToyRecord>(steps, state, {&rec});
  EXPECT_FALSE(out.usable);
  EXPECT_EQ(out.message, "step 2 substep -1 done 2: x above 1.3");  // 1.1^3 = 1.331 fails in step 2
  EXPECT_EQ(rec.seen.size(), 2u);
  EXPECT_NEAR(state.x, 1.21, 1e-12);

  // A recorder that throws after step 1 was committed: two steps done, the second recorder (after
  // it in the list) saw step 0 only.
  class Throwing : public irme::engine::StepRecorder<ToyState, ToyRecord> {
    void committed(std::int64_t done, const ToyState&, const ToyRecord&) override {
      if (done == 2) throw std::runtime_error("recorder full");
    }
  } throwing;
  MemoryRecorder after;
  ToyState s2;
  out = irme::engine::drive<ToyState, ToyRecord>(toy(6, 1), s2, {&throwing, &after});
  EXPECT_FALSE(out.usable);
  EXPECT_EQ(out.steps_done, 2);
  EXPECT_EQ(out.message, "step 1 substep -1 done 2: recorder full");
  EXPECT_EQ(after.seen.size(), 1u);
  EXPECT_NEAR(s2.x, 1.21, 1e-12);
}

TEST(Driver, InputErrorsKeepTheirFieldAndGetTheModesLocation) {
  auto steps = toy(4, 2);
  steps.advance = [](std::int64_t k, int, ToyState&, ToyRecord&) {
    if (k == 2) throw irme::InputError("/layers/2/modulus", "is -1 Pa");
  };
  MemoryRecorder rec;
  ToyState state;
  // Without `located`, the error propagates unchanged.
  try {
    irme::engine::drive<ToyState, ToyRecord>(steps, state, {&rec});
    ADD_FAILURE() << "no InputError";
  } catch (const irme::InputError& e) {
    EXPECT_EQ(e.where(), "/layers/2/modulus");
    EXPECT_EQ(e.message(), "is -1 Pa");
  }
  steps.located = [](const irme::InputError& e, const Location& loc) {
    return irme::InputError(e.where(), "at step " + std::to_string(loc.steps_done) + ": " + e.message());
  };
  state = {};
  try {
    irme::engine::drive<ToyState, ToyRecord>(steps, state, {&rec});
    ADD_FAILURE() << "no InputError";
  } catch (const irme::InputError& e) {
    EXPECT_EQ(e.where(), "/layers/2/modulus");
    EXPECT_EQ(e.message(), "at step 2: is -1 Pa");
  }
  EXPECT_EQ(state.x, 1.0);  // the toy advance leaves x alone; two steps were committed
  EXPECT_EQ(rec.seen.size(), 4u);  // 2 + 2 over the two runs
}

}  // namespace
