// A team of spinning workers for short parallel loops (irme/core/task_team.hpp).
#include "irme/core/task_team.hpp"

#include <limits>

namespace irme {

namespace {

constexpr unsigned kPauses = 4096;  // spins before yielding (a few microseconds)

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

TaskTeam::TaskTeam(unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads - 1);
  for (unsigned k = 1; k < threads; ++k) workers_.emplace_back([this] { worker_loop(); });
}

TaskTeam::~TaskTeam() {
  stop_ = true;
  epoch_.fetch_add(1, std::memory_order_release);
  epoch_.notify_all();
  for (auto& t : workers_) t.join();
}

void TaskTeam::work(std::size_t n) {
  for (std::size_t i; (i = next_.fetch_add(1, std::memory_order_relaxed)) < n;) {
    try {
      (*task_)(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_ || i < error_index_) {
        error_ = std::current_exception();
        error_index_ = i;
      }
    }
  }
}

void TaskTeam::worker_loop() {
  std::uint32_t seen = 0;
  for (;;) {
    // Spin for the next loop (yielding the core after a while, in case threads outnumber cores),
    // then sleep until it is published.
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (unsigned k = 0; epoch_.load(std::memory_order_acquire) == seen; ++k) {
      if (k < kPauses) {
        cpu_relax();
        continue;
      }
      std::this_thread::yield();
      if (std::chrono::steady_clock::now() > until) {
        epoch_.wait(seen, std::memory_order_acquire);
        break;
      }
    }
    seen = epoch_.load(std::memory_order_acquire);
    if (stop_) return;
    work(n_);
    remaining_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

void TaskTeam::run(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (workers_.empty() || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  // The previous loop's workers have all left it (remaining_ was 0): the fields are free.
  task_ = &task;
  n_ = n;
  error_ = nullptr;
  next_.store(0, std::memory_order_relaxed);
  remaining_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
  epoch_.fetch_add(1, std::memory_order_release);
  epoch_.notify_all();
  work(n);
  for (unsigned k = 0; remaining_.load(std::memory_order_acquire) != 0; ++k) {
    if (k < kPauses) cpu_relax();
    else std::this_thread::yield();
  }
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

}  // namespace irme
