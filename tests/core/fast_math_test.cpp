// exp_in_place and log_in_place (irme/core/fast_math.hpp) against std::exp and std::log. exp: within 2 ulp over the range it computes
// itself, 0 below it, std::exp's values above it (overflow, +inf) and for NaN, and the same values
// whether an argument is in a vector's lanes or alone. log: within 2 ulp over 600 decades, std::log's
// values for arguments that are not positive normal finite numbers.
#include "irme/core/fast_math.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace {

std::int64_t ulps(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(FastMath, ExpWithinTwoUlpOfStdExp) {
  std::mt19937_64 rng(7);
  std::vector<double> x;
  for (const double range : {1e-6, 0.5, 5.0, 50.0, 700.0}) {
    std::uniform_real_distribution<double> d(-range, range);
    for (int i = 0; i < 200000; ++i) x.push_back(d(rng));
  }
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.5 * std::log(2.0), -708.39, 709.0, 1e-300}) x.push_back(v);
  std::vector<double> y = x;
  irme::exp_in_place(y.data(), y.size());
  std::int64_t worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, ulps(y[i], std::exp(x[i])));
  EXPECT_LE(worst, 2);
  RecordProperty("worst_ulps", static_cast<int>(worst));
}

TEST(FastMath, ExpOutsideTheRangeIsStdExp) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x = {-inf, inf, -710.0, -745.0, -800.0, 709.5, 709.78, 710.0, std::nan(""), 1.0, 2.0, -3.0, 4.0, 5.0, 6.0, 7.0};
  std::vector<double> y = x;
  irme::exp_in_place(y.data(), y.size());
  EXPECT_EQ(y[0], 0.0);
  EXPECT_EQ(y[1], inf);
  for (std::size_t i = 5; i < 8; ++i) EXPECT_EQ(y[i], std::exp(x[i])) << x[i];
  EXPECT_TRUE(std::isnan(y[8]));
  for (std::size_t i = 9; i < x.size(); ++i) EXPECT_LE(ulps(y[i], std::exp(x[i])), 2) << x[i];
  // Below −708.39 (std::exp's subnormal results) the result is 0, in an array without a value
  // above the range as in one with.
  for (std::size_t i = 2; i < 5; ++i) EXPECT_EQ(y[i], 0.0) << x[i];
  std::vector<double> low = {-inf, -710.0, -745.0, -1.0};
  irme::exp_in_place(low.data(), low.size());
  EXPECT_EQ(low, (std::vector<double>{0.0, 0.0, 0.0, std::exp(-1.0)}));
}

TEST(FastMath, ExpBlocksAndTailGiveTheSameValues) {
  std::vector<double> x(29);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = -3.0 + 0.37 * double(i);
  std::vector<double> all = x;
  irme::exp_in_place(all.data(), all.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double one = x[i];
    irme::exp_in_place(&one, 1);
    EXPECT_EQ(one, all[i]) << i;
  }
}

TEST(FastMath, LogWithinTwoUlpOfStdLog) {
  std::mt19937_64 rng(11);
  std::vector<double> x;
  for (const double decades : {1e-12, 1e-3, 1.0, 10.0, 300.0}) {
    std::uniform_real_distribution<double> d(-decades, decades);
    for (int i = 0; i < 200000; ++i) x.push_back(std::pow(10.0, d(rng)));
  }
  for (double v : {1.0, 2.0, 0.5, std::sqrt(2.0), std::nextafter(std::sqrt(2.0), 2.0), 1e-300, 1e300, 2.2250738585072014e-308}) x.push_back(v);
  std::vector<double> y = x;
  irme::log_in_place(y.data(), y.size());
  std::int64_t worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, ulps(y[i], std::log(x[i])));
  EXPECT_LE(worst, 2);
  EXPECT_EQ(y[x.size() - 8], 0.0);  // ln 1 = 0 exactly
  RecordProperty("worst_ulps", static_cast<int>(worst));
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> odd = {0.0, -1.0, 1e-310, inf, std::nan(""), 3.0};
  irme::log_in_place(odd.data(), odd.size());
  EXPECT_EQ(odd[0], -inf);
  EXPECT_TRUE(std::isnan(odd[1]));
  EXPECT_EQ(odd[2], std::log(1e-310));
  EXPECT_EQ(odd[3], inf);
  EXPECT_TRUE(std::isnan(odd[4]));
  EXPECT_LE(ulps(odd[5], std::log(3.0)), 2);
}

}  // namespace
