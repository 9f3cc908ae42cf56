#!/usr/bin/env python3
"""End-to-end test of `ftaudit sweep`, `ftaudit merge` and the replay contract.

Asserts (exit 1 on any failure):
  1. samples.csv and summary.json are byte-identical at --threads 1 and --threads 2;
  2. --shard 0/3, 1/3, 2/3 merged with `ftaudit merge` equal the single run byte for byte;
  3. `ftaudit simulate --replay DIR:INDEX --json` reproduces the row's metrics exactly, and the
     commands that sweep, falsify and certify print name the directory as one shell word and
     run as printed, whatever its name;
  4. bad input exits with code 2 before any work (a shard given twice, a shard whose sweep.json
     holds a field of another type: before --out is made);
  5. an opt-in departure from the paper (control.sig_eps) is listed in the sweep's model;
  6. the text output of an order-3 sweep gives the worst margin of each of e1, e2, e3.
Usage: cli_test.py path/to/ftaudit
"""
import csv
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

exe = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="ftaudit_mc_cli_")
fail = []
COMMON = ["--n", "24", "--sampler", "lhs", "--seed", "5", "--monitor", "sampled", "--set", "sim.t_end=0.3"]


def run(args, code=0):
    p = subprocess.run([exe] + args, capture_output=True, text=True)
    if p.returncode != code:
        fail.append(f"{' '.join(args)}: exit {p.returncode} (expected {code}): {p.stderr.strip()}")
    return p


def read(path):
    with open(path, "rb") as f:
        return f.read()


d1, d2, dm = (os.path.join(tmp, x) for x in ("t1", "t2", "merged"))
run(["sweep"] + COMMON + ["--threads", "1", "--out", d1, "--json"])
out = run(["sweep"] + COMMON + ["--threads", "2", "--out", d2, "--json"]).stdout
for f in ("samples.csv", "summary.json", "sweep.json", "scenario.toml"):
    if read(os.path.join(d1, f)) != read(os.path.join(d2, f)):
        fail.append(f"{f} differs between 1 and 2 threads")
summary = json.loads(out)
for key in ("samples", "violations", "worst_margin_e1", "worst_margin_e2", "min_inter_event_s",
            "settling_time_s", "samples_per_s", "seed", "threads", "provenance"):
    if key not in summary:
        fail.append(f"summary lacks {key}")
if summary.get("samples") != 24 or summary.get("threads") != 2:
    fail.append(f"summary samples/threads wrong: {summary.get('samples')}, {summary.get('threads')}")

shards = []
for k in range(3):
    d = os.path.join(tmp, f"shard{k}")
    run(["sweep"] + COMMON + ["--threads", "1", "--shard", f"{k}/3", "--out", d])
    shards.append(d)
run(["merge", "--out", dm] + shards[::-1])
for f in ("samples.csv", "summary.json", "sweep.json", "scenario.toml"):
    if read(os.path.join(d1, f)) != read(os.path.join(dm, f)):
        fail.append(f"{f}: merged shards differ from the single run")

with open(os.path.join(d1, "samples.csv")) as f:
    rows = list(csv.DictReader(f))
ok_rows = [r for r in rows if r["status"] == "ok"]
bad_rows = [r for r in rows if r["status"] != "ok"]
if not ok_rows:
    fail.append("no ok row to replay")
for row in ok_rows[:2]:
    idx = row["index"]
    rep = json.loads(run(["simulate", "--replay", f"{d1}:{idx}", "--json", "--no-files"]).stdout or "{}")
    for col, key in (("margin_e1", "margin_e1"), ("margin_e2", "margin_e2"), ("events", "events"),
                     ("max_abs_u", "max_abs_u"), ("max_abs_varpi_dot", "max_abs_varpi_dot"),
                     ("band_5pct_s", "band_5pct_s"), ("status", "status")):
        want, got = row[col], rep.get(key)
        if col == "status":
            ok = want == got
        elif got is None:
            ok = want in ("", "inf")
        else:
            ok = float(want) == float(got)
        if not ok:
            fail.append(f"replay {idx}: {col} = {got!r}, row has {want!r}")

for row in bad_rows[:1]:  # a failed run fails again on replay (exit 1), with the same status
    p = run(["simulate", "--replay", f"{d1}:{row['index']}", "--json", "--no-files"], code=1)
    if row["status"] not in p.stderr:
        fail.append(f"replay {row['index']}: stderr lacks status {row['status']}: {p.stderr.strip()}")
run(["sweep", "--n", "0", "--out", os.path.join(tmp, "bad")], code=2)
run(["sweep", "--n", "4", "--shard", "3/3", "--out", os.path.join(tmp, "bad")], code=2)
run(["sweep", "--n", "4", "--sampler", "halton", "--out", os.path.join(tmp, "bad")], code=2)
run(["merge", "--out", os.path.join(tmp, "bad"), shards[0]], code=2)  # incomplete
# A shard given twice (an overlap) is refused by the merge plan, naming merge.shards, before the
# output directory is made (a refusal while streaming would come after it).
p = run(["merge", "--out", os.path.join(tmp, "overlap")] + shards + [shards[1]], code=2)
if "merge.shards" not in p.stderr or "overlap" not in p.stderr:
    fail.append(f"merge of overlapping shards: stderr does not name merge.shards and the overlap: {p.stderr.strip()}")
