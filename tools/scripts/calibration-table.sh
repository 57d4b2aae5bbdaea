#!/usr/bin/env bash
# The preview beside rcssserver for every calibration situation (docs/calibration.md):
# runs the preview's eval with the trials and seed of libs/eval/calibration/rcss_rates.json and
# prints the Markdown table of the docs, the real figures read from the data.
#   tools/scripts/calibration-table.sh [SETPLAY_BIN]   (default build/bin/setplay)
set -euo pipefail
cd "$(dirname "$0")/../.."
setplay="${1:-build/bin/setplay}"
[ -x "$setplay" ] || { echo "calibration-table.sh: $setplay: not built (make build)" >&2; exit 1; }
python3 - "$setplay" <<'PY'
import collections, json, subprocess, sys
setplay = sys.argv[1]
data = json.load(open("libs/eval/calibration/rcss_rates.json"))
real = {s["name"]: s["real"] for s in data["situations"]}
def causes(play):
    c = collections.Counter()
    for f in play["failures"]:
        c[f["cause"]] += f["trials"]
    return c
def common(c):
    return max(sorted(c), key=lambda k: c[k]) if c else "-"
def rate(p):
    lo, hi = p["interval95"]
    return f'{p["finished"]}/{p["trials"]} ({100*p["successRate"]:.1f} %, {100*lo:.1f}–{100*hi:.1f})'
print("| situation | preview (95 % interval) | rcssserver (95 % interval) | difference | preview's most common failure | rcssserver's | target met |")
print("|---|---|---|---|---|---|---|")
for s in json.load(open("libs/eval/calibration/situations.json"))["situations"]:
    r = real.get(s["name"])
    if r is None:
        print(f'| {s["name"]} | | not recorded | | | | |'); continue
    out = subprocess.run([setplay, "eval", s["setplay"], "--scenario", s["scenario"], "--trials", str(r["trials"]),
                          "--seed", str(r["seed"]), "--format", "json"], check=True, capture_output=True, text=True).stdout
    p = json.loads(out)["plays"][0]
    d = 100 * (p["successRate"] - r["successRate"])
    pc, rc = causes(p), causes(r)
    failed = sum(rc.values())
    cause_ok = failed < 0.1 * r["trials"] or common(pc) == common(rc)
    met = "yes" if abs(d) <= 10 and cause_ok else "**no**"
    share = lambda c, n: f'{common(c)} ({c[common(c)]})' if c else "-"
    print(f'| {s["name"]} | {rate(p)} | {rate(r)} | {d:+.1f} pp | {share(pc, p["trials"])} | {share(rc, r["trials"])} | {met} |')
PY
