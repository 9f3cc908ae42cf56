"""Shared helpers of the report tests (stdlib only)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True   # no __pycache__ in the source tree

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
GENERATOR = os.path.join(ROOT, "scripts", "report", "generate.py")
FAKE = os.path.join(HERE, "fixtures", "fake_ftaudit.py")
SCHEMA = os.path.join(ROOT, "docs", "report-schema.json")
sys.path.insert(0, os.path.join(ROOT, "scripts", "report"))

from ftreport import data, rules, runner, schema  # noqa: E402,F401


def generate(out, ftaudit, quick=True, extra=(), env=None, no_figures=False):
    cmd = [sys.executable, GENERATOR, "--ftaudit", ftaudit, "--out", out]
    if quick:
        cmd.append("--quick")
    if no_figures:
        cmd.append("--no-figures")
    cmd += list(extra)
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run(cmd, capture_output=True, text=True, env=e, cwd=ROOT, timeout=600)
    return p


def hermetic_root(parent, name="hermetic"):
    """A repository root for the generator under parent holding the schema only (the shared
    tree's docs change while the tests run)."""
    root = os.path.join(parent, name)
    os.makedirs(os.path.join(root, "docs"))
    shutil.copy(SCHEMA, os.path.join(root, "docs"))
    return root


class FakeFtauditTest(unittest.TestCase):
    """Runs the generator on the fake ftaudit (fixtures/fake_ftaudit.py) in a temporary
    directory `tmp` (removed afterwards) with a hermetic repository root `root`."""
    PREFIX = "ftreport-"

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix=cls.PREFIX)
        cls.root = hermetic_root(cls.tmp)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def generate_fake(cls, name, extra=(), env=None, no_figures=False, ftaudit=FAKE, root=None):
        """The report of tmp/name on the fake (or on ftaudit) with --root root (default: the
        hermetic one); returns the generator's process and the report's directory."""
        out = os.path.join(cls.tmp, name)
        p = generate(out, ftaudit, extra=list(extra) + ["--root", root or cls.root], env=env, no_figures=no_figures)
        return p, out


def load(out):
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


def strip_timing(obj):
    """The report without its `timing` section (the only machine-speed-dependent part)."""
    if isinstance(obj, dict):
        return {k: strip_timing(v) for k, v in obj.items() if k != "timing"}
    if isinstance(obj, list):
        return [strip_timing(v) for v in obj]
    return obj


def validate(report):
    with open(SCHEMA) as f:
        return schema.validate(report, json.load(f))


def evaluator_for(report_dir, report):
    """The generator's rule machinery over the runs stored in a written report."""
    ns, dirs = {}, {}
    for run in report["runs"]:
        if run["status"] == "ok":
            ns[run["id"]] = run["summary"]
        else:
            ns[run["id"]] = rules.StageFailed(run["reason"] or "failed")
        od = run["out_dir"]
        if od:
            dirs[run["id"]] = od if os.path.isabs(od) else os.path.join(ROOT, od)
    return rules.Evaluator(ns, data.make_functions(data.RunFiles(dirs)),
                           constants={"True": True, "False": False})
