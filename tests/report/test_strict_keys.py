"""JSON keys are looked up strictly: a key a run's output lacks fails loudly,
naming the run and the key (the claim is `untested` with that reason, the
generator exits 1), and is never read from another key (the requested sample
count `n` where `samples` was meant).  Its twin: the key the command emits is
read and the claim is judged."""
import sys as _sys
_sys.dont_write_bytecode = True
import os
import shutil
import tempfile
import unittest

from helpers import FAKE, ROOT, generate, load, rules, validate

KEYS = os.path.join(os.path.dirname(FAKE), "key_claims.toml")
FEW = ["--profile-set", "sensitivity_points=1", "--profile-set", 'sensitivity_parameters=["trigger.lambda3"]']


class RuleLookupTest(unittest.TestCase):
    RUNS = {"sweep": {"n": 8, "samples": 7}}

    def test_a_present_key_is_read_and_recorded_as_evidence(self):
        v, tr = rules.Evaluator(self.RUNS, {}).evaluate("sweep.samples")
        self.assertEqual(v, 7)
        self.assertEqual(tr.evidence, [{"run": "sweep", "key": "samples", "value": 7}])

    def test_a_missing_key_is_an_error_naming_the_run_and_the_key_not_another_key(self):
        runs = {"sweep": {"n": 8}}   # `samples` absent: must not fall back to `n`
        with self.assertRaises(rules.MissingKey) as cm:
            rules.Evaluator(runs, {}).evaluate("sweep.samples")
        self.assertEqual((cm.exception.run, cm.exception.key), ("sweep", "samples"))
        self.assertIn("run sweep has no key 'samples'", str(cm.exception))
        self.assertNotIsInstance(cm.exception, rules.Missing)   # not an ordinary `untested`


class GeneratorStrictKeyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="ftreport-keys-")
        cls.root = os.path.join(cls.tmp, "hermetic")
        os.makedirs(os.path.join(cls.root, "docs"))
        shutil.copy(os.path.join(ROOT, "docs", "report-schema.json"), os.path.join(cls.root, "docs"))
        cls.out = os.path.join(cls.tmp, "out")
        cls.p = generate(cls.out, FAKE, no_figures=True,
                         extra=["--root", cls.root, "--extra-claims", KEYS] + FEW)
        cls.r = load(cls.out)
        cls.v = {c["id"]: c for c in cls.r["claims"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_the_claim_reading_a_present_key_is_judged_on_it(self):
        c = self.v["key_present"]
        self.assertEqual(c["verdict"], "holds", c["reason"])
        self.assertIn({"run": "sweep_num", "key": "samples", "value": 8}, c["evidence"])

    def test_the_claim_reading_a_missing_key_is_untested_naming_the_run_and_the_key(self):
        c = self.v["key_missing"]
        self.assertEqual(c["verdict"], "untested")
        self.assertIn("run sweep_num has no key 'n_samples'", c["reason"])
        self.assertEqual(c["runs"], ["sweep_num"])

    def test_a_missing_key_makes_the_generator_fail_and_say_so(self):
        self.assertEqual(self.p.returncode, 1, self.p.stderr[-2000:])
        self.assertIn("report: error: key_missing: the output of run sweep_num has no key 'n_samples'",
                      self.p.stderr)
        errs = self.r["summary"]["registry_errors"]
        self.assertEqual(len(errs), 1, errs)
        self.assertIn("key_missing", errs[0])
        self.assertEqual(validate(self.r), [])   # the report is still written, and valid

    def test_a_registry_with_an_aliases_table_is_refused(self):
        reg = os.path.join(self.tmp, "aliased.toml")
        with open(os.path.join(ROOT, "scripts", "report", "claims.toml")) as f:
            text = f.read()
        with open(reg, "w") as f:
            f.write(text.replace("[profile.quick]", '[aliases]\nsamples = ["n"]\n\n[profile.quick]', 1))
        p = generate(os.path.join(self.tmp, "aliased"), FAKE, no_figures=True,
                     extra=["--root", self.root, "--registry", reg] + FEW)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("[aliases] is not supported", p.stderr)


if __name__ == "__main__":
    unittest.main()
