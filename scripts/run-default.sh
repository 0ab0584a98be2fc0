#!/usr/bin/env bash
# The main job: the default experiment (experiments/default.toml) into a fresh results
# database, then the report (Table I per budget in Markdown and LaTeX, figures, report.md).
# Usage: run-default.sh REPLAN_BINARY OUTPUT_DIR
#   env: EXPERIMENT=FILE.toml, JOBS_EXPERIMENT=N, ORACLE=0 (skip the exact optima: no suboptimality),
#        FORMATS=png,svg,pdf (vector copies of the figures too; slower)
set -euo pipefail
replan=${1:?usage: run-default.sh REPLAN_BINARY OUTPUT_DIR}
out=${2:?usage: run-default.sh REPLAN_BINARY OUTPUT_DIR}
here=$(cd "$(dirname "$0")/.." && pwd)
experiment=${EXPERIMENT:-$here/experiments/default.toml}
jobs=${JOBS_EXPERIMENT:-1}   # one run at a time: planning budgets are wall-clock
oracle=()
if [ "${ORACLE:-1}" != 0 ]; then oracle=(--oracle); fi   # suboptimality against the exact optimum
mkdir -p "$out"
db="$out/$(basename "$experiment" .toml).sqlite"
rm -f "$db" "$db-wal" "$db-shm"   # a fresh run each time (re-run the command by hand to resume)

"$replan" experiment run "$experiment" --db "$db" --jobs "$jobs" "${oracle[@]}"
echo
"$replan" experiment report "$db" --out "$out" --formats "${FORMATS:-png}"
echo
echo "report: $out/report.md (tables table-*.md / table-*.tex, figures in $out/figures/); results database: $db"
