#!/usr/bin/env python3
"""What changed between two verification reports, as Markdown (for a pull-request comment).

  compare.py OLD NEW [--rtol 1e-6] [--atol 1e-12]

OLD and NEW are report directories (or their report.json). Listed: claims added or removed,
verdict and grade changes, and every evidence number that moved beyond the tolerance
(|new - old| > atol + rtol |old|; intervals compared end by end). Exit 0 when nothing changed,
1 when something did, 2 on bad input.
"""
import argparse
import json
import os
import sys


def load(path):
    p = os.path.join(path, "report.json") if os.path.isdir(path) else path
    try:
        with open(p) as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as exc:
        print("compare: error: cannot read %s: %s" % (p, exc), file=sys.stderr)
        sys.exit(2)


def numbers(v):
    if isinstance(v, bool) or v is None:
        return None
    if isinstance(v, (int, float)):
        return [float(v)]
    if isinstance(v, list) and v and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in v):
        return [float(x) for x in v]
    return None


def moved(a, b, rtol, atol):
    na, nb = numbers(a), numbers(b)
    if na is None or nb is None:
        return a != b
    if len(na) != len(nb):
        return True
    return any(abs(y - x) > atol + rtol * abs(x) for x, y in zip(na, nb))


def grade_kind(c):
    g = c.get("grade")
    return g.get("kind") if isinstance(g, dict) else g


def compare(old, new, rtol, atol):
    """The Markdown lines of the differences (empty: none)."""
    lines = []
    oc = {c["id"]: c for c in old.get("claims", [])}
    nc = {c["id"]: c for c in new.get("claims", [])}
    for cid in sorted(set(nc) - set(oc)):
        lines.append("- **%s** added: %s" % (cid, nc[cid]["verdict"]))
    for cid in sorted(set(oc) - set(nc)):
        lines.append("- **%s** removed (was %s)" % (cid, oc[cid]["verdict"]))
    for cid in [c["id"] for c in new.get("claims", []) if c["id"] in oc]:
        a, b = oc[cid], nc[cid]
        if a["verdict"] != b["verdict"]:
            lines.append("- **%s**: verdict %s → %s. %s" % (cid, a["verdict"], b["verdict"], b.get("finding") or ""))
        if grade_kind(a) != grade_kind(b):
            lines.append("- **%s**: grade %s → %s" % (cid, grade_kind(a), grade_kind(b)))
        ev_a = {(e["run"], e["key"]): e["value"] for e in a.get("evidence", []) if "run" in e and "key" in e}
        for e in b.get("evidence", []):
            k = (e.get("run"), e.get("key"))
            if k in ev_a and moved(ev_a[k], e.get("value"), rtol, atol):
                lines.append("- **%s**: `%s.%s` %s → %s" % (cid, k[0], k[1], json.dumps(ev_a[k]), json.dumps(e["value"])))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--atol", type=float, default=1e-12)
    a = ap.parse_args()
    old, new = load(a.old), load(a.new)
    lines = compare(old, new, a.rtol, a.atol)
    vo, vn = old.get("summary", {}).get("verdicts", {}), new.get("summary", {}).get("verdicts", {})
    print("## Report changes\n")
    print("Verdicts: %s → %s\n" % (json.dumps(vo, sort_keys=True), json.dumps(vn, sort_keys=True)))
    print("\n".join(lines) if lines else "No verdict, grade or evidence number changed (rtol %g, atol %g)." % (a.rtol, a.atol))
    return 1 if lines else 0


if __name__ == "__main__":
    sys.exit(main())
