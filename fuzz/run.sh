#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for a bounded time and fails on the first finding.
#
#   fuzz/run.sh [SECONDS] [LIBFUZZER FLAGS...]
#
# SECONDS per target (default 20; 0 = no time limit, e.g. `fuzz/run.sh 0 -runs=10000000`).
# Environment: FUZZ_BUILD (build folder, default build-fuzz), FUZZ_TARGETS (default all five),
# FUZZ_JOBS (targets run at once, default 2), FUZZ_WORK (default $FUZZ_BUILD/fuzz-work). Each
# target reads its seeds from fuzz/corpus/<name>/ (never written) and keeps what it finds in
# $FUZZ_WORK/<name>/corpus/, so a second run starts from the first one's corpus; a crash, leak,
# sanitizer report, timeout (-timeout=15 s) or memory blow-up (-rss_limit_mb=2048) leaves its input
# in $FUZZ_WORK/<name>/ and makes the script exit 1 after printing the report. Build the targets first (docs/fuzzing.md).
set -uo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-20}
[ $# -gt 0 ] && shift
build=${FUZZ_BUILD:-build-fuzz}
targets=${FUZZ_TARGETS:-"scenario movingai qtable sweep actions"}
jobs=${FUZZ_JOBS:-2}
work=${FUZZ_WORK:-$build/fuzz-work}

run_one() {
  local name=$1
  shift
  local bin=$build/fuzz/${name}_fuzz dir=$work/$name
  mkdir -p "$dir/corpus"
  local dict=()
  [ -f "fuzz/$name.dict" ] && dict=(-dict="fuzz/$name.dict")
  # stdin from /dev/null: no input can make a parser block on the terminal.
  "$bin" -max_total_time="$seconds" -timeout=15 -rss_limit_mb=2048 -print_final_stats=1 \
    "${dict[@]}" -artifact_prefix="$dir/" "$@" "$dir/corpus" "fuzz/corpus/$name" \
    </dev/null >"$dir/log" 2>&1
}

summary() {
  local name=$1 log=$work/$1/log
  local runs rate cov
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1)
  printf '%-9s %10s runs %7s exec/s %s\n' "$name" "${runs:-?}" "${rate:-?}" "${cov:-?}"
}

for name in $targets; do
  if [ ! -x "$build/fuzz/${name}_fuzz" ]; then
    echo "fuzz/run.sh: $build/fuzz/${name}_fuzz is missing; build it first:" >&2
    echo "  cmake --build $build --target fuzz_targets" >&2
    exit 2
  fi
done

declare -A pid_of
failed=0
for name in $targets; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  run_one "$name" "$@" &
  pid_of[$name]=$!
done
for name in $targets; do
  if wait "${pid_of[$name]}"; then
    summary "$name"
  else
    failed=1
    echo "== ${name}_fuzz: FINDING (log $work/$name/log) ==" >&2
    grep -A40 -m1 -E '^==[0-9]+==|ERROR: libFuzzer|SUMMARY:|runtime error|deadly signal' \
      "$work/$name/log" >&2 || tail -40 "$work/$name/log" >&2
    ls "$work/$name"/crash-* "$work/$name"/leak-* "$work/$name"/timeout-* "$work/$name"/oom-* \
      "$work/$name"/slow-unit-* 2>/dev/null >&2
  fi
done
exit "$failed"
