#!/usr/bin/env python3
"""`ftaudit inverse` end to end: a reachable number is reproduced and its setting replays to
the same value; an unreachable one is not reproduced, with the closest value; the record
names the search. Usage: inverse_cli_test.py path/to/ftaudit"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

exe = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="ftaudit_inverse_")
fail = []
RANGES = ["--range", "trigger.lambda3=0.05:1", "--range", "trigger.lambda4=0.05:1"]


def inverse(name, target, tol):
    d = os.path.join(tmp, name)
    p = subprocess.run([exe, "inverse", "--example", "numerical", "--set", "sim.t_end=5", "--metric", "events",
                        "--target", str(target), "--tolerance", str(tol), "--budget", "12", "--seed", "3",
                        "--threads", "2", "--out", d, "--json", *RANGES], capture_output=True, text=True)
    if p.returncode != 0:
        fail.append(f"{name}: exit {p.returncode}: {p.stderr[-400:]}")
        return None, d
    return json.loads(p.stdout), d


try:
    wide, d = inverse("wide", 100, 1e9)  # any count is within 1e9 of 100
    if wide:
        if wide["verdict"] != "reproduced":
            fail.append(f"a tolerance of 1e9 is not reproduced: {wide['verdict']}")
        c = wide["closest"]
        argv = c["replay"].split()[1:]  # "ftaudit simulate --replay DIR:I"
        p = subprocess.run([exe, *argv, "--json"], capture_output=True, text=True, cwd=os.getcwd())
        if p.returncode != 0 or json.loads(p.stdout)["events"] != c["value"]:
            fail.append(f"the closest setting does not replay to {c['value']}: {p.stdout[:200]} {p.stderr[:200]}")
        if [s["name"] for s in wide["space"]] != ["trigger.lambda3", "trigger.lambda4"]:
            fail.append(f"the record's space is {wide['space']}")
        if wide["simulations"] != 24:
            fail.append(f"{wide['simulations']} simulations, expected 12 optimiser + 12 Sobol")
    far, _ = inverse("far", 1e9, 0.5)
    if far:
        if far["verdict"] != "not_reproduced":
            fail.append(f"10^9 events in 5 s are reproduced: {far['verdict']}")
        if not (far["closest"]["value"] < 1e9 and far["closest"]["distance"] > 0.5):
            fail.append(f"closest of the unreachable target: {far['closest']}")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
for f in fail:
    print("FAIL:", f)
sys.exit(1 if fail else 0)
