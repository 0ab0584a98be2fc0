#!/usr/bin/env bash
# The earlier default (before experiment files): per-run-set `replan run` commands. Both RRT-Connect variants on every built-in world at
# planning budgets of 1 ms, 0.1 ms and 0.01 ms (100 runs each; random rectangles: worlds 1-5, 20 runs
# each), then a report rebuilt from the raw summaries.
# Usage: run-sets.sh REPLAN_BINARY OUTPUT_DIR   (env: BUDGETS, SEED)
set -euo pipefail
replan=${1:?usage: run-sets.sh REPLAN_BINARY OUTPUT_DIR}
out=${2:?usage: run-sets.sh REPLAN_BINARY OUTPUT_DIR}
budgets=${BUDGETS:-0.001 0.0001 0.00001}
seed=${SEED:-1}
planners=(rrt-connect rrt-connect-smoothed)
mkdir -p "$out"

summaries=()
run_set() {  # world world-seed runs label budget
  local world=$1 wseed=$2 runs=$3 label=$4 budget=$5
  for p in "${planners[@]}"; do
    local base="$out/${label}_${p}_${budget}s"
    echo "running $label $p budget ${budget}s ($runs runs)"
    "$replan" run --world "$world" --world-seed "$wseed" --planner "$p" --budget "$budget" \
      --runs "$runs" --seed "$seed" --quiet --summary "$base.summary.json" \
      --trace "$base.trace.json" --svg "$base.svg" >/dev/null
    summaries+=("$base.summary.json")
  done
}

for b in $budgets; do
  run_set wall-gap 1 100 wall-gap "$b"
  run_set double-enclosure 1 100 double-enclosure "$b"
  for w in 1 2 3 4 5; do run_set random-rectangles "$w" 20 "random-rectangles-$w" "$b"; done
done

echo
"$replan" report "${summaries[@]}" --out "$out/report.md"
echo
echo "report: $out/report.md; raw results (*.summary.json, *.trace.json) and pictures of each first run (*.svg) in $out/"
