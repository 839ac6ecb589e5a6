// The design run's array kernels against the library calls they replace, in the same run:
// core/fast_math (e^x, ln x over arrays) against std::exp / std::log element by element, and
// engine::largest_eigenvalues against Eigen's closed-form SelfAdjointEigenSolver::computeDirect.
// Sizes as in a design period: 700 values (a group's brackets × outputs), 70 tensors (a
// reference solve's principal outputs). Time per element in the counters.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "irme/core/fast_math.hpp"
#include "irme/engine/largest_eigenvalue.hpp"

namespace {

std::vector<double> uniform(std::size_t n, double lo, double hi) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> x(n);
  for (auto& v : x) v = d(rng);
  return x;
}

// Time per element over `n` elements in the counter `name`.
void per_element(benchmark::State& state, const char* name, double n) {
  state.counters[name] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// f(y, n) over a fresh copy y of 700 values uniform in [lo, hi] per iteration.
template <class F>
void over_array(benchmark::State& state, double lo, double hi, F f) {
  const auto x = uniform(700, lo, hi);
  std::vector<double> y(x.size());
  for (auto _ : state) {
    y = x;
    f(y.data(), y.size());
    benchmark::DoNotOptimize(y.data());
  }
  per_element(state, "ns_per_value", double(x.size()));
}

void BM_ExpInPlace(benchmark::State& state) { over_array(state, -20.0, 5.0, irme::exp_in_place); }
BENCHMARK(BM_ExpInPlace);

void BM_StdExp(benchmark::State& state) {
  over_array(state, -20.0, 5.0, [](double* y, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) y[i] = std::exp(y[i]);
  });
}
BENCHMARK(BM_StdExp);

void BM_LogInPlace(benchmark::State& state) { over_array(state, 1e-3, 1e3, irme::log_in_place); }
BENCHMARK(BM_LogInPlace);

void BM_StdLog(benchmark::State& state) {
  over_array(state, 1e-3, 1e3, [](double* y, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) y[i] = std::log(y[i]);
  });
}
BENCHMARK(BM_StdLog);

struct Tensors {
  std::vector<double> c[6];
  explicit Tensors(std::size_t n) {
    for (int k = 0; k < 6; ++k) c[k] = uniform(n, k < 3 ? -1e-4 : -3e-5, k < 3 ? 1e-4 : 3e-5);
    for (auto& v : c[5]) v *= 0.5;
  }
};

void BM_LargestEigenvalues(benchmark::State& state) {
  const Tensors t(70);
  std::vector<double> out(70);
  for (auto _ : state) {
    irme::engine::largest_eigenvalues(t.c[0].data(), t.c[1].data(), t.c[2].data(), t.c[3].data(), t.c[4].data(), t.c[5].data(),
                                      out.data(), out.size());
    benchmark::DoNotOptimize(out.data());
  }
  per_element(state, "ns_per_tensor", 70.0);
}
BENCHMARK(BM_LargestEigenvalues);

void BM_EigenComputeDirect(benchmark::State& state) {
  const Tensors t(70);
  std::vector<double> out(70);
  for (auto _ : state) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      Eigen::Matrix3d M;
      M << t.c[0][i], t.c[3][i], t.c[4][i], t.c[3][i], t.c[1][i], t.c[5][i], t.c[4][i], t.c[5][i], t.c[2][i];
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(M, Eigen::EigenvaluesOnly);
      out[i] = es.eigenvalues()[2];
    }
    benchmark::DoNotOptimize(out.data());
  }
  per_element(state, "ns_per_tensor", 70.0);
}
BENCHMARK(BM_EigenComputeDirect);

}  // namespace
