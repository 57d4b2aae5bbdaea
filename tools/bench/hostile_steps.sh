#!/usr/bin/env bash
# The hostile file of issue 23 (one setplay whose N steps each go to a missing step) at
# 5k, 10k, 20k and 40k steps: `setplay check` as a process, `POST /api/validate` and
# `GET /api/library` of a served library holding it, with peak memory, time and output
# size. Figures, never a test (the tests assert sizes: cli_tests, server_tests'
# HostileInput). Linear means: twice the steps, about twice the time, and memory and
# output that no longer grow with the square.
#
#   bash tools/bench/hostile_steps.sh                       # this build
#   BASELINE=/path/to/old/bin BASELINE_MAX=10000 bash tools/bench/hostile_steps.sh
#
# BASELINE is a bin/ folder holding an older setplay (and its setplay-serve), measured in the
# same run up to BASELINE_MAX steps (the old check needed 5 GB at 20k steps).
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${BUILD_DIR:-build}/bin
sizes=${SIZES:-5000 10000 20000 40000}
baseline=${BASELINE:-}
baseline_max=${BASELINE_MAX:-10000}
for tool in /usr/bin/time curl python3; do
  command -v "$tool" >/dev/null || { echo "hostile_steps.sh: needs $tool; skipped"; exit 0; }
done
work=$(mktemp -d)
server_pid=""
trap '[ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null; rm -rf "$work"' EXIT

make_file() {  # steps path
  python3 - "$1" "$2" <<'EOF'
import sys
n, path = int(sys.argv[1]), sys.argv[2]
parts = ["(setplay :name hostile :id 1 :players (list (playerRole :roleName a)) :steps (seq"]
for i in range(n):
    parts.append("\n (step :id %d :waitTime 0 :abortTime 10 :participants (list (at a (pt :x 0 :y 0))) "
                 ":leadPlayer a :transitions (list (nextStep :id %d)))" % (i, n + i))
parts.append("))\n")
open(path, "w").write("".join(parts))
EOF
}

# The server's resident peak (VmHWM) and now (VmRSS), in MB.
server_memory() { awk '/VmHWM|VmRSS/ { printf "%s %.0f ", $1, $2 / 1024 }' "/proc/$server_pid/status"; }

start_server() {  # setplay library
  "$1" serve --port 0 --library "$2" --web "$work/web" > "$work/serve.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do
    port=$(sed -n 's|.*http://127.0.0.1:\([0-9]*\)/.*|\1|p' "$work/serve.log")
    [ -n "$port" ] && return 0
    sleep 0.1
  done
  echo "hostile_steps.sh: the server did not start"; cat "$work/serve.log"; exit 1
}
stop_server() { kill "$server_pid"; wait "$server_pid" 2>/dev/null || true; server_pid=""; }

mkdir -p "$work/web"
echo '<!doctype html>' > "$work/web/index.html"
printf '%-9s %-8s %8s | %-28s | %-34s | %-30s\n' steps build "text MB" \
  "check: s, peak MB, out MB" "validate: s, server peak MB, out MB" "listing: s, server peak MB"
for n in $sizes; do
  file=$work/steps$n.setplay
  make_file "$n" "$file"
  python3 -c 'import json,sys; json.dump({"text": open(sys.argv[1]).read()}, open(sys.argv[2], "w"))' "$file" "$work/body$n.json"
  text_mb=$(awk -v b="$(stat -c %s "$file")" 'BEGIN { printf "%.1f", b / 1e6 }')
  for build in this baseline; do
    dir=$bin
    if [ "$build" = baseline ]; then
      [ -n "$baseline" ] && [ "$n" -le "$baseline_max" ] || continue
      dir=$baseline
    fi
    /usr/bin/time -o "$work/time" -f '%e %M' "$dir/setplay" check "$file" > "$work/out" 2>/dev/null || true
    read -r check_s check_kb < <(tail -1 "$work/time")
    check_out=$(awk -v b="$(stat -c %s "$work/out")" 'BEGIN { printf "%.1f", b / 1e6 }')
    # A fresh server per size and build: its peak is this request's.
    mkdir -p "$work/lib$n-$build"
    start_server "$dir/setplay" "$work/lib$n-$build"
    start=$(date +%s.%N)
    curl -s -o "$work/answer" -H 'Content-Type: application/json' --data-binary "@$work/body$n.json" \
      "http://127.0.0.1:$port/api/validate" || true
    validate_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    validate_peak=$(server_memory | awk '{ print $2 }')
    validate_out=$(awk -v b="$(stat -c %s "$work/answer")" 'BEGIN { printf "%.1f", b / 1e6 }')
    stop_server
    cp "$file" "$work/lib$n-$build/hostile.setplay"
    start_server "$dir/setplay" "$work/lib$n-$build"
    start=$(date +%s.%N)
    status=$(curl -s -o "$work/listing" -w '%{http_code}' "http://127.0.0.1:$port/api/library" || true)
    listing_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    listing_peak=$(server_memory | awk '{ print $2 }')
    stop_server
    printf '%-9s %-8s %8s | %6s s %8.0f MB %8s MB | %6s s %10s MB %8s MB | %6s s %8s MB (%s)\n' \
      "$n" "$build" "$text_mb" "$check_s" "$(awk -v k="$check_kb" 'BEGIN { print k / 1024 }')" "$check_out" \
      "$validate_s" "$validate_peak" "$validate_out" "$listing_s" "$listing_peak" "$status"
  done
done
