"""The claim registry (claims.toml): loading and checking it, and choosing the
profile (quick or full, with --profile-set overrides) its commands are run with."""
from __future__ import annotations

import json
import tomllib

from .plain import GRADES, SEVERITIES


def load(path):
    """The registry at path; SystemExit naming the defect when a claim is malformed."""
    with open(path, "rb") as f:
        reg = tomllib.load(f)
    ids = [c["id"] for c in reg.get("claim", [])]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise SystemExit("registry %s: duplicate claim ids %s" % (path, sorted(dup)))
    for c in reg.get("claim", []):
        for k in ("id", "location", "quote", "check"):
            if not c.get(k):
                raise SystemExit("registry %s: claim %r lacks %r" % (path, c.get("id"), k))
        if not c.get("rule") and not c.get("untested_reason"):
            raise SystemExit("registry %s: claim %r has neither rule nor untested_reason"
                             % (path, c["id"]))
    for c in reg.get("claim", []):
        for k in ("title", "severity", "grade"):
            if not c.get(k):
                raise SystemExit("registry %s: claim %r lacks %r" % (path, c["id"], k))
        if c["severity"] not in SEVERITIES:
            raise SystemExit("registry %s: claim %r: severity %r is not one of %s"
                             % (path, c["id"], c["severity"], ", ".join(SEVERITIES)))
        if c["grade"] not in GRADES:
            raise SystemExit("registry %s: claim %r: grade %r is not one of %s"
                             % (path, c["id"], c["grade"], ", ".join(GRADES)))
        if c["grade"] == "swept" and not all(c.get(k) for k in ("grade_n", "grade_sampler", "grade_bad")):
            raise SystemExit("registry %s: claim %r: a swept grade needs grade_n, grade_sampler "
                             "and grade_bad" % (path, c["id"]))
        if c.get("rule") and not c.get("finding"):
            raise SystemExit("registry %s: claim %r has a rule but no `finding` template" % (path, c["id"]))
    if "aliases" in reg:
        raise SystemExit("registry %s: [aliases] is not supported: a rule names the key the "
                         "command emits" % path)
    return reg


def load_with_extra(path, extra_path=None):
    """The registry, with the [[claim]] entries of extra_path appended."""
    reg = load(path)
    if extra_path:
        reg["claim"] = reg.get("claim", []) + load(extra_path).get("claim", [])
    return reg


def profile(reg, name, overrides=()):
    """The profile's values, each KEY=VALUE of overrides applied (VALUE as JSON when it parses)."""
    prof = dict(reg["profile"][name])
    for kv in overrides:
        k, _, v = kv.partition("=")
        try:
            prof[k] = json.loads(v)
        except json.JSONDecodeError:
            prof[k] = v
    return prof
