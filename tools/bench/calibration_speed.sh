#!/usr/bin/env bash
# The preview's eval speed (trials/s) on the calibration situations (docs/calibration.md),
# for this build and, with BASELINE, another setplay (the one before the calibration) in
# the same run, interleaved. Figures, never a test. Run by `make bench` (tools/scripts/bench.sh).
#
#   BUILD_DIR=build TRIALS=1000 bash tools/bench/calibration_speed.sh
#   BASELINE=/path/to/before/bin/setplay bash tools/bench/calibration_speed.sh
# A baseline without the `helios` behaviour reads the scenarios with it as `static`.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
trials=${TRIALS:-1000}
setplay=$build/bin/setplay
[ -x "$setplay" ] || { echo "calibration_speed.sh: $setplay is not built; skipped"; exit 0; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# trials_per_second BIN SETPLAY SCENARIO: one eval on one core, best of two.
trials_per_second() {
  local best=0
  for _ in 1 2; do
    local start end
    start=$(date +%s.%N)
    "$1" eval "$2" --scenario "$3" --trials "$trials" --jobs 1 --format json -o "$work/out.json"
    end=$(date +%s.%N)
    best=$(python3 -c "import sys; print(max(float(sys.argv[1]), $trials / (float(sys.argv[3]) - float(sys.argv[2]))))" "$best" "$start" "$end")
  done
  printf '%.0f' "$best"
}
printf '%-28s %12s %12s\n' situation "${BASELINE:+before}" "trials/s"
python3 -c 'import json
for s in json.load(open("libs/eval/calibration/situations.json"))["situations"]: print(s["name"], s["setplay"], s["scenario"])' |
while read -r name file scenario; do
  before=""
  if [ -n "${BASELINE:-}" ]; then
    # The old build knows no `helios`: the same scenario with the behaviour it had.
    sed 's/"helios"/"static"/g' "$scenario" >"$work/old.scenario.json"
    before=$(trials_per_second "$BASELINE" "$file" "$work/old.scenario.json")
  fi
  after=$(trials_per_second "$setplay" "$file" "$scenario")
  printf '%-28s %12s %12s\n' "$name" "$before" "$after"
done
