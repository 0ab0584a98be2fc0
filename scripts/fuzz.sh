#!/usr/bin/env bash
# Builds the fuzz targets (in the "asan" preset: clang 14, ASan + UBSan, build/asan) and runs each
# for SECONDS on a copy of its seed corpus, JOBS targets at a time (docs/fuzzing.md).
#   usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 20; 0: replay the regressions only)] [JOBS (default 1)]
#   FUZZ_TARGETS="urdf srdf"  only these targets (default: all of tests/fuzz/CMakeLists.txt)
#   FUZZ_STRICT=1             known, unfixed regressions (tests/fuzz/regressions/known.txt) fail too
#   FUZZ_KEEP_GOING=1         fuzz on past findings (libFuzzer -fork=1 -ignore_crashes ...): every
#                             reproducer of the run is kept and described, deduplicated by message
# First each target replays its regressions, tests/fuzz/regressions/<target>/*, one file at a
# time; a failing file listed in known.txt is reported as KNOWN and does not fail the run (its
# fix has not landed), one not listed is a REGRESSION. Then the fuzzing: the corpus grows in
# build/asan/work/<target>/corpus (never in the source tree), reproducers land in
# build/asan/findings/<target>/. Exits non-zero on any regression or finding (crash, timeout,
# out-of-memory, leak). Per input: at most 1 s (-timeout), 256 MB RSS and 256 MB per malloc.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
jobs=${2:-1}
if ! [[ $seconds =~ ^[0-9]+$ && $jobs =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [JOBS]" >&2
  exit 2
fi
build=build/asan
src=tests/fuzz
limits=(-timeout=1 -rss_limit_mb=256 -malloc_limit_mb=256)

command -v clang++-14 >/dev/null 2>&1 || {
  echo "fuzz.sh: clang++-14 not found (apt-get install clang libfuzzer-14-dev; scripts/install-deps.sh --clang does)" >&2
  exit 2
}
cmake --preset asan >/dev/null
cmake --build --preset asan --target replan_fuzz -j "${FUZZ_BUILD_JOBS:-$jobs}"

# name executable dict, one target a line (written by tests/fuzz/CMakeLists.txt).
declare -A exe dict
names=()
while read -r n e d; do
  exe[$n]=$e
  dict[$n]=$d
  names+=("$n")
done <"$build/tests/fuzz/fuzz_targets.txt"
if [ -n "${FUZZ_TARGETS:-}" ]; then
  for n in $FUZZ_TARGETS; do
    [ -n "${exe[$n]:-}" ] || { echo "fuzz.sh: no fuzz target '$n' (targets: ${names[*]})" >&2; exit 2; }
  done
  read -r -a names <<<"$FUZZ_TARGETS"
fi

# What went wrong, in one line, from a libFuzzer or sanitizer log (an exception: its type and what()).
why() {
  awk '/^(SUMMARY: |==[0-9]+== ?ERROR: |replan fuzz: invalid object|terminate called)|runtime error: / {
         line = $0; if ($0 ~ /^terminate called/ && (getline next_line) > 0 && next_line ~ /what\(\)/) {
           sub(/^ *what\(\): */, "", next_line); line = line ": " next_line }
         if (length(line) > 240) line = substr(line, 1, 240) "..."
         print line; found = 1; exit }
       END { if (!found) exit 1 }' "$1" || echo "exit status $2, see $1"
}

known=$src/regressions/known.txt
is_known() { [ -f "$known" ] && grep -qxF "$1" <(sed -e 's/[[:space:]]*#.*//' -e '/^$/d' "$known"); }

# Replays tests/fuzz/regressions/<name>/*, one file a process. Writes results to $work/regressions.txt.
replay() {
  local n=$1 work=$2 out=$2/regressions.txt f rel status log
  : >"$out"
  [ -d "$src/regressions/$n" ] || return 0
  mkdir -p "$work/replay"
  for f in "$src/regressions/$n"/*; do
    [ -f "$f" ] || continue
    rel=$n/$(basename "$f")
    log=$work/replay/$(basename "$f").log
    status=0
    TMPDIR=$work/tmp "${exe[$n]}" "${limits[@]}" "$f" >"$log" 2>&1 || status=$?
    if [ $status -eq 0 ]; then
      if is_known "$rel"; then echo "FIXED      $rel: passes now; remove it from $known" >>"$out"; else echo "ok         $rel" >>"$out"; fi
    elif is_known "$rel"; then
      echo "KNOWN      $rel: $(why "$log" $status) (log: $log)" >>"$out"
    else
      echo "REGRESSION $rel: $(why "$log" $status) (log: $log)" >>"$out"
    fi
  done
}

# Fuzzes one target for $seconds. Writes its summary to $work/result.txt: executions, and each
# new reproducer with what it does (replayed once to say).
fuzz_one() {
  local n=$1 work=$build/work/$1 findings=$build/findings/$1 rc=0 st args=() units rate f line
  local -a new=()
  rm -rf "$work/tmp" "$work/replay" "$work/describe"
  mkdir -p "$work/corpus" "$work/tmp" "$work/describe" "$findings"
  replay "$n" "$work"
  # The seeds join the work corpus (entries found earlier stay); libFuzzer writes only there.
  cp -n "$src/corpus/$n"/* "$work/corpus/" 2>/dev/null || true
  if [ "$seconds" -eq 0 ]; then  # regressions only
    printf '%-20s %10s\n' "$n" "not fuzzed" >"$work/result.txt"
    return 0
  fi
  if [ "${dict[$n]}" != "-" ]; then args+=("-dict=$src/${dict[$n]}.dict"); fi
  if [ "${FUZZ_KEEP_GOING:-0}" = 1 ]; then args+=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1); fi
  touch "$work/started"
  # timeout(1): a safety net should the fuzzer itself not stop (libFuzzer stops at max_total_time).
  TMPDIR=$work/tmp timeout -k 10 $((2 * seconds + 60)) "${exe[$n]}" "${limits[@]}" -max_total_time="$seconds" \
    -print_final_stats=1 -artifact_prefix="$findings/" "${args[@]}" "$work/corpus" >"$work/fuzz.log" 2>&1 || rc=$?
  if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then echo "fuzz.sh: killed after $((2 * seconds + 60)) s" >>"$work/fuzz.log"; fi
  if [ "${FUZZ_KEEP_GOING:-0}" = 1 ]; then  # the parent's last status line: "#N: cov: ... exec/s: R ..."
    line=$(grep -E '^#[0-9]+: cov:' "$work/fuzz.log" | tail -1)
    units=$(sed -n 's/^#\([0-9]*\):.*/\1/p' <<<"$line")
    rate=$(sed -n 's/.* exec\/s:\{0,1\} \([0-9]*\).*/\1/p' <<<"$line")
  else
    units=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/fuzz.log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/fuzz.log" | tail -1)
  fi
  for f in "$findings"/*; do
    if [ -f "$f" ] && [ "$f" -nt "$work/started" ] && [[ $(basename "$f") != slow-unit-* ]]; then new+=("$f"); fi
  done
  # Describe each new reproducer by replaying it alone. A timeout or out-of-memory input that
  # passes alone is reported as unconfirmed, not as a finding: the limits are wall-clock and
  # whole-process, so a loaded machine (or the fuzzer's own growth) can trip them.
  local -a lines=()
  local confirmed=0 kind
  for f in "${new[@]}"; do
    kind=$(basename "$f")
    kind=${kind%%-*}
    st=0
    TMPDIR=$work/tmp "${exe[$n]}" "${limits[@]}" "$f" >"$work/describe/$(basename "$f").log" 2>&1 || st=$?
    if [ $st -ne 0 ]; then
      lines+=("$(basename "$f"): $(why "$work/describe/$(basename "$f").log" $st)")
      confirmed=$((confirmed + 1))
    elif [ "$kind" = timeout ] || [ "$kind" = oom ]; then
      lines+=("$(basename "$f"): unconfirmed $kind (passes when replayed alone; machine load?)")
    else
      lines+=("$(basename "$f"): does not fail when replayed alone (depends on earlier inputs?)")
      confirmed=$((confirmed + 1))
    fi
  done
  # ok: no confirmed reproducer, and the fuzzer stopped by itself (or for an unconfirmed one).
  if [ $confirmed -eq 0 ] && { [ $rc -eq 0 ] || { [ ${#new[@]} -gt 0 ] && [ $rc -ne 124 ] && [ $rc -ne 137 ]; }; }; then
    printf '%-20s %10s execs %7s/s  ok\n' "$n" "${units:-?}" "${rate:-?}" >"$work/result.txt"
  else
    printf '%-20s %10s execs %7s/s  FINDING (%d reproducers in %s/, log %s)\n' "$n" "${units:-?}" "${rate:-?}" \
      $confirmed "$findings" "$work/fuzz.log" >"$work/result.txt"
  fi
  if [ ${#new[@]} -eq 0 ] && [ $rc -ne 0 ]; then echo "    $(why "$work/fuzz.log" $rc)" >>"$work/result.txt"; fi
  # One line per distinct message, with how many more reproducers gave it.
  if [ ${#lines[@]} -gt 0 ]; then
    printf '%s\n' "${lines[@]}" | awk '{ k = substr($0, index($0, ": ") + 2); if (!(k in count)) order[++m] = $0; count[k]++ }
      END { for (i = 1; i <= m; i++) { k = substr(order[i], index(order[i], ": ") + 2)
              print "    " order[i] (count[k] > 1 ? "  (and " count[k] - 1 " more like it)" : "") } }' >>"$work/result.txt"
  fi
}

echo "fuzz.sh: ${#names[@]} targets, ${seconds} s each, $jobs at a time"
for n in "${names[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  fuzz_one "$n" &
done
wait

failed=0
echo
echo "== regressions (tests/fuzz/regressions/; KNOWN: listed in known.txt, fix not landed)"
for n in "${names[@]}"; do
  r=$build/work/$n/regressions.txt
  if [ -s "$r" ]; then cat "$r"; fi
  if grep -q '^REGRESSION' "$r" 2>/dev/null; then failed=1; fi
  if [ "${FUZZ_STRICT:-0}" = 1 ] && grep -q '^KNOWN' "$r" 2>/dev/null; then failed=1; fi
done
summary=$(for n in "${names[@]}"; do cat "$build/work/$n/regressions.txt" 2>/dev/null; done | awk '{ c[$1]++ }
  END { printf "%d ok, %d KNOWN, %d FIXED, %d REGRESSION", c["ok"], c["KNOWN"], c["FIXED"], c["REGRESSION"] }')
echo "regressions: $summary"
echo
echo "== fuzzing (${seconds} s per target)"
for n in "${names[@]}"; do
  cat "$build/work/$n/result.txt"
  if grep -q 'FINDING' "$build/work/$n/result.txt"; then failed=1; fi
done
if [ $failed -ne 0 ]; then
  echo
  echo "fuzz.sh: FAILED. Reproduce: $build/tests/fuzz/<target>_fuzz FILE; minimise: <target>_fuzz" \
    "-minimize_crash=1 -runs=10000 FILE; then add it to tests/fuzz/regressions/<target>/ (docs/fuzzing.md)"
fi
exit $failed
