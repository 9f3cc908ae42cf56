#!/usr/bin/env python3
"""Output directories that cannot mix runs, and bad input refused before any work.

Each case reproduces a defect of the issue (numbers in brackets) and asserts the fix:
  - two sweeps with different seeds on one --out at once: one is refused (exit 2, naming the
    lock holder's pid or the other run), the other's files match its manifest and its seed [1];
  - a held lock is refused naming the holder's pid; a killed holder's lock is free again [1];
  - simulate --out SWEEPDIR refused; merge --out into an existing sweep refused without
    --force and done with --force; a rerun without --baseline drops the old baseline/ [7];
  - --replay and merge refuse a file changed after the run, naming it (mutated twin of the
    digest check: the unchanged file replays) [7];
  - --range e1 outside the barrier, --t-bound/--t1-bound -1, 0, nan, inf, --scenario DIR and --config DIR,
    falsify --scenario DIR, --seed -1 and 99999999999999999999999, --n -5 shown as typed,
    simulate --out /proc/x and --out FILE (exit 2, no work), no empty --out left behind,
    unknown keys with a suggestion, 1e-400 and hex refused as typed, 10 MB values truncated,
    unknown subcommands named, bounds intervals reported as typed [2, 3, 4, 5, 6, 10, 12];
  - a run stopped by the Zeno guard reports no saving and no constraint verdict [11].
Usage: outdir_test.py path/to/ftaudit
"""
import fcntl
import json
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile

exe = os.path.abspath(sys.argv[1])
tmp = tempfile.mkdtemp(prefix="ftaudit_outdir_")
fail = []
FAST = ["--threads", "1", "--set", "sim.t_end=0.3", "--sampler", "lhs"]


def run(args, code=0, what=None):
    p = subprocess.run([exe] + args, capture_output=True, text=True)
    if code is not None and p.returncode != code:
        fail.append(f"{what or ' '.join(args)[:200]}: exit {p.returncode} (expected {code}): {p.stderr.strip()[:400]}")
    return p


def expect_in(text, needle, what):
    if needle not in text:
        fail.append(f"{what}: {needle!r} not in {text.strip()[:400]!r}")


def path(*p):
    return os.path.join(tmp, *p)


def manifest(d):
    try:
        with open(os.path.join(d, "manifest.json")) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail.append(f"{d}: no readable manifest.json ({e})")
        return {}


def check_manifest(d, what):
    m = manifest(d)
    if m.get("status") != "complete":
        fail.append(f"{what}: manifest status {m.get('status')}")
    for rel, sha in m.get("files", {}).items() if m else []:
        with open(os.path.join(d, rel), "rb") as f:
            if hashlib.sha256(f.read()).hexdigest() != sha:
                fail.append(f"{what}: {rel} does not match its manifest digest")
    return m


