#!/usr/bin/env bash
# Random packings with contacts that open, as the table in simulators/lattice/README.md:
#   scripts/bench_lattice_packings.sh [SEEDS [SIDE]]            prints the table
#   scripts/bench_lattice_packings.sh --write [SEEDS [SIDE]]    and replaces it in the page
# For each packing (deposited disc by disc; settled by the DEM engine at compaction 1, 30 and 300),
# SEEDS packings (default 8; seeds 1..SEEDS) of SIDE x SIDE discs (default 16) are loaded and
# sheared to 0.3 % with contacts that open (`doe sim`, two at a time); the table counts those that
# hold to the end and what they show. About 6 minutes on 2 cores at the defaults.
source "$(dirname "$0")/bench_common.sh"
seeds=${1:-8}
side=${2:-16}
doe=build/doe/doe
[ -x "$doe" ] || { echo "bench_lattice_packings: build first ($doe is missing)" >&2; exit 1; }
# BENCH_WORK=DIR keeps every trial's scene, log and results there (else a temporary folder).
if [ -n "${BENCH_WORK:-}" ]; then
  work=$BENCH_WORK
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
kinds="deposited settled-1 settled-30 settled-300"
for kind in $kinds; do
  case $kind in
    deposited) grains="packing: deposited" ;;
    settled-*) grains="packing: settled, compaction: ${kind#settled-}" ;;
  esac
  for seed in $(seq 1 "$seeds"); do
    printf 'simulator: lattice.shear\nscene:\n  grains: {%s, columns: %s, rows: %s, seed: %s}\n  shear: {max_strain: 0.003}\n' \
      "$grains" "$side" "$side" "$seed" > "$work/$kind.$seed.yaml"
  done
done
root=$(pwd)
# Each trial's wall time beside its result; a refused trial leaves its message in the log.
ls "$work"/*.yaml | xargs -P 2 -I {} sh -c 'f={}; b=${f%.yaml}; s=$(date +%s.%N); "$1" sim "$f" --json "$b.json" > "$b.log" 2>&1; echo $? > "$b.rc"; e=$(date +%s.%N); python3 -c "print($e - $s)" > "$b.seconds"' _ "$root/$doe"

table=$(python3 - "$work" "$seeds" "$side" "$kinds" "$machine" <<'PY'
import json, statistics, sys
work, seeds, side, kinds, machine = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4].split(), sys.argv[5]
def spread(values, digits=2):
    if not values: return ""
    mean = statistics.fmean(values)
    return f"{mean:.{digits}f}" + (f" ({statistics.stdev(values):.{digits}f})" if len(values) > 1 else "")
names = {"deposited": "deposited", "settled-1": "settled, compaction 1", "settled-30": "settled, compaction 30", "settled-300": "settled, compaction 300"}
print(f"Measured {machine}, by `scripts/bench_lattice_packings.sh {seeds} {side}`:")
print()
print("| packing | held to 0.3 % | refused: lost equilibrium | a mechanism | over a tenth held in tension | coordination | K0 | contacts sliding at the end | open (most) | held in tension (most) | deepest overlap / radius | s a trial |")
print("| :--- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for kind in kinds:
    held, lost, mechanism, tense, z, k0, sliding, opened, tension, overlap, seconds = 0, 0, 0, 0, [], [], [], [], [], [], []
    for seed in range(1, seeds + 1):
        base = f"{work}/{kind}.{seed}"
        seconds.append(float(open(base + ".seconds").read()))
        if open(base + ".rc").read().strip() != "0":
            log = open(base + ".log").read()
            lost += "lost equilibrium" in log
            tense += "were held in tension" in log
            mechanism += "became a mechanism" in log or "cannot carry load" in log
            continue
        j = json.load(open(base + ".json"))
        r, d = j["responses"], j["diagnostics"]
        held += 1
        z.append(r["coordination"]); k0.append(r["k0"]); sliding.append(r["sliding_fraction"])
        opened.append(d["open_contacts_max"]); tension.append(d["tensile_contacts_max"])
        overlap.append(d.get("settle_max_overlap_ratio", 0.0))
    most = lambda v, digits=0: f"{max(v):.{digits}f}" if v else ""  # empty where none held
    cells = [names.get(kind, kind), f"{held} of {seeds}", lost, mechanism, tense, spread(z), spread(k0), spread(sliding, 3), most(opened),
             most(tension), most(overlap, 3), f"{statistics.fmean(seconds):.1f}"]
    print("| " + " | ".join(str(c) for c in cells) + " |")
print()
print("Means over the packings that held, standard deviations in brackets; coordination counts walls and the bottom.")
PY
)
publish simulators/lattice/README.md bench_lattice_packings "$table"
