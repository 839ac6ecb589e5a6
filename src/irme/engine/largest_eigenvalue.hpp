// irme/engine/largest_eigenvalue.hpp — the largest eigenvalue of many symmetric 3×3 tensors.
//
// The group responder needs the largest principal strain of every superposed tensor at the
// asphalt bottoms (about 400 000 per design run). Smith's closed form (1961):
//   q = tr(A)/3,  p² = ‖A − qI‖²_F / 6,  cos θ = det((A − qI)/p) / 2,  λ_max = q + 2p·cos(θ/3),
// with cos(θ/3) = C(√((1 + cos θ)/2)), C(s) = cos(⅔·acos s), which is analytic on [0, 1]: a
// Chebyshev series of degree 20 (coefficients computed once; truncation below 1e-17) replaces the
// trigonometric calls, so a loop the compiler vectorises (AVX-512/AVX2 clones, core/lanes.hpp)
// computes eight tensors at a time, the same bits on every CPU. Where the two largest eigenvalues
// nearly coincide (cos(θ/2) < 1e-3) the cubic's root is ill-conditioned — any closed form, Eigen's
// computeDirect included, loses accuracy like 1e-16·‖A‖/gap — and those tensors go to Eigen's
// iterative solver. Accuracy (test LargestEigenvalue.*): within 1e-13 of ‖A‖ against the iterative
// solver for any gap. p = 0 (a multiple of I) gives q.
#pragma once

#include <cstddef>

namespace irme::engine {

// out[i] = the largest eigenvalue of the tensor (xx[i], yy[i], zz[i], xy[i], xz[i], yz[i]).
void largest_eigenvalues(const double* xx, const double* yy, const double* zz, const double* xy, const double* xz,
                         const double* yz, double* out, std::size_t n);

}  // namespace irme::engine
