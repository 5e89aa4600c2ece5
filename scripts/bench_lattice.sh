#!/usr/bin/env bash
# The lattice engine's cost against size, as the table in simulators/lattice/README.md:
#   scripts/bench_lattice.sh [LARGEST_SIDE DENSE_LIMIT]            prints the table
#   scripts/bench_lattice.sh --write [LARGEST_SIDE DENSE_LIMIT]    and replaces it in the page
# Regular arrays from seed 001's 8 x 8 up to LARGEST_SIDE (default 578: about a million nodes), on
# one core, by build/simulators/lattice/lattice_bench; the dense LDL^T only up to DENSE_LIMIT free
# unknowns (default 6200). Its peak memory is the largest lattice's. Other work on the machine
# slows the figures: run it on a quiet machine.
source "$(dirname "$0")/bench_common.sh"
largest=${1:-578}
dense=${2:-6200}
bench=build/simulators/lattice/lattice_bench
[ -x "$bench" ] || { echo "bench_lattice: build first ($bench is missing)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The bench under python3, which reads its peak memory afterwards (no GNU time needed).
python3 - "$bench" "$largest" "$dense" "$work/out.txt" "$work/peak.txt" <<'PY'
import resource, subprocess, sys
with open(sys.argv[4], "w") as out:
    subprocess.run(sys.argv[1:4], stdout=out, check=True)
open(sys.argv[5], "w").write(str(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss))
PY

table=$(python3 - "$work/out.txt" "$work/peak.txt" "$largest" "$dense" "$today on one core of $cores ($cpu)" <<'PY'
import sys, re
out, peak_kib, largest, dense, machine = open(sys.argv[1]).read().splitlines(), int(open(sys.argv[2]).read()), sys.argv[3], sys.argv[4], sys.argv[5]
def figure(x):  # two or three significant digits, never an exponent
    return f"{x:.0f}" if x >= 100 else f"{x:.1f}" if x >= 10 else f"{x:.2f}" if x >= 1 else f"{x:.2g}"
def duration(s):
    s = float(s)
    if s != s: return ""
    if s < 1e-3: return f"{figure(s * 1e6)} us"
    if s < 1.0: return f"{figure(s * 1e3)} ms"
    return f"{figure(s)} s"
def grouped(n): return f"{int(n):,}".replace(",", " ")
rows, exponents, ratio = [], "", ""
for line in out:
    cells = line.split()
    if len(cells) == 9 and cells[0].isdigit():
        side, nodes, dofs, build, fac, solve, stage, dense_s, pivots = cells
        label = f"{side} x {side}" + (" (the seed's)" if side == "8" else "")
        if dense_s != "nan":
            ratio = f" The sparse factorisation is {float(dense_s) / float(fac):,.0f} times the dense one's speed at {grouped(dofs)} unknowns.".replace(",", " ")
        rows.append(f"| {label} | {grouped(nodes)} | {grouped(dofs)} | {duration(fac)} | {duration(solve)} | {duration(stage)} | {duration(dense_s) if dense_s != 'nan' else ''} |")
    elif line.startswith("scaling exponent"):
        m = re.findall(r"([0-9.]+)", line.split(":", 1)[1])
        exponents = f"From 10^4 nodes up the factorisation grows as nodes^{m[0]} and a solve as nodes^{m[1]} (least squares on the logs)."
peak = peak_kib / 1024 / 1024
print(f"Measured {machine}, by `scripts/bench_lattice.sh` "
      f"(`lattice_bench {largest} {dense}`):")
print()
print("| array | nodes | free dofs | factorise | one solve (a redistribution pass) | an elastic stage | dense LDL^T |")
print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
print("\n".join(rows))
print()
memory = f"{peak:.1f} GB" if peak >= 1 else f"{peak * 1024:.0f} MB"
print(f"{exponents}{ratio} The largest lattice peaked at {memory}.".strip())
PY
)
publish simulators/lattice/README.md bench_lattice "$table"
