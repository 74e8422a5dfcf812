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
run=runs/paper-12x12-grid-N3-d2-s1
./build/fieldcov train scenarios/paper-12x12.toml --robots 3 --delta 2 --seed 1 --out "$run" --overwrite
echo "== fieldcov: a video of the trained robots covering the field (greedy policy) =="
./build/fieldcov eval scenarios/paper-12x12.toml --policy "$run/qtable.bin" --episodes 1 \
  --video "$run/greedy.mp4" --fps 4 --size 640x640 --quiet
echo "== where everything is =="
echo "  $run/summary.md           Table-I style row (and the paper's row)"
echo "  $run/learning-curve.png   steps per episode, moving average, parity bound (also .svg)"
echo "  $run/coverage.png         final greedy episode, cells coloured by the robot that covered them"
echo "  $run/greedy.mp4           video of the trained robots"
echo "  $run/episodes.csv, summary.json, qtable.bin"
