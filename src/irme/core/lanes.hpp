// irme/core/lanes.hpp — the vector lanes of the hot loops (the response engine, core/fast_math).
//
// v4d and v8d are four and eight doubles in the lanes of a GCC/Clang vector (v8l: eight 64-bit
// integers). Functions marked IRME_LANE_CLONES are compiled three times on x86-64 (AVX-512, AVX2
// and the baseline) and the loader picks the best the CPU has. The files that use them are
// compiled with -ffp-contract=off (src/irme/CMakeLists.txt), so no clone fuses a multiply with an
// add: every lane rounds as the scalar code does and results do not depend on the CPU.
#pragma once

namespace irme {

typedef double v4d __attribute__((vector_size(32)));
typedef double v8d __attribute__((vector_size(64)));
typedef long long v8l __attribute__((vector_size(64)));

}  // namespace irme

#if defined(__x86_64__) && defined(__GNUC__) && defined(__ELF__)
#define IRME_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define IRME_LANE_CLONES
#endif
