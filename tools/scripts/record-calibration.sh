#!/usr/bin/env bash
# Re-records the real success rates the preview is calibrated against (docs/calibration.md):
# every situation of libs/eval/calibration/situations.json in real rcssserver trials against
# helios-base, written to libs/eval/calibration/rcss_rates.json with the command and the
# rcssserver, librcsc and helios-base commits that produced it.
#   tools/scripts/record-calibration.sh [--setplay BIN] [--trials N] [--jobs J] [--only NAME] [--out FILE] [--resume]
#                                 [--places] [--places-repeat N]
# Default: build-rcss/bin/setplay (make test-rcss builds it), the manifest's trials, 2 jobs.
# First it measures where helios-base stands (libs/preview/data/helios_places.json, about a
# minute, with setplay-measure-helios-places beside BIN); --places does only that, and
# --places-repeat N walks the grid N times each way and averages (one measure is noisy).
# --only re-records one situation and keeps the others' figures. About 40 real trials a
# minute with 2 jobs on two cores: the whole set (2,200 trials) takes about an hour. Each
# situation's result is kept in build-rcss/calibration/ as it is done; --resume skips those
# (an interrupted run goes on where it stopped).
set -euo pipefail
cd "$(dirname "$0")/../.."
setplay=build-rcss/bin/setplay
trials=""
jobs=2
only=""
resume=false
out=libs/eval/calibration/rcss_rates.json
manifest=libs/eval/calibration/situations.json
places_only=false
places_repeat=1
usage() { sed -n 2,15p "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --setplay) setplay="$2"; shift 2 ;;
    --trials) trials="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --resume) resume=true; shift ;;
    --places) places_only=true; shift ;;
    --places-repeat) places_repeat="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "record-calibration.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done
[ -x "$setplay" ] || { echo "record-calibration.sh: $setplay: not built (run make test-rcss, or give --setplay)" >&2; exit 1; }
prefix="${SETPLAY_RCSS_PREFIX:-$HOME/.cache/setplay-rcss}"
for p in rcssserver librcsc helios-base; do
  [ -f "$prefix/.stamp-$p" ] || { echo "record-calibration.sh: $prefix: no $p (run tools/scripts/setup-rcss.sh)" >&2; exit 1; }
done
stamps() {  # the JSON fields naming the stack: rcssserver, librcsc, heliosBase
  python3 - "$prefix" <<'PY'
import json, os, re, sys
def stamp(package):  # the stamp names an archive (NAME-COMMIT) or a checkout's commit
    text = open(os.path.join(sys.argv[1], ".stamp-" + package)).read()
    found = re.search(r"\b[0-9a-f]{7,40}\b", text)
    return found.group(0) if found else text.strip()
print(json.dumps({"rcssserver": stamp("rcssserver"), "librcsc": stamp("librcsc"), "heliosBase": stamp("helios-base")}))
PY
}
# helios-base's places, unless resuming past them or recording one situation.
places_out=libs/preview/data/helios_places.json
if $places_only || { [ -z "$only" ] && ! $resume; }; then
  measure="$(dirname "$setplay")/setplay-measure-helios-places"
  [ -x "$measure" ] || { echo "record-calibration.sh: $measure: not built" >&2; exit 1; }
  echo "record-calibration.sh: helios-base's places" >&2
  mkdir -p build-rcss
  "$measure" --out build-rcss/helios_places.part.json --repeat "$places_repeat"
  python3 - build-rcss/helios_places.part.json "$places_out" "$(stamps)" "$places_repeat" <<'PY'
import datetime, json, os, subprocess, sys
measured, out, stack, repeat = json.load(open(sys.argv[1])), sys.argv[2], json.loads(sys.argv[3]), sys.argv[4]
data = {
    "version": 1,
    "comment": "Where helios-base's players 1..11 (1 its goalie) stand for the ball held at each grid point, at our free kick (setPiece) and in play (playOn): [x index][y index][number - 1] = [x, y], null for a player at the ball. Measured in rcssserver (docs/calibration.md); re-record with the command below, do not edit by hand.",
    "command": "tools/scripts/record-calibration.sh --places" + ("" if repeat == "1" else " --places-repeat " + repeat),
    "recorded": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
    "setplayCommit": subprocess.run(["git", "describe", "--always", "--dirty", "--abbrev=7"], capture_output=True, text=True).stdout.strip(),
    **stack, "grid": measured["grid"], "setPiece": measured["setPiece"], "playOn": measured["playOn"],
}
# A row of the grid a line, for diffs a reader can follow.
text = "{\n" + ",\n".join(" %s: %s" % (json.dumps(k), json.dumps(v, separators=(",", ":")))
                           for k, v in data.items() if k not in ("setPiece", "playOn"))
