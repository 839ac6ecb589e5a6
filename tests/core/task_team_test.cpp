// TaskTeam (irme/core/task_team.hpp): every index runs exactly once per loop, on any team size,
// over many consecutive loops (with pauses long enough for the workers to fall asleep between
// some of them); the lowest index's exception is rethrown after the loop has finished.
#include "irme/core/task_team.hpp"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

TEST(TaskTeam, EveryIndexRunsOnceInEveryLoopOnAnyTeamSize) {
  for (const unsigned size : {1u, 2u, 3u, 5u}) {
    irme::TaskTeam team(size);
    EXPECT_EQ(team.size(), size);
    for (int loop = 0; loop < 400; ++loop) {
      const std::size_t n = static_cast<std::size_t>(loop % 9);
      std::vector<std::atomic<int>> hits(n);
      std::vector<double> out(n, 0.0);
      team.run(n, [&](std::size_t i) {
        hits[i].fetch_add(1);
        out[i] = 1.5 * double(i) + loop;
      });
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(hits[i].load(), 1) << "size " << size << " loop " << loop << " index " << i;
        ASSERT_EQ(out[i], 1.5 * double(i) + loop);
      }
      if (loop % 100 == 50) std::this_thread::sleep_for(irme::TaskTeam::kSpin * 3);  // the workers sleep
    }
  }
}

TEST(TaskTeam, TheLowestFailingIndexIsRethrownAfterEveryTaskFinished) {
  irme::TaskTeam team(2);
  std::atomic<int> finished{0};
  try {
    team.run(8, [&](std::size_t i) {
      if (i == 5 || i == 2) throw std::runtime_error("task " + std::to_string(i));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      finished.fetch_add(1);
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 2");
  }
  EXPECT_EQ(finished.load(), 6);
  // The team works on after a failure.
  std::vector<int> out(4, 0);
  team.run(4, [&](std::size_t i) { out[i] = int(i) + 1; });
  EXPECT_EQ(out, (std::vector<int>{1, 2, 3, 4}));
}

}  // namespace
