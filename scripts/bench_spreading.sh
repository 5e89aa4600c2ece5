#!/usr/bin/env bash
# dem.spreading's run time against error, as the tables of simulators/dem_spreading/README.md:
#   scripts/bench_spreading.sh SECTION [BENCH OPTIONS]            prints the section's table
#   scripts/bench_spreading.sh --write SECTION [BENCH OPTIONS]    and replaces it in the page
# SECTION is one of the benchmark's sections:
#   noise     the blade speed's effect against the heap's scatter (default options: --noise 8, 25 min)
#   presets   every preset on the quick strip over several heaps (default: --seeds 2 --heaps 0, 45 min)
#   heap      the fall against the compact heap build (default: --presets quick --seeds 1 --heaps 3)
#   skips     each skip against its reference (default: --presets quick --seeds 1 --heaps 0 --ablations 4)
# BENCH OPTIONS replace the defaults (see build/simulators/dem_spreading/spreading_bench's header).
# Runs spreading_bench into a temporary folder (two runs at a time, one a core) and takes the
# section's table from its report.md; `noise` also prints the study's noise.yaml (the reference the
# noise test reads is plans/reference-runs/spreading_noise.yaml). Run it on a quiet machine.
source "$(dirname "$0")/bench_common.sh"
section=${1:-}
shift || true
case $section in
  noise) heading="Noise against the blade speed's effect"; defaults=(--noise 8) ;;
  presets) heading="Presets"; defaults=(--seeds 2 --heaps 0) ;;
  heap) heading="Heap: fall from the factory box against the compact build"; defaults=(--presets quick --seeds 1 --heaps 3) ;;
  skips) heading="Skips: the error each one makes against what it saves"; defaults=(--presets quick --seeds 1 --heaps 0 --ablations 4) ;;
  *) echo "bench_spreading: the first argument is noise, presets, heap or skips, not '$section'" >&2; exit 2 ;;
esac
options=("$@")
[ ${#options[@]} -gt 0 ] || options=("${defaults[@]}")
bench=build/simulators/dem_spreading/spreading_bench
[ -x "$bench" ] || { echo "bench_spreading: build first ($bench is missing)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench" "$work" "${options[@]}" > "$work/log.txt"
[ "$section" = noise ] && cat "$work/noise.yaml" >&2
table=$(python3 - "$work/report.md" "$heading" "$section" "${options[*]}" "$machine" <<'PY'
import sys
report, heading, section, options, machine = sys.argv[1:6]
lines = open(report).read().splitlines()
start = lines.index("## " + heading)
rows = []
for line in lines[start + 1:]:
    if line.startswith("## "): break
    if line.startswith("|"): rows.append(line)
    elif rows: break
if not rows: sys.exit(f"bench_spreading: no table under '{heading}' in the benchmark's report")
print(f"Measured {machine}, by `scripts/bench_spreading.sh {section} {options}`:")
print()
print("\n".join(rows))
PY
)
publish simulators/dem_spreading/README.md "bench_spreading_$section" "$table"
