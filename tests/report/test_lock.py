"""The verdict lock (ftreport/lock.py, scripts/report/verdicts.lock): a report
whose verdicts equal the lock passes --check-lock; a claim whose rule is mutated
changes its verdict and --check-lock exits 3 with a readable diff naming the
claim, the old and the new verdict.

  test_lock.py                               on the synthetic fixture (hermetic lock)
  test_lock.py --ftaudit EXE                 on the real ftaudit, against the
                                             checked-in scripts/report/verdicts.lock: the
                                             mutated rule alone (the unchanged registry on
                                             real runs is CTest
                                             report_quick_profile_verdicts_equal_the_checked_in_lock)
"""
import sys as _sys
_sys.dont_write_bytecode = True
import argparse
import os
import re
import shutil
import sys
import tempfile
import unittest

from helpers import FAKE, ROOT, generate

REGISTRY = os.path.join(ROOT, "scripts", "report", "claims.toml")
LOCK = os.path.join(ROOT, "scripts", "report", "verdicts.lock")
FTAUDIT = None


def mutated_registry(path):
    """claims.toml with s41_triggers_ttm's rule mutated (2000 -> 2100 updates)."""
    with open(REGISTRY) as f:
        text = f.read()
    old = 'rule = "abs(num_sampled.ttm_updates - 2000) <= 1"'
    assert text.count(old) == 1, "the rule of s41_triggers_ttm changed: update the test"
    with open(path, "w") as f:
        f.write(text.replace(old, 'rule = "abs(num_sampled.ttm_updates - 2100) <= 1"'))
    return path


class LockTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="ftreport-lock-")
        if FTAUDIT:
            cls.exe, cls.lock, cls.base = FTAUDIT, LOCK, ["--no-figures"]
        else:
            root = os.path.join(cls.tmp, "hermetic")
            os.makedirs(os.path.join(root, "docs"))
            shutil.copy(os.path.join(ROOT, "docs", "report-schema.json"), os.path.join(root, "docs"))
            cls.exe, cls.lock = FAKE, os.path.join(cls.tmp, "verdicts.lock")
            cls.base = ["--no-figures", "--root", root,
                        "--profile-set", 'sensitivity_parameters=["trigger.lambda3"]']
            p = generate(os.path.join(cls.tmp, "w"), FAKE, extra=cls.base + ["--write-lock", cls.lock])
            assert p.returncode == 0, p.stderr[-2000:]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_the_unchanged_registry_passes_the_lock(self):
        if FTAUDIT:  # on real runs: CTest report_quick_profile_verdicts_equal_the_checked_in_lock
            self.skipTest("the real profile against the checked-in lock is a test of its own")
        p = generate(os.path.join(self.tmp, "same"), self.exe, extra=self.base + ["--check-lock", self.lock])
        self.assertEqual(p.returncode, 0, p.stderr[-3000:])
        self.assertIn("verdicts equal the lock", p.stderr)

    def test_a_mutated_rule_fails_the_lock_with_a_readable_diff(self):
        reg = mutated_registry(os.path.join(self.tmp, "mutated.toml"))
        p = generate(os.path.join(self.tmp, "mut"), self.exe,
                     extra=self.base + ["--registry", reg, "--check-lock", self.lock])
        self.assertEqual(p.returncode, 3, p.stderr[-3000:])
        self.assertIn("s41_triggers_ttm: verdict holds -> fails", p.stderr)
        self.assertRegex(p.stderr, r"(?m)^-s41_triggers_ttm  holds  single-run$")
        self.assertRegex(p.stderr, r"(?m)^\+s41_triggers_ttm  fails  single-run$")
        # only the mutated claim is named
        self.assertEqual(len(re.findall(r"(?m)^  \w+: verdict", p.stderr)), 1, p.stderr[-3000:])

    def test_a_lock_without_the_profile_fails_naming_the_fix(self):
        if FTAUDIT:  # the lock's reading does not depend on the runs: the synthetic fixture's test
            self.skipTest("checked on the synthetic fixture")
        empty = os.path.join(self.tmp, "empty.lock")
        open(empty, "w").close()
        p = generate(os.path.join(self.tmp, "empty"), self.exe, extra=self.base + ["--check-lock", empty])
        self.assertEqual(p.returncode, 3)
        self.assertIn("has no [quick] section", p.stderr)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--ftaudit")
    a, rest = ap.parse_known_args()
    FTAUDIT = a.ftaudit
    unittest.main(argv=[sys.argv[0]] + rest)
