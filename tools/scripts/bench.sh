#!/usr/bin/env bash
# Runs every benchmark program and script, printing their figures (make bench).
set -euo pipefail
cd "$(dirname "$0")/../.."
for program in build/bin/*_bench; do
  [ -x "$program" ] || continue
  echo "== $program"
  "$program" --benchmark_counters_tabular=true
done
# The server under a mixed load on loopback for LOAD_SECONDS (default 300; 0 skips it).
if [ -x build/bin/server_load ] && [ "${LOAD_SECONDS:-300}" != 0 ]; then
  echo "== build/bin/server_load --seconds ${LOAD_SECONDS:-300}"
  build/bin/server_load --seconds "${LOAD_SECONDS:-300}"
fi
for script in tools/bench/*.sh tools/bench/*.mjs; do
  [ -f "$script" ] || continue
  echo "== $script"
  case "$script" in *.sh) bash "$script" ;; *.mjs) node "$script" ;; esac
done
