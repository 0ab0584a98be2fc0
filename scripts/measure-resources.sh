#!/usr/bin/env bash
# Time and peak memory of replan at sizes far beyond the shipped experiments: a world of 10,000
# rectangles, a run of about 1000 queries, an experiment of 100,000 runs, a 2-million-point
# cloud. Prints one Markdown table (wall s, CPU s = user + sys, peak resident MB) for the
# README's resource table. Writes only inside WORK (default: a fresh temporary directory, removed
# at the end).
#   usage: scripts/measure-resources.sh [BUILD_DIR (default build/release)] [WORK]
# Measure on an idle machine: `taskset -c 0,1 scripts/measure-resources.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
replan=$build/replan
bench=$build/bench/replan_bench
[ -x "$replan" ] || { echo "measure-resources: no $replan (build first: make build)" >&2; exit 2; }
if [ -n "${2:-}" ]; then
  work=$2
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

# name, then the command: one table row from GNU time's wall, user, sys and max RSS (KB).
row() {
  local name=$1
  shift
  /usr/bin/time -f '%e %U %S %M' -o "$work/time.txt" "$@" >"$work/out.txt" 2>"$work/err.txt" || {
    echo "measure-resources: '$name' failed: $*" >&2
    cat "$work/err.txt" >&2
    exit 1
  }
  read -r wall user sys kb <"$work/time.txt"
  awk -v n="$name" -v w="$wall" -v u="$user" -v s="$sys" -v k="$kb" \
    'BEGIN { printf "| %s | %.2f | %.2f | %.0f |\n", n, w, u + s, k / 1024 }'
}

# 10,000 rectangles of side 0.004 on a 100 x 100 grid of cells 0.01 apart in [-0.5, 0.5]^2,
# each shifted at random inside its cell (seeded): corridors at least 0.004 wide everywhere,
# start and goal free.
/usr/bin/awk 'BEGIN {
  srand(7)
  print "name = \"grid-10000\"\nbounds = { lo = [-0.5, -0.5], hi = [0.5, 0.5] }"
  print "start = [-0.4985, -0.4985]\ngoal = [0.4985, 0.4985]\nsensor_range = 0.05"
  for (i = 0; i < 100; ++i) for (j = 0; j < 100; ++j) {
    x = -0.5 + 0.01 * i + 0.002 + 0.002 * rand(); y = -0.5 + 0.01 * j + 0.002 + 0.002 * rand()
    printf "[[rectangles]]\nlo = [%.6f, %.6f]\nhi = [%.6f, %.6f]\n", x, y, x + 0.004, y + 0.004
  }
}' >"$work/grid-10000.toml"

# 100,000 runs: 100 random-rectangles worlds x 1000 runs, one planner at 0.1 ms.
cat >"$work/runs-100000.toml" <<'EOF'
name = "runs-100000"
runs = 1000
budgets = [0.0001]
[[planners]]
name = "rrt-connect"
[[worlds]]
world = "random-rectangles"
seeds = { first = 1, count = 100 }
EOF

echo "| case | wall s | CPU s | peak MB |"
echo "|---|---:|---:|---:|"
row "world of 10,000 rectangles: \`world check\` (bounds, overlaps, exact path existence)" \
  "$replan" world check "$work/grid-10000.toml"
row "world of 10,000 rectangles: one run of AORRTC at 100 ms per query" \
  "$replan" run --world "$work/grid-10000.toml" --planner aorrtc --budget 0.1 --quiet
row "one run of about 2900 queries (Wall Gap, sensor range 0.0003), with \`--trace\`" \
  "$replan" run --world wall-gap --planner rrt-connect --sensor-range 0.0003 --max-queries 100000 \
  --trace "$work/trace.json" --quiet
row "10,000 runs of RRT-Connect at 0.1 ms with \`--trace\`" \
  "$replan" run --world random-rectangles --planner rrt-connect --budget 0.0001 --runs 10000 \
  --trace "$work/trace-10000.json" --quiet
row "experiment of 100,000 runs: \`experiment run --jobs 2\`" \
  "$replan" experiment run "$work/runs-100000.toml" --db "$work/runs.sqlite" --jobs 2 --quiet
row "experiment of 100,000 runs: \`experiment run\` again (resume: nothing left)" \
  "$replan" experiment run "$work/runs-100000.toml" --db "$work/runs.sqlite" --quiet
row "experiment of 100,000 runs: \`experiment report --no-figures\`" \
  "$replan" experiment report "$work/runs.sqlite" --out "$work/report" --no-figures --quiet
if [ -x "$bench" ]; then
  row "2,000,000-point cloud (a table scene at 1.9 mm): sample, filter, CAPT build, 4M sphere queries" \
    "$bench" --benchmark_filter='CaptHugeCloud/cloud:0/points:2000000'
fi
