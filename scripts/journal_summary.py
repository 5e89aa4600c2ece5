#!/usr/bin/env python3
"""A calibration journal (doe calibrate --journal FILE) point by point: for each set of calibrated
values, each scene's responses over its seeds (mean, sample sd, the values), with the runs' wall
times. Responses are SI as stored; --degrees NAME shows a response (an angle in radians) in degrees.
A value that stood in for a measurement (a heap's column that stood) is marked with '*' and left
out of the mean and sd, as doe calibrate leaves its point out of the surface.

  scripts/journal_summary.py plans/reference-runs/powder_calibration.jsonl --degrees repose_angle avalanche_angle
"""
import argparse
import json
import math
import statistics
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("journal")
    parser.add_argument("--degrees", nargs="*", default=[], help="responses to show in degrees")
    parser.add_argument("--responses", nargs="*", help="only these responses (default: every one)")
    args = parser.parse_args()
    points = {}
    with open(args.journal) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                run = json.loads(line)
            except json.JSONDecodeError as error:
                sys.exit(f"{args.journal}, line {number}: not JSON ({error})")
            values = tuple(sorted(run.get("values", {}).items()))
            per_scene = points.setdefault(values, {}).setdefault(run.get("scene", "?"), [])
            per_scene.append(run)
    for values, scenes in points.items():
        print(", ".join(f"{key} = {value:.6g}" for key, value in values) or "(no values)")
        for scene, runs in scenes.items():
            runs.sort(key=lambda r: r.get("seed", 0))
            names = sorted({name for r in runs for name in r["responses"]})
            if args.responses:
                names = [n for n in names if n in args.responses]
            walls = [r.get("diagnostics", {}).get("wall_time_s", r.get("wall_time_s")) for r in runs]
            wall_text = ", ".join(f"{w:.0f}" for w in walls if w is not None)
            print(f"  {scene}: seeds {', '.join(str(r.get('seed')) for r in runs)}" + (f" ({wall_text} s)" if wall_text else ""))
            for name in names:
                scale = 180.0 / math.pi if name in args.degrees else 1.0
                given = [r for r in runs if name in r["responses"]]
                measured = [r["responses"][name] * scale for r in given if name not in r.get("stand_ins", [])]
                shown = ", ".join(f"{r['responses'][name] * scale:.4g}" + ("*" if name in r.get("stand_ins", []) else "") for r in given)
                sd = f", sd {statistics.stdev(measured):.4g}" if len(measured) > 1 else ""
                unit = " deg" if name in args.degrees else ""
                mean = f"mean {statistics.fmean(measured):.6g}{unit}{sd}" if measured else "no measurement"
                stood = len(given) - len(measured)
                print(f"    {name}: {mean} ({shown}){f'; * {stood} a stand-in' if stood else ''}")


if __name__ == "__main__":
    main()
