#!/usr/bin/env bash
# Set-up, build (Release, warnings as errors), and the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFIELDCOV_BUILD_TESTS=ON -DFIELDCOV_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
