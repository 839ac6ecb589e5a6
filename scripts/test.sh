#!/usr/bin/env bash
# Builds irme (Release, warnings as errors) and runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh -DIRME_WERROR=ON
ctest --test-dir build --output-on-failure -j"$(nproc)"
