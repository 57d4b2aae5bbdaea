#!/usr/bin/env bash
# Fails when the last ctest run of a build folder reports a skipped test that is not on
# tests/allowed_skips.txt. A skip on a condition of our own making hides a failure
# (docs/testing.md, "Skips"); only skips that depend on the machine may stand, each
# listed with its reason. Usage: tools/scripts/check_skips.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/../.."
log="${1:?usage: check_skips.sh BUILD_DIR}/Testing/Temporary/LastTest.log"
[ -f "$log" ] || { echo "check_skips: no test log at $log (run ctest first)" >&2; exit 1; }
allowed=tests/allowed_skips.txt
# One line per skip: GoogleTest's "[  SKIPPED ] Suite.Name (N ms)", node's "# SKIP".
found=$(grep -E '^\[  SKIPPED \] [^ ]+ \(|# SKIP' "$log" | sed -E 's/^\[  SKIPPED \] ([^ ]+) \(.*/\1/' || true)
bad=0
while IFS= read -r skip; do
  [ -n "$skip" ] || continue
  matched=false
  while IFS=$'\t' read -r pattern reason; do
    case "$pattern" in ''|'#'*) continue ;; esac
    if printf '%s\n' "$skip" | grep -qE -- "$pattern"; then matched=true; break; fi
  done < "$allowed"
  if ! $matched; then
    echo "check_skips: a skip not on $allowed: $skip" >&2
    bad=1
  fi
done <<< "$found"
count=$(printf '%s\n' "$found" | grep -c . || true)
[ "$bad" -eq 0 ] && echo "check_skips: $count skip(s), all on $allowed"
exit "$bad"
