#!/usr/bin/env bash
# The DEM engine's speed against LIGGGHTS, as the table of simulators/dem/README.md:
#   scripts/bench_dem.sh [STEPS ROUNDS]            prints the table
#   scripts/bench_dem.sh --write [STEPS ROUNDS]    and replaces it in the page
# Runs simulators/dem/bench/compare_liggghts.sh (which installs Debian's liggghts if missing) on
# both of the baseline's settled beds (without cohesion, and with the simplified JKR in both), with
# both of this engine's rolling models (epsd2, LIGGGHTS's, and cdt), STEPS steps (default 2000) and
# ROUNDS interleaved rounds (default 3) each: about 3 min a round on 2 cores. Other work on the
# machine slows both programs: run it on a quiet machine.
source "$(dirname "$0")/bench_common.sh"
steps=${1:-2000}
rounds=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for bed in plain cohesive; do
  for rolling in epsd2 cdt; do
    cohesion=(); [ $bed = cohesive ] && cohesion=(cohesive)
    echo "bench_dem: $bed bed, rolling $rolling ($rounds rounds of $steps steps)" >&2
    simulators/dem/bench/compare_liggghts.sh "$steps" "$rounds" "${cohesion[@]+"${cohesion[@]}"}" rolling_model=$rolling \
      > "$work/$bed-$rolling.txt"
  done
done
table=$(python3 - "$work" "$steps" "$rounds" "$machine" <<'PY'
import os, sys
work, steps, rounds, machine = sys.argv[1:5]
def medians(name):  # the compare script's median row and its second-core line
    lines = open(os.path.join(work, name + ".txt")).read().splitlines()
    row = next(line.split() for line in lines if line.startswith("median"))
    gain = next(line for line in lines if line.startswith("second core"))
    liggghts_gain, ours_gain = [float(w.strip("x,")) for w in gain.split() if w.startswith("x")][:2]
    return [float(x) for x in row[1:7]], liggghts_gain, ours_gain
print(f"Measured {machine}, by `scripts/bench_dem.sh {steps} {rounds}` "
      f"(`compare_liggghts.sh`, {rounds} interleaved rounds of {steps} steps, medians; million particle-steps per second; "
      "LIGGGHTS rolls by its epsd2 in every row):")
print()
print("| bed | rolling here | cores | LIGGGHTS | this engine | ratio |")
print("| --- | --- | ---: | ---: | ---: | ---: |")
gains = []
for bed, label in (("plain", "without cohesion"), ("cohesive", "cohesive (simplified JKR in both)")):
    for rolling in ("epsd2", "cdt"):
        (l1, o1, r1, l2, o2, r2), lg, og = medians(f"{bed}-{rolling}")
        first = f"| {label} |" if rolling == "epsd2" else "| |"
        print(f"{first} {rolling} | 1 | {l1:.2f} | {o1:.2f} | {r1:.2f} |")
        print(f"| | | 2 | {l2:.2f} | {o2:.2f} | {r2:.2f} |")
        gains.append((lg, og))
print()
print(f"The second core gave LIGGGHTS x{min(g[0] for g in gains):.2f}-{max(g[0] for g in gains):.2f} and this engine "
      f"x{min(g[1] for g in gains):.2f}-{max(g[1] for g in gains):.2f} (medians of the rounds, over the four rows).")
PY
)
publish simulators/dem/README.md bench_dem "$table"
