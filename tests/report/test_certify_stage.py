"""The report's `certify` stage (docs/certify.md): the placeholders of its commands, the
evidence grade "proved on [0, T]" of the constraint claim of the paper's run, and the
certified counterexample of Theorem 2's constraint claim; each rule with its twin.

Unit tests over the generator's modules, then two reports on SYNTHETIC outputs
(fixtures/fake_ftaudit.py): the default (constraints proved, no sweep violation) and the
twin (FAKE_FTAUDIT_CERTIFY=unproved, FAKE_FTAUDIT_VIOLATIONS=1: nothing proved, the sweep
violates and its first violator is certified)."""
import sys as _sys
_sys.dont_write_bytecode = True
import os
import shutil
import tempfile
import unittest

from helpers import FAKE, FakeFtauditTest, load, validate
from ftreport import plain, rules, runner, stages

FEW = ["--profile-set", 'sensitivity_parameters=["trigger.lambda3"]', "--no-figures"]


def evaluator(ns):
    return rules.Evaluator(ns, {}, constants={"True": True, "False": False})


CLAIM = {"id": "c", "grade": "single-run", "grade_proved_if": "cert.constraints_proved",
         "grade_proved_on": "cert.certified_horizon_s"}


class GradeTest(unittest.TestCase):
    def grade(self, out, verdict="holds", claim=CLAIM):
        return plain.grade(claim, {"verdict": verdict}, evaluator({"cert": out}))

    def test_proved_constraints_give_the_proved_on_horizon_grade_with_its_horizon(self):
        g = self.grade({"constraints_proved": True, "certified_horizon_s": 1.88})
        self.assertEqual(g["kind"], "proved-on-horizon")
        self.assertEqual(g["horizon_s"], 1.88)
        self.assertIn("[0, 1.88 s]", g["text"])
        self.assertIn("single run", g["text"])   # beyond the horizon: the declared grade

    def test_twins_unproved_zero_horizon_failed_run_or_failing_verdict_keep_the_declared_grade(self):
        for out, verdict in (({"constraints_proved": False, "certified_horizon_s": 1.88}, "holds"),
                             ({"constraints_proved": True, "certified_horizon_s": 0.0}, "holds"),
                             (rules.StageFailed("cert: exit 1"), "holds"),
                             ({"constraints_proved": True, "certified_horizon_s": 1.88}, "fails")):
            g = self.grade(out, verdict)
            self.assertEqual(g["kind"], "single-run", (out, verdict))
            self.assertNotIn("horizon_s", g)

    def test_a_claim_without_grade_proved_if_is_unchanged(self):
        claim = {"id": "c", "grade": "single-run"}
        g = self.grade({"constraints_proved": True, "certified_horizon_s": 1.88}, claim=claim)
        self.assertEqual(g["kind"], "single-run")


class PlaceholderTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="ftreport-ph-")
        self.tool = stages.Tool(exe="x", display="x", root=self.tmp, out=os.path.join(self.tmp, "rep"),
                                out_disp="rep")
        self.rec = stages.Record()
        sw = runner.RunResult("sweep", [], "x sweep", os.path.join(self.tmp, "rep", "runs", "sweep"))
        sw.stdout_json = {"checks": {"constraints": {"first_violating_samples": [7, 9]}}}
        self.rec.results["sweep"] = sw
        bad = runner.RunResult("broken", [], "x broken", None)
        bad.error = "exit code 1"
        self.rec.results["broken"] = bad

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_dir_out_and_json_placeholders_are_resolved(self):
        argv, own = stages.resolve(["certify", "--replay", "{out:sweep}:{json:sweep:checks.constraints."
                                    "first_violating_samples.0}", "--tube", "{dir}/tube.csv"], "cert",
                                   self.tool, self.rec)
        self.assertEqual(argv[2], os.path.join("rep", "runs", "sweep") + ":7")
        self.assertEqual(argv[4], os.path.join("rep", "runs", "cert") + "/tube.csv")
        self.assertEqual(own, os.path.join("rep", "runs", "cert"))

    def test_twins_a_missing_value_or_a_failed_run_is_not_ready(self):
        for arg in ("{json:sweep:checks.constraints.first_violating_samples.5}", "{json:sweep:nope}",
                    "{out:broken}", "{json:absent:x}"):
            with self.assertRaises(stages.NotReady, msg=arg):
                stages.resolve([arg], "cert", self.tool, self.rec)

    def test_profile_keys_are_still_whole_arguments_only(self):
        self.assertEqual(stages.expand(["{n}", "{out:sweep}"], {"n": 3}), ["3", "{out:sweep}"])


