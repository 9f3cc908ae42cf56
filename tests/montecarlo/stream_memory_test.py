#!/usr/bin/env python3
"""A sweep of 10^8 samples under a 2 GiB address-space limit streams its rows in bounded memory.

`ftaudit sweep --n 100000000 --set sim.t_end=0.05` runs under `ulimit -v` 2 GiB (RLIMIT_AS).
Asserts: it does not die at start (no std::bad_alloc), rows appear in samples.partial.csv
and keep growing, and its resident set size (VmRSS from /proc/PID/status, read twice a few
seconds apart) stays small and does not grow with the rows written; then SIGTERM stops it
with exit 143 and manifest status interrupted.
The mutated twin (--twin) applies the same RSS check to a process that keeps every row in
memory, so the check must fail there (CTest WILL_FAIL).
Usage: stream_memory_test.py path/to/ftaudit [--twin]
"""
import json
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

exe = sys.argv[1]
twin = "--twin" in sys.argv
LIMIT = 2 << 30
tmp = tempfile.mkdtemp(prefix="ftaudit_stream_")
out = os.path.join(tmp, "big")
fail = []


def limit():
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT, LIMIT))


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return -1


def rows(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n") - 1
    except FileNotFoundError:
        return -1


if twin:  # keeps 20 MB more per second in memory, like rows collected in a vector
    cmd = [sys.executable, "-c",
           "import time,os\nkeep=[]\nos.makedirs(%r)\nf=open(%r,'w')\nf.write('h\\n')\n"
           "while True:\n keep.append(bytearray(2<<20)); f.write('r\\n'); f.flush(); time.sleep(0.1)"
           % (out, os.path.join(out, "samples.partial.csv"))]
else:
    cmd = [exe, "sweep", "--n", "100000000", "--set", "sim.t_end=0.05", "--threads", "2", "--out", out]
p = subprocess.Popen(cmd, preexec_fn=limit, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
part = os.path.join(out, "samples.partial.csv")
t0 = time.time()
while rows(part) < 100 and p.poll() is None and time.time() - t0 < 30:
    time.sleep(0.1)
if p.poll() is not None:
    fail.append(f"exited {p.returncode} before streaming rows: {p.stderr.read().strip()[:300]}")
else:
    time.sleep(1.0)
    r1, m1 = rows(part), rss_kb(p.pid)
    time.sleep(4.0)
    r2, m2 = rows(part), rss_kb(p.pid)
    print(f"rows {r1} -> {r2}, VmRSS {m1} kB -> {m2} kB")
    if not r2 > r1:
        fail.append(f"rows did not grow: {r1} -> {r2}")
    if m2 > 200 * 1024:
        fail.append(f"VmRSS {m2} kB > 200 MB")
    if m2 - m1 > 16 * 1024:
        fail.append(f"VmRSS grew by {m2 - m1} kB while {r2 - r1} rows were written")
    p.send_signal(signal.SIGTERM)
    err = p.communicate(timeout=60)[1]
    if not twin:
        if p.returncode != 128 + signal.SIGTERM:
            fail.append(f"SIGTERM: exit {p.returncode}: {err.strip()[:300]}")
        with open(os.path.join(out, "manifest.json")) as f:
            m = json.load(f)
        if m.get("status") != "interrupted" or m["resume"]["rows_done"] < r2:
            fail.append(f"manifest after SIGTERM: {m.get('status')} {m.get('resume')}")
if p.poll() is None:
    p.kill()
    p.wait()
shutil.rmtree(tmp)
for f in fail:
    print("FAIL:", f)
print("stream_memory_test" + (" (twin)" if twin else "") + ":", "FAILED" if fail else "passed")
sys.exit(1 if fail else 0)
