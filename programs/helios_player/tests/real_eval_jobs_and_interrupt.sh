#!/usr/bin/env bash
# `setplay eval --engine rcssserver` with two servers at once, and Ctrl-C in the middle of
# real trials (docs/rcss.md): 4 trials on --jobs 2 are all counted and none is an error;
# SIGINT stops every process the evaluation started (by PID), writes no result, exits 1
# (make test-rcss).
#   real_eval_jobs_and_interrupt.sh SETPLAY_BIN SOURCE_DIR
set -euo pipefail
setplay="$1"
src="$2"
out="$(mktemp -d)"
# The trials' folders (and so every process's arguments) are under this TMPDIR.
export TMPDIR="$out/tmp"
mkdir -p "$TMPDIR"
# Every process a trial starts runs in its trial's folder: the ones whose folder is under TMPDIR.
ours() {
  local p
  for p in /proc/[0-9]*; do
    case "$(readlink "$p/cwd" 2>/dev/null)" in "$TMPDIR"/*) echo "${p#/proc/}" ;; esac
  done
}
cleanup() { for p in $(ours); do kill -KILL "$p" 2>/dev/null || true; done; rm -rf "$out"; }
trap cleanup EXIT

"$setplay" eval "$src/setplays/thesis_corner.setplay" --engine rcssserver --trials 4 --jobs 2 \
  --format json -o "$out/jobs.json" || [ $? -eq 1 ]
python3 - "$out/jobs.json" <<'PY'
import json, sys
play = json.load(open(sys.argv[1]))["plays"][0]
assert play["trials"] == 4, play["trials"]
errors = [f for f in play["failures"] if f["cause"] == "error"]
assert not errors, errors
print("4 real trials on 2 jobs:", play["finished"], "finished")
PY

"$setplay" eval "$src/setplays/thesis_corner.setplay" --engine rcssserver --trials 50 --jobs 2 \
  --format json -o "$out/interrupted.json" > "$out/stdout.txt" 2> "$out/stderr.txt" &
eval_pid=$!
# Wait until both servers of the jobs run, then press Ctrl-C.
for _ in $(seq 1 200); do
  [ "$(pgrep -c -f "rcssserver.*$TMPDIR" || true)" -ge 1 ] && break
  sleep 0.1
done
[ "$(pgrep -c -f "rcssserver.*$TMPDIR" || true)" -ge 1 ] || { echo "no rcssserver started"; cat "$out/stderr.txt"; exit 1; }
sleep 1
kill -INT "$eval_pid"
status=0
for _ in $(seq 1 150); do kill -0 "$eval_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$eval_pid" 2>/dev/null; then echo "setplay eval still runs 15 s after Ctrl-C"; exit 1; fi
wait "$eval_pid" || status=$?
[ "$status" -eq 1 ] || { echo "exit status $status after Ctrl-C, not 1"; cat "$out/stderr.txt"; exit 1; }
[ ! -e "$out/interrupted.json" ] || { echo "an interrupted evaluation wrote its result"; exit 1; }
left="$(ours)"
[ -z "$left" ] || { echo "processes left after Ctrl-C:"; ps -o pid,args -p $left; exit 1; }
echo "Ctrl-C: exit 1, no result, no process left; stderr: $(tr '\n' ' ' < "$out/stderr.txt" | cut -c1-200)"