class FakeReportTest(FakeFtauditTest):
    PREFIX = "ftreport-cert-"

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.pa, a = cls.generate_fake("a", extra=FEW)
        cls.pb, b = cls.generate_fake("b", extra=FEW,
                                      env={"FAKE_FTAUDIT_CERTIFY": "unproved", "FAKE_FTAUDIT_VIOLATIONS": "1"})
        cls.a = load(a) if cls.pa.returncode == 0 else None
        cls.b = load(b) if cls.pb.returncode in (0, 1) and os.path.exists(os.path.join(b, "report.json")) else None

    def claim(self, rep, cid):
        return next(c for c in rep["claims"] if c["id"] == cid)

    def test_reports_validate(self):
        self.assertEqual(self.pa.returncode, 0, self.pa.stderr[-2000:])
        self.assertIsNotNone(self.b, self.pb.stderr[-2000:])
        self.assertEqual(validate(self.a), [])
        self.assertEqual(validate(self.b), [])

    def test_the_paper_runs_constraints_are_graded_proved_on_the_certified_horizon(self):
        g = self.claim(self.a, "s41_constraints")["grade"]
        self.assertEqual(g["kind"], "proved-on-horizon")
        self.assertGreater(g["horizon_s"], 0)
        self.assertIn("certify", self.claim(self.a, "s41_constraints")["reproduce"])

    def test_twin_unproved_constraints_keep_the_single_run_grade(self):
        self.assertEqual(self.claim(self.b, "s41_constraints")["grade"]["kind"], "single-run")

    def test_the_arms_constraints_are_graded_proved_on_the_arms_certified_horizon(self):
        c = self.claim(self.a, "s42_constraints")
        self.assertEqual(c["verdict"], "holds")   # the fake arm sweep has no violation
        self.assertEqual(c["grade"]["kind"], "proved-on-horizon")
        self.assertEqual(c["grade"]["horizon_s"], 0.2)   # the quick profile's 0.2 s, reached
        self.assertIn("proved (validated enclosure) on [0, 0.2 s], margins at least 0.25 (e1) and 1.25 (e2)",
                      c["finding"])
        self.assertIn("--example robot-arm", c["reproduce"])

    def test_twin_the_arms_unproved_constraints_keep_the_swept_grade(self):
        self.assertEqual(self.claim(self.b, "s42_constraints")["grade"]["kind"], "swept")

    def test_the_fake_refuses_an_example_the_certifier_does_not_model(self):
        import subprocess
        p = subprocess.run([_sys.executable, FAKE, "certify", "--example", "chain", "--json"], capture_output=True,
                           text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--example = chain", p.stderr)

    def test_without_a_violating_sample_the_replay_is_skipped_not_failed(self):
        st = next(s for s in self.a["stages"] if s["id"] == "certify")
        self.assertEqual((st["status"], st["failed"]), ("ok", 0))
        self.assertIn("skipped", self.pa.stderr)

    def test_a_sweep_violation_cites_the_certified_counterexample(self):
        c = self.claim(self.b, "theorem2_bounded")
        self.assertEqual(c["verdict"], "fails")
        self.assertIn("proved_violation", c["finding"])
        self.assertIn("--replay", c["finding"])
        vals = [e.get("value") for e in c["evidence"]]
        self.assertIn("proved_violation", vals)
        c_a = self.claim(self.a, "theorem2_bounded")
        self.assertNotIn("proved_violation", c_a["finding"])   # twin: no violation, nothing cited

    def test_the_trigger_claim_cites_the_certified_event_count(self):
        self.assertIn("Certified (validated enclosure): 40 events on [0, ",
                      self.claim(self.a, "s41_triggers_aetm")["finding"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
