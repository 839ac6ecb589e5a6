#!/usr/bin/env bash
# Builds irme (Release, warnings as errors) and runs the whole test suite: ctest, then the Python
# module's pytest suite (python/tests) with the interpreter the module was built for; then builds
# the library and the tests again in build-asan/ with AddressSanitizer and UndefinedBehaviorSanitizer
# (-O1, benchmarks, examples and the Python module off) and runs ctest there too
# (IRME_SKIP_ASAN=1 skips that part).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DIRME_WERROR=ON
ctest --test-dir build --output-on-failure -j"$(nproc)"

# pytest: skipped (with the reason) only when the Python module was not built or pytest is missing.
py=$(sed -n 's/^IRME_PYTHON_EXECUTABLE:INTERNAL=//p' build/CMakeCache.txt 2>/dev/null || true)
if [ -z "$py" ]; then
  echo "pytest: SKIPPED: the Python module was not built (needs pybind11-dev, python3-dev, python3-numpy; see cmake output)"
elif ! "$py" -c "import pytest" 2>/dev/null; then
  echo "pytest: SKIPPED: $py has no pytest (install python3-pytest)"
else
  PYTHONPATH="$PWD/build/python${PYTHONPATH:+:$PYTHONPATH}" IRME_BUILD_DIR="$PWD/build" \
    "$py" -m pytest -q -rs -p no:cacheprovider python/tests
fi

# The sanitizer build: warnings are not errors there (GCC 12's -Wmaybe-uninitialized reports false
# positives inside libstdc++'s <regex> under -fsanitize); the Release build above enforces -Werror.
if [ "${IRME_SKIP_ASAN:-0}" != 1 ]; then
  generator=(); command -v ninja >/dev/null && [ ! -f build-asan/Makefile ] && generator=(-G Ninja)
  launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  cmake -S . -B build-asan "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DIRME_SANITIZERS="address;undefined" -DIRME_WERROR=OFF \
        -DIRME_BUILD_BENCHMARKS=OFF -DIRME_BUILD_EXAMPLES=OFF -DIRME_BUILD_PYTHON=OFF >/dev/null
  cmake --build build-asan -j"$(nproc)"
  # The packaging test installs and builds a consumer project: nothing a sanitizer adds to. The
  # MPI batch test runs with leak detection off: LeakSanitizer reports OpenMPI's own start-up
  # allocations (libmpi and its plugins), not irme's; AddressSanitizer and UBSan still watch it.
  export ASAN_OPTIONS=abort_on_error=1:strict_string_checks=1 UBSAN_OPTIONS=print_stacktrace=1
  ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=1 \
    ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E '^(packaging\.|batch\.mpi$)'
  if ctest --test-dir build-asan -N -R '^batch\.mpi$' | grep -q 'batch.mpi'; then
    ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0 ctest --test-dir build-asan --output-on-failure -R '^batch\.mpi$'
  fi
fi