for k in ("setPiece", "playOn"):
    text += ",\n %s: [\n" % json.dumps(k) + ",\n".join("  " + json.dumps(r, separators=(",", ":")) for r in data[k]) + "\n ]"
text += "\n}\n"
with open(out + ".tmp", "w") as f:
    f.write(text)
os.replace(out + ".tmp", out)
PY
  rm -f build-rcss/helios_places.part.json
  $places_only && exit 0
fi
[ -n "$trials" ] || trials="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["trials"])' "$manifest")"
work=build-rcss/calibration
$resume || rm -rf "$work"
mkdir -p "$work"
python3 -c 'import json,sys
for s in json.load(open(sys.argv[1]))["situations"]: print(s["name"], s["setplay"], s["scenario"])' "$manifest" |
while read -r name file scenario; do
  if [ -n "$only" ] && [ "$name" != "$only" ]; then continue; fi
  if $resume && [ -f "$work/$name.json" ]; then continue; fi
  limit="$(python3 -c 'import json,sys; print(min(6000, json.load(open(sys.argv[1])).get("timeLimit", 300)))' "$scenario")"
  echo "record-calibration.sh: $name: $trials real trials" >&2
  start=$(date +%s.%N)
  "$setplay" eval "$file" --scenario "$scenario" --engine rcssserver --trials "$trials" --jobs "$jobs" \
    --max-cycles "$limit" --format json -o "$work/$name.json.part"
  end=$(date +%s.%N)
  echo "$name $start $end" >>"$work/times"
  mv "$work/$name.json.part" "$work/$name.json"
done
python3 - "$manifest" "$work" "$out" "$(stamps)" "$trials" "$jobs" "$only" <<'PY'
import datetime, json, os, subprocess, sys
manifest, work, out, stack, trials, jobs, only = sys.argv[1:]
stack = json.loads(stack)
times = {l.split()[0]: float(l.split()[2]) - float(l.split()[1]) for l in open(os.path.join(work, "times"))
         if os.path.exists(os.path.join(work, l.split()[0] + ".json"))}
old = {}
if only and os.path.exists(out):
    old = {s["name"]: s for s in json.load(open(out))["situations"]}
commit = subprocess.run(["git", "describe", "--always", "--dirty", "--abbrev=7"], capture_output=True, text=True).stdout.strip()
situations = []
for s in json.load(open(manifest))["situations"]:
    if s["name"] not in times:
        if s["name"] in old: situations.append(old[s["name"]])
        continue
    play = json.load(open(os.path.join(work, s["name"] + ".json")))["plays"][0]
    situations.append({"name": s["name"], "setplay": s["setplay"], "scenario": s["scenario"],
                       "trialsPerMinute": round(60 * play["trials"] / times[s["name"]], 1), "real": play})
data = {
    "version": 1,
    "comment": "Real success rates of libs/eval/calibration/situations.json in rcssserver against helios-base (docs/calibration.md). Re-record with the command below; do not edit by hand.",
    "command": "tools/scripts/record-calibration.sh --trials %s --jobs %s" % (trials, jobs) + (" --only " + only if only else ""),
    "recorded": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
    "setplayCommit": commit,
    **stack,
    "situations": situations,
}
tmp = out + ".tmp"
with open(tmp, "w") as f:
    json.dump(data, f, indent=1); f.write("\n")
os.replace(tmp, out)
for s in situations:
    r = s["real"]
    print(f'{s["name"]:28} {r["finished"]:4}/{r["trials"]:<4} {100*r["interval95"][0]:5.1f}-{100*r["interval95"][1]:5.1f} %')
PY
