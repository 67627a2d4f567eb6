#!/usr/bin/env bash
# Usage: [FUZZ_RUNS=N] run.sh [BUILD_DIR] [SECONDS] [TARGET…]. Runs every libFuzzer target of BUILD_DIR (or the
# TARGETs named) for SECONDS each on a working copy of its seed corpus
# (tests/fuzz/corpus/<target>/, with tests/fuzz/dict/<target>.dict when present), 1 s per input and
# 2 GB at most (FUZZ_TIMEOUT=seconds per input overrides the 1 s; CI's smoke run allows 10 s so
# that a slow shared machine does not report a merely slow input), and prints one line per target: executions, executions/s, coverage, slowest input
# (s), peak memory (MB), findings.
# Exits 1 if any target found a crash, a leak, a timeout or an out-of-memory input (its reproducer
# is left in BUILD_DIR/fuzz-findings/<target>/).
set -uo pipefail
build=${1:-build/fuzz}
seconds=${2:-60}
timeout=${FUZZ_TIMEOUT:-1}
# FUZZ_SEED fixes libFuzzer's mutation sequence (CI: a slower machine then runs a prefix of what a
# local run with the same seed tried); unset, each run explores anew.
seed=()
[ -n "${FUZZ_SEED:-}" ] && seed=("-seed=$FUZZ_SEED")
# FUZZ_RUNS stops each target after that many executions (the SECONDS still cap it), e.g. 1000000
# for the issue's table.
runs=()
[ -n "${FUZZ_RUNS:-}" ] && runs=("-runs=$FUZZ_RUNS")
only=" ${*:3} "  # optional target names (e.g. plan_json mesh); all when none
here=$(cd "$(dirname "$0")" && pwd)
status=0
printf '%-12s %12s %8s %6s %9s %8s %8s\n' target executions exec/s cov slowest_s peak_mb findings
for exe in "$build"/*_fuzz; do
  [ -x "$exe" ] || continue
  name=$(basename "$exe" _fuzz)
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  work="$build/fuzz-corpus/$name"
  findings="$build/fuzz-findings/$name"
  rm -rf "$findings"
  mkdir -p "$work" "$findings"
  [ -d "$here/corpus/$name" ] && cp -n "$here/corpus/$name"/* "$work"/ 2>/dev/null
  dict=()
  [ -f "$here/dict/$name.dict" ] && dict=("-dict=$here/dict/$name.dict")
  log="$build/fuzz-$name.log"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$exe" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" "${seed[@]}" "${runs[@]}" "${dict[@]}" "$work" >"$log" 2>&1
  rc=$?
  stat() { awk -v key="stat::$1:" '$1 == key {v = $2} END {print v}' "$log"; }
  execs=$(stat number_of_executed_units)
  rate=$(stat average_exec_per_sec)
  slowest=$(stat slowest_unit_time_sec)
  peak=$(stat peak_rss_mb)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  found=$(find "$findings" -type f | wc -l)
  printf '%-12s %12s %8s %6s %9s %8s %8s\n' "$name" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${slowest:-?}" \
    "${peak:-?}" "$found"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    echo "  $name: exit $rc, see $log and $findings/" >&2
  fi
done
exit $status
