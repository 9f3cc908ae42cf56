#!/usr/bin/env python3
"""The comparison of Section 4.1 in the report (ftreport/figures.py, ftreport/judge.py, the three
s41_compare_* claims of claims.toml), on SYNTHETIC compare runs (fixtures/fake_ftaudit.py):

- Figures 1-6 and the log-scale |e1| panel are drawn for both examples, each overlaying every
  method of the run; the twin (the run wrote no trajectory for one method) is rejected by the
  check, naming the method in every figure;
- the sensitivity figure of each baseline (the IAE ratio at every feasible setting evaluated);
- each claim reaches each of its three outcomes: holds, not-reproducible (the proposed method
  wins at the documented settings but not tuned, or the reverse), fails."""
import sys as _sys
_sys.dont_write_bytecode = True
import copy
import json
import os
import shutil
import subprocess
import tempfile
import tomllib
import unittest

from helpers import FAKE, ROOT, data, rules, runner  # noqa: F401

from ftreport import figures, judge, stages  # noqa: E402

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
    figures.compare_sensitivity_figures(P, {figures.COMPARE_RUN: out})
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

    def test_the_sensitivity_figure_of_each_baseline_shows_both_examples_and_searches(self):
        by = {f["id"]: f for f in self.figs}
        for b in BASELINES:
            self.assertEqual(by["cmp_sens_" + b]["status"], "ok", by["cmp_sens_" + b]["reason"])
            labels = figures.figure_series(self.dir, "cmp_sens_" + b)
            self.assertIn("numerical, search on iae_e1: proposed wins at 5 of 5", labels)
            self.assertIn("robot-arm, search on band_1pct_s: proposed wins at 5 of 5", labels)

    def test_the_claims_list_the_figures(self):
        with open(REGISTRY, "rb") as f:
            claims = {c["id"]: c for c in tomllib.load(f)["claim"]}
        for b in BASELINES:
            figs = claims["s41_compare_" + b]["figures"]
            for prefix in ("cmp_num", "cmp_arm"):
                for fid in figures.compare_figure_ids(prefix):
                    self.assertIn(fid, figs)
            self.assertIn("cmp_sens_" + b, figs)


class CompareVerdictTest(unittest.TestCase):
    """Each outcome of each comparison claim is reachable, from fixture records."""

    @classmethod
    def setUpClass(cls):
        with open(REGISTRY, "rb") as f:
            cls.claims = {c["id"]: c for c in tomllib.load(f)["claim"] if c["id"].startswith("s41_compare_")}
        cls.tmp = tempfile.mkdtemp(prefix="ftreport-cmpverdict-")
        cls.out = fake_compare(os.path.join(cls.tmp, "run"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def verdict(self, b, change):
        out = copy.deepcopy(self.out)
        for ex in ("numerical", "robot_arm"):
            change(out["summary"][ex][b], ex)
        rec = stages.Record()
        res = runner.RunResult(figures.COMPARE_RUN, [], "ftaudit compare", None)
        rec.results = {figures.COMPARE_RUN: res}
        rec.outputs = {figures.COMPARE_RUN: out}
        claim = self.claims["s41_compare_" + b]
        entries, errors = judge.judge_all([claim], judge.evaluator(rec, rec.files()), rec, [], 0.5)
        self.assertEqual(errors, [])
        return entries[0]

    def test_each_claim_can_hold_be_not_reproducible_and_fail(self):
        def wins(s, ex):
            pass

        def loses_tuned_only(s, ex):   # wins at the documented settings, not tuned: not-reproducible
            s["tuned_iae_e1"]["proposed_wins"] = False
            s["tuned_wins"] = False
            s["settings_disagree"] = True

        def wins_tuned_only_on_the_arm(s, ex):   # loses documented, wins tuned (effort): not-reproducible
            if ex == "robot_arm":
                s["documented_wins"] = False
                s["settings_disagree"] = True
                s["sweep"]["iae_e1_win_rate"] = 0.4

        def loses_both(s, ex):   # loses at the documented settings and tuned: fails
            s["tuned_band_1pct_s"]["proposed_wins"] = False
            s["tuned_wins"] = False
            s["documented_wins"] = False
            s["settings_disagree"] = False

        for b in BASELINES:
            with self.subTest(baseline=b):
                self.assertEqual(self.verdict(b, wins)["verdict"], "holds")
                e = self.verdict(b, loses_tuned_only)
                self.assertEqual(e["verdict"], "not-reproducible", e["reason"])
                self.assertIn("documented settings", e["reason"])
                self.assertIn({"run": figures.COMPARE_RUN, "key": "summary.numerical.%s.settings_disagree" % b,
                               "value": True}, e["evidence"])
                self.assertEqual(self.verdict(b, wins_tuned_only_on_the_arm)["verdict"], "not-reproducible")
                e = self.verdict(b, loses_both)
                self.assertEqual(e["verdict"], "fails", e["reason"])
                self.assertNotRegex(e["finding"], r"[{}]")


if __name__ == "__main__":
    unittest.main()
