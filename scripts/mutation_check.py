#!/usr/bin/env python3
"""Mutation check: do the tests notice when a reported number is computed wrongly?

Applies the small source mutations of scripts/mutations.ini one at a time (a constant changed, a
sign flipped, a term dropped, a comparison inverted) to a copy of the working tree, rebuilds that
copy incrementally, runs the tests named for the mutation and records whether any failed (the
mutation is killed) or all passed (it survived). A survivor needs a test that kills it or, in the
list, a written reason why it cannot change a result (`equivalent = ...`).

    scripts/mutation_check.py                 every mutation
    scripts/mutation_check.py --only ID[,ID]  some of them
    scripts/mutation_check.py --check         only check that every mutation still applies

The copy and its build live in build-mutation/ (kept between runs, so a second run rebuilds only
what changed); the report is written to build-mutation/report.md (--report) and printed. Exit status: 0 when
every mutation is killed or reasoned equivalent, 1 when one survives, 2 on a usage or list error.
"""

import argparse
import configparser
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def fail(message):
    print(f"mutation_check: {message}", file=sys.stderr)
    sys.exit(2)


def load_mutations(path):
    parser = configparser.ConfigParser(interpolation=None, delimiters=("=",))
    parser.optionxform = str
    try:
        with open(path, encoding="utf-8") as f:
            parser.read_file(f)
    except (OSError, configparser.Error) as e:
        fail(f"{path}: {e}")
    mutations = []
    for name in parser.sections():
        section = parser[name]
        missing = [k for k in ("file", "from", "to", "tests", "what") if k not in section]
        if missing:
            fail(f"{path}: [{name}] lacks {', '.join(missing)}")
        # A leading '|' keeps the indentation of a line that starts with spaces; further lines of a
        # value are indented in the list and start with '|' too.
        def unbar(value):
            return "\n".join(line[1:] if line.startswith("|") else line for line in value.split("\n"))
        mutations.append({
            "id": name,
            "file": section["file"],
            "from": unbar(section["from"]),
            "to": unbar(section["to"]),
            "tests": section["tests"],
            "what": section["what"],
            "equivalent": section.get("equivalent", ""),
        })
    return mutations


def tracked_files():
    out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                         check=True, capture_output=True).stdout
    return [p for p in out.decode().split("\0") if p]


def sync_tree(tree):
    """Copies the working tree into `tree`, touching only files whose contents differ."""
    tree.mkdir(parents=True, exist_ok=True)
    wanted = set()
    for rel in tracked_files():
        src = ROOT / rel
        if not src.is_file():
            continue
        wanted.add(rel)
        dst = tree / rel
        data = src.read_bytes()
        if dst.is_file() and dst.read_bytes() == data:
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        dst.write_bytes(data)
        shutil.copymode(src, dst)
    for dst in list(tree.rglob("*")):
        rel = dst.relative_to(tree).as_posix()
        if dst.is_file() and rel not in wanted:
            dst.unlink()


def run(cmd, log, **kw):
    with open(log, "a", encoding="utf-8") as f:
        f.write(f"\n$ {' '.join(map(str, cmd))}\n")
        f.flush()
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT, **kw).returncode


def test_executables(build, regex):
    """The CTest names matching `regex` and the executables that run them."""
    out = subprocess.run(["ctest", "--test-dir", str(build), "-R", regex, "--show-only=json-v1"], check=True,
                         capture_output=True, text=True).stdout
    tests = json.loads(out).get("tests", [])
    names = [t["name"] for t in tests]
    executables = sorted({Path(t["command"][0]).name for t in tests if t.get("command")})
    return names, executables


