#!/usr/bin/env bash
# helios-base's places (docs/calibration.md, "helios-base's places"): the measure runs in a
# real rcssserver on a coarse grid and gives every point a place for each of the eleven (or
# null for one at the ball), on the field, with helios-base defending the right goal: with
# the ball in their corner their field players stand in their half (make test-rcss).
#   measure_places.sh MEASURE_BIN
set -euo pipefail
measure="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$measure" --out "$out/places.json" --x-step 35 --y-step 34
python3 - "$out/places.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
xs, ys = d["grid"]["x"], d["grid"]["y"]
assert xs == [-52.5, -17.5, 17.5, 52.5] and ys == [-34.0, 0.0, 34.0], d["grid"]
for situation in ("setPiece", "playOn"):
    table = d[situation]
    assert len(table) == len(xs) and all(len(row) == len(ys) for row in table), situation
    placed = 0
    for row in table:
        for point in row:
            assert len(point) == 11, point
            for p in point:
                if p is None:
                    continue
                placed += 1
                assert -57.5 <= p[0] <= 57.5 and -39 <= p[1] <= 39, (situation, p)  # the pitch and its margin
    assert placed >= len(xs) * len(ys) * 9, (situation, placed)
# The ball at their corner flag: their keeper in its goal, their field players in their half.
corner = d["setPiece"][xs.index(52.5)][ys.index(34.0)]
assert corner[0] is not None and corner[0][0] > 40, corner[0]
assert sum(1 for p in corner[1:] if p is not None and p[0] > 0) >= 8, corner
PY
echo "measure_places: ok"
