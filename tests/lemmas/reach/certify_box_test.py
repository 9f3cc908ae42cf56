#!/usr/bin/env python3
"""`ftaudit certify --box` end to end (CTest certify_box_cli): the leaves of a small box around
the paper's initial state tile it, their volume fractions sum to 1, the boxes CSV is written,
--box-around HW certifies the box around the paper's state (safe; HW out of range exits 2), and
scripts/certify_box_figure.py draws the (e1(0), e2(0)) plane from it (when gnuplot is there);
the figure script refuses a CSV that is not a boxes CSV (exit 2 naming it).

usage: certify_box_test.py FTAUDIT SOURCE_DIR
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_checks import Checks  # noqa: E402

EXE, SRC = sys.argv[1], sys.argv[2]
_checks = Checks(EXE)
check, ftaudit = _checks.check, _checks.ftaudit
FIG = os.path.join(SRC, "scripts", "certify_box_figure.py")



with tempfile.TemporaryDirectory() as tmp:
    boxes = os.path.join(tmp, "boxes.csv")
    # e2(0) of the paper's state: x2(0) - alpha_1(x1(0), 0) = 4.41228524746027 (the simulator's)
    p = subprocess.run([EXE, "certify", "--box", "e1=0.599999:0.600001,e2=4.412284:4.412286", "--t-end", "0.02",
                        "--max-depth", "2", "--max-boxes", "8", "--order", "10", "--substeps", "8",
                        "--observer-substeps", "100", "--boxes-csv", boxes, "--json"],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, "certify --box exits 0: %d %s" % (p.returncode, p.stderr))
    j = json.loads(p.stdout) if p.returncode == 0 else {}
    if j:
        fr = j["volume_fraction"]
        check(abs(fr["safe"] + fr["violating"] + fr["undecided"] - 1) < 1e-12, "fractions sum to 1: %s" % fr)
        area = sum((l["e1"][1] - l["e1"][0]) * (l["e2"][1] - l["e2"][0]) for l in j["leaves"])
        whole = (j["box"]["e1"][1] - j["box"]["e1"][0]) * (j["box"]["e2"][1] - j["box"]["e2"][0])
        check(abs(area / whole - 1) < 1e-9, "the leaves tile the box: %g of %g" % (area, whole))
        check(sum(j["counts"].values()) == len(j["leaves"]), "counts: %s" % j["counts"])
        check("--box e1=0.599999:0.600001,e2=4.412284:4.412286" in j["reproduce"], "reproduce: %s" % j["reproduce"])
        rows = list(csv.DictReader(open(boxes)))
        check(len(rows) == len(j["leaves"]) and {"e1_lo", "e2_hi", "outcome"} <= set(rows[0]), "the boxes CSV")
    # --box-around HW: the same box mode around the paper's state (e2(0) computed, not typed)
    p = subprocess.run([EXE, "certify", "--box-around", "0.000000001", "--t-end", "0.05", "--max-depth", "1",
                        "--order", "10", "--substeps", "8", "--observer-substeps", "100", "--json"],
                       capture_output=True, text=True, timeout=300)
    check(p.returncode == 0, "certify --box-around exits 0: %s" % p.stderr)
    if p.returncode == 0:
        k = json.loads(p.stdout)
        check(k["counts"]["safe"] == len(k["leaves"]) > 0, "the box around the paper's state is safe: %s" % k["counts"])
        check(abs(k["box"]["e2"][0] - 4.412284) < 1e-5 and "--box-around 0.000000001" in k["reproduce"],
              "centred on the paper's e2(0): %s" % k["box"])
    p = subprocess.run([EXE, "certify", "--box-around", "0.5"], capture_output=True, text=True, timeout=60)
    check(p.returncode == 2 and "--box-around" in p.stderr and "0.5" in p.stderr, "--box-around 0.5: exit 2")
    png = os.path.join(tmp, "plane.png")
    if shutil.which("gnuplot"):
        q = subprocess.run([sys.executable, FIG, boxes, png], capture_output=True, text=True, timeout=60)
        check(q.returncode == 0 and os.path.getsize(png) > 1000, "the figure is drawn: %s" % q.stderr)
    bad = os.path.join(tmp, "bad.csv")
    with open(bad, "w") as f:
        f.write("a,b\n1,2\n")
    q = subprocess.run([sys.executable, FIG, bad, png], capture_output=True, text=True, timeout=60)
    check(q.returncode == 2 and bad in q.stderr and "BOXES_CSV" in q.stderr, "a bad CSV exits 2: %s" % q.stderr)

_checks.finish()
