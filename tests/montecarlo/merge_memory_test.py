#!/usr/bin/env python3
"""`ftaudit merge` streams: its peak memory does not grow with the shards' rows.

Three shard directories of a real 3-sample sweep (`sweep --n 3 --shard i/3`) are blown up to
ROWS rows in all (each shard's one row repeated with the shard's indices; sweep.json's n and
shard bounds edited to match; the manifests removed, which merge accepts as directories of
older versions), about 300 bytes a row. Asserts: merge exits 0, the merged samples.csv has
every row and equals the concatenation of the shards' rows, summary.json counts ROWS
samples, and the merge's peak resident set (ru_maxrss of the child) stays below LIMIT_MIB,
a fraction of the shards' size on disk.
The mutated twin (--twin) applies the same peak-memory check to a process that reads every
shard into memory, so the check must fail there (CTest WILL_FAIL).
Usage: merge_memory_test.py path/to/ftaudit [--twin]
"""
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile

exe = sys.argv[1]
twin = "--twin" in sys.argv
ROWS = 300_000
LIMIT_MIB = 64
tmp = tempfile.mkdtemp(prefix="ftaudit_merge_mem_")
fail = []
try:
    shards = []
    per = ROWS // 3
    for i in range(3):
        d = os.path.join(tmp, f"s{i}")
        subprocess.run([exe, "sweep", "--n", "3", "--shard", f"{i}/3", "--seed", "5", "--threads", "1",
                        "--set", "sim.t_end=0.05", "--out", d], check=True, stdout=subprocess.DEVNULL)
        os.remove(os.path.join(d, "manifest.json"))
        with open(os.path.join(d, "sweep.json")) as f:
            sw = json.load(f)
        sw["n"] = ROWS
        sw["shard"]["begin"], sw["shard"]["end"] = i * per, (i + 1) * per
        with open(os.path.join(d, "sweep.json"), "w") as f:
            f.write(json.dumps(sw, indent=2) + "\n")
        with open(os.path.join(d, "samples.csv")) as f:
            header, row = f.readline(), f.readline()
        rest = row[row.index(","):]
        with open(os.path.join(d, "samples.csv"), "w") as f:
            f.write(header)
            f.writelines(f"{k}{rest}" for k in range(i * per, (i + 1) * per))
        shards.append(d)
    size_mib = sum(os.path.getsize(os.path.join(d, "samples.csv")) for d in shards) / 2**20
    out = os.path.join(tmp, "merged")
    if twin:  # the same check on a process that holds every row
        cmd = [sys.executable, "-c", "import sys; d=[open(p).read() for p in sys.argv[1:]]; print(sum(map(len, d)))"]
        cmd += [os.path.join(d, "samples.csv") for d in shards]
    else:
        cmd = [exe, "merge", *shards, "--out", out]
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    peak_mib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    print(f"shards {size_mib:.0f} MiB on disk, {ROWS} rows; peak RSS of the merge {peak_mib:.1f} MiB (limit {LIMIT_MIB})")
    if p.returncode != 0:
        fail.append(f"exit {p.returncode}: {p.stderr[-500:]}")
    if peak_mib >= LIMIT_MIB:
        fail.append(f"peak RSS {peak_mib:.1f} MiB >= {LIMIT_MIB} MiB: memory grows with the rows")
    if not twin and p.returncode == 0:
        with open(os.path.join(out, "samples.csv")) as f:
            merged = f.read()
        expect = ""
        for d in shards:
            with open(os.path.join(d, "samples.csv")) as f:
                text = f.read()
            expect += text if not expect else text[text.index("\n") + 1:]
        if merged != expect:
            fail.append("merged samples.csv differs from the shards' rows in index order")
        with open(os.path.join(out, "summary.json")) as f:
            if json.load(f)["samples"] != ROWS:
                fail.append("summary.json does not count every row")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
for f in fail:
    print("FAIL:", f)
sys.exit(1 if fail else 0)
