"""Every rule of the registry can be false: for each claim with a rule,
fixtures/falsifiers.toml names a change of the synthetic runs on which the rule
(and its corrected_rule) evaluate false, and on the unchanged runs the change is
what flips it (a rule that is false on both is not tested by its fixture).  A
claim without a fixture fails the test: a rule nobody can make false is vacuous
(e.g. the old `max_abs(u, after=5) <= max_abs(u)`, a maximum over a subset
against the maximum over the whole)."""
import sys as _sys
_sys.dont_write_bytecode = True
import copy
import csv
import os
import re
import shutil
import tempfile
import tomllib
import unittest

from helpers import FAKE, ROOT, data, generate, load, rules

REGISTRY = os.path.join(ROOT, "scripts", "report", "claims.toml")
FALSIFIERS = os.path.join(os.path.dirname(FAKE), "falsifiers.toml")
_SEG = re.compile(r"^(\w+)(?:\[([^\]]*)\])?$")


def _match(elem, sel):
    for cond in sel.split(","):
        k, _, v = cond.partition("=")
        actual = elem.get(k.strip()) if isinstance(elem, dict) else None
        if str(actual) != v.strip() and not (_num(actual) and _num(v) and float(actual) == float(v)):
            return False
    return True


def _num(x):
    try:
        float(x)
        return not isinstance(x, bool)
    except (TypeError, ValueError):
        return False


def set_path(ns, path, value):
    """Sets ns[run]...key = value; a segment name[k=v,...] selects list elements.
    Returns how many places were set (0: the path names nothing: a fixture defect)."""
    segs = re.findall(r"(?:[^.\[]|\[[^\]]*\])+", path)
    nodes = [ns]
    for i, seg in enumerate(segs):
        m = _SEG.match(seg)
        if not m:
            raise ValueError("bad segment %r in %r" % (seg, path))
        name, sel = m.groups()
        last = i == len(segs) - 1
        nxt = []
        for node in nodes:
            if not isinstance(node, dict) or name not in node:
                continue
            if sel is None:
                if last:
                    node[name] = copy.deepcopy(value)
                    nxt.append(node)
                else:
                    nxt.append(node[name])
            else:
                for j, elem in enumerate(node[name]):
                    if _match(elem, sel):
                        nxt.append(elem)
        if sel is not None and last:
            raise ValueError("a path must end with a key: %r" % path)
        nodes = nxt
    return len(nodes)


def shift_column(run_dir, column, add):
    path = data.find_csv(run_dir, "traj")
    with open(path) as f:
        rows = list(csv.reader(f))
    i = rows[0].index(column)
    for r in rows[1:]:
        r[i] = repr(float(r[i]) + add)
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(rows)


class RulesCanFailTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="ftreport-falsify-")
        cls.root = os.path.join(cls.tmp, "hermetic")
        os.makedirs(os.path.join(cls.root, "docs"))
        shutil.copy(os.path.join(ROOT, "docs", "report-schema.json"), os.path.join(cls.root, "docs"))
        cls.reports = {}
        cls.report = cls.base_report({})
        with open(REGISTRY, "rb") as f:
            cls.claims = [c for c in tomllib.load(f)["claim"] if c.get("rule")]
        with open(FALSIFIERS, "rb") as f:
            cls.fixtures = tomllib.load(f)

    @classmethod
    def base_report(cls, env):
        """The synthetic report the fixtures change: 715 triggers (the synthetic runs reproduce the
        paper's numbers, so that each fixture is what makes a rule false), plus a fixture's
        `base_env` (e.g. FAKE_FTAUDIT_VIOLATIONS = "1" for a claim whose run needs a sweep
        violator); one report per distinct environment."""
        key = tuple(sorted(env.items()))
        if key not in cls.reports:
            out = os.path.join(cls.tmp, "rep%d" % len(cls.reports))
            p = generate(out, FAKE, no_figures=True, env={"FAKE_FTAUDIT_EVENTS": "715", **env},
                         extra=["--root", cls.root, "--profile-set", 'sensitivity_parameters=["trigger.lambda3"]'])
            assert p.returncode == 0, p.stderr[-2000:]
            cls.reports[key] = load(out)
        return cls.reports[key]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def evaluator(self, fixture, name):
        report = self.base_report(fixture.get("base_env", {}))
        ns = {r["id"]: copy.deepcopy(r["summary"]) for r in report["runs"] if r["status"] == "ok"}
        dirs = {r["id"]: r["out_dir"] for r in report["runs"] if r["out_dir"]}
        for path, value in fixture.get("set", {}).items():
            n = set_path(ns, path, value)
            self.assertGreater(n, 0, "%s: fixture path %r names nothing in the runs" % (name, path))
        for c in fixture.get("csv", []):
            src = dirs[c["run"]]
            dst = os.path.join(self.tmp, "csv", name, c["run"])
            if not os.path.isdir(dst):
                shutil.copytree(src, dst)
            dirs[c["run"]] = dst
            shift_column(dst, c["column"], c["add"])
        return rules.Evaluator(ns, data.make_functions(data.RunFiles(dirs)),
                               constants={"True": True, "False": False})

    def value(self, ev, text):
        try:
            v, _ = ev.evaluate(text)
        except rules.Missing:
            return False   # a missing value judges the claim untested, never holds
        return bool(v)

    def test_every_rule_has_a_fixture(self):
        missing = [c["id"] for c in self.claims if c["id"] not in self.fixtures]
        self.assertEqual(missing, [], "claims whose rule no fixture makes false")
        unknown = sorted(set(self.fixtures) - {c["id"] for c in self.claims})
        self.assertEqual(unknown, [], "fixtures of claims that do not exist (or have no rule)")

    def test_every_rule_is_false_on_its_fixture_and_true_without_it(self):
        for c in self.claims:
            fx = self.fixtures.get(c["id"])
            if fx is None:
                continue
            plain = self.evaluator({"base_env": fx.get("base_env", {})}, "plain")
            with self.subTest(claim=c["id"]):
                for key in ("rule", "corrected_rule"):
                    if not c.get(key):
                        continue
                    text = c[key]
                    ev = self.evaluator(fx, c["id"])
                    if "rule_replace" in fx:
                        old, new = fx["rule_replace"]
                        self.assertIn(old, text)
                        text = text.replace(old, new)
                    self.assertFalse(self.value(ev, text), "%s of %s holds on its fixture" % (key, c["id"]))
                # the fixture is what flips the verdict: the rule or corrected rule
                # holds on the unchanged synthetic runs
                self.assertTrue(self.value(plain, c["rule"]) or
                                (c.get("corrected_rule") and self.value(plain, c["corrected_rule"])),
                                "%s is false even without its fixture: the fixture proves nothing" % c["id"])

    def test_the_old_vacuous_control_input_rule_cannot_be_falsified_by_its_fixture(self):
        # the old rule: a maximum over a subset against the maximum over the whole
        old = "finite(num_sampled.max_abs_u) and max_abs(num_sampled, 'u', after=5.0) <= max_abs(num_sampled, 'u')"
        self.assertTrue(self.value(self.evaluator(self.fixtures["s41_control_input"], "old_u"), old))


if __name__ == "__main__":
    unittest.main()