# [1] concurrent writers: both start at once on one --out.
d = path("concurrent")
procs = [subprocess.Popen([exe, "sweep", "--n", "200", "--seed", str(s), "--out", d] + FAST,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for s in (11, 12)]
res = [(p.wait(), p.stderr.read()) for p in procs]
codes = sorted(c for c, _ in res)
if codes != [0, 2]:
    fail.append(f"concurrent sweeps: exit codes {codes}, expected one 0 and one 2: {res}")
else:
    winner = 11 if res[0][0] == 0 else 12
    loser_err = res[1][1] if res[0][0] == 0 else res[0][1]
    if "locked by pid" not in loser_err and "holds a sweep" not in loser_err:
        fail.append(f"concurrent sweeps: the refusal names neither the holder nor the other run: {loser_err}")
    m = check_manifest(d, "concurrent sweeps")
    with open(os.path.join(d, "summary.json")) as f:
        if json.load(f).get("seed") != winner:
            fail.append("concurrent sweeps: summary.json is not the winner's")
    with open(os.path.join(d, "sweep.json")) as f:
        if json.load(f).get("seed") != winner or m.get("seed") != winner:
            fail.append("concurrent sweeps: sweep.json / manifest is not the winner's")
    leftovers = [f for f in os.listdir(d) if ".tmp" in f]
    if leftovers:
        fail.append(f"concurrent sweeps: temporaries left: {leftovers}")

# [1] a held lock is refused naming the holder; once released, the directory is free.
d = path("locked")
os.makedirs(d)
with open(os.path.join(d, ".ftaudit.lock"), "w") as lk:
    fcntl.flock(lk, fcntl.LOCK_EX | fcntl.LOCK_NB)
    lk.write(f"{os.getpid()}\n")
    lk.flush()
    p = run(["sweep", "--n", "8", "--out", d] + FAST, code=2, what="sweep on a locked --out")
    expect_in(p.stderr, f"locked by pid {os.getpid()}", "sweep on a locked --out")
    if os.path.exists(os.path.join(d, "samples.csv")):
        fail.append("sweep on a locked --out wrote samples.csv")
run(["sweep", "--n", "8", "--out", d] + FAST, what="sweep once the lock is released")

# [7] simulate into a sweep directory; merge into an existing sweep; --force.
sw = path("sweep")
run(["sweep", "--n", "12", "--seed", "3", "--out", sw] + FAST)
before = open(os.path.join(sw, "scenario.toml"), "rb").read()
p = run(["simulate", "--set", "sim.t_end=0.3", "--out", sw], code=2, what="simulate --out SWEEPDIR")
expect_in(p.stderr, "holds a sweep", "simulate --out SWEEPDIR")
if open(os.path.join(sw, "scenario.toml"), "rb").read() != before:
    fail.append("simulate --out SWEEPDIR changed the sweep's scenario.toml")
shards = []
for k in range(2):
    sd = path(f"shard{k}")
    run(["sweep", "--n", "12", "--seed", "3", "--shard", f"{k}/2", "--out", sd] + FAST)
    shards.append(sd)
p = run(["merge", "--out", sw] + shards, code=2, what="merge --out into an existing sweep")
expect_in(p.stderr, "--force", "merge --out into an existing sweep")
if not os.path.exists(os.path.join(sw, "run.json")):
    fail.append("refused merge touched the sweep")
run(["merge", "--force", "--out", sw] + shards, what="merge --force into an existing sweep")
if os.path.exists(os.path.join(sw, "run.json")):
    fail.append("merge --force left the old sweep's run.json beside the merged rows")
if manifest(sw).get("kind") != "merge":
    fail.append("merge --force: manifest kind is not merge")
check_manifest(sw, "merge --force")
run(["merge", "--out", sw] + shards, what="the same merge again into its own output")
# a shard merged into itself is refused (it would overwrite its own input)
run(["merge", "--out", shards[0]] + shards, code=2, what="merge --out a shard")
# files without a manifest are not silently overwritten
od = path("other")
os.makedirs(od)
open(os.path.join(od, "notes.txt"), "w").write("mine\n")
run(["simulate", "--set", "sim.t_end=0.3", "--out", od], code=2, what="simulate --out a directory of other files")
# --force never clears the working directory (twin: a named directory is cleared)
cw = path("cwd")
os.makedirs(cw)
open(os.path.join(cw, "keep.txt"), "w").write("x\n")
p = subprocess.run([exe, "sweep", "--n", "4", "--force", "--out", "."] + FAST, cwd=cw, capture_output=True, text=True)
if p.returncode != 2 or not os.path.exists(os.path.join(cw, "keep.txt")):
    fail.append(f"sweep --force --out . cleared the working directory (exit {p.returncode})")
run(["sweep", "--n", "4", "--force", "--out", cw] + FAST, what="sweep --force into a named directory")
if os.path.exists(os.path.join(cw, "keep.txt")):
    fail.append("--force did not clear a named directory of other files")
# [7] a rerun without --baseline drops the old baseline/
bd = path("baseline")
run(["sweep", "--n", "6", "--baseline", "--out", bd] + FAST)
if not os.path.isdir(os.path.join(bd, "baseline")):
    fail.append("--baseline wrote no baseline/")
run(["sweep", "--n", "6", "--out", bd] + FAST, what="rerun without --baseline")
if os.path.exists(os.path.join(bd, "baseline")):
    fail.append("a rerun without --baseline kept the old baseline/")

# [7] replay and merge verify digests (twin: unchanged files pass).
run(["simulate", "--replay", f"{shards[0]}:2", "--no-files", "--json"], code=None)
with open(os.path.join(shards[1], "samples.csv"), "a") as f:
    f.write("\n")
p = run(["simulate", "--replay", f"{shards[1]}:8", "--no-files"], code=2, what="replay of an edited samples.csv")
expect_in(p.stderr, "samples.csv", "replay of an edited samples.csv")
p = run(["merge", "--out", path("m2")] + shards, code=2, what="merge of an edited shard")
expect_in(p.stderr, os.path.join(shards[1], "samples.csv"), "merge of an edited shard")
if os.path.exists(path("m2", "samples.csv")):
    fail.append("merge of an edited shard wrote samples.csv")
p = run(["simulate", "--replay", f"{shards[0]}:2", "--no-files"], code=None)
if p.returncode == 2:
    fail.append(f"replay of an unchanged shard refused: {p.stderr.strip()}")
# merge refusal names the differing field
s3 = path("shard_seed4")
run(["sweep", "--n", "12", "--seed", "4", "--shard", "1/2", "--out", s3] + FAST)
p = run(["merge", "--out", path("m3"), shards[0], s3], code=2, what="merge of different seeds")
expect_in(p.stderr, "sweep.json/seed", "merge of different seeds")

# [2] [3] [4] [5] [6] [10] [12] bad input: exit 2, message, nothing created.
big = "9" * 100000  # one argument: at most 128 KiB on Linux
cfg = path("big.toml")
with open(cfg, "w") as f:
    f.write('[sim]\nmonitor = "' + "x" * (10 * 1024 * 1024) + '"\n')  # a 10 MB value
BAD = [
    (["sweep", "--range", "e1=-2:2"], "(-0.9, 0.9)"),
    (["sweep", "--range", "e2=-100:100"], "(-6, 6)"),
    (["sweep", "--t-bound", "-1"], "t-bound = -1"),
    (["sweep", "--t-bound", "0"], "t-bound = 0"),
    (["sweep", "--t-bound", "nan"], "t-bound = nan"),
    (["sweep", "--t-bound", "inf"], "t-bound = inf"),
    (["sweep", "--observer", "--t1-bound", "-1"], "t1-bound = -1"),
    (["sweep", "--scenario", tmp], "not a directory"),
    (["falsify", "--scenario", tmp], "not a directory"),
    (["sweep", "--seed", "-1"], "seed = -1 "),
    (["sweep", "--seed", "99999999999999999999999"], "seed = 99999999999999999999999 "),
    (["sweep", "--n", "-5"], "n = -5 "),
    (["sweep", "--n", "0x10"], "n = 0x10 "),
    (["sweep", "--threads", "-1"], "threads = -1"),
    (["falsify", "--budget", "0"], "budget = 0 "),
    (["sweep", "--set", "kd=[14,16]"], "did you mean observer.kd?"),
    (["sweep", "--set", "control.k11=1e-400"], "control.k11 = 1e-400 "),
    (["sweep", "--set", "observer.kd=0x10"], "observer.kd = 0x10 "),
    (["sweep", "--set", "observer.kd=" + big], "characters)"),
    (["sweep", "--scenario", cfg], "characters)"),
    (["sweep", "--observer", "--observer-min", "0", "--observer-max", "0"], "= 0:0 "),
]
for args, needle in BAD:
    out = path("bad_" + str(BAD.index((args, needle))))
    p = run(args + ["--out", out], code=2, what=" ".join(args)[:120])
    expect_in(p.stderr, needle, " ".join(args)[:120])
    if len(p.stderr) > 5000:
        fail.append(f"{' '.join(args)[:80]}: {len(p.stderr)} characters on stderr")
    if os.path.exists(out):
        fail.append(f"{' '.join(args)[:80]}: left {out} behind")
for opt in ("--scenario", "--config"):  # one option, two names; the refusal names the option
    p = run(["simulate", opt, tmp, "--out", path("bad_cfg")], code=2)
    expect_in(p.stderr, "invalid --scenario = " + tmp + " (allowed: a readable TOML file, not a directory",
              f"simulate {opt} DIR")
for target in ("/proc/x", cfg):
    p = run(["simulate", "--out", target], code=2, what=f"simulate --out {target}")
    expect_in(p.stderr, "invalid out", f"simulate --out {target}")
p = run(["bounds", "--set", "observer.kd=[-1,1]"], code=2, what="bounds kd=[-1,1]")
expect_in(p.stderr, "observer.kd = [-1,1] ", "bounds kd=[-1,1] (the interval as typed, not its midpoint 0)")
p = run(["frobnicate"], code=2)
expect_in(p.stderr, "subcommand = frobnicate", "ftaudit frobnicate")

# [11] a run stopped by the Zeno guard at t = 0 reports no success figures.
zeno = ["simulate", "--no-files", "--json", "--monitor", "continuous", "--trigger", "fixed", "--set", "trigger.h=0",
        "--set", "trigger.rho=0", "--set", "trigger.allow_zero_threshold=true", "--set", "sim.t_end=1"]
p = run(zeno, code=1, what="Zeno twin")
try:
    j = json.loads(p.stdout)
    if j.get("status") == "ok":
        fail.append("Zeno twin ended ok; the case does not reproduce")
    if j.get("saving_percent") is not None:
        fail.append(f"failed run reports saving_percent {j.get('saving_percent')}")
    if j.get("constraints_ok") is True:
        fail.append("failed run reports constraints_ok: true")
except json.JSONDecodeError:
    fail.append(f"Zeno twin printed no JSON: {p.stdout[:200]}")
p = run([a for a in zeno if a != "--json"], code=1, what="Zeno twin, human output")
if "saving" in p.stdout and "no saving" not in p.stdout:
    fail.append(f"failed run prints a saving: {p.stdout.strip()}")

shutil.rmtree(tmp)
for f in fail:
    print("FAIL:", f)
print("outdir_test:", "FAILED" if fail else "passed")
sys.exit(1 if fail else 0)
