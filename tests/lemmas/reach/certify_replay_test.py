#!/usr/bin/env python3
"""`ftaudit certify --replay SWEEP_DIR:INDEX` end to end (CTest certify_replay).

A small sweep of the numerical example under the paper's 0.01-s sampling (seeded Sobol, 1-s
horizon: its violations happen in the first milliseconds) has violating rows; the first one is
certified: the certifier must prove the violation (a barrier margin whose upper bound is < 0) no
earlier than the sweep's own crossing instant, write its tube, and print a reproduce command that
gives the same verdict; a box of half-width 1e-8 around it (--box-around) has violating leaves and no
safe one. The twin: a row of the same sweep without a violation is not a proved
violation; scripts/certify_violations.py proves every violating row of the sweep, none before its
crossing. Refusals (exit 2, before any work, naming --replay and the value): a directory that
does not exist, an INDEX that is not a row, an INDEX that is not a number, a sweep under
continuous monitoring.

usage: certify_replay_test.py FTAUDIT
"""
import csv
import json
import os
import shlex
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_checks import Checks  # noqa: E402

EXE = sys.argv[1]
_checks = Checks(EXE)
check, ftaudit = _checks.check, _checks.ftaudit




def certify(spec, *extra):
    p = ftaudit("certify", "--replay", spec, "--t-end", "0.05", "--order", "10", "--substeps", "8",
                "--observer-substeps", "100", "--json", *extra)
    if p.returncode != 0:
        return p, None
    return p, json.loads(p.stdout)


with tempfile.TemporaryDirectory() as tmp:
    sweep = os.path.join(tmp, "sweep")
    p = ftaudit("sweep", "--example", "numerical", "--n", "40", "--sampler", "sobol", "--seed", "1",
                "--threads", "1", "--monitor", "sampled", "--set", "sim.t_end=1", "--out", sweep, "--json")
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader(open(os.path.join(sweep, "samples.csv"))))

    def violates(r):
        return float(r["margin_e1"]) <= 0 or float(r["margin_e2"]) <= 0

    bad = [r for r in rows if violates(r)]
    good = [r for r in rows if not violates(r)]
    assert bad and good, "the 40-sample sweep should have both violating and clean rows"
    row = bad[0]
    t_cross = min(float(row["t_margin_e1"]) if float(row["margin_e1"]) <= 0 else 1e9,
                  float(row["t_margin_e2"]) if float(row["margin_e2"]) <= 0 else 1e9)
    tube = os.path.join(tmp, "tube.csv")
    spec = sweep + ":" + row["index"]
    p, j = certify(spec, "--tube", tube)
    check(p.returncode == 0, "certify --replay exits 0: rc %d %s" % (p.returncode, p.stderr))
    if j:
        check(j["verdict"] == "proved_violation", "row %s: verdict %s (stop %s)" % (row["index"], j["verdict"], j["stop"]))
        v = j.get("violation") or {}
        check(v.get("margin", [0, 0])[1] < 0, "the violated margin's upper bound is < 0: %s" % v)
        check(v.get("barrier") in ("kb1 - e1", "e1 + ka1", "kb2 - e2", "e2 + ka2"), "names the barrier: %s" % v)
        check(v.get("t_s", [0, 0])[1] >= t_cross - 1e-9,
              "not before the sweep's crossing at %.17g s: %s" % (t_cross, v.get("t_s")))
        check(j["stop"]["cause"] == "barrier_violated", "stop cause barrier_violated: %s" % j["stop"])
        check(j["replay"]["spec"] == spec and abs(j["replay"]["initial_state"]["x1"] - float(row["set:init.x1"])) == 0,
              "the record names the sample and its initial state")
        check("--replay " + spec in j["reproduce"], "reproduce names the replay: %s" % j["reproduce"])
        # the reproduce command gives the same verdict
        args = shlex.split(j["reproduce"])[1:]
        p2 = ftaudit(*args)
        check(p2.returncode == 0 and json.loads(p2.stdout)["verdict"] == "proved_violation",
              "the reproduce command proves it again")
        with open(tube) as f:
            trows = list(csv.DictReader(f))
        check(len(trows) >= 1 and "e2_period_lo" in trows[0] and "kb2" in trows[0], "the tube CSV is written")
    # box mode around the sample (--replay with --box-around): a whole box of initial states
    # certified violating, none safe; the reproduce command names the replay
    p, j = certify(spec, "--box-around", "0.00000001", "--max-depth", "1", "--max-boxes", "3")
    check(p.returncode == 0, "certify --replay --box-around exits 0: %s" % p.stderr)
    if j:
        check(j["counts"]["violating"] >= 1 and j["counts"]["safe"] == 0,
              "the box around violating row %s has violating and no safe leaves: %s" % (row["index"], j["counts"]))
        check("--replay " + spec in j["reproduce"] and "--box-around" in j["reproduce"],
              "box reproduce names the replay: %s" % j["reproduce"])
    # the twin: a clean row is no proved violation
    p, j = certify(sweep + ":" + good[0]["index"])
    check(p.returncode == 0 and j and j["verdict"] != "proved_violation",
          "a clean row (%s) is no proved violation: %s" % (good[0]["index"], j and j["verdict"]))

    # every violating row of the sweep, by scripts/certify_violations.py: all proved, none before
    # the sweep's own crossing
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scripts",
                          "certify_violations.py")
    p = subprocess.run([sys.executable, script, "--ftaudit", EXE, sweep], capture_output=True, text=True, timeout=600)
    check(p.returncode == 0, "certify_violations.py exits 0: %s" % p.stderr)
    if p.returncode == 0:
        s = json.loads(p.stdout)
        check(s["violations"] == len(bad) and s["proved"] == len(bad) and s["proved_before_crossing"] == 0,
              "every violation proved, none before its crossing: %s" % s)

    # refusals: exit 2 naming the option and the value, before any work
    def refused(spec, word):
        p = ftaudit("certify", "--replay", spec, "--t-end", "0.05")
        check(p.returncode == 2, "%s: exit 2, got %d" % (spec, p.returncode))
        check("--replay" in p.stderr and spec in p.stderr and word in p.stderr,
              "%s: the message names --replay, the value and %r: %s" % (spec, word, p.stderr.strip()))

    refused(os.path.join(tmp, "no_such_dir") + ":3", "not a directory")
    refused(sweep + ":99999", "no row with index 99999")
    refused(sweep + ":x", "INDEX a non-negative integer")
    cont = os.path.join(tmp, "cont")
    p = ftaudit("sweep", "--example", "numerical", "--n", "2", "--sampler", "sobol", "--seed", "1",
                "--threads", "1", "--monitor", "continuous", "--set", "sim.t_end=0.05", "--out", cont)
    assert p.returncode == 0, p.stderr
    refused(cont + ":0", "sim.monitor = continuous")

_checks.finish()
