"""The inverse search decides an unspecified number (ftreport.judge.inverse_decision):
reproduced within the printed precision -> not-reproducible with the setting; not reproduced
-> fails with the closest value even where the one-at-a-time range contains the target; a
record that searched for another number, or a run that failed, changes nothing."""
import sys as _sys
_sys.dont_write_bytecode = True
import unittest
from types import SimpleNamespace

import helpers  # noqa: F401  (puts scripts/report on sys.path)
from ftreport import judge

CLAIM = {"id": "c", "inverse": "inv", "target": 715}
OK = SimpleNamespace(ok=True)


def record(verdict, value, target=715):
    return {"metric": "events", "target": target, "tolerance": 7.15, "verdict": verdict,
            "simulations": 400, "algorithm": "GN_DIRECT_L",
            "space": [{"name": "trigger.lambda1"}, {"name": "trigger.lambda3"}],
            "closest": {"value": value, "set": {"trigger.lambda1": "0.6", "trigger.lambda3": "0.9"},
                        "replay": "ftaudit simulate --replay D:7"}, "basis": "400 of 400 runs ended ok"}


class InverseDecision(unittest.TestCase):
    def test_a_reproduced_number_is_not_reproducible_with_its_setting_and_replay(self):
        entry = {}
        v, why = judge.inverse_decision(CLAIM, OK, record("reproduced", 712), "fails", "the rule is false: x", entry)
        self.assertEqual(v, "not-reproducible")
        self.assertIn("trigger.lambda1 = 0.6", why)
        self.assertIn("replay: ftaudit simulate --replay D:7", why)
        self.assertEqual(entry["inverse"]["closest"], 712)

    def test_a_number_the_joint_search_misses_fails_even_if_the_one_at_a_time_range_reaches_it(self):
        v, why = judge.inverse_decision(CLAIM, OK, record("not_reproduced", 640), "not-reproducible",
                                        "under the default reading x; over 8 readings ...", {})
        self.assertEqual(v, "fails")
        self.assertIn("the closest is 640", why)

    def test_a_record_for_another_number_or_a_failed_run_changes_nothing(self):
        for res, rec in ((OK, record("reproduced", 99, target=100)), (SimpleNamespace(ok=False), None)):
            entry = {}
            v, why = judge.inverse_decision(CLAIM, res, rec, "fails", "the rule is false: x", entry)
            self.assertEqual(v, "fails")
            self.assertNotIn("inverse", entry)
        v, _ = judge.inverse_decision(dict(CLAIM, inverse_target=100), OK, record("reproduced", 99, target=100),
                                      "fails", "r", {})
        self.assertEqual(v, "not-reproducible")

    def test_an_inconclusive_search_keeps_the_verdict_and_says_why(self):
        v, why = judge.inverse_decision(CLAIM, OK, record("inconclusive", None), "fails", "r", {})
        self.assertEqual(v, "fails")
        self.assertIn("inconclusive", why)


if __name__ == "__main__":
    unittest.main()
