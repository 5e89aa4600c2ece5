#!/usr/bin/env bash
# The evaluator's backends measured here, as the table in doe/README.md ("Beyond one machine"):
#   scripts/bench_backends.sh [RUN_DIR PLAN FIDELITY]            prints the table
#   scripts/bench_backends.sh --write [RUN_DIR PLAN FIDELITY]    and replaces it in doe/README.md
# 1. Scheduling overhead: a plan of 999 closed-form trials (L9 x 111 replicates of compaction.janssen,
#    microseconds of engine time each) and its 9, so the wall time is the driver's: threads, mpirun
#    -np 3 and 5 (oversubscribed on a small machine: compare ratios), and 3 shards at once plus merge.
# 2. Longest first against plan order: the trial times of a finished run (RUN_DIR, default the main
#    job's runs/spreading_l27_quick, made from PLAN at FIDELITY) dealt to W workers by the dispatcher's rule (each free worker
#    takes the next trial) in the plan's order and most costly first (doe plan --estimate's costs).
source "$(dirname "$0")/bench_common.sh"
run_dir=${1:-runs/spreading_l27_quick}
run_plan=${2:-plans/spreading_l27.yaml}
run_fidelity=${3:-quick}
doe=build/doe/doe
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)

sed -e 's/^seed: .*/seed: 7\nreplicates: 111/' plans/compaction_janssen_l9.yaml > "$work/janssen_999.yaml"
seconds() { local start end; start=$(date +%s.%N); "$@" > /dev/null 2>&1; end=$(date +%s.%N); echo "$end - $start" | bc; }
shards() {  # PLAN DIR: 3 shards at once, then the merge
  for k in 1 2 3; do "$doe" run "$1" -o "$2" -q -j 1 --shard "$k/3" & done
  wait
  "$doe" merge "$2"
}
# Each backend on the 999 trials and on the plan's own 9 (start-up and a store of nine), so that
# the per-trial figure is the difference over 990 trials.
figures=()
for plan in plans/compaction_janssen_l9.yaml "$work/janssen_999.yaml"; do
  tag=$(basename "$plan" .yaml)
  figures+=("$(seconds "$doe" run "$plan" -o "$work/threads_$tag" -q -j 2)")
  figures+=("$(seconds mpirun "${root[@]}" --oversubscribe -np 3 "$doe" run "$plan" -o "$work/mpi3_$tag" -q)")
  figures+=("$(seconds mpirun "${root[@]}" --oversubscribe -np 5 "$doe" run "$plan" -o "$work/mpi5_$tag" -q)")
  figures+=("$(seconds shards "$plan" "$work/shards_$tag")")
done
for d in mpi3 mpi5 shards; do
  cmp <("$doe" export "$work/threads_janssen_999" | cut -d, -f1-8) <("$doe" export "$work/${d}_janssen_999" | cut -d, -f1-8) > /dev/null ||
    { echo "bench: $d's store differs from the threads' run" >&2; exit 1; }
done

"$doe" export "$run_dir" > "$work/times.csv"
"$doe" plan "$run_plan" --fidelity "$run_fidelity" --estimate --csv > "$work/costs.csv"
table=$(python3 - "$work/times.csv" "$work/costs.csv" "$run_dir" "$machine" "${figures[@]}" <<'PY'
import csv, sys
times = {int(r["trial"]): float(r["wall_time_s"]) for r in csv.DictReader(open(sys.argv[1])) if r["status"] == "done"}
costs = {int(r["trial"]): float(r["cost"]) for r in csv.DictReader(open(sys.argv[2]))}
run_dir, machine = sys.argv[3], sys.argv[4]
small, large = list(map(float, sys.argv[5:9])), list(map(float, sys.argv[9:13]))
def makespan(order, workers):
    free = [0.0] * workers
    for t in order:
        i = free.index(min(free))
        free[i] += times[t]
    return max(free)
plain = sorted(times)
reverse = sorted(times, reverse=True)
longest = sorted(times, key=lambda t: (-costs[t], t))
total = sum(times.values())
print(f"Measured {machine}, by `scripts/bench_backends.sh`.")
print()
print("| closed-form trials (driver overhead) | 9 trials | 999 trials | per trial beyond the 9 | against threads |")
print("| --- | ---: | ---: | ---: | ---: |")
names = ["threads, -j 2", "mpirun -np 3 (2 workers)", "mpirun -np 5 (4 workers, oversubscribed)", "3 shards at once, then merge"]
per = [(b - a) / 990 for a, b in zip(small, large)]
for name, a, b, p in zip(names, small, large, per):
    print(f"| {name} | {a:.2f} s | {b:.2f} s | {1000 * p:.2f} ms | {p / per[0]:.2f} |")
print()
print(f"| {len(times)} trials of {run_dir} ({total:.0f} s of trials) on | plan order | the plan's levels reversed (its costly trials last) | most costly first |")
print("| --- | ---: | ---: | ---: |")
for w in (2, 4, 8):
    cells = []
    for order in (plain, reverse, longest):
        m = makespan(order, w)
        cells.append(f"{m:.0f} s ({100 * total / (w * m):.0f} %)")
    print(f"| {w} workers | " + " | ".join(cells) + " |")
print()
print("(wall time of the schedule from the trials' measured times, and in brackets the efficiency: trial time over workers x wall)")
PY
)
publish doe/README.md bench_backends "$table"
