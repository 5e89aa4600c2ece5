#!/bin/bash
# Runs a plan on a Slurm cluster: an array job of N shards, then a merge job after all of them.
#
#   scripts/slurm/submit.sh N PLAN DIR [doe run options, e.g. --fidelity standard]
#
# Then `doe status DIR` and `doe analyze DIR` as for a run on one machine. Set the cores, time and
# partition in shard.sbatch's #SBATCH lines (or pass sbatch options in SBATCH_OPTIONS).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 N PLAN DIR [doe run options]" >&2
  exit 2
fi
shards=$1 plan=$2 dir=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=1-"$shards" "$here/shard.sbatch" "$shards" "$plan" "$dir" "$@")
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterany:"${array%%;*}" "$here/merge.sbatch" "$dir")
echo "array job $array ($shards shards of $plan into $dir/shards), merge job $merge"
