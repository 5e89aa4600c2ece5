#!/usr/bin/env bash
# The README's first command: installs what is missing, builds in Release, runs the main job
# (the paper's powder-spreading L27 at the quick fidelity, every row on four heaps), analyses it
# and writes its report.
set -euo pipefail
cd "$(dirname "$0")"
scripts/dependencies.sh
scripts/build.sh
plan=plans/spreading_l27.yaml
out=runs/spreading_l27_quick
rm -rf "$out"  # the main job always starts fresh; your own runs are never touched
echo
build/doe/doe plan "$plan" --fidelity quick   # the design; the run spreads every row on four heaps
echo
build/doe/doe run "$plan" -o "$out" --fidelity quick --replicates 4
echo
build/doe/doe status "$out"
echo
build/doe/doe export "$out" --table
echo
build/doe/doe analyze "$out" --json "$out/analysis.json"
build/doe/doe report "$out" -o "$out/report"
echo
echo "Report: $out/report/report.html (and report.md); analysis as JSON: $out/analysis.json"
echo "The paper's confirmation runs (optima, no vibration): build/doe/doe confirm $out  (about 2 minutes: each point on the four heaps)"
