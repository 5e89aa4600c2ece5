#!/usr/bin/env bash
# compaction.mc's speed, run time against error and numerical stability, as the tables of
# simulators/compaction_mc/README.md:
#   scripts/bench_mc.sh [--quick]              prints the tables
#   scripts/bench_mc.sh --write [--quick]      and replaces them in the page
# Runs build/simulators/compaction_mc/compaction_mc_bench (about 4 min on 2 cores; --quick: seconds,
# too few walks for figures worth keeping) into a temporary folder and formats its figures.json.
# Other work on the machine slows the rates: run it on a quiet machine.
source "$(dirname "$0")/bench_common.sh"
quick=()
for arg in "$@"; do
  case $arg in
    --write) write=1 ;;
    --quick) quick=(--quick) ;;
    *) echo "bench_mc: unknown argument '$arg' (--write, --quick)" >&2; exit 2 ;;
  esac
done
bench=build/simulators/compaction_mc/compaction_mc_bench
[ -x "$bench" ] || { echo "bench_mc: build first ($bench is missing)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bench" "$work" "${quick[@]+"${quick[@]}"}" > "$work/log.txt"
table=$(python3 - "$work/figures.json" "$machine" <<'PY'
import json, sys
f, machine = json.load(open(sys.argv[1])), sys.argv[2]
def figure(x):  # two to four significant digits, never an exponent
    return f"{x:,.0f}".replace(",", " ") if x >= 100 else f"{x:.1f}" if x >= 10 else f"{x:.2f}" if x >= 1 else f"{x:.2g}"
def seconds(s): return f"{figure(s)} s"
quick = " (`--quick`: too few walks to keep)" if f["quick"] else ""
print(f"Measured {machine}, by `scripts/bench_mc.sh`{quick}: "
      "iron 200-300 um, 1 inch die, 0.4 inch compact, mu = 0.15, irregular model; rates include drawing the pool.")
print()
print("| particle responses | top punch | particles/walk | walks/s, 1 thread | walks/s, 2 threads | a particle, 1 thread |")
print("| --- | --- | ---: | ---: | ---: | ---: |")
for pooled in (False, True):
    for reflects in (True, False):
        rows = [r for r in f["speed"] if r["pooled"] == pooled and r["top_reflects"] == reflects]
        one = next(r for r in rows if r["threads"] == 1)
        two = next(r for r in rows if r["threads"] == 2)
        per_particle = 1e6 / (one["walks_per_second"] * one["particles_per_walk"])
        print(f"| {'pool of 2^20 (default)' if pooled else 'drawn at every particle'} | "
              f"{'reflects (default)' if reflects else 'absorbs (the thesis walk)'} | {one['particles_per_walk']:.0f} | "
              f"{figure(one['walks_per_second'])} | {figure(two['walks_per_second'])} | {per_particle:.2g} us |")
print()
print("Run time against the standard error of the bottom fraction (2 threads, pooled responses, 16 batches):")
print()
runs = f["time_against_error"]
counts = sorted({r["walks"] for r in runs})
print("| walks | " + " | ".join(f"{n:,}".replace(",", " ") for n in counts) + " |")
print("| --- |" + " ---: |" * len(counts))
for reflects, name in ((True, "top reflects (default)"), (False, "top absorbs (the thesis walk)")):
    cell = {r["walks"]: r for r in runs if r["top_reflects"] == reflects}
    print(f"| {name} | " + " | ".join(f"{seconds(cell[n]['seconds'])}, {cell[n]['bottom_fraction_error']:.2g}"
                                      if n in cell else "" for n in counts) + " |")
print()
largest = max((r for r in runs if r["top_reflects"]), key=lambda r: r["walks"])
print(f"At the defaults that is {largest['walks'] / largest['seconds'] * 60 / 1e6:.2f} million walks a minute "
      f"({largest['walks']:,} walks in {seconds(largest['seconds'])}).".replace(",", " "))
print()
print("The stable scheme's conservation against the faithful scheme's underflow (the followed force in plain "
      f"doubles from 1e50; conservation error: |load at the boundaries - load put in| / load put in; "
      f"{f['stability'][0]['walks']:,} walks each):".replace(",", " "))
print()
print("| H/D | stable: conservation error | stable: worst sub-system balance | faithful: conservation error | "
      "faithful: walks underflowed | mean depth of underflow | particles to underflow |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
for r in f["stability"]:
    depth = r["faithful_underflow_depth"]
    print(f"| {r['height_to_diameter']:g} | {r['stable_conservation_error']:.2g} | {r['stable_subsystem_balance_error']:.2g} | "
          f"{r['faithful_conservation_error']:.3g} | {100 * r['faithful_underflow_fraction']:.0f} % | "
          f"{'none' if depth is None else f'{depth * 1e3:.2g} mm'} | {r['faithful_underflow_steps']:.0f} |")
print()
seed = f["seed_case"]
def each(key, scale=1.0, form="{:.1f}"): return " / ".join(form.format(scale * r[key]) for r in seed)
walks = f"{seed[0]['walks']:,}".replace(",", " ")
print(f"The seed case ({each('tons', form='{:g}')} tons with Table 5.1's voidages {each('voidage', form='{:g}')}; "
      f"{walks} walks each): {each('bottom_fraction', 100)} % of the load reaches the bottom punch; side-wall pressure "
      f"at mid-height {each('wall_pressure_mid_height', 1e-6)} MPa against Janssen/Unckel's "
      f"{each('janssen_wall_pressure_mid_height', 1e-6)} MPa (mu = 0.15, mu_i = 0.25); the load spreads "
      f"{seed[0]['lateral_spread_diameters']:.0f} particle diameters sideways.")
PY
)
publish simulators/compaction_mc/README.md bench_mc "$table"
