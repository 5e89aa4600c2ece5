#!/bin/bash
# Reruns the shards that did not finish (a task killed by its time limit, a lost node, failed
# trials) and merges again: the shards `doe merge DIR` names as still to run, each resumed.
#
#   scripts/slurm/resubmit.sh N PLAN DIR [doe run options]
set -euo pipefail
# shellcheck source=scripts/slurm/arguments.sh
. "$(dirname "$0")/arguments.sh"
doe=${DOE:-build/doe/doe}
tasks=()
for k in $(seq 1 "$shards"); do
  # A shard never started has no store; one that started is checked by merge below.
  [ -f "$dir/shards/$k-of-$shards/results.h5" ] || tasks+=("$k")
done
if [ -d "$dir/shards" ]; then
  report=$("$doe" merge "$dir" || true)
  while read -r k; do tasks+=("$k"); done < <(printf '%s\n' "$report" | sed -n "s|.*--shard \([0-9]*\)/$shards .*|\1|p")
fi
if [ ${#tasks[@]} -eq 0 ]; then
  echo "every shard of $dir is done"
  exit 0
fi
list=$(printf '%s\n' "${tasks[@]}" | sort -n -u | paste -sd, -)
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="$list" "$here/shard.sbatch" "$shards" "$plan" "$dir" "$@")
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterany:"${array%%;*}" "$here/merge.sbatch" "$dir")
echo "resubmitted shards $list of $shards (array job $array), merge job $merge"
