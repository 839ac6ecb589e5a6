// e^x and ln x in vector lanes (irme/core/fast_math.hpp).
#include "irme/core/fast_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "irme/core/lanes.hpp"

namespace irme {

namespace {

constexpr double kLog2e = 1.4426950408889634074;
constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 0x3fe62e42fee00000: k·kLn2Hi exact for |k| < 2^11
constexpr double kLn2Lo = 1.90821492927058770002e-10;
constexpr double kRound = 6755399441055744.0;  // 1.5·2^52: x + kRound − kRound rounds x to an integer
constexpr double kLow = -708.39, kHigh = 709.0;

// e^x for x in [kLow, kHigh].
[[gnu::always_inline]] inline double exp_in_range(double x) {
  const double shifted = x * kLog2e + kRound;
  const double k = shifted - kRound;
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // e^r = Σ r^j / j!, j = 0..13, by Estrin's scheme (pairs, then powers r², r⁴, r⁸: a short
  // chain of dependent operations, so that the lanes' multiplies overlap).
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double q0 = 1.0 + r, q1 = 0.5 + r * (1.0 / 6.0), q2 = 1.0 / 24.0 + r * (1.0 / 120.0),
               q3 = 1.0 / 720.0 + r * (1.0 / 5040.0), q4 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
               q5 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0), q6 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const double s0 = q0 + r2 * q1, s1 = q2 + r2 * q3, s2 = q4 + r2 * q5;
  const double p = (s0 + r4 * s1) + r8 * (s2 + r4 * q6);
  // 2^k from the integer in the low bits of `shifted` (−1022 <= k <= 1023 in range).
  std::int64_t bits;
  std::memcpy(&bits, &shifted, sizeof bits);
  bits = (bits - 0x4338000000000000LL + 1023) << 52;
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kMinNormal = 2.2250738585072014e-308, kMaxFinite = 1.7976931348623157e308;

// ln x for a positive normal finite x.
[[gnu::always_inline]] inline double log_normal(double x) {
  std::int64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const std::int64_t mant = (bits & 0x000fffffffffffffLL) | 0x3ff0000000000000LL;
  double m;
  std::memcpy(&m, &mant, sizeof m);
  const bool high = m > kSqrt2;
  m = high ? 0.5 * m : m;
  // The exponent field as a double without an integer conversion (2^52 + field − 2^52), which
  // AVX-512F has no vector instruction for.
  const std::int64_t field = (bits >> 52) | 0x4330000000000000LL;
  double e;
  std::memcpy(&e, &field, sizeof e);
  e = (e - 4503599627370496.0) - 1023.0 + (high ? 1.0 : 0.0);
  const double f = m - 1.0, s = f / (2.0 + f), z = s * s;
  // ln(1 + f) = 2·atanh s = f − (f²/2 − s·(f²/2 + R)), R = 2z·Σ z^j/(2j + 3), j = 0..9 (fdlibm's
  // arrangement: f exact, the rounding in the small correction; R by Estrin's scheme).
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double q0 = 2.0 / 3.0 + z * (2.0 / 5.0), q1 = 2.0 / 7.0 + z * (2.0 / 9.0), q2 = 2.0 / 11.0 + z * (2.0 / 13.0),
               q3 = 2.0 / 15.0 + z * (2.0 / 17.0), q4 = 2.0 / 19.0 + z * (2.0 / 21.0);
  const double R = z * ((q0 + z2 * q1) + z4 * (q2 + z2 * q3) + z8 * q4);
  const double hfsq = 0.5 * f * f;
  return e * kLn2Hi - ((hfsq - (s * (hfsq + R) + e * kLn2Lo)) - f);
}

}  // namespace

IRME_LANE_CLONES void log_in_place(double* x, std::size_t n) {
  int rare = 0;
  for (std::size_t i = 0; i < n; ++i) rare |= int(!(x[i] >= kMinNormal)) | int(!(x[i] <= kMaxFinite));
  if (rare) {
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] >= kMinNormal && x[i] <= kMaxFinite ? log_normal(x[i]) : std::log(x[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) x[i] = log_normal(x[i]);
}

// Arrays without a value above kHigh or NaN (the usual case) in one loop the compiler vectorises
// (lanes of the clone's width), with 0 below kLow; others value by value, std::exp outside the range.
IRME_LANE_CLONES void exp_in_place(double* x, std::size_t n) {
  int rare = 0;
  for (std::size_t i = 0; i < n; ++i) rare |= int(!(x[i] <= kHigh));
  if (rare) {
    for (std::size_t i = 0; i < n; ++i) x[i] = x[i] < kLow ? 0.0 : x[i] <= kHigh ? exp_in_range(x[i]) : std::exp(x[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double v = x[i];
    const bool low = v < kLow;
    const double e = exp_in_range(low ? kLow : v);
    x[i] = low ? 0.0 : e;
  }
}

}  // namespace irme
