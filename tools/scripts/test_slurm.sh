#!/usr/bin/env bash
# `make test-slurm` (docs/cluster.md): proves the Slurm path of `setplay eval --shard` on
# this machine. Installs Debian's slurm-wlm and munge when missing, starts a private
# single-node Slurm (munged with a generated key, slurmctld and slurmd with a generated
# slurm.conf, all in a temporary folder, in a network namespace of their own with only
# loopback), submits tools/deploy/slurm/eval-array.sbatch as a 4-task array of the thesis corner
# and tools/deploy/slurm/eval-merge.sbatch after it (afterok), and checks that the merged JSON is
# byte for byte a single run's. Then it reads tools/deploy/k8s/*.yaml and runs their pods' shell
# lines as processes, which must give the same bytes. The daemons are stopped and the
# folder removed on every exit. Not part of `make test`: it installs packages, runs as root.
#
# Environment: SETPLAY (default build/bin/setplay), TRIALS (2000), SHARDS (4),
# TIMEOUT seconds for the jobs (300), KEEP=1 keeps the temporary folder.
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$PWD

SETPLAY=$(realpath -m "${SETPLAY:-build/bin/setplay}")
TRIALS=${TRIALS:-2000}
SHARDS=${SHARDS:-4}
TIMEOUT=${TIMEOUT:-300}
PLAY=setplays/thesis_corner.setplay
SCENARIO=setplays/thesis_corner.scenario.json

say() { echo "test-slurm: $*"; }
fail() { echo "test-slurm: FAIL: $*" >&2; exit 1; }

[ -x "$SETPLAY" ] || fail "no setplay program at $SETPLAY (make build, or set SETPLAY)"
[ "$(id -u)" -eq 0 ] || fail "run as root: slurmd starts the jobs as the submitting user and needs root"

# --- packages --------------------------------------------------------------------------
packages=(slurm-wlm munge python3-yaml)  # python3-yaml reads tools/deploy/k8s
missing=()
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # The packages' own services are not wanted (ours run from the temporary folder): a
  # policy-rc.d that answers 101 keeps their postinst from starting them.
  policy=/usr/sbin/policy-rc.d own_policy=false
  if [ ! -e "$policy" ]; then
    printf '#!/bin/sh\nexit 101\n' >"$policy"; chmod +x "$policy"; own_policy=true
  fi
  install_rc=0
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null || install_rc=$?
  $own_policy && rm -f "$policy"
  [ $install_rc -eq 0 ] || fail "apt-get install ${missing[*]} failed (exit $install_rc)"
fi

# --- a private network and process namespace --------------------------------------------
# slurmctld listens on every address whatever slurm.conf says, so the cluster runs in a
# namespace of its own: its only network is a fresh loopback (nothing outside can reach
# it, and it cannot clash with a Slurm of the machine), and when the script ends the
# kernel ends every daemon and job left in it. The second address on lo (192.0.2.1, a
# documentation range) is there because getaddrinfo's AI_ADDRCONFIG, which Slurm uses,
# finds no address at all on a loopback-only machine. Without unshare(1) rights it says so and
# runs in the machine's namespace, the daemons still reached on localhost.
if [ -z "${SETPLAY_SLURM_INNER:-}" ]; then
  if unshare --net --pid --fork --mount-proc true 2>/dev/null; then
    export SETPLAY_SLURM_INNER=namespace
    exec unshare --net --pid --fork --mount-proc --kill-child -- \
      bash -c 'ip link set lo up && ip addr add 192.0.2.1/32 dev lo && exec "$0" "$@"' "$0" "$@"
  fi
  export SETPLAY_SLURM_INNER=host
  say "note: unshare --net is not permitted here; the daemons run in the host's network"
fi
say "slurm-wlm $(dpkg-query -W -f='${Version}' slurm-wlm), munge $(dpkg-query -W -f='${Version}' munge)," \
  "network: $([ "$SETPLAY_SLURM_INNER" = namespace ] && echo 'private namespace, loopback only' || echo host)"

