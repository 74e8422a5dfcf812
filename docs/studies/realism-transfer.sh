#!/bin/sh
# The transfer part of docs/studies/realism.md: the paper's and the tuned learner trained in the
# ideal world and evaluated under failures and under limited communication, beside the same
# learner trained with that realism. Paper field, grid world, seeds 1..3; failures are drawn
# anew in every evaluation episode (5 episodes each). Prints one CSV line per run:
#   learner,realism,trained_with,seed,steps_mean,completed_fraction,coverage_mean
# Usage: docs/studies/realism-transfer.sh [FIELDCOV] [OUT]   (defaults: build/fieldcov, runs/realism-transfer)
set -eu
bin=${1:-build/fieldcov}
out=${2:-runs/realism-transfer}
scenario=scenarios/paper-12x12.toml
mkdir -p "$out"
value() { sed -n "s/^  \"$1\": \([^,]*\),\{0,1\}$/\1/p" "$2" | head -n 1; }
echo "learner,realism,trained_with,seed,steps_mean,completed_fraction,coverage_mean"
for learner in paper tuned; do
  for seed in 1 2 3; do
    "$bin" train "$scenario" --learner "$learner" --seed "$seed" --out "$out/ideal-$learner-$seed" --overwrite >/dev/null
    for realism in failures communication; do
      if [ "$realism" = failures ]; then
        set -- --set failures.rate=0.02 --set failures.seed="$seed"
      else
        set -- --set communication.range=2.0
      fi
      "$bin" train "$scenario" --learner "$learner" --seed "$seed" "$@" \
        --out "$out/with-$realism-$learner-$seed" --overwrite >/dev/null
      for trained in ideal "with-$realism"; do
        dir="$out/eval-$realism-$trained-$learner-$seed"
        "$bin" eval "$scenario" --policy "$out/$trained-$learner-$seed/qtable.bin" --episodes 5 \
          --seed "$seed" --max-steps 2000 "$@" --out "$dir" --overwrite >/dev/null
        s="$dir/summary.json"
        echo "$learner,$realism,$trained,$seed,$(value steps_mean "$s"),$(value completed_fraction "$s"),$(value coverage_mean "$s")"
      done
    done
  done
done
