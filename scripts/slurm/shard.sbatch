#!/bin/bash
#SBATCH --job-name=doe-shard
#SBATCH --cpus-per-task=4
#SBATCH --time=04:00:00
#SBATCH --output=doe-shard-%A_%a.out
# One task of an array job runs one shard of a plan: task K of `sbatch --array=...` runs shard K/N
# into DIR/shards/K-of-N (a results store of its own, safe beside the others on shared storage).
# A task that finds its shard's store (a rerun after a time limit or a lost node) resumes it.
#
#   sbatch --array=1-N shard.sbatch N PLAN DIR [more doe run options]
#
# N is given, not taken from Slurm, so that resubmitting a few tasks (--array=3,7) keeps the cut.
# DOE names the doe executable (default: build/doe/doe under the submission directory).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=1-N $0 N PLAN DIR [doe run options]" >&2
  exit 2
fi
shards=$1 plan=$2 dir=$3
shift 3
k=${SLURM_ARRAY_TASK_ID:?this script runs as a task of an array job (sbatch --array=1-N)}
doe=${DOE:-build/doe/doe}
resume=()
if [ -f "$dir/shards/$k-of-$shards/results.h5" ]; then resume=(--resume --retry-failed); fi
exec "$doe" run "$plan" -o "$dir" --shard "$k/$shards" -j "${SLURM_CPUS_PER_TASK:-1}" -q "${resume[@]}" "$@"
