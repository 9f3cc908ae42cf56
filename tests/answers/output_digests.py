#!/usr/bin/env python3
"""Digests of ftaudit's outputs that a refactoring must leave unchanged.

Pinned outputs (tests/answers/output_digests.json):
  - `simulate --json` for 2 examples x 3 monitors x 3 triggers (18 summaries), with the
    fields that describe the run rather than its result removed (wall_s, provenance, files),
    plus the trajectory.csv and events.csv of each run, byte for byte;
  - a 1 000-sample sweep (seed 7, two threads): samples.csv byte for byte and summary.json
    without its provenance.
JSON is compared by value: parsed, the listed keys dropped, and dumped with sorted keys
(Python prints every double so that it reads back to the same bits).

  output_digests.py --ftaudit build/ftaudit --check     compare (exit 1 on any difference)
  output_digests.py --ftaudit build/ftaudit --write     re-pin (a deliberate output change)
  output_digests.py ... --check --perturb               the mutated twin: changes one run's
                                                        rtol, so --check must fail
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DIGESTS = os.path.join(HERE, "output_digests.json")
EXAMPLES = ["numerical", "robot-arm"]
MONITORS = ["continuous", "sampled", "fixed-step"]
TRIGGERS = ["aetm", "fixed", "ttm"]
RUN_FIELDS = {"wall_s", "provenance", "files"}


def canon(obj):
    return json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()


def sha(data):
    return hashlib.sha256(data).hexdigest()


def file_sha(path):
    with open(path, "rb") as f:
        return sha(f.read())


def digests(ftaudit, tmp, perturb):
    out = {}
    for ex in EXAMPLES:
        for mon in MONITORS:
            for tr in TRIGGERS:
                name = f"simulate/{ex}/{mon}/{tr}"
                d = os.path.join(tmp, ex, mon, tr)
                cmd = [ftaudit, "simulate", "--example", ex, "--monitor", mon, "--trigger", tr,
                       "--json", "--out", d]
                if perturb and (ex, mon, tr) == ("numerical", "sampled", "aetm"):
                    cmd += ["--set", "sim.rtol=1.0000001e-8"]
                res = subprocess.run(cmd, check=True, capture_output=True, text=True)
                summary = {k: v for k, v in json.loads(res.stdout).items() if k not in RUN_FIELDS}
                out[name + "/summary"] = sha(canon(summary))
                out[name + "/trajectory.csv"] = file_sha(os.path.join(d, "trajectory.csv"))
                out[name + "/events.csv"] = file_sha(os.path.join(d, "events.csv"))
    sw = os.path.join(tmp, "sweep")
    subprocess.run([ftaudit, "sweep", "--n", "1000", "--seed", "7", "--threads", "2", "--out", sw],
                   check=True, capture_output=True)
    out["sweep/samples.csv"] = file_sha(os.path.join(sw, "samples.csv"))
    with open(os.path.join(sw, "summary.json")) as f:
        summ = {k: v for k, v in json.load(f).items() if k != "provenance"}
    out["sweep/summary.json"] = sha(canon(summ))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ftaudit", required=True)
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--write", action="store_true")
    ap.add_argument("--perturb", action="store_true")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        got = digests(os.path.abspath(a.ftaudit), tmp, a.perturb)
    if a.write:
        with open(DIGESTS, "w") as f:
            json.dump(got, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"output_digests: wrote {len(got)} digests to {DIGESTS}")
        return 0
    with open(DIGESTS) as f:
        want = json.load(f)
    bad = sorted(k for k in set(want) | set(got) if want.get(k) != got.get(k))
    for k in bad:
        print(f"output_digests: {k}: pinned {want.get(k)} got {got.get(k)}")
    if bad:
        print(f"output_digests: {len(bad)} of {len(want)} outputs differ")
        return 1
    print(f"output_digests: all {len(want)} outputs identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
