#!/usr/bin/env python3
"""Interrupted and killed sweeps resume to the same bytes.

A 20 000-sample sweep is started and stopped at random points (random delays, seeded):
>= KILLS times with SIGINT or SIGTERM and >= KILLS times with SIGKILL, in turn, then
continued with `ftaudit sweep --resume DIR` (which may be stopped again) until it completes.
A sweep that completes before enough stops landed is checked against the reference too and
started again from nothing, so the count does not depend on the machine's speed.
Asserts:
  - every run stopped by SIGINT/SIGTERM exits 128 + signal and leaves manifest.json with
    status interrupted, its rows in samples.partial.csv (a prefix of the slice, matching the
    manifest digest);
  - every run killed by SIGKILL leaves manifest.json with status running (interrupted if it
    was killed before it took the directory) and a
    samples.partial.csv whose complete lines are a prefix of the slice's indices (a torn
    last line at most), from which --resume continues;
  - the completed directory's samples.csv, summary.json, sweep.json, scenario.toml are
    byte-identical to an uninterrupted run, and samples.partial.csv is gone;
  - mutated twin: a partial file edited after the stop is refused (exit 2, naming it);
  - --resume of a complete run, and --resume with other sweep options, are refused (exit 2).
Usage: resume_test.py path/to/ftaudit [KILLS]
"""
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

exe = sys.argv[1]
kills_wanted = int(sys.argv[2]) if len(sys.argv) > 2 else 20
tmp = tempfile.mkdtemp(prefix="ftaudit_resume_")
fail = []
SWEEP = ["sweep", "--n", "20000", "--seed", "5", "--sampler", "sobol", "--set", "sim.t_end=1", "--threads", "2"]
FILES = ("samples.csv", "summary.json", "sweep.json", "scenario.toml")
rng = random.Random(19)


def read(p):
    with open(p, "rb") as f:
        return f.read()


def manifest(d):
    p = os.path.join(d, "manifest.json")
    return json.loads(read(p)) if os.path.exists(p) else None


ref = os.path.join(tmp, "ref")
subprocess.run([exe] + SWEEP + ["--out", ref], check=True, capture_output=True)

d = os.path.join(tmp, "killed")
kills = sigkills = attempts = restarts = 0
done = False
SIGNALS = [signal.SIGINT, signal.SIGKILL, signal.SIGTERM, signal.SIGKILL]
part = os.path.join(d, "samples.partial.csv")


def prefix_rows(text):
    """Indices of the complete lines of a partial file (None if they are not 0, 1, ...)."""
    lines = text.split("\n")[1:-1]  # the header, then complete lines; the last piece is torn
    idx = [int(r.split(",", 1)[0]) for r in lines]
    return len(idx) if idx == list(range(len(idx))) else None


