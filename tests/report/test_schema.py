"""The stdlib JSON Schema validator accepts a valid report and rejects each
mutated one (its own mutated twins: the validator must be able to fail)."""
import sys as _sys
_sys.dont_write_bytecode = True
import copy
import json
import unittest

from helpers import SCHEMA, schema

MINIMAL_CLAIM = {
    "id": "c1", "location": "Section 4.1", "quote": "the total number of triggers was 715",
    "check": "events within 1 % of 715", "verdict": "holds", "reason": "the rule holds",
    "evidence": [{"run": "num", "key": "events", "value": 716}], "reproduce": "build/ftaudit simulate",
    "runs": ["num"], "errata": [], "slack": None, "weak_evidence": False, "failed_comparison": None,
    "sensitivity": None, "rule": "abs(num.events - 715) <= 7.15", "corrected_rule": None, "not_reproducible_if": None,
    "sound_if": None, "counterexample": None, "title": "715 AETM triggers",
    "finding": "The AETM run triggers 716 times.", "severity": "headline",
    "grade": {"kind": "single-run", "text": "single run"}, "margin": None, "reading": None,
    "statement": "c1", "figures": [],
}
MINIMAL = {
    "schema_version": "1.0", "paper": "Zhang et al., Actuators 2025", "profile": "quick",
    "summary": {"claims": 1, "verdicts": {"holds": 1, "holds-after-correction": 0, "fails": 0,
                                          "not-reproducible": 0, "untested": 0},
                "weak_evidence": 0, "registry_errors": [], "findings": []},
    "claims": [MINIMAL_CLAIM], "errata": [], "errata_notes": [],
    "stages": [{"id": "simulate", "runs": ["num"], "ok": 1, "failed": 0, "status": "ok"}],
    "runs": [], "sensitivity": [], "figures": [],
    "provenance": {"repository_commit": "x", "commands": [], "tools": {"python": "3", "gnuplot": "5"},
                   "ftaudit": "build/ftaudit", "profile": "quick", "profile_parameters": {}, "seeds": {}},
    "timing": {"total_s": 1.0, "stages": {}, "runs": {}},
}


class SchemaValidatorTest(unittest.TestCase):
    def setUp(self):
        with open(SCHEMA) as f:
            self.schema = json.load(f)

    def test_the_minimal_report_is_valid(self):
        self.assertEqual(schema.validate(MINIMAL, self.schema), [])

    def mutate(self, fn):
        doc = copy.deepcopy(MINIMAL)
        fn(doc)
        return schema.validate(doc, self.schema)

    def test_a_claim_without_evidence_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0].pop("evidence")))

    def test_a_claim_with_empty_evidence_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0].__setitem__("evidence", [])))

    def test_an_unknown_grade_or_severity_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0]["grade"].__setitem__("kind", "vibes")))
        self.assertTrue(self.mutate(lambda d: d["claims"][0].__setitem__("severity", "urgent")))
        self.assertTrue(self.mutate(lambda d: d["claims"][0]["grade"].__setitem__("rate_upper_95", 1.5)))

    def test_a_claim_without_a_finding_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0].pop("finding")))

    def test_an_unknown_verdict_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0].__setitem__("verdict", "probably")))

    def test_a_missing_reproduce_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["claims"][0].pop("reproduce")))

    def test_an_unexpected_top_level_key_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d.__setitem__("date", "today")))

    def test_a_wrong_type_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["summary"].__setitem__("claims", "one")))

    def test_no_claims_is_rejected(self):
        self.assertTrue(self.mutate(lambda d: d.__setitem__("claims", [])))

    def test_a_bad_figure_reference_is_rejected(self):
        def f(d):
            d["figures"] = [{"id": "f1", "title": "t", "paper_figure": "Fig. 1", "file": None,
                             "status": "ok", "reason": None, "runs": []}]
        self.assertTrue(self.mutate(f))

    def test_non_finite_numbers_are_rejected(self):
        self.assertTrue(self.mutate(lambda d: d["timing"].__setitem__("total_s", float("nan"))))

    def test_an_unsupported_schema_keyword_is_an_error_not_a_silent_pass(self):
        with self.assertRaises(schema.SchemaError):
            schema.validate({}, {"type": "object", "propertys": {}})

    def test_refs_any_of_and_patterns_work(self):
        s = {"$defs": {"p": {"type": "string", "pattern": "^a"}}, "anyOf": [{"$ref": "#/$defs/p"}, {"type": "null"}]}
        self.assertEqual(schema.validate("abc", s), [])
        self.assertEqual(schema.validate(None, s), [])
        self.assertTrue(schema.validate("xbc", s))
        self.assertTrue(schema.validate(3, s))


if __name__ == "__main__":
    unittest.main()
