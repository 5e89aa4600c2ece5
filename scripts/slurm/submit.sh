#!/bin/bash
# Runs a plan on a Slurm cluster: an array job of N shards, then a merge job after all of them.
#
#   scripts/slurm/submit.sh N PLAN DIR [doe run options, e.g. --fidelity standard]
#
# Then `doe status DIR` and `doe analyze DIR` as for a run on one machine. Set the cores, time and
# partition in shard.sbatch's #SBATCH lines (or pass sbatch options in SBATCH_OPTIONS).
set -euo pipefail
# shellcheck source=scripts/slurm/arguments.sh
. "$(dirname "$0")/arguments.sh"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=1-"$shards" "$here/shard.sbatch" "$shards" "$plan" "$dir" "$@")
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterany:"${array%%;*}" "$here/merge.sbatch" "$dir")
echo "array job $array ($shards shards of $plan into $dir/shards), merge job $merge"
