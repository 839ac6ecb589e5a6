// irme/core/task_team.hpp — a few threads that run the independent tasks of a short loop.
//
// A design period solves five reference structures and then sums each axle group's distress;
// each of those loops takes tens of microseconds, so threads started per loop (or woken from a
// sleep) would cost more than they save. A TaskTeam keeps its workers for its lifetime: between
// loops they spin for up to kSpin (then sleep on an atomic wait), so the next run() starts them
// within a microsecond.
//
// run(n, task) calls task(i) for every i in [0, n) exactly once, on the calling thread and the
// workers, and returns when all calls have returned. Indices are handed out one at a time in
// increasing order, so the caller may order the tasks longest first. Which thread runs which index
// varies: tasks must be independent (write only their own outputs), and then the results do not
// depend on the team's size. If tasks throw, the exception of the lowest index is rethrown after
// every task has finished. A team of size 1 runs the loop on the caller. One run() at a time (a
// team belongs to one thread); not reentrant from inside a task.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace irme {

class TaskTeam {
 public:
  static constexpr std::chrono::microseconds kSpin{2000};

  // `threads` counts the caller; 0 = the hardware's count.
  explicit TaskTeam(unsigned threads = 1);
  ~TaskTeam();
  TaskTeam(const TaskTeam&) = delete;
  TaskTeam& operator=(const TaskTeam&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }
  void run(std::size_t n, const std::function<void(std::size_t)>& task);

 private:
  void work(std::size_t n);  // claims and runs indices of the current loop
  void worker_loop();

  std::vector<std::thread> workers_;
  std::atomic<std::uint32_t> epoch_{0};   // bumped for each loop (and to stop)
  std::atomic<unsigned> remaining_{0};    // workers that have not finished the current loop
  std::atomic<std::size_t> next_{0};      // next index to hand out
  std::size_t n_ = 0;
  const std::function<void(std::size_t)>* task_ = nullptr;
  bool stop_ = false;
  std::mutex error_mutex_;
  std::size_t error_index_ = 0;
  std::exception_ptr error_;
};

}  // namespace irme
