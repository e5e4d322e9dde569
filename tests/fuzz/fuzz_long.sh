#!/usr/bin/env bash
# Long fuzzing runs (docs/reliability.md#fuzzing): each harness of the asan build in turn, for
# SECONDS each (default 600), under nice 19 and one at a time (the machine is shared). New
# inputs go to build-asan/tests/fuzz/new_inputs/<name>, crashes to .../findings/<name>/; one
# summary line per harness (runs, coverage, outcome) is appended to .../fuzz_long.log.
#   tests/fuzz/fuzz_long.sh [seconds] [harness...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
seconds=${1:-600}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] ||
  harnesses=(scenario vessel trial_csv ppo_profile sac_profile dwa_profile demos checkpoint policy
    chart deploy key_script plot_csv mission_replay ros_cloud)
build=build-asan/tests/fuzz
log=$build/fuzz_long.log
for name in "${harnesses[@]}"; do
  # ros_cloud is built only where ROS 1 is
  [ -x "$build/fuzz_$name" ] || {
    echo "$name: not built, skipped" | tee -a "$log"
    continue
  }
  mkdir -p "$build/new_inputs/$name" "$build/findings/$name"
  out=$build/findings/$name/run.log
  start=$(date -u +%H:%M:%S)
  status=0
  corpora=("$build/new_inputs/$name" "tests/fuzz/corpus/$name")
  # seeds too large to commit, made by the build (the checkpoint's, tests/fuzz/CMakeLists.txt)
  [ -d "$build/generated/$name" ] && corpora+=("$build/generated/$name")
  # libFuzzer caps inputs at 1 MB unless told: a whole checkpoint is 4.3 MB
  max_len=()
  [ "$name" = checkpoint ] && max_len=(-max_len=4400000)
  nice -n 19 "$build/fuzz_$name" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$build/findings/$name/" "${max_len[@]}" "${corpora[@]}" \
    >"$out" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$out" | tail -1 | awk '{print $2}')
  cov=$(grep -o 'cov: [0-9]*' "$out" | tail -1 | awk '{print $2}')
  corpus=$(find "$build/new_inputs/$name" -type f | wc -l)
  outcome=$([ "$status" -eq 0 ] && echo "no finding" || echo "FINDING (exit $status)")
  echo "$name start $start UTC ${seconds}s runs ${runs:-?} cov ${cov:-?} new_inputs $corpus: $outcome" |
    tee -a "$log"
done
