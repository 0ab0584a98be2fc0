#!/usr/bin/env bash
# The cost of a portable build: the build for this CPU (build/release) against the portable
# one (build/portable), in interleaved rounds on one pinned core, one job at a time:
#   - 8 Panda configurations through the checker's run-time kernel (bench BM_ArmChecker8);
#   - the median RRT-Connect planning time over the Panda MotionBenchMaker problems;
# and, in the portable build, the same figures per kernel this CPU runs (REPLAN_SIMD), and
# the block check at 1, 4, 8 and 16 lanes (BM_ArmBlock, compiled for this CPU).
# Needs the shared Panda model and problems (../shared or REPLAN_SHARED_DIR).
# Usage: scripts/bench-portable.sh [ROUNDS] [CORE]. Run it on an idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-3}"
core="${2:-1}"
shared="${REPLAN_SHARED_DIR:-../shared}"
urdf="$shared/robots/panda/panda_spherized.urdf"
srdf="$shared/robots/panda/panda.srdf"
problems="$shared/mbm/panda"
[ -f "$urdf" ] && [ -d "$problems" ] || { echo "bench-portable: no Panda model or problems under $shared" >&2; exit 2; }
for b in release portable; do
  [ -x "build/$b/replan" ] && [ -x "build/$b/bench/replan_bench" ] ||
    { echo "bench-portable: build/$b is missing: cmake --preset $b && cmake --build --preset $b" >&2; exit 2; }
done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
pin=(taskset -c "$core")

block() {  # build, kernel ("" = default): prints "wall_ns cpu_ns" of BM_ArmChecker8/free_only:1
  REPLAN_SIMD="$2" "${pin[@]}" "build/$1/bench/replan_bench" --benchmark_filter='BM_ArmChecker8/free_only:1$' \
    --benchmark_repetitions=5 --benchmark_min_time=0.2 --benchmark_format=json 2>/dev/null |
    /usr/bin/python3 -c 'import json,sys; b=[x for x in json.load(sys.stdin)["benchmarks"] if x.get("aggregate_name")=="median"][0]; print(b["real_time"], b["cpu_time"])'
}
plan() {  # build, kernel: prints the median planning time (us) over all problems
  REPLAN_SIMD="$2" "${pin[@]}" "build/$1/replan" bench mbm --robot "$urdf" --srdf "$srdf" --problems "$problems" \
    --planner rrt-connect --quiet --json "$out/mbm.json" >/dev/null
  /usr/bin/python3 -c 'import json,sys; r=[x for x in json.load(open(sys.argv[1]))["rows"] if x["family"]=="all"][0]; print(r["median_time_us"])' "$out/mbm.json"
}

echo "round | native block ns (cpu) | portable block ns (cpu) | ratio | native plan p50 us | portable plan p50 us | ratio"
for r in $(seq 1 "$rounds"); do
  read -r nb nbc < <(block release "")
  read -r pb pbc < <(block portable "")
  np=$(plan release "")
  pp=$(plan portable "")
  /usr/bin/python3 -c "import sys; r,nb,nbc,pb,pbc,np,pp=sys.argv[1:]; print(f'{r} | {float(nb):.0f} ({float(nbc):.0f}) | {float(pb):.0f} ({float(pbc):.0f}) | {float(pb)/float(nb):.3f} | {float(np):.1f} | {float(pp):.1f} | {float(pp)/float(np):.3f}')" \
    "$r" "$nb" "$nbc" "$pb" "$pbc" "$np" "$pp"
done

echo
echo "portable build, per kernel: kernel | lanes | block ns (cpu) | plan p50 us"
for k in $(build/portable/replan --version | sed -n 's/.*compiled: \([^;]*\);.*/\1/p' | tr -d ','); do
  if REPLAN_SIMD="$k" build/portable/replan --version >/dev/null 2>&1; then
    read -r b bc < <(block portable "$k")
    p=$(plan portable "$k")
    lanes=$(REPLAN_SIMD="$k" build/portable/replan --version | sed -n 's/.*(\([0-9]*\) lanes.*/\1/p')
    echo "$k | $lanes | $(printf '%.0f (%.0f)' "$b" "$bc") | $p"
  else
    echo "$k | - | not run: this CPU lacks it | -"
  fi
done

echo
echo "block check by width (build/release, this CPU's instructions): BM_ArmBlock, random configurations"
"${pin[@]}" build/release/bench/replan_bench --benchmark_filter='BM_ArmBlock<[0-9]+>/free_only:[01]/parts:0$' \
  --benchmark_min_time=0.3 2>/dev/null | grep BM_ArmBlock
