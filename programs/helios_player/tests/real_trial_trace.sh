#!/usr/bin/env bash
# A real trial's trace (docs/rcss.md, "A real trial in the preview player"): `setplay preview
# --engine rcssserver --trial I` prints it, the .rcg turned into frames; `--open-trial`
# reads the kept folder back to the same lines; the frames start where the scenario puts
# everyone and the summary is the trial's result (make test-rcss).
#   real_trial_trace.sh SETPLAY_BIN SOURCE_DIR
set -euo pipefail
setplay="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
"$setplay" preview "$src/setplays/thesis_corner.setplay" --engine rcssserver --trial 2 --keep "$out/kept" \
  > "$out/run.jsonl" || status=$?
[ "$status" -le 1 ] || { echo "preview --engine rcssserver exited $status"; exit 1; }
again=0
"$setplay" preview --open-trial "$out/kept/trial-2" > "$out/open.jsonl" || again=$?
[ "$again" -eq "$status" ] || { echo "--open-trial exited $again, the run $status"; exit 1; }
cmp "$out/run.jsonl" "$out/open.jsonl"
# A folder that is no trial: a clear message, exit 1.
mkdir "$out/empty"
if "$setplay" preview --open-trial "$out/empty" 2> "$out/err.txt"; then echo "an empty folder was read"; exit 1; fi
grep -q "roster.json: cannot read" "$out/err.txt"
python3 - "$out" "$src" <<'PY'
import json, sys, os
out, src = sys.argv[1], sys.argv[2]
lines = [json.loads(l) for l in open(os.path.join(out, "run.jsonl"))]
header, summary = lines[0], lines[-1]
assert header["type"] == "header" and header["engine"] == "rcssserver" and header["trial"] == 2, header
assert summary["type"] == "summary", summary
result = json.load(open(os.path.join(out, "kept", "trial-2", "result.json")))
assert summary["outcome"] == result["outcome"], (summary, result)
assert summary["cycles"] == result["cycles"], (summary, result)
frames = [l for l in lines if l["type"] == "frame"]
assert len(frames) >= result["cycles"], (len(frames), result["cycles"])
assert [f["cycle"] for f in frames] == list(range(len(frames)))
# Cycle 0: the ball and our players where the scenario puts them (the trainer's moves).
scenario = json.load(open(os.path.join(src, "setplays", "thesis_corner.scenario.json")))
ball = frames[0]["ball"]
assert abs(ball["x"] - scenario["ball"]["x"]) < 0.05 and abs(ball["y"] - scenario["ball"]["y"]) < 0.05, ball
ours = {p["number"]: p for p in frames[0]["players"] if p["team"] == "our"}
for p in scenario["ourPlayers"]:
    q = ours[p["number"]]
    assert abs(q["x"] - p["x"]) < 1.0 and abs(q["y"] - p["y"]) < 1.0, (p, q)
# The game goes on in the frames: past step 0 the corner was kicked, and the ball moved.
if any(s > 0 for s in summary["steps_visited"]):
    assert any(abs(f["ball"]["x"] - ball["x"]) > 1 for f in frames), "step 1 was entered, but the ball never moved"
# The roles in the scenario's numbers, one of them on each step's lead.
roles = header["roles"]
assert len(roles) == 3 and 1 not in roles.values(), roles
events = [l for l in lines if l["type"] == "event"]
assert any(e["event"] == "step_entered" for e in events), "no step entered"
print(f'trial 2 for real: {summary["outcome"]} after {summary["cycles"]} cycles, {len(frames)} frames, '
      f'{len(events)} events, roles {roles}')
PY