# --- a private cluster in a temporary folder --------------------------------------------
tmp=$(mktemp -d /tmp/setplay-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $rc -ne 0 ]; then
    for log in "$tmp"/log/*.log; do
      [ -f "$log" ] && { echo "--- $log (last lines)"; tail -n 15 "$log"; }
    done >&2
  fi
  if [ "${KEEP:-0}" = 1 ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
  say "daemons stopped"
  exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM

mkdir -p "$tmp"/{munge,log,state,spool,out,job}
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# munged: its own key, socket, pid and seed files; --force because the key lives under /tmp.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munge_socket=$tmp/munge/munge.socket
munged --force --foreground --key-file="$tmp/munge/munge.key" --socket="$munge_socket" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/log/munged.log" 2>>"$tmp/log/munged.log" &
pids+=($!)
for _ in $(seq 50); do [ -S "$munge_socket" ] && break; sleep 0.1; done
munge --socket="$munge_socket" -n | unmunge --socket="$munge_socket" >/dev/null \
  || fail "munged does not answer on $munge_socket"

# slurm.conf: one node named localhost (this machine, as slurmd -C sees it), both daemons
# on free ports, bound to what localhost resolves to (NoInAddrAny) instead of every address.
node=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]*/NodeName=localhost NodeAddr=127.0.0.1/')
conf=$tmp/slurm.conf
cat >"$conf" <<CONF
ClusterName=setplay-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
CommunicationParameters=NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
DependencyParameters=kill_invalid_depend
MinJobAge=600
MailProg=/bin/true
$node State=UNKNOWN
PartitionName=eval Nodes=localhost Default=YES MaxTime=30 State=UP
CONF
export SLURM_CONF=$conf

slurmctld -D -i -f "$conf" >"$tmp/log/slurmctld.stdout" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$conf" >"$tmp/log/slurmd.stdout" 2>&1 &
pids+=($!)

ready=false
for _ in $(seq 100); do
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) ended while starting"; done
  state=$(timeout 5 sinfo -h -n localhost -o '%t' 2>/dev/null || true)
  case "$state" in idle*|mix*|alloc*) ready=true; break ;; esac
  sleep 0.2
done
$ready || fail "the node did not come up (state '${state:-none}')"
say "single-node Slurm up: node localhost $state, $(sinfo -h -o '%c' -n localhost) CPUs, partition eval"
ss -Hltnp 2>/dev/null | grep -E 'slurm(ctld|d)' | awk '{print "test-slurm:   listening " $4 " " $6}' || true

# --- the array, the merge after it, and a single run to compare -------------------------
out=$tmp/out
export SETPLAY PLAY SCENARIO TRIALS OUT_DIR=$out
cd "$repo"   # the jobs run in the submission folder, so the file names in the JSON match
array=$(sbatch --parsable --array=0-$((SHARDS - 1)) --output="$tmp/job/eval-%A_%a.out" \
  tools/deploy/slurm/eval-array.sbatch)
say "submitted array job $array (tasks 0-$((SHARDS - 1)), $TRIALS trials of $PLAY)"
started=$(date +%s.%N)
merge_rc=0
timeout "$TIMEOUT" sbatch --parsable --wait --dependency=afterok:"$array" \
  --output="$tmp/job/merge-%j.out" tools/deploy/slurm/eval-merge.sbatch >"$tmp/merge.id" || merge_rc=$?
elapsed=$(python3 -c "import time; print(f'{time.time() - $started:.1f}')")
merge_job=$(head -n 1 "$tmp/merge.id" 2>/dev/null || true)

job_state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
bad_tasks=0
for k in $(seq 0 $((SHARDS - 1))); do
  st=$(job_state "${array}_$k")
  [ "$st" = COMPLETED ] || bad_tasks=$((bad_tasks + 1))
  part=$out/part-$k.json
  say "  task ${array}_$k: ${st:-unknown}, part-$k.json $([ -f "$part" ] && echo "$(stat -c %s "$part") bytes" || echo missing)"
