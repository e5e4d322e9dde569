#!/usr/bin/env bash
# Regenerates docs/results/: the paper's curriculum (phase 1 for 100,000 steps, then phase 2 for
# 200,000) trained with ppo, ppo-demo in the paper's mode and ppo-demo in bc mode, seeds 1-3;
# reward and success curves with their seed spread; and each final policy's 100-episode
# evaluation on phase 2. About 10 minutes on 2 cores. docs/results.md shows and explains them.
#
#   tools/learning_curves.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
out="${2:-$root/docs/results}"
runs="${RUNS_DIR:-$build/learning_curves}"
usv="$build/usv"
seeds=(1 2 3)
mkdir -p "$out" "$runs"

declare -A options=(
  [ppo]="--algo ppo"
  [ppo-demo-paper]="--algo ppo-demo --demo-mode paper"
  [ppo-demo-bc]="--algo ppo-demo --demo-mode bc"
)
methods=(ppo ppo-demo-paper ppo-demo-bc)

table="$out/evaluation.csv.tmp"
echo "method,seed,train_seconds,episodes,success,collision,lost" > "$table"
for method in "${methods[@]}"; do
  for seed in "${seeds[@]}"; do
    dir="$runs/$method-$seed"
    rm -rf "$dir"
    # shellcheck disable=SC2086  # the options are words
    "$usv" train --curriculum paper ${options[$method]} --seed "$seed" --out "$dir" --quiet \
      > "$dir.log"
    seconds=$(awk -F, 'END { print $2 }' "$dir/metrics.csv")  # wall_s of the last update
    eval_json=$("$usv" eval --scenario phase2 --policy "$dir/policy.usvpol" --episodes 100 \
      --seed 1000 --json)
    counts=$(echo "$eval_json" | sed -E 's/.*"episodes":([0-9]+),"success":([0-9]+),"collision":([0-9]+),"lost":([0-9]+).*/\1,\2,\3,\4/')
    echo "$method,$seed,$seconds,$counts" >> "$table"
    echo "$method seed $seed: ${seconds%.*} s, eval (episodes,success,collision,lost) $counts"
  done
done
mv "$table" "$out/evaluation.csv"

series=()
for method in "${methods[@]}"; do
  list=""
  for seed in "${seeds[@]}"; do list+="${list:+,}$runs/$method-$seed"; done
  series+=(--runs "$list" --label "$method")
done
# Fig. 16: the first four test episodes of the bc policy of seed 1
"$usv" eval --scenario phase2 --policy "$runs/ppo-demo-bc-1/policy.usvpol" --episodes 100 \
  --seed 1000 --picture "$out/trajectories_phase2.svg" --picture-episodes 4 > /dev/null
for column in mean_return success_rate collision_rate; do
  "$usv" plot curves "${series[@]}" --column "$column" \
    --title "Curriculum: phase 1 (0-100k steps), phase 2 (100k-300k); 3 seeds" \
    --out "$out/curriculum_$column.svg"
done
echo "wrote $out"
