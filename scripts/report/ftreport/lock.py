"""The verdict lock (scripts/report/verdicts.lock, checked in): per profile, each
claim's verdict and evidence grade.  `--check-lock` compares a fresh report with
it and fails (exit 3) with a readable diff when a verdict or grade changed, a
claim appeared or disappeared; `--write-lock` rewrites the profile's section.

Format (text, one claim a line, so that `git diff` of the lock reads as the
change of the verdicts):

    [quick]
    lemma1  holds  formula-enclosure
"""
from __future__ import annotations

import difflib
import os

HEADER = ("# ftaudit verdict lock: per report profile, claim id, verdict, evidence grade.\n"
          "# Checked by `bash scripts/report.sh [--quick] --check-lock` (exit 3 with a diff when a\n"
          "# verdict changes); rewritten by `bash scripts/report.sh [--quick] --write-lock` after a\n"
          "# change of the verdicts has been reviewed.\n")


def lines_of(claims):
    w = max((len(c["id"]) for c in claims), default=0)
    v = max((len(c["verdict"]) for c in claims), default=0)
    return ["%-*s  %-*s  %s" % (w, c["id"], v, c["verdict"], (c.get("grade") or {}).get("kind", "none"))
            for c in claims]


def read(path):
    """{profile: [lines]} of the lock file ({} when it does not exist)."""
    sections, cur = {}, None
    if not os.path.isfile(path):
        return sections
    with open(path) as f:
        for ln in f:
            ln = ln.rstrip("\n")
            if not ln.strip() or ln.startswith("#"):
                continue
            if ln.startswith("[") and ln.endswith("]"):
                cur = ln[1:-1]
                sections[cur] = []
            elif cur is not None:
                sections[cur].append(ln)
    return sections


def write(path, profile, claims):
    sections = read(path)
    sections[profile] = lines_of(claims)
    with open(path, "w") as f:
        f.write(HEADER)
        for name in sorted(sections, key=lambda s: (s != "quick", s)):
            f.write("\n[%s]\n" % name)
            f.write("".join(ln + "\n" for ln in sections[name]))


def _parse(lines):
    out = {}
    for ln in lines:
        parts = ln.split()
        if len(parts) >= 3:
            out[parts[0]] = (parts[1], parts[2])
    return out


def check(path, profile, claims):
    """None when the report's verdicts equal the lock's, else a readable diff."""
    sections = read(path)
    if profile not in sections:
        return ("verdict lock %s has no [%s] section: write it with "
                "`bash scripts/report.sh%s --write-lock`" % (path, profile,
                                                              " --quick" if profile == "quick" else ""))
    old, new = _parse(sections[profile]), _parse(lines_of(claims))
    if old == new:
        return None
    words = []
    for cid in sorted(set(old) | set(new), key=lambda k: (k not in new, k)):
        if cid not in old:
            words.append("  new claim %s: %s (%s)" % (cid, *new[cid]))
        elif cid not in new:
            words.append("  claim %s is gone (was %s, %s)" % (cid, *old[cid]))
        elif old[cid] != new[cid]:
            (ov, og), (nv, ng) = old[cid], new[cid]
            what = []
            if ov != nv:
                what.append("verdict %s -> %s" % (ov, nv))
            if og != ng:
                what.append("grade %s -> %s" % (og, ng))
            words.append("  %s: %s" % (cid, ", ".join(what)))
    diff = difflib.unified_diff(lines_of_parsed(old), lines_of_parsed(new),
                                "%s [%s]" % (path, profile), "this report", lineterm="", n=0)
    return ("the verdicts differ from the lock %s [%s]:\n%s\n\n%s\n\nIf the change is intended, "
            "review it and run `bash scripts/report.sh%s --write-lock`."
            % (path, profile, "\n".join(words), "\n".join(diff),
               " --quick" if profile == "quick" else ""))


def lines_of_parsed(d):
    return ["%s  %s  %s" % (k, v, g) for k, (v, g) in d.items()]