done
for f in "$tmp"/job/*.out; do sed "s|^|test-slurm:   $(basename "$f"): |" "$f"; done
merge_state=$(job_state "$merge_job")
# sbatch --wait exits 0 for a job cancelled because its dependency failed, so the states
# decide.
[ $bad_tasks -eq 0 ] || fail "$bad_tasks of $SHARDS array tasks did not complete"
[ $merge_rc -eq 0 ] && [ "$merge_state" = COMPLETED ] \
  || fail "merge job ${merge_job:-?} ${merge_state:-did not run} (sbatch --wait exit $merge_rc)"
say "merge job $merge_job COMPLETED, ${elapsed} s after submitting"

"$SETPLAY" eval "$PLAY" --scenario "$SCENARIO" --trials "$TRIALS" --format json -o "$tmp/single.json"
if cmp -s "$out/result.json" "$tmp/single.json"; then
  say "merged result of $SHARDS shards equals a single run byte for byte ($(stat -c %s "$tmp/single.json") bytes, sha256 $(sha256sum <"$tmp/single.json" | cut -c1-16))"
else
  diff <(head -c 4000 "$out/result.json") <(head -c 4000 "$tmp/single.json") | head -n 20 >&2 || true
  fail "merged result differs from the single run"
fi
python3 - "$tmp/single.json" <<'PY'
import json, sys
play = json.load(open(sys.argv[1]))["plays"][0]
keys = [k for k in ("setplay", "trials", "finished", "withGoal", "successRate", "interval95") if k in play]
print("test-slurm:   " + ", ".join(f"{k} {play[k]}" for k in keys))
PY

# --- the Kubernetes job files: well formed, and their pods' commands give the same bytes --
# No cluster here, so each pod's shell line runs as a process with JOB_COMPLETION_INDEX
# set, its /eval/out in the temporary folder and `setplay` on PATH.
k8s=$tmp/k8s
mkdir -p "$k8s/bin" "$k8s/out"
ln -s "$SETPLAY" "$k8s/bin/setplay"
python3 - "$repo/tools/deploy/k8s" "$k8s" <<'PY' || fail "tools/deploy/k8s: the job files are not as expected"
import json, os, sys
import yaml  # python3-yaml
folder, work = sys.argv[1], sys.argv[2]
def jobs(name):
    docs = [d for d in yaml.safe_load_all(open(os.path.join(folder, name))) if d]
    return [d for d in docs if d["kind"] == "Job"]
def pod(job):
    c = job["spec"]["template"]["spec"]["containers"][0]
    assert c["command"] == ["/bin/sh", "-c"], "the container runs /bin/sh -c LINE"
    env = {e["name"]: e["value"] for e in c.get("env", [])}
    return env, " ".join(c["args"]).replace("/eval/out", work + "/out")
[shard_job], [merge_job] = jobs("eval-job.yaml"), jobs("eval-merge-job.yaml")
spec = shard_job["spec"]
assert spec["completionMode"] == "Indexed", spec["completionMode"]
env, line = pod(shard_job)
assert int(env["SHARDS"]) == spec["completions"], "SHARDS must equal completions"
for name, text in (("completions", str(spec["completions"])), ("shard", line), ("merge", pod(merge_job)[1])):
    open(os.path.join(work, name), "w").write(text)
print(f"test-slurm: k8s: eval-job.yaml: PersistentVolumeClaim + Indexed Job, completions "
      f"{spec['completions']}, parallelism {spec['parallelism']}; eval-merge-job.yaml: Job")
PY
completions=$(cat "$k8s/completions")
for k in $(seq 0 $((completions - 1))); do
  (cd "$repo" && env PATH="$k8s/bin:$PATH" JOB_COMPLETION_INDEX=$k SHARDS="$completions" \
     PLAY="$PLAY" SCENARIO="$SCENARIO" TRIALS="$TRIALS" /bin/sh -c "$(cat "$k8s/shard")") \
    || fail "k8s: pod $k's command failed"
done
env PATH="$k8s/bin:$PATH" /bin/sh -c "$(cat "$k8s/merge")" >"$k8s/merge.out" || fail "k8s: the merge command failed"
cmp -s "$k8s/out/result.json" "$tmp/single.json" \
  || fail "k8s: the pods' merged result differs from the single run"
say "k8s: the $completions pods' commands and the merge's, run as processes here, equal the single run byte for byte"
say "PASS"
