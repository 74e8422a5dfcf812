#!/usr/bin/env bash
# Set-up, Release build, then the main job on the bundled default scenario.
# With arguments, runs `fieldcov ARGS...` instead of the default job.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFIELDCOV_BUILD_TESTS=OFF >/dev/null
cmake --build build --target fieldcov -j "$(nproc)"
if [ $# -gt 0 ]; then
  exec ./build/fieldcov "$@"
fi
echo "== fieldcov: training the paper's field (3 robots, delta 2, 1000 episodes) =="
./build/fieldcov train scenarios/paper-12x12.toml --robots 3 --delta 2 --seed 1
