#!/usr/bin/env bash
# Speed of this DEM engine against LIGGGHTS on the same machine, in the same run, from the same
# settled bed (the baseline's bed_nocoh.txt: 20 000 alumina spheres, no cohesion, dt 3.317e-8 s,
# skin 2 um, Hertz + tangential history + rolling friction). Installs Debian's liggghts if missing.
# Prints million particle-steps per second for each on 1 and 2 cores and their ratios. The runs
# alternate (LIGGGHTS, this engine, on 1 then 2 cores) for ROUNDS rounds, since a shared machine's
# speed drifts by 10-40 % over minutes; a round's ratio compares runs seconds apart, and the
# medians of the rounds are the figures to quote. The one-core runs are on the first core; each
# round also runs both programs on the second core alone, because the two cores of a shared
# machine need not run alike (one at 60 % of the other's speed, for minutes, has been seen): the
# gain from the second core is then printed against the first core alone and as the share of the
# sum of both cores' one-core speeds that the two-core run reaches (its parallel efficiency).
# With `cohesive` as the third argument both start from the cohesive bed (bed_coh.txt) with
# LIGGGHTS's `cohesion sjkr` at the baseline's cohesion energy density 5e4 J/m3: this engine runs
# the same simplified JKR (an attraction k A over the overlap's contact area), so the ratio compares
# the same physics. With `jkr` (or `jkr=GAMMA`, J/m2; default 1e-3, the scenes') as the fourth
# argument this engine runs full JKR instead, which solves for the contact radius at every step and
# holds contacts in tension down to the pull-off force: two programs each running its own cohesion.
# Both roll by LIGGGHTS's elastic-plastic spring (epsd2), the baseline's model; rolling_model=cdt
# (anywhere among the arguments) runs this engine's constant torque instead, as before it had epsd2.
# Usage: simulators/dem/bench/compare_liggghts.sh [STEPS] [ROUNDS] [cohesive [jkr[=GAMMA]]] [rolling_model=epsd2|cdt]
# (from the repository root, after building)
set -euo pipefail
rolling_model=epsd2
args=()
for arg in "$@"; do
  case $arg in
    rolling_model=*) rolling_model=${arg#rolling_model=} ;;
    *) args+=("$arg") ;;
  esac
done
set -- "${args[@]+"${args[@]}"}"
steps=${1:-2000}
rounds=${2:-3}
cohesive=0; cohesion=0  # this engine's cohesion argument (dem_bed_bench: Gamma in J/m2 for JKR, sjkr=K)
if [[ ${3:-} == cohesive ]]; then
  cohesive=1; cohesion=sjkr=5e4
  case ${4:-} in
    "") ;;
    jkr) cohesion=1e-3 ;;
    jkr=*) cohesion=${4#jkr=} ;;
    *) echo "the fourth argument is jkr or jkr=GAMMA (J/m2), not '$4'" >&2; exit 2 ;;
  esac
fi
bed_file=bed_nocoh.txt; [[ $cohesive == 1 ]] && bed_file=bed_coh.txt
root=$(cd "$(dirname "$0")/../../.." && pwd)
source "$root/simulators/dem/bench/liggghts_bed.sh"
liggghts_comparison_setup
liggghts_bed_data "$baseline/$bed_file" "$work/bed.data"
liggghts_bed_input "$work" "$cohesive" "$steps"
liggghts_rate() {  # million particle-steps per second from the last "Loop time" line
  awk '/^Loop time of/ { t = $4; p = $6; s = $9; a = $12 } END { printf "%.3f", a * s / t / 1e6 }' "$1"
}
cd "$work"
# Bound to cores on both sides (mpirun --bind-to core for LIGGGHTS, OMP_PROC_BIND for this engine):
# unbound, the two OpenMP threads trade cores between loops and lose their caches (5-7 % slower).
ours_rate() {
  OMP_PROC_BIND=true OMP_PLACES=${2:-cores} "$bench" "$baseline/$bed_file" "$steps" "$1" "$cohesion" rolling_model="$rolling_model" |
    awk '/million particle-steps/ { print $5 }'
}
median() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "rolling: LIGGGHTS epsd2, this engine $rolling_model"
if [[ $cohesive == 1 ]]; then
  if [[ $cohesion == sjkr=* ]]; then echo "cohesive bed: both with simplified JKR (sjkr, 5e4 J/m3): the same models"
  else echo "cohesive bed: LIGGGHTS sjkr (5e4 J/m3), this engine JKR (Gamma = $cohesion J/m2): different models"; fi
fi
printf "%-6s %10s %10s %8s %10s %10s %8s %10s %10s\n" "round" "LIGGGHTS-1" "ptdoe-1" "ratio" "LIGGGHTS-2" "ptdoe-2" "ratio" \
  "L-core2" "p-core2"
all_l1=""; all_o1=""; all_l2=""; all_o2=""; all_r1=""; all_r2=""; all_sl=""; all_so=""; all_el=""; all_eo=""
for ((round = 1; round <= rounds; ++round)); do
  mpirun --allow-run-as-root -np 1 --bind-to core liggghts -in in.bench -log log.1 -screen none
  l1=$(liggghts_rate log.1)
  o1=$(ours_rate 1)
  mpirun --allow-run-as-root -np 2 --bind-to core liggghts -in in.bench -log log.2 -screen none
  l2=$(liggghts_rate log.2)
  o2=$(ours_rate 2)
  taskset -c 1 mpirun --allow-run-as-root -np 1 --bind-to none liggghts -in in.bench -log log.c -screen none
  lc=$(liggghts_rate log.c)
  oc=$(ours_rate 1 "{1}")
  r1=$(echo "$o1 / $l1" | bc -l); r2=$(echo "$o2 / $l2" | bc -l)
  printf "%-6s %10s %10s %8.2f %10s %10s %8.2f %10s %10s\n" "$round" "$l1" "$o1" "$r1" "$l2" "$o2" "$r2" "$lc" "$oc"
  all_l1+=" $l1"; all_o1+=" $o1"; all_l2+=" $l2"; all_o2+=" $o2"; all_r1+=" $r1"; all_r2+=" $r2"
  all_sl+=" $(echo "$l2 / $l1" | bc -l)"; all_so+=" $(echo "$o2 / $o1" | bc -l)"
  all_el+=" $(echo "$l2 / ($l1 + $lc)" | bc -l)"; all_eo+=" $(echo "$o2 / ($o1 + $oc)" | bc -l)"
done
printf "%-6s %10.3f %10.3f %8.2f %10.3f %10.3f %8.2f\n" "median" "$(median <<< "$all_l1")" "$(median <<< "$all_o1")" \
  "$(median <<< "$all_r1")" "$(median <<< "$all_l2")" "$(median <<< "$all_o2")" "$(median <<< "$all_r2")"
printf "second core (median of the rounds): LIGGGHTS x%.2f, ptdoe x%.2f (million particle-steps per second, %s steps)\n" \
  "$(median <<< "$all_sl")" "$(median <<< "$all_so")" "$steps"
printf "two cores against the sum of each core alone (median): LIGGGHTS %.0f %%, ptdoe %.0f %% (x%.2f and x%.2f on equal cores)\n" \
  "$(echo "100 * $(median <<< "$all_el")" | bc -l)" "$(echo "100 * $(median <<< "$all_eo")" | bc -l)" \
  "$(echo "2 * $(median <<< "$all_el")" | bc -l)" "$(echo "2 * $(median <<< "$all_eo")" | bc -l)"
