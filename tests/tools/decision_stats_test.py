#!/usr/bin/env python3
"""tools.decision_stats: tools/decision-stats counts a decisions.csv as documented (the shares by output, by
rules with fewer than --untried samples, random draws, stopped modules, the periods in which every deciding
module took an untried rule, each period in the window its t ends), and refuses malformed files and flags with
the file, line and what is wrong, exit status 1.

    decision_stats_test.py SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

# Two modules, six periods of 0.1 s: windows of 0.3 s hold rows 0.1-0.3 and 0.4-0.6.
ROWS = [
    "t,m1_rule,m2_rule",
    "0.100000,forall i: (y=0) -> r=0.000 (n=0),forall i: (y=0) -> r=0.000 (n=0)",
    "0.200000,forall i: (y=1) -> r=0.000 (n=1),forall i: (x4=2) & (y=0) -> r=-0.012 (n=40)",
    "0.300000,random,forall i: (i=2) & (x1=3) & (y=2) -> r=1.5e-03 (n=9)",
    "0.400000,forall i: (y=0) -> r=0.300 (n=50),none",
    "0.500000,forall i: (y=3) -> r=0.100 (n=1),forall i: (y=3) -> r=0.100 (n=1)",
    "0.600000,forall i: (y=0) -> r=0.300 (n=51),forall i: (y=0) -> r=0.300 (n=52)",
]


def run(tool, *args):
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=60)


def main():
    tool = os.path.join(os.path.realpath(sys.argv[1]), "tools", "decision-stats")
    failures = []

    def check(what, ok):
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as d:
        good = os.path.join(d, "decisions.csv")
        with open(good, "w") as f:
            f.write("\n".join(ROWS) + "\n")
        r = run(tool, d, "--window", "0.3", "--json")
        check(f"a good file is read (status {r.returncode}: {r.stderr})", r.returncode == 0)
        if r.returncode == 0:
            w = json.loads(r.stdout)["windows"]
            check(f"two windows, not {len(w)}", len(w) == 2)
            if len(w) == 2:
                a, b = w
                check(f"window 1 periods/decisions: {a['periods']}/{a['decisions']}",
                      (a["periods"], a["decisions"]) == (3, 6))
                check(f"window 1 outputs: {a['outputs_percent']}",
                      a["outputs_percent"] == {"0": 50.0, "1": 100.0 / 6, "2": 100.0 / 6})
                check(f"window 1 untried (n < 2: three of six): {a['untried_percent']}",
                      abs(a["untried_percent"] - 50.0) < 1e-9)
                check(f"window 1 periods all untried: {a['all_untried_periods']}", a["all_untried_periods"] == 1)
                check(f"window 1 random: {a['random_percent']}", abs(a["random_percent"] - 100.0 / 6) < 1e-9)
                check(f"window 2 decisions and stopped: {b['decisions']}, {b['stopped']}",
                      (b["decisions"], b["stopped"]) == (5, 1))
                check(f"window 2 periods all untried: {b['all_untried_periods']}", b["all_untried_periods"] == 1)
                check(f"window 2 untried: {b['untried_percent']}", abs(b["untried_percent"] - 40.0) < 1e-9)
        r = run(tool, good, "--from", "0.3", "--untried", "52", "--json")
        check(f"--from and --untried (status {r.returncode}: {r.stderr})", r.returncode == 0)
        if r.returncode == 0:
            w = json.loads(r.stdout)["windows"]
            check(f"--from 0.3 leaves rows 0.4-0.6 in one window: {w}",
                  len(w) == 1 and w[0]["periods"] == 3 and abs(w[0]["untried_percent"] - 80.0) < 1e-9)
        r = run(tool, d, "--window", "0.3")
        check(f"the table (status {r.returncode})", r.returncode == 0 and "| 0-0.3 s | 6 |" in r.stdout)

        bad_cases = [
            ("a bad rule", ROWS[:2] + ["0.200000,garbage,none"], "decisions.csv:3: m1_rule"),
            ("a short row", ROWS[:2] + ["0.200000,none"], "decisions.csv:3: 2 fields"),
            ("a bad time", ROWS[:2] + ["soon,none,none"], "decisions.csv:3: t is not a number"),
            ("a bad header", ["time,m1_rule"] + ROWS[1:2], "decisions.csv:1: not a decisions.csv"),
            ("an empty file", [""], "decisions.csv:1: not a decisions.csv"),
        ]
        for what, rows, expected in bad_cases:
            with open(good, "w") as f:
                f.write("\n".join(rows) + "\n")
            r = run(tool, good)
            check(f"{what}: status {r.returncode}, stderr {r.stderr!r}",
                  r.returncode == 1 and expected in r.stderr and "Traceback" not in r.stderr)
        with open(good, "w") as f:
            f.write("\n".join(ROWS) + "\n")
        for flags, expected in [(["--window", "0"], "--window"), (["--untried", "0"], "--untried"),
                                (["--from", "1", "--to", "0.5"], "--to"), (["--from", "5"], "no period")]:
            r = run(tool, good, *flags)
            check(f"{flags}: status {r.returncode}, stderr {r.stderr!r}",
                  r.returncode == 1 and expected in r.stderr and "Traceback" not in r.stderr)
        r = run(tool, os.path.join(d, "missing"))
        check(f"a missing file: {r.stderr!r}", r.returncode == 1 and "no such file" in r.stderr)

    for f in failures:
        print("FAIL:", f)
    if failures:
        sys.exit(1)
    print("decision-stats: every case as documented")


if __name__ == "__main__":
    main()
