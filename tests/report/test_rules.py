"""The rule machinery: evidence is recorded, missing data is `untested` (not a
crash or a guess), forbidden constructs are rejected, and mutated claims
("x1 error within 0.05 %", "no more than 300 triggers") are judged false by the
same evaluator that judges the real claims."""
import sys as _sys
_sys.dont_write_bytecode = True
import math
import os
import tempfile
import unittest

from helpers import data, rules


def make_run_dir(tmp, e1_amp=0.6, rate=4.0):
    os.makedirs(tmp, exist_ok=True)
    with open(os.path.join(tmp, "trajectory.csv"), "w") as f:
        f.write("t,x1,x2,x_d,e1,e2,d,d_hat,u,varpi,V\n")
        for i in range(2001):
            t = i * 0.01
            e1 = e1_amp * math.exp(-rate * t) + 0.001 * math.sin(3 * t)   # settles into ±0.1 %
            d = 0.1 * math.sin(1.2 * t)
            f.write("%.9g,%.9g,0,%.9g,%.9g,0,%.9g,%.9g,1,1,0\n" % (t, math.sin(t) + e1, math.sin(t), e1, d,
                                                                   d - 0.05 * math.exp(-50 * t)))
    with open(os.path.join(tmp, "events.csv"), "w") as f:
        f.write("t_k,u_k,inter_event_s\n0,1,0\n0.5,1,0.5\n0.75,1,0.25\n")


class RulesTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        make_run_dir(os.path.join(self.tmp, "num"))
        self.runs = {"num": {"events": 731, "ttm_updates": 2000, "saving_percent": 63.45,
                             "settling": {"max": 1.5}, "nothing": None},
                     "bad": rules.StageFailed("bad: exit code 1 from `ftaudit sweep`: not yet implemented"),
                     "lem": {"entries": [{"id": "lemma5", "status": "proved", "sharp_constant": [0.2784, 0.27847]},
                                         {"id": "lemma5_twin_a", "status": "refuted"}]}}
        self.ev = rules.Evaluator(self.runs, data.make_functions(data.RunFiles({"num": os.path.join(self.tmp, "num")})),
                                  constants={"True": True, "False": False})

    def judge(self, text):
        value, trace = self.ev.evaluate(text)
        return value, trace

    def test_a_true_claim_holds_and_records_its_evidence(self):
        ok, tr = self.judge("abs(num.events - 715) <= 0.05 * 715")
        self.assertTrue(ok)
        self.assertIn({"run": "num", "key": "events", "value": 731}, tr.evidence)

    def test_mutated_claim_no_more_than_300_triggers_is_judged_false(self):
        ok, tr = self.judge("num.events <= 300")
        self.assertFalse(ok)
        self.assertEqual(tr.comparisons[-1]["lhs"], 731)

    def test_the_x1_error_within_half_percent_holds_on_this_run(self):
        ok, _ = self.judge("settle(num, 'e1', 0.005 * max_abs(num, 'x_d')) <= 0.5 * t_end(num)")
        self.assertTrue(ok)

    def test_mutated_claim_x1_error_within_0_05_percent_is_judged_false(self):
        # the residual oscillation is 0.1 % of max|x_d|: a 0.05 % band is never entered for good
        ok, tr = self.judge("settle(num, 'e1', 0.0005 * max_abs(num, 'x_d')) <= 0.5 * t_end(num)")
        self.assertFalse(ok)
        settle = [e["value"] for e in tr.evidence if "settle" in e["key"]]
        self.assertEqual(len(settle), 1)
        self.assertTrue(settle[0] is None or settle[0] > 10.0)

    def test_observer_settling_is_computed_from_the_csv(self):
        v, tr = self.judge("settle(num, 'd', 0.005 * max_abs(num, 'd'), minus='d_hat')")
        self.assertGreater(v, 0.05)
        self.assertLess(v, 0.2)

    def test_a_missing_key_raises_missing_key_naming_the_run_and_the_key(self):
        with self.assertRaises(rules.MissingKey) as cm:
            self.judge("num.no_such_key > 0")
        self.assertEqual((cm.exception.run, cm.exception.key), ("num", "no_such_key"))
        self.assertIn("run num", str(cm.exception))
        self.assertIn("'no_such_key'", str(cm.exception))

    def test_a_null_value_in_arithmetic_is_missing_and_in_a_comparison_false(self):
        with self.assertRaises(rules.Missing):
            self.judge("num.nothing + 1 > 0")
        ok, _ = self.judge("num.nothing <= 5")
        self.assertFalse(ok)

    def test_a_failed_stage_propagates_its_reason(self):
        with self.assertRaises(rules.StageFailed) as cm:
            self.judge("bad.violations == 0")
        self.assertIn("exit code 1", str(cm.exception))

    def test_no_other_spelling_of_a_key_is_tried(self):
        ev = rules.Evaluator({"r": {"n_events": 5, "settling": {"max": 1.0}}}, {})
        with self.assertRaises(rules.MissingKey):
            ev.evaluate("r.events")
        with self.assertRaises(rules.MissingKey) as cm:
            ev.evaluate("r.settling['min']")
        self.assertIn("under r.settling", str(cm.exception))

    def test_entries_are_found_by_id_and_enclosures_read(self):
        ok, _ = self.judge("entry(lem, 'lemma5').status == 'proved' and 0.2785 >= hi(entry(lem, 'lemma5').sharp_constant)")
        self.assertTrue(ok)
        ok, _ = self.judge("0.2784 >= hi(entry(lem, 'lemma5').sharp_constant)")   # mutated constant
        self.assertFalse(ok)
        with self.assertRaises(rules.Missing):
            self.judge("entry(lem, 'lemma9').status == 'proved'")

    def test_forbidden_constructs_are_rejected(self):
        for text in ("__import__('os').system('true')", "num.events.__class__", "[x for x in (1,2)]",
                     "lambda: 1", "open('/etc/passwd')", "num.events if"):
            with self.assertRaises(rules.RuleError, msg=text):
                self.judge(text)

    def test_slack_is_the_tightest_satisfied_inequality(self):
        _, tr = self.judge("num.events < 1000 and num.events > 700")
        s = rules.slack(tr.comparisons)
        self.assertAlmostEqual(s["relative"], (731 - 700) / 731)

    def test_nan_never_satisfies_a_comparison(self):
        ev = rules.Evaluator({"r": {"x": 0.0}}, {})
        ok, _ = ev.evaluate("r.x / 0 <= 1")
        self.assertFalse(ok)


if __name__ == "__main__":
    unittest.main()
