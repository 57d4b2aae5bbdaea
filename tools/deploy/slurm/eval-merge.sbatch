#!/bin/bash
# Sums the parts of eval-array.sbatch into the single run's result (docs/cluster.md).
# Submit it after the array, so that it starts only when every shard succeeded:
#
#   sbatch --dependency=afterok:$array tools/deploy/slurm/eval-merge.sbatch
#
# with the same SETPLAY and OUT_DIR in the environment. FORMAT picks json (the default,
# byte for byte a single run's `--format json`), table or csv; RESULT the file written.
#SBATCH --job-name=setplay-eval-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=setplay-eval-merge-%j.out
set -euo pipefail

SETPLAY=${SETPLAY:-setplay}
OUT_DIR=${OUT_DIR:?set OUT_DIR to the folder of the parts}
FORMAT=${FORMAT:-json}
RESULT=${RESULT:-$OUT_DIR/result.$FORMAT}

shopt -s nullglob
parts=("$OUT_DIR"/part-*.json)
if [ ${#parts[@]} -eq 0 ]; then
  echo "eval-merge: no part-*.json in $OUT_DIR" >&2
  exit 1
fi
# `setplay eval merge` checks that every shard K of K/N is there exactly once.
echo "eval-merge: ${#parts[@]} parts into $RESULT"
exec "$SETPLAY" eval merge "${parts[@]}" --format "$FORMAT" -o "$RESULT"
