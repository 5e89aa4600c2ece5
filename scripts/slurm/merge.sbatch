#!/bin/bash
#SBATCH --job-name=doe-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
#SBATCH --output=doe-merge-%j.out
# Gathers the shards of DIR into DIR/results.h5 once the array job has ended (submit.sh makes it
# depend on the array with afterany, so it runs even when some tasks failed). Its exit status is
# doe merge's: 0 every trial done, 3 some failed or missing (the log names the shards to rerun;
# resubmit.sh reruns them). Merging again is harmless: what is in the store stays.
#
#   sbatch merge.sbatch DIR
set -euo pipefail
doe=${DOE:-build/doe/doe}
exec "$doe" merge "${1:?usage: sbatch merge.sbatch DIR}"
