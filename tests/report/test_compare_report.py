#!/usr/bin/env python3
"""The comparison of Section 4.1 in the report (ftreport/figures.py, ftreport/judge.py, the three
s41_compare_* claims of claims.toml), on SYNTHETIC compare runs (fixtures/fake_ftaudit.py):

- Figures 1-6 and the log-scale |e1| panel are drawn for both examples, each overlaying every
  method of the run; the twin (the run wrote no trajectory for one method) is rejected by the
  check, naming the method in every figure;
- the claims list them."""
import sys as _sys
_sys.dont_write_bytecode = True
import json
import os
import shutil
import subprocess
import tempfile
import tomllib
import unittest

from helpers import FAKE, ROOT, data, rules, runner  # noqa: F401

from ftreport import figures  # noqa: E402

REGISTRY = os.path.join(ROOT, "scripts", "report", "claims.toml")
PP = {"ka1": 0.9, "kb1": 0.9, "ka2": 6.0, "kb2": 6.0}
METHODS = ["proposed", "rbfnn", "fts", "fteso"]
BASELINES = ("rbfnn", "fts", "fteso")


def fake_compare(out, drop=""):
    env = dict(os.environ, FAKE_FTAUDIT_COMPARE_DROP=drop)
    p = subprocess.run([sys_exe(), FAKE, "compare", "--example", "both", "--methods", ",".join(METHODS),
                        "--protocol", "sweep", "--budget", "5", "--out", out, "--json"],
                       capture_output=True, text=True, env=env, check=True)
    j = json.loads(p.stdout)
    j.pop("provenance", None)
    return j


def sys_exe():
    return _sys.executable


def draw(tmp, drop=""):
    run_dir = os.path.join(tmp, "run_" + (drop or "all"))
    fig_dir = os.path.join(tmp, "fig_" + (drop or "all"))
    os.makedirs(fig_dir)
    out = fake_compare(run_dir, drop)
    P = figures.Plotter(fig_dir, lambda msg: None)
    files = data.RunFiles({figures.COMPARE_RUN: run_dir})
    figures.compare_figures(P, files, {figures.COMPARE_RUN: out}, PP)
    P.flush()
    return P.figs, fig_dir


@unittest.skipUnless(shutil.which("gnuplot"), "gnuplot is not installed")
class CompareFiguresTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="ftreport-cmpfig-")
        cls.figs, cls.dir = draw(cls.tmp)
        cls.twin_figs, cls.twin_dir = draw(cls.tmp, drop="fts")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_figure_exists_and_overlays_every_method(self):
        for prefix in ("cmp_num", "cmp_arm"):
            self.assertEqual(figures.compare_figure_problems(self.figs, self.dir, METHODS, prefix), [])
        by = {f["id"]: f for f in self.figs}
        for n, tag in enumerate(figures.COMPARE_TAGS[:6], start=1):   # the paper's Figures 1-6
            self.assertEqual(by["cmp_num_" + tag]["paper_figure"], "Figure %d" % n)
        # the band, the reference and d are drawn too
        self.assertIn("x_d", figures.figure_series(self.dir, "cmp_num_fig01_x1"))
        self.assertIn("d", figures.figure_series(self.dir, "cmp_num_fig05_d"))
        # a method without an observer is labelled so, never drawn as an estimate
        self.assertIn("fts: no estimate (d̂ = 0)", figures.figure_series(self.dir, "cmp_num_fig05_d"))
        self.assertIn("fteso: d̂", figures.figure_series(self.dir, "cmp_num_fig05_d"))

    def test_the_twin_that_drops_one_method_is_rejected_naming_it_in_every_figure(self):
        problems = figures.compare_figure_problems(self.twin_figs, self.twin_dir, METHODS, "cmp_num")
        self.assertEqual(problems, ["%s: no series for fts" % f for f in figures.compare_figure_ids("cmp_num")])
        by = {f["id"]: f for f in self.twin_figs}
        self.assertIn("no trajectory: fts", by["cmp_num_fig03_e1"]["title"])

    def test_a_figure_not_drawn_is_a_problem(self):
        figs = [f for f in self.figs if f["id"] != "cmp_arm_fig02_x2"]
        self.assertEqual(figures.compare_figure_problems(figs, self.dir, METHODS, "cmp_arm"),
                         ["cmp_arm_fig02_x2: not drawn (absent)"])

    def test_the_claims_list_the_figures(self):
        with open(REGISTRY, "rb") as f:
            claims = {c["id"]: c for c in tomllib.load(f)["claim"]}
        for b in BASELINES:
            figs = claims["s41_compare_" + b]["figures"]
            for prefix in ("cmp_num", "cmp_arm"):
                for fid in figures.compare_figure_ids(prefix):
                    self.assertIn(fid, figs)


if __name__ == "__main__":
    unittest.main()