def failed_tests(output):
    return re.findall(r"^\s*\d+ - (\S+) \(", output, flags=re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--list", default=str(ROOT / "scripts" / "mutations.ini"))
    ap.add_argument("--only", default="", help="comma-separated mutation ids")
    ap.add_argument("--dir", default=str(ROOT / "build-mutation"), help="where the copy, its build and the report go")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=int, default=600, help="seconds per test")
    ap.add_argument("--report", default="report.md", help="the report's file name inside --dir")
    ap.add_argument("--check", action="store_true", help="only check that every mutation applies to the sources")
    args = ap.parse_args()

    mutations = load_mutations(args.list)
    if args.only:
        wanted = args.only.split(",")
        unknown = [w for w in wanted if w not in {m["id"] for m in mutations}]
        if unknown:
            fail(f"no mutation called {', '.join(unknown)} in {args.list}")
        mutations = [m for m in mutations if m["id"] in wanted]

    # Every mutation must apply to today's sources exactly once, or the list has gone stale.
    stale = []
    for m in mutations:
        path = ROOT / m["file"]
        text = path.read_text(encoding="utf-8") if path.is_file() else ""
        count = text.count(m["from"])
        if count != 1:
            stale.append(f"[{m['id']}] {m['file']}: the text to mutate occurs {count} times (must be once)")
        if m["from"] == m["to"]:
            stale.append(f"[{m['id']}] changes nothing")
    if stale:
        fail("the list does not match the sources:\n  " + "\n  ".join(stale))
    if args.check:
        print(f"{len(mutations)} mutations apply to the sources")
        return 0

    work = Path(args.dir)
    tree, build, log = work / "tree", work / "build", work / "log.txt"
    work.mkdir(parents=True, exist_ok=True)
    log.write_text("", encoding="utf-8")
    shared = work / "shared"  # the tests find the seeds and references beside the sources
    if not shared.exists():
        shared.symlink_to((ROOT.parent / "shared").resolve())
    print(f"copying the tree to {tree} and building it (log: {log}) ...", flush=True)
    sync_tree(tree)
    if run(["cmake", "-S", tree, "-B", build, "-DCMAKE_BUILD_TYPE=Release"], log) != 0:
        fail(f"the copy does not configure; see {log}")
    if run(["cmake", "--build", build, "-j", str(args.jobs)], log) != 0:
        fail(f"the copy does not build unmutated; see {log}")

    # The tests must pass unmutated, or a failure would say nothing about a mutation.
    regex = "|".join(f"({m['tests']})" for m in mutations)
    baseline = subprocess.run(["ctest", "--test-dir", build, "-R", regex, "-j", str(args.jobs), "--timeout",
                               str(args.timeout)], capture_output=True, text=True)
    if baseline.returncode != 0:
        fail("tests fail without any mutation: " + ", ".join(failed_tests(baseline.stdout)))

    results = []
    start_all = time.monotonic()
    for k, m in enumerate(mutations, 1):
        path = tree / m["file"]
        original = path.read_text(encoding="utf-8")
        path.write_text(original.replace(m["from"], m["to"], 1), encoding="utf-8")
        start = time.monotonic()
        try:
            names, executables = test_executables(build, m["tests"])
            if not names:
                fail(f"[{m['id']}] no test matches '{m['tests']}'")
            # The command-line tests run the doe program: rebuild it for them.
            cli = [e for e in executables if e in ("cli_tests", "analysis_cli_tests", "dem_cli_tests", "hostile_input_tests")]
            targets = (["doe"] if cli else []) + executables
            built = run(["cmake", "--build", build, "-j", str(args.jobs), "--target", *targets], log)
            if built != 0:
                outcome, killers = "does not compile", []
            else:
                r = subprocess.run(["ctest", "--test-dir", build, "-R", m["tests"], "-j", str(args.jobs), "--timeout",
                                    str(args.timeout)], capture_output=True, text=True)
                killers = failed_tests(r.stdout)
                outcome = "killed" if r.returncode != 0 else ("equivalent" if m["equivalent"] else "SURVIVED")
        finally:
            path.write_text(original, encoding="utf-8")
        seconds = time.monotonic() - start
        results.append({**m, "outcome": outcome, "killers": killers, "seconds": seconds, "tests_run": len(names)})
        shown = ", ".join(killers[:3]) + (" ..." if len(killers) > 3 else "")
        print(f"[{k}/{len(mutations)}] {m['id']}: {outcome} ({seconds:.0f} s){' by ' + shown if shown else ''}", flush=True)
    # Leave the copy's binaries unmutated.
    run(["cmake", "--build", build, "-j", str(args.jobs)], log)

    killed = sum(r["outcome"] == "killed" for r in results)
    equivalent = sum(r["outcome"] == "equivalent" for r in results)
    survived = [r for r in results if r["outcome"] == "SURVIVED"]
    broken = [r for r in results if r["outcome"] == "does not compile"]
    counted = len(results) - equivalent - len(broken)
    rate = 100.0 * killed / counted if counted else 0.0
    lines = ["# Mutation check", "",
             f"{len(results)} mutations: {killed} killed, {len(survived)} survived, {equivalent} equivalent "
             f"(reasoned), {len(broken)} not compiling; kill rate {killed}/{counted} = {rate:.0f} % "
             f"({(time.monotonic() - start_all) / 60:.0f} min).", "",
             "| id | file | mutation | outcome | first killing tests |", "| --- | --- | --- | --- | --- |"]
    for r in results:
        note = ", ".join(r["killers"][:2]) if r["killers"] else (r["equivalent"] if r["outcome"] == "equivalent" else "")
        lines.append(f"| {r['id']} | {r['file']} | {r['what']} | {r['outcome']} | {note} |")
    report = "\n".join(lines) + "\n"
    (work / args.report).write_text(report, encoding="utf-8")
    print()
    print(report)
    return 1 if survived or broken else 0


if __name__ == "__main__":
    sys.exit(main())
