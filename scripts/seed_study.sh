#!/usr/bin/env bash
# Runs a plan at several plan seeds and prints, for each, the blade speed's share of the variation
# (regression ANOVA), its rank and the optima: how much of a run's answer is its seed's.
#   scripts/seed_study.sh [PLAN] [SEED ...] [-- DOE RUN OPTIONS]
#   scripts/seed_study.sh plans/spreading_l27.yaml 2 3 4 -- --fidelity quick
# Each run goes to runs/seed_study/<plan name>/seed_<N> (started afresh).
set -euo pipefail
cd "$(dirname "$0")/.."
plan=${1:-plans/spreading_l27.yaml}
shift || true
seeds=()
while [[ $# -gt 0 && $1 != -- ]]; do seeds+=("$1"); shift; done
[[ $# -gt 0 ]] && shift
[[ ${#seeds[@]} -eq 0 ]] && seeds=(2 3 4)
name=$(basename "$plan" .yaml)
for seed in "${seeds[@]}"; do
  [[ $seed =~ ^[0-9]+$ ]] || { echo "seed_study: a seed is a whole number, not '$seed'" >&2; exit 2; }
  dir=runs/seed_study/$name/seed_$seed
  rm -rf "$dir"
  mkdir -p "$dir"
  sed -E "s/^seed: .*/seed: $seed/" "$plan" > "$dir/plan.yaml"
  grep -q "^seed: $seed\$" "$dir/plan.yaml" || { echo "seed_study: $plan has no top-level 'seed:' line" >&2; exit 1; }
  start=$(date +%s)
  build/doe/doe run "$dir/plan.yaml" -o "$dir/run" -q "$@"
  echo "seed $seed: $(( $(date +%s) - start )) s"
  build/doe/doe analyze "$dir/run" --json "$dir/analysis.json" > /dev/null
done
python3 - "$name" "${seeds[@]}" <<'PY'
import json, sys
name, seeds = sys.argv[1], sys.argv[2:]
print(f"{'seed':>6} {'response':>8} {'u_tr %':>7} {'rank':>5} {'error %':>8}  optimum u_tr")
for seed in seeds:
    a = json.load(open(f"runs/seed_study/{name}/seed_{seed}/analysis.json"))
    for r in ("absLTD", "SCR", "Sq"):
        res = a["responses"][r]
        terms = {t["name"]: t["contribution_pct"] for t in res["regression"]["terms"]}
        mains = sorted((v, k) for k, v in terms.items() if "*" not in k)[::-1]
        rank = [k for _, k in mains].index("u_tr") + 1
        print(f"{seed:>6} {r:>8} {terms['u_tr']:7.1f} {rank:5d} {res['regression']['error']['contribution_pct']:8.1f}  "
              f"{res['optimum']['values']['u_tr']}")
PY