while not done and attempts < 300:
    attempts += 1
    m = manifest(d)
    resumable = m is not None and m.get("status") in ("interrupted", "running") and "sweep.json" in m.get("files", {})
    if m is not None and m.get("status") not in ("interrupted", "running"):
        fail.append(f"attempt {attempts}: manifest status {m.get('status')!r} before a restart")
        break
    cmd = [exe, "sweep", "--resume", d, "--threads", "2"] if resumable else [exe] + SWEEP + ["--out", d]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    sig = SIGNALS[attempts % len(SIGNALS)]
    want_more = (sigkills if sig == signal.SIGKILL else kills) < kills_wanted
    time.sleep(rng.uniform(0.02, 0.25) if want_more else 0)
    if want_more and p.poll() is None:
        p.send_signal(sig)
        if sig == signal.SIGKILL:
            sigkills += 1
        else:
            kills += 1
    err = p.communicate()[1]
    rc = p.returncode
    m = manifest(d)
    if rc != 0 and m is not None and m.get("status") == "complete" and rc in (-signal.SIGKILL, -sig, 128 + sig):
        rc = 0  # the stop landed after the run had finished its files: a completed run
    if rc == 0:
        if kills < kills_wanted or sigkills < kills_wanted:
            # the sweep outran the stops (a fast or idle machine): compare this run too, then start over
            for f in FILES:
                if read(os.path.join(d, f)) != read(os.path.join(ref, f)):
                    fail.append(f"attempt {attempts}: {f} of a completed, resumed run differs from the uninterrupted run")
            shutil.rmtree(d)
            restarts += 1
            continue
        done = True
        break
    m = manifest(d)
    if rc == -signal.SIGKILL:
        if m is not None and m.get("status") not in ("running", "interrupted"):  # interrupted: killed early
            fail.append(f"attempt {attempts}: a killed run left manifest status {m.get('status')!r}")
            break
        if os.path.exists(part) and prefix_rows(read(part).decode()) is None:
            fail.append(f"attempt {attempts}: the killed run's samples.partial.csv is not a prefix of the indices")
        continue
    if rc == -sig:  # killed before main() installed the handlers: nothing may have changed
        continue
    if rc != 128 + sig:
        fail.append(f"attempt {attempts}: exit {rc} after signal {int(sig)}: {err.strip()[:300]}")
        break
    if m is None or m.get("status") != "interrupted":
        fail.append(f"attempt {attempts}: stopped run left manifest {m and m.get('status')!r}")
        break
    if hashlib.sha256(read(part)).hexdigest() != m["files"].get("samples.partial.csv"):
        fail.append(f"attempt {attempts}: samples.partial.csv does not match its digest")
    text = read(part).decode()
    rows = prefix_rows(text)
    if rows is None or not text.endswith("\n"):
        fail.append(f"attempt {attempts}: samples.partial.csv is not a prefix of the indices")
    elif m["resume"]["rows_done"] != rows:
        fail.append(f"attempt {attempts}: manifest says {m['resume']['rows_done']} rows, file has {rows}")
if kills < kills_wanted or sigkills < kills_wanted:
    fail.append(f"only {kills} SIGINT/SIGTERM and {sigkills} SIGKILL landed (wanted {kills_wanted} each)")
if not done:
    fail.append(f"not complete after {attempts} attempts")
else:
    for f in FILES:
        if read(os.path.join(d, f)) != read(os.path.join(ref, f)):
            fail.append(f"{f} after {kills} + {sigkills} stops and resumes differs from the uninterrupted run")
    if os.path.exists(os.path.join(d, "samples.partial.csv")):
        fail.append("samples.partial.csv left after completion")
    if (manifest(d) or {}).get("status") != "complete":
        fail.append("the resumed run's manifest is not complete")
    run = json.loads(read(os.path.join(d, "run.json")))
    if run.get("evaluated", -1) + run.get("resumed_rows", -1) != run.get("samples") or run.get("resumed_rows", 0) <= 0:
        fail.append(f"run.json of the resumed run: samples {run.get('samples')} != evaluated {run.get('evaluated')} "
                    f"+ resumed_rows {run.get('resumed_rows')} (or nothing was resumed)")

# refusals
p = subprocess.run([exe, "sweep", "--resume", d], capture_output=True, text=True)
if p.returncode != 2 or "status is complete" not in p.stderr:
    fail.append(f"--resume of a complete run: exit {p.returncode}: {p.stderr.strip()}")
p = subprocess.run([exe, "sweep", "--resume", d, "--seed", "3"], capture_output=True, text=True)
if p.returncode != 2 or "--seed" not in p.stderr:
    fail.append(f"--resume with --seed: exit {p.returncode}: {p.stderr.strip()}")
# mutated twin: an edited partial file is refused
e = os.path.join(tmp, "edited")
p = subprocess.Popen([exe] + SWEEP + ["--out", e], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
time.sleep(0.4)
p.send_signal(signal.SIGINT)
p.wait()
if (manifest(e) or {}).get("status") == "interrupted":
    with open(os.path.join(e, "samples.partial.csv"), "a") as f:
        f.write("\n")
    p = subprocess.run([exe, "sweep", "--resume", e], capture_output=True, text=True)
    if p.returncode != 2 or "samples.partial.csv" not in p.stderr:
        fail.append(f"--resume of an edited partial file: exit {p.returncode}: {p.stderr.strip()}")
else:
    fail.append("the twin's sweep was not interrupted")

shutil.rmtree(tmp)
for f in fail:
    print("FAIL:", f)
print(f"resume_test: {kills} SIGINT/SIGTERM, {sigkills} SIGKILL, {attempts} runs, {restarts} restarts:", "FAILED" if fail else "passed")
sys.exit(1 if fail else 0)
