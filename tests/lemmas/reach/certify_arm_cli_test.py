#!/usr/bin/env python3
"""`ftaudit certify` on the robot arm (Sec. 4.2) end to end (CTest certify_arm_cli).

The point run from the arm's initial state (`--example robot-arm`) is certified over a short
horizon and its record names the example; `--replay` of a small robot-arm sweep (sampled
monitoring) certifies a row of it from the row's initial state; `--box-around` boxes the arm's
initial errors; the twin: an example the certified loop does not model (`--example chain`) exits 2
naming --example, the value and the allowed values, before any work, as does a chain sweep's
replay (naming --replay).

usage: certify_arm_cli_test.py FTAUDIT
"""
import csv
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_checks import Checks  # noqa: E402

EXE = sys.argv[1]
_checks = Checks(EXE)
check, ftaudit = _checks.check, _checks.ftaudit
CHEAP = ["--order", "10", "--substeps", "8", "--observer-substeps", "100"]




p = ftaudit("certify", "--example", "robot-arm", "--t-end", "0.05", *CHEAP, "--json")
check(p.returncode == 0, "certify --example robot-arm exits 0: rc %d %s" % (p.returncode, p.stderr))
if p.returncode == 0:
    j = json.loads(p.stdout)
    check(j["settings"]["example"] == "robot-arm", "settings name the example: %s" % j["settings"])
    check(j["reached_t_end"] and j["constraints_proved"], "0.05 s certified: %s" % j["stop"])
    check("--example robot-arm" in j["reproduce"], "reproduce names the example: %s" % j["reproduce"])
    check(j["events"] >= 1, "the first sample fires")

p = ftaudit("certify", "--example", "chain", "--t-end", "20", "--json")
check(p.returncode == 2, "--example chain exits 2: rc %d" % p.returncode)
check("--example" in p.stderr and "chain" in p.stderr and "numerical | robot-arm" in p.stderr,
      "the refusal names the option, the value and the allowed values: %s" % p.stderr)

p = ftaudit("certify", "--example", "robot-arm", "--box-around", "0.000000001", "--t-end", "0.02", "--max-depth", "1",
            "--max-boxes", "4", *CHEAP, "--json")
check(p.returncode == 0, "box mode on the arm exits 0: rc %d %s" % (p.returncode, p.stderr))
if p.returncode == 0:
    j = json.loads(p.stdout)
    check("--example robot-arm" in j["reproduce"], "the box's reproduce names the example: %s" % j["reproduce"])
    check(j["counts"]["safe"] >= 1, "a box of half-width 1e-9 around the arm's state is safe over 0.02 s: %s"
          % j["counts"])

with tempfile.TemporaryDirectory() as tmp:
    sweep = os.path.join(tmp, "sweep")
    p = ftaudit("sweep", "--example", "robot-arm", "--n", "8", "--sampler", "sobol", "--seed", "1", "--threads", "1",
                "--monitor", "sampled", "--set", "sim.t_end=0.2", "--out", sweep, "--json")
    check(p.returncode == 0, "the arm's sweep runs: %s" % p.stderr)
    if p.returncode == 0:
        rows = list(csv.DictReader(open(os.path.join(sweep, "samples.csv"))))
        spec = sweep + ":" + rows[0]["index"]
        p = ftaudit("certify", "--replay", spec, "--t-end", "0.02", *CHEAP, "--json")
        check(p.returncode == 0, "certify --replay of an arm sweep exits 0: rc %d %s" % (p.returncode, p.stderr))
        if p.returncode == 0:
            j = json.loads(p.stdout)
            check(j["settings"]["example"] == "robot-arm", "the replay certifies the arm: %s" % j["settings"])
            check(j["replay"]["initial_state"]["x1"] == float(rows[0]["set:init.x1"]), "from the row's state")
            # a proved violation must be one the sweep saw too (its row violates a barrier)
            violates = float(rows[0]["margin_e1"]) <= 0 or float(rows[0]["margin_e2"]) <= 0
            if j["verdict"] == "proved_violation":
                check(violates, "a proved violation of a row the sweep found clean: %s" % j["violation"])
            else:
                check(j["samples_decided"] >= 1, "at least one sample decided: %s" % j["stop"])
    chain = os.path.join(tmp, "chain")
    p = ftaudit("sweep", "--example", "chain", "--n", "2", "--sampler", "sobol", "--seed", "1", "--threads", "1",
                "--monitor", "sampled", "--set", "sim.t_end=0.05", "--out", chain, "--json")
    if p.returncode in (0, 1) and os.path.exists(os.path.join(chain, "samples.csv")):
        p = ftaudit("certify", "--replay", chain + ":0", "--json")
        check(p.returncode == 2 and "--replay" in p.stderr and "example = chain" in p.stderr,
              "a chain sweep's replay exits 2 naming --replay and the example: rc %d %s" % (p.returncode, p.stderr))

_checks.finish()
