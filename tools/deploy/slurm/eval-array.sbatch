#!/bin/bash
# One `setplay eval` shard per task of a Slurm job array (docs/cluster.md).
# Task K of an array 0-(N-1) runs the trials i with i % N == K and writes PART_DIR/part-K.json;
# eval-merge.sbatch, submitted with --dependency=afterok:<this job>, sums them into the
# single run's result. Override the defaults on the command line (`sbatch --array=0-15`)
# and pass the variables through the environment (sbatch exports it):
#
#   export SETPLAY=/opt/setplay/bin/setplay PLAY=setplays/thesis_corner.setplay \
#          SCENARIO=setplays/thesis_corner.scenario.json TRIALS=100000 OUT_DIR=$PWD/eval-out
#   array=$(sbatch --parsable tools/deploy/slurm/eval-array.sbatch)
#   sbatch --dependency=afterok:$array tools/deploy/slurm/eval-merge.sbatch
#
# OUT_DIR must be on a file system every node sees. The array must be 0-(N-1) with step 1
# (no `%` limit is needed, but `0-7%2` is fine): the shard count is the number of tasks.
#SBATCH --job-name=setplay-eval
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=setplay-eval-%A_%a.out
set -euo pipefail

SETPLAY=${SETPLAY:-setplay}          # the program (a path, or found on PATH)
PLAY=${PLAY:?set PLAY to the setplay file or folder to evaluate}
SCENARIO=${SCENARIO:-}               # empty: each file's NAME.scenario.json (as `setplay eval`)
TRIALS=${TRIALS:-1000}               # trials per setplay, over all shards together
SEED=${SEED:-}                       # empty: the scenario's seed
OUT_DIR=${OUT_DIR:?set OUT_DIR to a shared folder for the parts}

task=${SLURM_ARRAY_TASK_ID:?not inside a Slurm job array}
shards=${SLURM_ARRAY_TASK_COUNT:?not inside a Slurm job array}
# A stride or an offset would leave shards out or name them twice; refuse it here rather
# than at the merge.
if [ "${SLURM_ARRAY_TASK_MIN:-0}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-$((shards - 1))}" != $((shards - 1)) ]; then
  echo "eval-array: the array must be 0-$((shards - 1)), got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}" >&2
  exit 2
fi

args=(eval "$PLAY" --trials "$TRIALS" --jobs "${SLURM_CPUS_PER_TASK:-1}"
      --shard "$task/$shards" --format json -o "$OUT_DIR/part-$task.json")
[ -n "$SCENARIO" ] && args+=(--scenario "$SCENARIO")
[ -n "$SEED" ] && args+=(--seed "$SEED")

mkdir -p "$OUT_DIR"
echo "eval-array: shard $task/$shards on $(hostname): $SETPLAY ${args[*]}"
exec "$SETPLAY" "${args[@]}"
