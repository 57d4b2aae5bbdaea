#!/usr/bin/env bash
# `setplay check` as a whole process (start-up, reading, parsing, validating, exit), beside
# nlohmann parsing the JSON form of the same setplays in the same run (issue 13). Figures,
# never a test: nothing fails on a slow machine. Run by `make bench` (tools/scripts/bench.sh).
#
#   BUILD_DIR=build RUNS=5 SMALL_RUNS=50 bash tools/bench/check_process.sh
#   BASELINE=/path/to/other/bin/setplay bash tools/bench/check_process.sh   # both, same run
#
# Wall time is the best of RUNS (SMALL_RUNS for the small file); CPU time is perf's task-clock (median of RUNS) when perf
# works, else user+sys from /usr/bin/time; peak memory is the maximum resident set size.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
runs=${RUNS:-5}
# A small check takes milliseconds: many runs, or the load of a shared machine decides.
small_runs=${SMALL_RUNS:-50}
setplay=$build/bin/setplay
for program in "$setplay" "$build/bin/make_bench_inputs" "$build/bin/json_parse_process"; do
  [ -x "$program" ] || { echo "check_process.sh: $program is not built; skipped"; exit 0; }
done
[ -x /usr/bin/time ] || { echo "check_process.sh: needs /usr/bin/time (GNU time); skipped"; exit 0; }
inputs=$(mktemp -d)
trap 'rm -rf "$inputs"' EXIT
"$build/bin/make_bench_inputs" "$inputs"
have_perf=0
perf stat -x, -e task-clock true >/dev/null 2>&1 && have_perf=1

# measure CMD...: sets wall (best, s), cpu (ms) and peak (KiB); the exit status 1 of a
# check with findings is a result, not a failure.
measure() {
  local best="" peak=0 elapsed user sys rss cpu_sum=0
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$inputs/time" -f '%e %U %S %M' "$@" >/dev/null 2>&1 || true
    read -r elapsed user sys rss < <(tail -1 "$inputs/time")
    cpu_sum=$(awk -v a="$cpu_sum" -v u="$user" -v s="$sys" 'BEGIN { print a + 1000 * (u + s) }')
    if [ -z "$best" ] || awk -v a="$elapsed" -v b="$best" 'BEGIN { exit !(a < b) }'; then best=$elapsed; fi
    [ "$rss" -gt "$peak" ] && peak=$rss
  done
  wall=$best
  peak_kib=$peak
  if [ "$have_perf" = 1 ]; then
    # The median of the runs: on a shared VM one slow run moves a mean by milliseconds.
    cpu=$(for _ in $(seq "$runs"); do
            { perf stat -x, -e task-clock "$@" 2>&1 >/dev/null || true; } | awk -F, '/task-clock/ { print $1 }'
          done | sort -n | awk '{ v[NR] = $1 } END { printf "%.1f", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')
  else
    cpu=$(awk -v s="$cpu_sum" -v n="$runs" 'BEGIN { printf "%.1f", s / n }')
  fi
}

size() { stat -c %s "$1"; }
mbps() { awk -v b="$1" -v s="$2" 'BEGIN { if (s <= 0) s = 0.005; printf "%.0f", b / 1e6 / s }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", a / b }'; }

printf '%-44s %10s %8s %10s %9s %10s\n' case bytes wall_s MB/s cpu_ms peak/input
row() {  # name file
  local bytes
  bytes=$(size "$2")
  printf '%-44s %10d %8s %10s %9.1f %9.1fx\n' "$1" "$bytes" "$wall" "$(mbps "$bytes" "$wall")" "$cpu" \
    "$(awk -v p="$peak_kib" -v b="$bytes" 'BEGIN { print p * 1024 / b }')"
}

measure "$build/bin/json_parse_process" "$inputs/big.json"
json_wall=$wall; row "nlohmann parse of the same setplays as JSON" "$inputs/big.json"
# cases PROGRAM LABEL: the check rows for one binary; sets ours_wall (big.setplay).
cases() {
  measure "$1" check "$inputs/big.setplay"
  ours_wall=$wall; row "$2check big.setplay" "$inputs/big.setplay"
  runs=$small_runs measure "$1" check tests/fixtures/library_freekick.setplay
  row "$2check library_freekick.setplay" tests/fixtures/library_freekick.setplay
  measure "$1" check "$inputs/many.setplay"
  row "$2check many.setplay (1 M setplays)" "$inputs/many.setplay"
  measure "$1" check "$inputs/parens.setplay"
  row "$2check parens.setplay (60 MB of (a))" "$inputs/parens.setplay"
}
if [ -n "${BASELINE:-}" ]; then
  cases "$BASELINE" "baseline "
  echo "baseline: setplays per second, ours / nlohmann's JSON DOM: $(ratio "$json_wall" "$ours_wall")x"
fi
cases "$setplay" "setplay "
# The same setplays, whole process against whole process: seconds per setplay file.
echo "setplays per second, ours / nlohmann's JSON DOM: $(ratio "$json_wall" "$ours_wall")x" \
     "(targets: >= 100 MB/s, >= 1.5x, ~7 ms CPU for one small file, peak <= 8x input)"
