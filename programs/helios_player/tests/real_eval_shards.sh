#!/usr/bin/env bash
# 20 real trials of the thesis corner through `setplay eval --engine rcssserver`, in two
# shards of 10, merged: the counts add up (make test-rcss).
#   real_eval_shards.sh SETPLAY_BIN SOURCE_DIR
set -euo pipefail
setplay="$1"
src="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
for k in 0 1; do
  "$setplay" eval "$src/setplays/thesis_corner.setplay" --engine rcssserver --trials 20 --shard "$k/2" \
    --format json -o "$out/shard$k.json" --keep "$out/kept"
done
"$setplay" eval merge "$out/shard0.json" "$out/shard1.json" --format json -o "$out/merged.json"
python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
shards = [json.load(open(os.path.join(out, f"shard{k}.json"))) for k in (0, 1)]
merged = json.load(open(os.path.join(out, "merged.json")))
play = merged["plays"][0]
shard_trials = [s["plays"][0]["trials"] for s in shards]
assert shard_trials == [10, 10], shard_trials
assert play["trials"] == 20, play["trials"]
failed = sum(f["trials"] for f in play["failures"])
assert play["finished"] + failed == 20, (play["finished"], failed)
assert play["finished"] == sum(s["plays"][0]["finished"] for s in shards)
# Each trial left its folder: the .rcg, the logs and the result with the server's seed.
kept = sorted(os.listdir(os.path.join(out, "kept")))
assert len(kept) == 20, kept
for t in kept:
    r = json.load(open(os.path.join(out, "kept", t, "result.json")))
    assert "serverSeed" in r, r
    assert os.path.exists(os.path.join(out, "kept", t, "trial.rcg")), t
print("20 real trials in two shards:", play["finished"], "finished,", failed, "failed;",
      ", ".join(f'{f["cause"]} {f["trials"]}' for f in play["failures"]))
PY
