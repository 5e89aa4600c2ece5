# shellcheck shell=bash disable=SC2034  # the variables are the sourcing script's
# Sourced by submit.sh, resubmit.sh and run_locally.sh: reads their common arguments
# N PLAN DIR [doe run options] into shards, plan and dir (the options stay in "$@"), and sets here
# to this folder. Not for the .sbatch scripts: Slurm runs a copy of those from its spool.
if [ $# -lt 3 ]; then
  echo "usage: $0 N PLAN DIR [doe run options]" >&2
  exit 2
fi
shards=$1 plan=$2 dir=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
