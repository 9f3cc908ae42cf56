"""Consistency of the verdicts: claims that test the same statement of the paper
(`statement` in claims.toml; by default each claim is its own statement) must
each declare the `reading` they test, and two claims on the same statement and
the same reading must not disagree (one passes, the other fails).  A claim may
pass on one reading (e.g. "sampled simulation of Figure 8": no Zeno trivially)
and fail on another ("continuous-time theorem"); the report says which is which.

Each defect found is a registry error: the generator exits 1.
"""
from __future__ import annotations

PASS = ("holds", "holds-after-correction")
FAIL = ("fails", "not-reproducible")


def statement_of(claim):
    return claim.get("statement") or claim["id"]


def check_declared(claims):
    """Registry errors: a statement shared by several claims whose claims do not all
    declare a reading, or that declare the same reading twice... (allowed: same
    reading is checked for agreement)."""
    errors, groups = [], {}
    for c in claims:
        groups.setdefault(statement_of(c), []).append(c)
    for st, cs in groups.items():
        if len(cs) < 2:
            continue
        lacking = [c["id"] for c in cs if not c.get("reading")]
        if lacking:
            errors.append("consistency: claims %s test statement %r but %s declare%s no `reading`"
                          % (", ".join(c["id"] for c in cs), st, ", ".join(lacking),
                             "s" if len(lacking) == 1 else ""))
    return errors


def check_verdicts(entries):
    """Registry errors for every pair of claims on the same statement and reading
    whose verdicts disagree (untested claims take no side)."""
    errors, groups = [], {}
    for e in entries:
        if e.get("reading"):
            groups.setdefault((e.get("statement") or e["id"], e["reading"]), []).append(e)
    for (st, reading), es in groups.items():
        passing = [e for e in es if e["verdict"] in PASS]
        failing = [e for e in es if e["verdict"] in FAIL]
        for p in passing:
            for f in failing:
                errors.append("consistency: %s is %s but %s is %s on the same statement %r and "
                              "reading %r: one of the two rules tests something else"
                              % (p["id"], p["verdict"], f["id"], f["verdict"], st, reading))
    return errors
