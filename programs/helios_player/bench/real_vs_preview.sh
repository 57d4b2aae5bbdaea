#!/usr/bin/env bash
# The preview's and rcssserver's success rates side by side, for the library's rcss2d
# plays, with their Wilson intervals, and the real trials per minute (docs/rcss.md).
#   real_vs_preview.sh [SETPLAY_BIN] [TRIALS] [JOBS]   (default build-rcss/bin/setplay 100 1)
# Figures, not a test: rcssserver is not repeatable run to run.
set -euo pipefail
cd "$(dirname "$0")/../../.."
setplay="${1:-build-rcss/bin/setplay}"
trials="${2:-100}"
jobs="${3:-1}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for play in thesis_corner fivedpo_free_kick; do
  "$setplay" eval "setplays/$play.setplay" --trials "$trials" --format json -o "$out/$play.preview.json"
  start=$(date +%s.%N)
  "$setplay" eval "setplays/$play.setplay" --engine rcssserver --trials "$trials" --jobs "$jobs" \
    --format json -o "$out/$play.rcss.json"
  end=$(date +%s.%N)
  echo "$play $start $end" >>"$out/times"
done
python3 - "$out" "$trials" "$jobs" <<'PY'
import json, os, sys
out, trials, jobs = sys.argv[1], int(sys.argv[2]), sys.argv[3]
times = {l.split()[0]: float(l.split()[2]) - float(l.split()[1]) for l in open(os.path.join(out, "times"))}
print(f"{'play':20} {'preview':>22} {'rcssserver':>22}  real trials/min (jobs {jobs})  errors  rcssserver causes")
for play in ("thesis_corner", "fivedpo_free_kick"):
    p = json.load(open(os.path.join(out, f"{play}.preview.json")))["plays"][0]
    r = json.load(open(os.path.join(out, f"{play}.rcss.json")))["plays"][0]
    def cell(x):
        lo, hi = x["interval95"]
        return f'{x["finished"]}/{x["trials"]} {100*lo:5.1f}-{100*hi:5.1f} %'
    errors = sum(f["trials"] for f in r["failures"] if f["cause"] == "error")
    causes = ", ".join(f'{f["cause"]}{"" if f.get("step") is None else " s"+str(f["step"])}{" ("+f["detail"]+")" if f.get("detail") else ""} {f["trials"]}' for f in r["failures"])
    print(f"{play:20} {cell(p):>22} {cell(r):>22}  {60*trials/times[play]:8.1f}                  {errors:6}  {causes}")
PY
