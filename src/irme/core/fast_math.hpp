// irme/core/fast_math.hpp — e^x and ln x over arrays, eight lanes at a time.
//
// The design run's distress sums take about ten million exponentials (strains to powers of a
// reference strain, log strains back to strains). exp_in_place computes them in vector lanes
// (core/lanes.hpp: AVX-512 or AVX2 clones, chosen at run time, about 4× std::exp's speed):
// Cody–Waite reduction x = k·ln 2 + r, |r| <= ln2/2, the degree-13 Taylor polynomial of e^r
// (truncation below 1e-17) by Estrin's scheme, times 2^k. Within 2 ulp of std::exp (test
// FastMath.*), the same bits on every CPU (no fused multiply-add). Below −708.39 (results under
// the smallest normal double, e^{−inf}) the result is 0; above 709 (near or past the largest
// double, +inf) and for NaN it is std::exp's.
#pragma once

#include <cstddef>

namespace irme {

// x[i] = e^{x[i]} for i < n.
void exp_in_place(double* x, std::size_t n);

// x[i] = ln x[i] for i < n: x = 2^e·m, m in [√½, √2), ln m = 2·atanh(s), s = (m − 1)/(m + 1),
// by its series in s² to s²⁰ (truncation below 1e-18, fdlibm's arrangement), plus e·ln 2 in two
// parts. Within 2 ulp of std::log (test FastMath.*), the same bits on every CPU; arguments that
// are not positive normal finite numbers (0, negatives, subnormals, +inf, NaN) are std::log's.
void log_in_place(double* x, std::size_t n);

}  // namespace irme
