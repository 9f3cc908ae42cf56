"""Consistency of the verdicts (ftreport/consistency.py): two claims on the same
statement and the same reading must agree, and claims sharing a statement must
each declare their reading.  The check must be able to fail: on a registry with
the OLD s41_event_intervals rule ("min inter-event time > 0" on the continuous
run, i.e. the continuous-time reading) next to theorem2_no_zeno, which fails on
the same reading, the generator exits 1 naming both; with the new rule (the
sampled-simulation reading of Figure 8) it passes."""
import sys as _sys
_sys.dont_write_bytecode = True
import os
import re
import unittest

from helpers import ROOT, FakeFtauditTest, load

sys_path = os.path.join(ROOT, "scripts", "report")
_sys.path.insert(0, sys_path)
from ftreport import consistency  # noqa: E402

REGISTRY = os.path.join(ROOT, "scripts", "report", "claims.toml")
OLD_EVENT_INTERVALS = '''[[claim]]
id = "s41_event_intervals"
title = "No Zeno phenomenon in Figure 8 (Section 4.1), old rule"
severity = "cosmetic"
statement = "no_zeno"
reading = %s
grade = "single-run"
finding = "The smallest inter-event time of the continuous run is {num_cont.min_inter_event_s:.2g} s."
location = "Section 4.1, Figure 8"
quote = "Notably, as seen in Figure 8, there was no Zeno phenomenon."
check = "Under continuous monitoring the smallest inter-event time is positive."
rule = "num_cont.min_inter_event_s > 0 and min_interval(num_cont) > 0"
reproduce_runs = ["num_cont"]

'''


def registry_with_old_rule(path, reading='"continuous-time theorem"'):
    """claims.toml with s41_event_intervals replaced by its old (vacuous) rule."""
    with open(REGISTRY) as f:
        text = f.read()
    block = re.compile(r'\[\[claim\]\]\nid = "s41_event_intervals"\n.*?(?=\[\[claim\]\])', re.S)
    assert block.search(text), "s41_event_intervals not found in claims.toml"
    old = OLD_EVENT_INTERVALS % reading if reading else \
        OLD_EVENT_INTERVALS.replace("reading = %s\n", "")
    with open(path, "w") as f:
        f.write(block.sub(lambda m: old, text, count=1))
    return path


class UnitTest(unittest.TestCase):
    def entry(self, cid, verdict, statement, reading):
        return {"id": cid, "verdict": verdict, "statement": statement, "reading": reading}

    def test_same_reading_disagreeing_is_an_error_naming_both(self):
        errs = consistency.check_verdicts([self.entry("a", "holds", "s", "r"),
                                           self.entry("b", "fails", "s", "r")])
        self.assertEqual(len(errs), 1)
        self.assertIn("a is holds but b is fails", errs[0])

    def test_different_readings_may_disagree_and_untested_takes_no_side(self):
        self.assertEqual(consistency.check_verdicts([
            self.entry("a", "holds", "s", "sampled"), self.entry("b", "fails", "s", "continuous"),
            self.entry("c", "untested", "s", "continuous")]), [])
        self.assertEqual(consistency.check_verdicts([
            self.entry("a", "holds-after-correction", "s", "r"), self.entry("b", "holds", "s", "r")]), [])

    def test_a_shared_statement_without_readings_is_an_error(self):
        errs = consistency.check_declared([{"id": "a", "statement": "s", "reading": "x"},
                                           {"id": "b", "statement": "s"}])
        self.assertEqual(len(errs), 1)
        self.assertIn("b declares no `reading`", errs[0])

    def test_the_registry_declares_the_two_zeno_readings(self):
        import tomllib
        with open(REGISTRY, "rb") as f:
            claims = {c["id"]: c for c in tomllib.load(f)["claim"]}
        self.assertEqual(consistency.check_declared(list(claims.values())), [])
        a, b = claims["s41_event_intervals"], claims["theorem2_no_zeno"]
        self.assertEqual(a["statement"], b["statement"])
        self.assertEqual(a["reading"], "sampled simulation of Figure 8")
        self.assertEqual(b["reading"], "continuous-time theorem")


class GeneratorTest(FakeFtauditTest):
    """On the synthetic fixture with a Zeno-like accumulation (theorem2_no_zeno fails)."""
    PREFIX = "ftreport-cons-"
    ARGS = ["--profile-set", 'sensitivity_parameters=["trigger.lambda3"]']
    ENV = {"FAKE_FTAUDIT_ZENO": "1"}

    def run_with(self, registry, name):
        extra = self.ARGS + (["--registry", registry] if registry else [])
        return self.generate_fake(name, extra=extra, env=self.ENV, no_figures=True)

    def test_the_new_rule_passes_the_check(self):
        p, out = self.run_with(None, "new")
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        v = {c["id"]: c for c in load(out)["claims"]}
        self.assertEqual(v["theorem2_no_zeno"]["verdict"], "fails")
        self.assertEqual(v["s41_event_intervals"]["verdict"], "holds")
        self.assertNotIn("consistency", p.stderr)

    def test_the_old_rule_on_the_same_reading_fails_the_check(self):
        reg = registry_with_old_rule(os.path.join(self.tmp, "old.toml"))
        p, out = self.run_with(reg, "old")
        self.assertEqual(p.returncode, 1, p.stderr[-2000:])
        self.assertRegex(p.stderr, r"consistency: s41_event_intervals is holds but theorem2_no_zeno "
                                   r"is fails on the same statement 'no_zeno' and reading "
                                   r"'continuous-time theorem'")
        r = load(out)   # the report is still written, the defect listed
        self.assertTrue(any("consistency" in e for e in r["summary"]["registry_errors"]))

    def test_the_old_rule_without_a_reading_fails_the_check(self):
        reg = registry_with_old_rule(os.path.join(self.tmp, "old-noreading.toml"), reading=None)
        p, _ = self.run_with(reg, "old-noreading")
        self.assertEqual(p.returncode, 1, p.stderr[-2000:])
        self.assertIn("s41_event_intervals declares no `reading`", p.stderr)


if __name__ == "__main__":
    unittest.main()
