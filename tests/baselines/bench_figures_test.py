#!/usr/bin/env python3
"""The benchmarks' table code (tools/bench_figures.py, tools/bench-compare) reads runs' files correctly:

- made-up summaries give the medians, quartiles, counts and times the tables print, a run that never reached
  half the reference counting as infinitely late;
- a real `vertebra baseline` run (argv[1], the executable): the figures read from its summary.json agree with
  the same figures recomputed here from its log.csv (the centre of mass every 0.1 s) and the reference file.

Run by ctest; standard library only.
"""
import csv
import importlib.machinery
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile
import tomllib
import unittest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "tools"))
import bench_figures  # noqa: E402


def load_script(name):
    loader = importlib.machinery.SourceFileLoader(name.replace("-", "_"), os.path.join(SOURCE, "tools", name))
    spec = importlib.util.spec_from_loader(loader.name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def write_run(root, seed, fraction, half, eighty, straightness):
    d = os.path.join(root, f"seed{seed}")
    os.makedirs(d)
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump({"fraction_of_reference": fraction, "net_speed_mps": 0.5 * fraction, "straightness": straightness,
                   "time_to_half_reference_s": half, "time_to_80pct_reference_s": eighty,
                   "reference_net_speed_mps": 0.5, "heading_speed_mps": 0.1, "reward_speed_mps": 0.2}, f)
    return d


class TableFromMadeUpRuns(unittest.TestCase):
    def test_medians_quartiles_counts_and_times(self):
        with tempfile.TemporaryDirectory() as root:
            figures = [(1, 0.2, None, None, 0.5), (2, 0.5, 40.0, None, 0.7), (3, 0.6, 10.0, 30.0, 0.9),
                       (4, 0.9, 20.0, 25.0, 0.95)]
            runs = {str(f[0]): bench_figures.read_summary(write_run(root, *f)) for f in figures}
            row = bench_figures.summarise("m", runs, None)
            self.assertEqual(row["runs"], 4)
            self.assertEqual(row["runs_at_half_reference"], 3)
            # statistics.quantiles' inclusive method on 0.2, 0.5, 0.6, 0.9: 0.425, 0.55, 0.675.
            for got, want in zip(row["fraction_quartiles"], (0.425, 0.55, 0.675)):
                self.assertAlmostEqual(got, want)
            self.assertAlmostEqual(row["straightness_median"], 0.8)
            half = bench_figures.time_quartiles(runs, "time_to_half_reference_s")  # 10, 20, 40, never
            self.assertEqual(half, (17.5, 30.0, math.inf))
            self.assertEqual(bench_figures.time_quartiles(runs, "time_to_80pct_reference_s")[1], math.inf)
            row["time_to_half_quartiles"] = half
            row["time_to_80pct_quartiles"] = bench_figures.time_quartiles(runs, "time_to_80pct_reference_s")
            compare = load_script("bench-compare")
            text = compare.table({"robot": "snake6", "seconds": 600.0, "seeds": [1, 4], "reference_net_speed_mps": 0.5,
                                  "methods": {"m": {"summary": row, "runs": runs}}})
            self.assertIn("| m | 55% (42-68%) | 3 of 4 | 30.0 s (17.5 s-never) | never (28.8 s-never) | 0.80 |", text)
            self.assertIsNone(bench_figures.json_safe({"t": [math.inf]})["t"][0])

    def test_a_missing_or_foreign_summary_is_named(self):
        with tempfile.TemporaryDirectory() as root:
            done = subprocess.run([sys.executable, "-c", "import sys; sys.path.insert(0, sys.argv[1]);"
                                   "import bench_figures; bench_figures.read_summary(sys.argv[2])",
                                   os.path.join(SOURCE, "tools"), os.path.join(root, "nothing")],
                                  capture_output=True, text=True)
            self.assertEqual(done.returncode, 2)
            self.assertIn("nothing/summary.json", done.stderr)


class FiguresOfARealRun(unittest.TestCase):
    VERTEBRA = None

    def test_summary_agrees_with_the_log(self):
        if not self.VERTEBRA:
            self.skipTest("no vertebra executable given")
        with tempfile.TemporaryDirectory() as root:
            out = os.path.join(root, "run")
            subprocess.run([self.VERTEBRA, "baseline", "--method", "es", "--robot", "configs/multiped6.toml",
                            "--seconds", "75", "--seed", "3", "--set", "episode_s=4", "--set", "deploy_s=30",
                            "--out", out], check=True, capture_output=True, cwd=SOURCE)
            summary = bench_figures.read_summary(out)
            with open(os.path.join(out, "log.csv")) as f:
                rows = [(float(r["t"]), float(r["com_x"]), float(r["com_y"])) for r in csv.DictReader(f)]
            with open(os.path.join(SOURCE, "configs", "reference_speeds.toml"), "rb") as f:
                reference = tomllib.load(f)["multiped6"]["anisotropic"]["net_speed_mps"]
            self.assertEqual(len(rows), 750)
            # Net progress over the last 60 s: rows 150 (t = 15 s) to 749 (t = 75 s), displacement / 60 s.
            (_, x0, y0), (_, x1, y1) = rows[149], rows[-1]
            net = math.hypot(x1 - x0, y1 - y0) / 60.0
            self.assertAlmostEqual(summary["net_speed_mps"], net, delta=1e-5)
            self.assertAlmostEqual(summary["fraction_of_reference"], net / reference, delta=1e-4)
            # Time to half the reference: the first row from 10 s on whose 10 s net speed reaches it.
            first = None
            for i in range(99, len(rows)):
                xa, ya = (rows[i - 100][1], rows[i - 100][2]) if i >= 100 else (None, None)
                if xa is None:
                    continue  # the track's start point is not a row of log.csv: from 10.1 s on here
                if math.hypot(rows[i][1] - xa, rows[i][2] - ya) / 10.0 >= 0.5 * reference:
                    first = rows[i][0]
                    break
            got = summary["time_to_half_reference_s"]
            if first is None:
                self.assertTrue(got is None or got <= 10.0 + 1e-9)
            else:
                self.assertTrue(got is not None and (abs(got - first) < 1e-6 or got <= 10.0 + 1e-9), (got, first))
            self.assertEqual(summary["resets"], summary["episodes"])


if __name__ == "__main__":
    if len(sys.argv) > 1:
        FiguresOfARealRun.VERTEBRA = os.path.abspath(sys.argv.pop(1))
    unittest.main()
