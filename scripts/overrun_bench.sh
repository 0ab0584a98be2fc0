#!/usr/bin/env bash
# Deadline overruns with and without --realtime, on an idle and on a loaded CPU.
#
#   scripts/overrun_bench.sh [REPLAN_BINARY]
#
# Runs `replan run` (wall-gap, aorrtc, 1 ms budget by default) on one CPU, four ways: idle or
# with LOAD busy loops started by this script on the same CPU, each with and without --realtime;
# reads the traces and prints, per case, the queries, the overrun p99 / p99.9 / max and the
# preempted queries. Environment: CPU (default 1), RUNS (500), LOAD (2 busy loops), WORLD
# (wall-gap), PLANNER (aorrtc), BUDGET (0.001). The busy loops are this script's own children,
# stopped by their process ids when it exits.
set -euo pipefail

REPLAN=${1:-build/rel/replan}
CPU=${CPU:-1}
RUNS=${RUNS:-500}
LOAD=${LOAD:-2}
WORLD=${WORLD:-wall-gap}
PLANNER=${PLANNER:-aorrtc}
BUDGET=${BUDGET:-0.001}
[[ -x $REPLAN ]] || { echo "overrun_bench: no replan binary at '$REPLAN'" >&2; exit 2; }
command -v taskset >/dev/null || { echo "overrun_bench: needs taskset (util-linux)" >&2; exit 2; }

work=$(mktemp -d)
loops=()
stop_loops() {
  for pid in "${loops[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${loops[@]}"; do wait "$pid" 2>/dev/null || true; done
  loops=()
}
trap 'stop_loops; rm -rf "$work"' EXIT

start_loops() {
  for ((i = 0; i < LOAD; ++i)); do
    taskset -c "$CPU" bash -c 'while :; do :; done' &
    loops+=($!)
  done
  sleep 0.2
}

# run NAME [--realtime]: one run set, its trace in $work/NAME.json and stderr in $work/NAME.err.
run_case() {
  local name=$1
  shift
  taskset -c "$CPU" "$REPLAN" run --world "$WORLD" --planner "$PLANNER" --budget "$BUDGET" --runs "$RUNS" \
    --quiet --trace "$work/$name.json" "$@" >"$work/$name.out" 2>"$work/$name.err"
}

run_case idle-plain
run_case idle-realtime --realtime
start_loops
run_case loaded-plain
run_case loaded-realtime --realtime
stop_loops

echo "replan run --world $WORLD --planner $PLANNER --budget $BUDGET --runs $RUNS on CPU $CPU;" \
  "loaded = $LOAD busy loops on the same CPU"
grep -h '^realtime:' "$work/idle-realtime.err" || true
python3 - "$work" "$BUDGET" <<'EOF'
import json, math, sys
work, budget = sys.argv[1], float(sys.argv[2])

def quantile(v, q):  # linear interpolation between order statistics
    v = sorted(v)
    if not v:
        return float("nan")
    x = q * (len(v) - 1)
    lo = math.floor(x)
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (x - lo) * (v[hi] - v[lo])

print(f"{'case':<18} {'queries':>8} {'p99 us':>9} {'p99.9 us':>9} {'max us':>9} {'preempted':>14}")
for case in ["idle-plain", "idle-realtime", "loaded-plain", "loaded-realtime"]:
    with open(f"{work}/{case}.json") as f:
        trace = json.load(f)
    over, pre = [], 0
    for run in trace["runs"]:
        for q in run["query_records"]:
            over.append(q["overrun"])
            pre += q["planning_time"] - q.get("cpu_time", q["planning_time"]) > 0.5 * budget
    n = len(over)
    print(f"{case:<18} {n:>8} {quantile(over, 0.99) * 1e6:>9.1f} {quantile(over, 0.999) * 1e6:>9.1f} "
          f"{max(over) * 1e6:>9.1f} {pre:>6} ({100.0 * pre / max(n, 1):.2f}%)")
EOF
