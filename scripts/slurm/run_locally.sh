#!/bin/bash
# The array job on this machine, for trying the flow without a cluster: every task of
# shard.sbatch at once as separate processes (each with SLURM_ARRAY_TASK_ID set, one core each),
# then merge.sbatch, as Slurm would run them.
#
#   scripts/slurm/run_locally.sh N PLAN DIR [doe run options]
set -uo pipefail
# shellcheck source=scripts/slurm/arguments.sh
. "$(dirname "$0")/arguments.sh"
pids=()
for k in $(seq 1 "$shards"); do
  SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=1 bash "$here/shard.sbatch" "$shards" "$plan" "$dir" "$@" &
  pids+=($!)
done
failed=0
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
bash "$here/merge.sbatch" "$dir"
status=$?
[ $failed -eq 0 ] || echo "some shard tasks failed; rerun them with the same command (each resumes)" >&2
exit $status
