#!/usr/bin/env bash
# Both programs continue one of the baseline's settled beds for STEPS steps (default 20 000) from
# the identical state (positions and velocities as the dump holds them; spins zero, no contact
# histories, in both) with the same contact models, and print the contacts per particle and the
# kinetic energy (translational plus rotational) every 2000 steps side by side. The beds are not
# quite at rest at step 150 000, so they creep on, and how fast is a test of the contact laws that
# a single impact does not see (it found the Coulomb load of the simplified JKR: see the README).
# `cohesive`: bed_coh.txt with LIGGGHTS's sjkr at 5e4 J/m3 (this engine's simplified JKR), else
# bed_nocoh.txt. friction=MU and rolling=MU_R replace the baseline's 0.34 and 0.05 in both (rolling=0
# drops LIGGGHTS's epsd2 model). Both roll by LIGGGHTS's elastic-plastic spring (epsd2);
# rolling_model=cdt gives this engine the constant torque instead. About a minute and a half on two
# cores. Installs liggghts if missing.
# Usage: simulators/dem/bench/compare_bed_continuation.sh [cohesive] [STEPS] [friction=MU] [rolling=MU_R] [rolling_model=epsd2|cdt]
set -euo pipefail
cohesive=0 steps=20000 friction=0.34 rolling=0.05 rolling_model=epsd2
for arg in "$@"; do
  case $arg in
    cohesive) cohesive=1 ;;
    friction=*) friction=${arg#friction=} ;;
    rolling=*) rolling=${arg#rolling=} ;;
    rolling_model=*) rolling_model=${arg#rolling_model=} ;;
    *[!0-9]*) echo "unknown argument '$arg' (cohesive, STEPS, friction=MU, rolling=MU_R, rolling_model=NAME)" >&2; exit 2 ;;
    *) steps=$arg ;;
  esac
done
root=$(cd "$(dirname "$0")/../../.." && pwd)
source "$root/simulators/dem/bench/liggghts_bed.sh"
liggghts_comparison_setup
bed_file=bed_nocoh.txt cohesion=0
[[ $cohesive == 1 ]] && { bed_file=bed_coh.txt; cohesion=sjkr=5e4; }
liggghts_bed_data "$baseline/$bed_file" "$work/bed.data"
liggghts_bed_input "$work" "$cohesive" "$steps" "$friction" "$rolling" 2000
(cd "$work" && mpirun --allow-run-as-root -np 2 --bind-to core liggghts -in in.bench -log log -screen none)
OMP_PROC_BIND=true OMP_PLACES=cores "$bench" "$baseline/$bed_file" "$steps" 2 "$cohesion" friction="$friction" rolling="$rolling" rolling_model="$rolling_model" \
  report=2000 > "$work/ptdoe.txt"
echo "$bed_file, friction $friction, rolling friction $rolling (LIGGGHTS epsd2, this engine $rolling_model)$([[ $cohesive == 1 ]] && echo ', simplified JKR 5e4 J/m3')"
# LIGGGHTS's thermo of the second run (step atoms ke rke Zgeo ...; its step counts the first run's
# one, as this engine's count leaves out the bench's first step); this engine's report lines.
awk '/^ *Step/ { run++; next } run == 2 && $1 ~ /^[0-9]+$/ && $1 > 0 && $1 % 2000 == 0 { print $1, $5, $3 + $4 }' "$work/log" > "$work/liggghts.txt"
awk '/^step/ { sub(":", "", $2); print $2, $8, $5 }' "$work/ptdoe.txt" > "$work/ours.txt"
printf "%8s %14s %14s %16s %16s\n" step "LIGGGHTS Z" "ptdoe Z" "LIGGGHTS KE (J)" "ptdoe KE (J)"
join "$work/liggghts.txt" "$work/ours.txt" | awk '{ printf "%8d %14.4f %14.4f %16.4e %16.4e\n", $1, $2, $4, $3, $5 }'
