#!/usr/bin/env bash
# Runs each libFuzzer target (built by `make fuzz` in $FUZZ_DIR) on one core, from its
# committed seeds, for FUZZ_SECONDS each (and at most FUZZ_RUNS executions when set), then
# prints executions, libs/exec/s and seconds per target. Exit 1 if any target found a defect;
# the input is left in $FUZZ_DIR/artifacts/<target>/ (see docs/testing.md).
set -uo pipefail
cd "$(dirname "$0")/../.."
FUZZ_DIR=${FUZZ_DIR:-build-fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
FUZZ_RUNS=${FUZZ_RUNS:-}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(text json scenario preview)

summary=()
failed=0
for t in "${targets[@]}"; do
  bin=$FUZZ_DIR/bin/fuzz_$t
  [ -x "$bin" ] || { echo "fuzz: $bin is missing (make fuzz builds it)" >&2; exit 2; }
  work=$FUZZ_DIR/corpus/$t artifacts=$FUZZ_DIR/artifacts/$t log=$FUZZ_DIR/fuzz_$t.log
  mkdir -p "$work" "$artifacts"
  args=(-max_total_time="$FUZZ_SECONDS" -print_final_stats=1 -artifact_prefix="$artifacts/"
        -rss_limit_mb=2048 -timeout=10)
  [ -n "$FUZZ_RUNS" ] && args+=(-runs="$FUZZ_RUNS")
  echo "fuzz: $t for ${FUZZ_SECONDS}s${FUZZ_RUNS:+ or $FUZZ_RUNS runs} (log: $log)"
  # New inputs go to the work corpus; the committed seeds are only read. CPU seconds are
  # kept beside wall seconds: on a shared machine libs/exec/s says more about the neighbours.
  TIMEFORMAT='%R %U %S'
  times=$( { time "$bin" "${args[@]}" "$work" tests/fuzz/corpus/$t > "$log" 2>&1; } 2>&1 )
  rc=$?
  read -r wall user sys <<< "$times"
  seconds=$(awk -v w="$wall" 'BEGIN { printf "%.0f", w }')
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  # libFuzzer exits 72 when interrupted (SIGINT, SIGTERM): nothing found up to then.
  if [ $rc -eq 0 ]; then result=clean; elif [ $rc -eq 72 ]; then result="interrupted, clean"; else result="FAILED (rc $rc)"; failed=1; grep -m3 -E 'ERROR|fuzz check failed|SUMMARY' "$log"; fi
  per_cpu=$(awk -v e="${execs:-0}" -v c="$cpu" 'BEGIN { printf "%.0f", (c > 0 ? e / c : 0) }')
  summary+=("$(printf '%-9s %12s %9s %9s %9s %11s  %s' "$t" "${execs:-?}" "${rate:-?}" "$seconds" "$cpu" \
                "$per_cpu" "$result")")
done
printf '%-9s %12s %9s %9s %9s %11s  %s\n' target executions libs/exec/s seconds cpu-sec libs/exec/cpu-s result
printf '%s\n' "${summary[@]}"
exit $failed
