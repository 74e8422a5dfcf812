#!/bin/sh
# The transfer part of docs/studies/realism.md: the paper's and the tuned learner trained in the
# ideal world and evaluated under each kind of realism, beside the same learner trained with it.
# Paper field, seeds 1..3 (SEEDS), 5 evaluation episodes each:
#   failures       grid world, failures.rate 0.02 (failures.seed = the seed)
#   communication  grid world, communication.range 2 cells
#   noise          physics world, noise.actuation.slip 0.1 and noise.localisation.drift 0.05,
#                  NOISE_EPISODES training episodes (default 300: physics training is slow)
# Prints one CSV line per evaluation:
#   learner,realism,trained_with,seed,steps_mean,completed_fraction,coverage_mean
# Usage: docs/studies/realism-transfer.sh [FIELDCOV] [OUT]   (defaults: build/fieldcov, runs/realism-transfer)
# Environment: LEARNERS (default "paper tuned"), REALISMS (default "failures communication noise"),
# SEEDS (default "1 2 3"), NOISE_EPISODES (default 300).
set -eu
bin=${1:-build/fieldcov}
out=${2:-runs/realism-transfer}
scenario=scenarios/paper-12x12.toml
learners=${LEARNERS:-paper tuned}
realisms=${REALISMS:-failures communication noise}
seeds=${SEEDS:-1 2 3}
noise_episodes=${NOISE_EPISODES:-300}
mkdir -p "$out"
value() { sed -n "s/^  \"$1\": \([^,]*\),\{0,1\}$/\1/p" "$2" | head -n 1; }
echo "learner,realism,trained_with,seed,steps_mean,completed_fraction,coverage_mean"
for learner in $learners; do
  for seed in $seeds; do
    for realism in $realisms; do
      case "$realism" in
        failures) world=grid; set -- --set failures.rate=0.02 --set failures.seed="$seed" ;;
        communication) world=grid; set -- --set communication.range=2.0 ;;
        noise) world=physics; set -- --set noise.actuation.slip=0.1 --set noise.localisation.drift=0.05 ;;
        *) echo "unknown realism $realism" >&2; exit 2 ;;
      esac
      train_args="--world $world"
      if [ "$world" = physics ]; then train_args="$train_args --episodes $noise_episodes"; fi
      ideal="ideal-$world-$learner-$seed"
      if [ ! -f "$out/$ideal/summary.json" ]; then
        # shellcheck disable=SC2086
        "$bin" train "$scenario" --learner "$learner" --seed "$seed" $train_args --no-figures \
          --out "$out/$ideal" --overwrite >/dev/null
      fi
      # shellcheck disable=SC2086
      "$bin" train "$scenario" --learner "$learner" --seed "$seed" $train_args "$@" --no-figures \
        --out "$out/with-$realism-$learner-$seed" --overwrite >/dev/null
      for trained in "$ideal" "with-$realism-$learner-$seed"; do
        dir="$out/eval-$realism-$trained"
        "$bin" eval "$scenario" --world "$world" --policy "$out/$trained/qtable.bin" --episodes 5 \
          --seed "$seed" --max-steps 2000 "$@" --out "$dir" --overwrite >/dev/null
        s="$dir/summary.json"
        case "$trained" in ideal-*) label=ideal ;; *) label="with-$realism" ;; esac
        echo "$learner,$realism,$label,$seed,$(value steps_mean "$s"),$(value completed_fraction "$s"),$(value coverage_mean "$s")"
      done
    done
  done
done
