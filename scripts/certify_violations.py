#!/usr/bin/env python3
"""Certifies every violating sample of a sweep: `ftaudit certify --replay SWEEP_DIR:INDEX` for
each row of SWEEP_DIR/samples.csv with a barrier margin <= 0, and a JSON summary on stdout:
how many violations are proved, which are not (with their stop cause), and whether any proved
violation lies before the sweep's own crossing instant (it cannot, for a sound certifier: the
check is `proved_before_crossing == 0`).

usage: certify_violations.py [--ftaudit build/ftaudit] [--t-end 0.05] [--limit N] SWEEP_DIR
Exit 2 on bad arguments (naming them), 1 when a certify command fails."""
import argparse
import csv
import json
import os
import subprocess
import sys
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir")
    ap.add_argument("--ftaudit", default="build/ftaudit")
    ap.add_argument("--t-end", default="0.05")
    ap.add_argument("--limit", type=int, default=0, help="certify at most N violators (0 = all)")
    a = ap.parse_args()
    path = os.path.join(a.sweep_dir, "samples.csv")
    try:
        rows = list(csv.DictReader(open(path, newline="")))
    except OSError as exc:
        print("certify_violations.py: error: invalid SWEEP_DIR = %s (%s)" % (a.sweep_dir, exc), file=sys.stderr)
        return 2
    if not rows or not {"index", "margin_e1", "margin_e2", "t_margin_e1", "t_margin_e2"} <= set(rows[0]):
        print("certify_violations.py: error: invalid SWEEP_DIR = %s (allowed: a sweep directory with margins)"
              % a.sweep_dir, file=sys.stderr)
        return 2
    bad = []
    for r in rows:
        ts = [float(r["t_margin_" + e]) for e in ("e1", "e2") if float(r["margin_" + e]) <= 0]
        if ts:
            bad.append((r["index"], min(ts)))
    if a.limit:
        bad = bad[:a.limit]
    out = {"sweep_dir": a.sweep_dir, "samples": len(rows), "violations": len(bad), "proved": 0,
           "proved_before_crossing": 0, "not_proved": []}
    t0 = time.monotonic()
    for idx, t_cross in bad:
        p = subprocess.run([a.ftaudit, "certify", "--replay", "%s:%s" % (a.sweep_dir, idx), "--t-end", a.t_end,
                            "--json"], capture_output=True, text=True)
        if p.returncode != 0:
            print("certify_violations.py: certify --replay %s:%s exited %d: %s"
                  % (a.sweep_dir, idx, p.returncode, p.stderr.strip()), file=sys.stderr)
            return 1
        j = json.loads(p.stdout)
        if j["verdict"] == "proved_violation":
            out["proved"] += 1
            if j["violation"]["t_s"][1] < t_cross - 1e-9:
                out["proved_before_crossing"] += 1
        else:
            out["not_proved"].append({"index": int(idx), "verdict": j["verdict"],
                                      "cause": (j["stop"] or {}).get("cause")})
    out["elapsed_s"] = round(time.monotonic() - t0, 1)
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
