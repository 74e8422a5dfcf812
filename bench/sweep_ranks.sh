#!/bin/sh
# Trials per second of one sweep against the number of MPI ranks (docs/cluster.md#speed-up).
#
#   bench/sweep_ranks.sh [BUILD_DIR] [RANKS] [SEEDS] [EPISODES] [REPEAT]
#     BUILD_DIR  a build of fieldcov with MPI (default build-mpi)
#     RANKS      the rank counts, quoted (default "1 2 4"; more ranks than cores run
#                oversubscribed: mpirun --oversubscribe --bind-to none)
#     SEEDS      seeds of study/examples/robots-delta.toml (default 2: 48 trials)
#     EPISODES   its learner.episodes (default 300)
#     REPEAT     runs per rank count, the fastest is kept (default 3)
#
# Each run sweeps into a fresh folder (nothing reused) with --jobs 1 per rank; rank 0 computes
# with its own thread too. Printed: a Markdown table of wall time, trials per second, speed-up
# and efficiency per rank against 1 rank, and the workers' mean wait per trial request (rank 0's
# scheduling overhead as a worker sees it), then the mean and largest trial time from
# timings.csv and a projection for 64 ranks from them. Every run's results.csv is checked
# byte-identical to the 1-rank one.
set -eu
build=${1:-build-mpi}
ranks=${2:-"1 2 4"}
seeds=${3:-2}
episodes=${4:-300}
repeat=${5:-3}
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(cd "$build" && pwd)/fieldcov
[ -x "$bin" ] || { echo "sweep_ranks: no fieldcov in $build" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e "s|^scenario = \"[^\"]*\"|scenario = \"$root/scenarios/paper-12x12.toml\"|" \
    -e "s|^seeds = 5|seeds = $seeds|" \
    -e "s|\"learner.episodes\" = 1000|\"learner.episodes\" = $episodes|" \
    "$root/study/examples/robots-delta.toml" >"$work/sweep.toml"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
now() { date +%s.%N; }
calc() { awk "BEGIN { print $* }"; }

echo "| ranks | wall s (best of $repeat) | trials/s | speed-up | efficiency per rank | worker wait per request |"
echo "|---:|---:|---:|---:|---:|---:|"
base=""
trials=0
for p in $ranks; do
  best=""
  wait_ms=""
  r=1
  while [ "$r" -le "$repeat" ]; do
    out="$work/out-$p-$r"
    t0=$(now)
    mpirun --oversubscribe --bind-to none -np "$p" "$bin" sweep "$work/sweep.toml" --out "$out" \
      >"$work/log-$p-$r" 2>&1 || { cat "$work/log-$p-$r" >&2; exit 1; }
    t1=$(now)
    wall=$(calc "$t1 - $t0")
    if [ -z "$best" ] || [ "$(calc "($wall < $best)")" = 1 ]; then
      best=$wall
      wait_ms=$(sed -n 's/.*waited \([0-9.]*\) ms per trial request.*/\1/p' "$work/log-$p-$r")
    fi
    if [ -f "$work/reference.csv" ]; then
      cmp -s "$out/results.csv" "$work/reference.csv" || { echo "results.csv differs at $p ranks" >&2; exit 1; }
    else
      cp "$out/results.csv" "$work/reference.csv"
      cp "$out/timings.csv" "$work/timings.csv"
    fi
    r=$((r + 1))
  done
  trials=$(($(wc -l <"$work/reference.csv") - 1))
  rate=$(calc "$trials / $best")
  [ -n "$base" ] || base=$rate
  speedup=$(calc "$rate / $base")
  eff=$(calc "100 * $speedup / $p")
  printf '| %d | %.2f | %.1f | %.2f | %.0f%% | %s |\n' "$p" "$best" "$rate" "$speedup" \
    "$eff" "${wait_ms:+$wait_ms ms}"
done

# Per-trial times (1-rank run) and the projection.
awk -F, -v ranks=64 -v trials="$trials" '
  NR > 1 { n++; s += $4; if ($4 > m) m = $4 }
  END {
    mean = s / n
    printf "\ntrials: %d, trial time: mean %.3f s, largest %.3f s, sum %.1f s\n", n, mean, m, s
    printf "projection for %d ranks (one trial per rank at a time): wall >= sum / ranks + largest = %.2f s\n", ranks, s / ranks + m
  }' "$work/timings.csv"
