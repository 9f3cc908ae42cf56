#!/usr/bin/env python3
"""Results that must not look better than they are: each case reproduces the defect first.

  - merge refuses a row with an unknown status (status=bogus) and a row whose metric was
    edited: through the manifest's digest (naming the file) and, without a manifest, through
    the row check (naming file:line and the field) when the value is outside its domain;
  - an empty shard (0 samples) reports no_samples, never constraints: satisfied;
  - reference.amplitude=0: every settling time is undefined, and the summary says why;
  - falsify spends no evaluation on the singular point e1 = 0, and its record says how many
    evaluations failed and how; when every run failed the verdict is inconclusive, unless the
    runs failed at a barrier they reached (the chain of order 3): then it is a refutation, and
    the worst evaluation's metrics give the margin of e3 that reached it.
Each check has its mutated twin (the unedited shard merges, a shard with samples is
satisfied, amplitude 1 has no undefined settling times, an e1 range of {0} fails every run).
Usage: defects_test.py path/to/ftaudit
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

exe = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="ftaudit_defects_")
fail = []
BASE = ["--set", "sim.t_end=0.5", "--seed", "3", "--threads", "1"]


def run(*args):
    return subprocess.run([exe, *args], capture_output=True, text=True)


def check(cond, what):
    if not cond:
        fail.append(what)


def shards(name):
    dirs = []
    for i in range(2):
        d = os.path.join(tmp, name, f"shard_{i}")
        p = run("sweep", "--n", "40", "--shard", f"{i}/2", "--out", d, *BASE)
        check(p.returncode == 0, f"shard {i}: exit {p.returncode}: {p.stderr.strip()}")
        dirs.append(d)
    return dirs


def edit(path, row, column, value):
    with open(path) as f:
        lines = f.read().split("\n")
    head = lines[0].split(",")
    cells = lines[row].split(",")
    cells[head.index(column)] = value
    lines[row] = ",".join(cells)
    with open(path, "w") as f:
        f.write("\n".join(lines))
    return head.index(column)


# Twin first: the unedited shards merge.
good = shards("good")
p = run("merge", "--out", os.path.join(tmp, "good", "merged"), *good)
check(p.returncode == 0, f"merge of unedited shards: exit {p.returncode}: {p.stderr.strip()}")

for column, value, in_domain in (("status", "bogus", False), ("margin_e1", "0.5", True), ("events", "-3", False)):
    dirs = shards(f"{column}")
    csv = os.path.join(dirs[1], "samples.csv")
    edit(csv, 3, column, value)
    p = run("merge", "--out", os.path.join(tmp, column, "merged"), *dirs)
    check(p.returncode == 2 and "samples.csv" in p.stderr and "sha256" in p.stderr,
          f"merge of a shard with {column}={value} (manifest): exit {p.returncode}: {p.stderr.strip()[:300]}")
    os.remove(os.path.join(dirs[1], "manifest.json"))
    p = run("merge", "--out", os.path.join(tmp, column, "merged2"), *dirs)
    if in_domain:  # a plausible edit is caught only by the digests: documented, not claimed
        check(p.returncode == 0, f"merge without manifest, {column}={value}: exit {p.returncode}")
    else:
        check(p.returncode == 2 and f"samples.csv:4 {column} = {value}" in p.stderr,
              f"merge of a shard with {column}={value} (no manifest): exit {p.returncode}: {p.stderr.strip()[:300]}")

# An empty shard is no evidence.
p = run("sweep", "--n", "2", "--shard", "0/4", "--out", os.path.join(tmp, "empty"), "--json", *BASE)
s = json.loads(p.stdout) if p.returncode == 0 else {}
check(p.returncode == 0 and s.get("samples") == 0, f"empty shard: exit {p.returncode}: {p.stderr.strip()}")
for c in ("constraints", "controller_independence", "inter_event", "zeno"):
    check(s.get("checks", {}).get(c, {}).get("verdict") == "no_samples", f"empty shard: {c} is not no_samples")
p = run("sweep", "--n", "2", "--shard", "3/4", "--out", os.path.join(tmp, "one"), "--json", *BASE)
check(json.loads(p.stdout)["checks"]["constraints"]["verdict"] == "satisfied", "twin: a 1-sample shard")

# A constant reference: settling undefined, and said so.
for amp, want in (("0", True), ("1", False)):
    p = run("sweep", "--n", "16", "--set", f"reference.amplitude={amp}", "--out", os.path.join(tmp, "amp" + amp),
            "--json", *BASE)
    st = json.loads(p.stdout)["settling_time_s"]
    if want:
        check(st.get("undefined", 0) > 0 and "reference.amplitude = 0" in st.get("undefined_reason", ""),
              f"amplitude 0: settling_time_s = {st}")
        ci = json.loads(p.stdout)["checks"]["controller_independence"]
        check(ci["verdict"] == "inconclusive" and "max|x_d| = 0" in ci["reason"], f"amplitude 0: {ci['verdict']}")
    else:
        check("undefined" not in st, f"twin amplitude 1: settling_time_s = {st}")

# Falsify: no evaluation at e1 = 0; failures counted.
p = run("falsify", "--budget", "5", "--out", os.path.join(tmp, "falsify"), "--json")
j = json.loads(p.stdout) if p.returncode == 0 else {}
with open(os.path.join(tmp, "falsify", "samples.csv")) as f:
    rows = f.read().split("\n")
e1 = rows[0].split(",").index("coord:e1")
check(all(float(r.split(",")[e1]) != 0.0 for r in rows[1:] if r), "falsify evaluated e1 = 0")
fo = j.get("failed_evaluations", {}).get("optimizer", {})
check(fo.get("runs") == 5 and fo.get("failed") == 0, f"falsify failed_evaluations: {fo}")
check("10 of 10 runs ended ok" in j.get("verdict_basis", ""), f"falsify verdict_basis: {j.get('verdict_basis')}")
p = run("falsify", "--budget", "5", "--range", "e1=0:0", "--out", os.path.join(tmp, "falsify0"), "--json")
j = json.loads(p.stdout) if p.returncode == 0 else {}
check(j.get("failed_evaluations", {}).get("optimizer", {}).get("failed") == 5 and
      j.get("verdict", "").startswith("inconclusive") and "non_finite" in j.get("verdict_basis", ""),
      f"twin: falsify at e1 = 0 only: {j.get('verdict')} / {j.get('verdict_basis')}")
# Runs that fail because they reach a barrier refute by the margin they reached (the chain of
# order 3 from the paper's x1(0), x2(0) reaches e3's barrier in its first sampling period):
# every run failed, and the verdict is a refutation, not "inconclusive".
p = run("falsify", "--example", "chain", "--budget", "3", "--set", "sim.t_end=0.05", "--out",
        os.path.join(tmp, "falsify_chain"), "--json")
j = json.loads(p.stdout) if p.returncode == 0 else {}
worst = j.get("optimizer_worst", {}).get("metrics", {})
check(j.get("verdict") == "refuted: a barrier is reached" and
      j.get("failed_evaluations", {}).get("optimizer", {}).get("failed") == 3 and
      "refutes only by what it reached" in j.get("verdict_basis", "") and
      worst.get("margin_e3") is not None and worst["margin_e3"] <= 0,
      f"falsify of the chain of order 3: {j.get('verdict')} / {j.get('verdict_basis')} / {worst}")

shutil.rmtree(tmp)
for f in fail:
    print("FAIL:", f)
print("defects_test:", "FAILED" if fail else "passed")
sys.exit(1 if fail else 0)