if os.path.exists(os.path.join(tmp, "overlap")):
    fail.append("merge of overlapping shards made its output directory before refusing")
# A shard without a manifest (no digests to catch an edit) whose sweep.json holds a field of
# another type is refused naming the field (exit 2, not an internal error), before --out is made.
edited = os.path.join(tmp, "edited_shard")
shutil.copytree(shards[0], edited)
os.remove(os.path.join(edited, "manifest.json"))
with open(os.path.join(edited, "sweep.json")) as f:
    sj = json.load(f)
sj["shard"]["count"] = "3"
with open(os.path.join(edited, "sweep.json"), "w") as f:
    json.dump(sj, f, indent=2)
p = run(["merge", "--out", os.path.join(tmp, "edited_merge"), edited] + shards[1:], code=2)
if "sweep.json/shard/count" not in p.stderr or "internal error" in p.stderr:
    fail.append(f"merge of a shard with a malformed sweep.json: stderr does not name the field: {p.stderr.strip()}")
if os.path.exists(os.path.join(tmp, "edited_merge")):
    fail.append("merge of a shard with a malformed sweep.json made its output directory before refusing")

# A directory whose name needs quoting (a quote, a backslash, a space): sweep, falsify and certify
# complete, and every command they print names the directory as one shell word: the shell splits
# the command into the argv it stands for, and a printed replay runs as printed.
def strings(j):
    if isinstance(j, str):
        yield j
    elif isinstance(j, dict):
        for v in j.values():
            yield from strings(v)
    elif isinstance(j, list):
        for v in j:
            yield from strings(v)


def check_commands(label, stdout, directory):
    try:
        commands = [x for x in strings(json.loads(stdout)) if x.startswith("ftaudit ")]
    except json.JSONDecodeError:
        fail.append(f"{label}: stdout is not JSON: {stdout[:200]}")
        return
    replays = [c for c in commands if c.startswith("ftaudit simulate --replay ")]
    if not replays:
        fail.append(f"{label}: no replay command in its output")
    for c in commands:
        try:
            argv = shlex.split(c)
        except ValueError as e:
            fail.append(f"{label}: the shell cannot read the printed command `{c}`: {e}")
            continue
        for flag in ("--replay", "--resume"):
            if flag in argv and not argv[argv.index(flag) + 1].startswith(directory):
                fail.append(f"{label}: `{c}` does not name {directory!r} as one word after {flag}")
    if replays:
        cmd = shlex.quote(exe) + replays[0][len("ftaudit"):] + " --json --no-files"
        p = subprocess.run(["bash", "-c", cmd], capture_output=True, text=True)
        if p.returncode not in (0, 1) or not p.stdout.strip().startswith("{"):
            fail.append(f"{label}: the printed replay `{replays[0]}` does not run: exit {p.returncode}: {p.stderr.strip()}")


odd = os.path.join(tmp, 'q"x \\s')
check_commands("sweep", run(["sweep", "--n", "2", "--set", "sim.t_end=0.2", "--out", odd, "--json"]).stdout, odd)
odd_f = os.path.join(tmp, "f'q\"x \\s")
check_commands("falsify", run(["falsify", "--budget", "3", "--set", "sim.t_end=0.2", "--out", odd_f, "--json"]).stdout,
               odd_f)
check_commands("certify", run(["certify", "--replay", odd + ":0", "--t-end", "0.01", "--json"]).stdout, odd)

# 5. a sweep of the paper's design lists no departure; one under control.sig_eps lists it in its
#    model (summary.json) and on its text output.
if "departures" in summary.get("model", {}):
    fail.append("the paper's design lists a departure in the sweep's model")
dr = os.path.join(tmp, "regularised")
reg = ["sweep", "--example", "chain", "--set", "plant.n=3", "--set", "control.sig_eps=0.01", "--n", "4", "--seed", "1",
       "--set", "sim.t_end=0.3", "--out", dr]
text = run(reg).stdout
with open(os.path.join(dr, "summary.json")) as f:
    model = json.load(f).get("model", {})
if not [d for d in model.get("departures", []) if d.startswith("control.sig_eps = 0.01: ")]:
    fail.append(f"the regularised sweep's model lists no departure: {model}")
if "departure from the paper: control.sig_eps = 0.01" not in text:
    fail.append("the regularised sweep's text output names no departure")
# 6. the text output of a sweep of order 3 gives the worst margin of every error, e3 included.
if not re.search(r"worst margins e1 \S+, e2 \S+, e3 \S+\n", text):
    fail.append(f"the order-3 sweep's text output does not give the worst margin of e1, e2 and e3: {text[:300]!r}")

shutil.rmtree(tmp)
for f in fail:
    print("FAIL:", f)
print("cli_test:", "FAILED" if fail else "passed")
sys.exit(1 if fail else 0)
