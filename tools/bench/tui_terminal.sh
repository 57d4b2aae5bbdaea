#!/usr/bin/env bash
# `setplay tui` as a whole program in tmux (issue 8's budgets): start-up to the first
# screen (<= 100 ms, median of 10 starts, including tmux's own latency) and the CPU share
# of the preview playing at x1 (<= 5 % of a core), from /proc/PID/stat.
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=build/bin/setplay
command -v tmux >/dev/null || { echo "tmux missing: skipped"; exit 0; }
socket="setplay-tui-bench-$$"
dir=$(mktemp -d)
trap 'tmux -L "$socket" kill-server 2>/dev/null || true; rm -rf "$dir"' EXIT
cp setplays/thesis_corner.setplay "$dir/corner.setplay"
cp setplays/thesis_corner.scenario.json "$dir/corner.scenario.json"

now_ms() { date +%s%3N; }
wait_for() {  # wait_for TEXT TIMEOUT_MS
  local end=$(( $(now_ms) + $2 ))
  while [ "$(now_ms)" -lt "$end" ]; do
    tmux -L "$socket" capture-pane -p -t t 2>/dev/null | grep -qF -- "$1" && return 0
    sleep 0.002
  done
  echo "timed out waiting for $1" >&2
  return 1
}

# median_start LABEL COMMAND...: ten starts in a fresh tmux server each, until the pane shows
# "Diagnostics (0)". The same with a shell that prints it at once is tmux's own share.
median_start() {
  local times=() start main="$socket"
  for i in $(seq 10); do
    socket="$main-$i"  # a fresh server each time: a dying one may still hold the socket
    start=$(now_ms)
    tmux -L "$socket" -f /dev/null new-session -d -s t -x 120 -y 40 "$@"
    wait_for "Diagnostics (0)" 5000
    times+=($(( $(now_ms) - start )))
    tmux -L "$socket" kill-server
  done
  socket="$main"
  printf '%s\n' "${times[@]}" | sort -n | sed -n 6p
}
tui=$(median_start env LC_ALL=C.UTF-8 "$bin" tui "$dir/corner.setplay")
baseline=$(median_start sh -c 'echo "Diagnostics (0)"; sleep 10')
echo "start-up to the first screen (tmux, 120x40, median of 10): ${tui} ms; tmux itself with a shell printing at once: ${baseline} ms; setplay tui's share: $(( tui - baseline )) ms (budget 100 ms)"

tmux -L "$socket" -f /dev/null new-session -d -s t -x 120 -y 40 env LC_ALL=C.UTF-8 "$bin" tui "$dir/corner.setplay"
wait_for "Diagnostics (0)" 5000
pid=$(tmux -L "$socket" display-message -p -t t '#{pane_pid}')
ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
hz=$(getconf CLK_TCK)
before=$(ticks); start=$(now_ms)
tmux -L "$socket" send-keys -t t p
wait_for "outcome: finished" 20000
after=$(ticks); wall=$(( $(now_ms) - start ))
awk -v t=$((after - before)) -v hz="$hz" -v w="$wall" \
  'BEGIN { printf "preview at x1 (thesis corner, 44 cycles): %.1f %% of a core over %.2f s (%d ticks of 1/%d s; budget 5 %%)\n", 100 * t / hz / (w / 1000), w / 1000, t, hz }'
