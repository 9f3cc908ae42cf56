#!/usr/bin/env python3
"""scripts/report/compare.py: a report against itself shows no change; a copy with one verdict
flipped and one evidence number moved shows exactly those (the twin), and a move inside the
tolerance is not shown."""
import copy
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts", "report"))
import compare  # noqa: E402

REPORT = {"summary": {"verdicts": {"holds": 1, "fails": 1}}, "claims": [
    {"id": "a", "verdict": "holds", "grade": {"kind": "single-run"}, "finding": "A holds.",
     "evidence": [{"run": "r", "key": "x", "value": 1.0}, {"run": "r", "key": "iv", "value": [0.5, 0.5000001]}]},
    {"id": "b", "verdict": "fails", "grade": {"kind": "swept"}, "finding": "B fails.",
     "evidence": [{"run": "s", "key": "n", "value": 7}]}]}


class CompareTest(unittest.TestCase):
    def test_a_report_against_itself_shows_no_change(self):
        self.assertEqual(compare.compare(REPORT, copy.deepcopy(REPORT), 1e-6, 1e-12), [])

    def test_a_flipped_verdict_and_a_moved_number_are_listed_and_nothing_else(self):
        new = copy.deepcopy(REPORT)
        new["claims"][0]["verdict"] = "fails"
        new["claims"][1]["evidence"][0]["value"] = 8
        new["claims"][0]["evidence"][1]["value"] = [0.5, 0.50000010000001]   # within rtol
        lines = compare.compare(REPORT, new, 1e-6, 1e-12)
        self.assertEqual(len(lines), 2, lines)
        self.assertIn("**a**: verdict holds → fails", lines[0])
        self.assertIn("`s.n` 7 → 8", lines[1])

    def test_the_command_exits_one_on_a_change_and_zero_without(self):
        with tempfile.TemporaryDirectory() as tmp:
            a, b = os.path.join(tmp, "a.json"), os.path.join(tmp, "b.json")
            new = copy.deepcopy(REPORT)
            new["claims"].append({"id": "c", "verdict": "holds", "evidence": []})
            for p, r in ((a, REPORT), (b, new)):
                with open(p, "w") as f:
                    json.dump(r, f)
            cmd = [sys.executable, os.path.join(ROOT, "scripts", "report", "compare.py")]
            self.assertEqual(subprocess.run(cmd + [a, a], capture_output=True).returncode, 0)
            p = subprocess.run(cmd + [a, b], capture_output=True, text=True)
            self.assertEqual(p.returncode, 1)
            self.assertIn("**c** added: holds", p.stdout)


if __name__ == "__main__":
    unittest.main()
