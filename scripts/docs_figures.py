#!/usr/bin/env python3
"""No typed measured figures in the docs: a time, a rate or a speed-up ratio in README.md or
docs/*.md must come from a generated block (scripts/docs_tables.py), not from the prose.

The prose may state parameters, defaults, targets and definitions; what it may not state is a
measurement, because a typed measurement goes stale without anything failing. This check finds
the measurement-shaped figures: a number with ms, µs, ns, samples/s or executions, and a
speed-up written N× or N % faster/slower/cheaper. It skips the generated blocks
(`<!-- ... begin -->` ... `<!-- ... end -->`), code (fenced blocks and `inline`) and the
phrases of ALLOWED, each a parameter, a target or a definition with its reason.

  docs_figures.py                 check README.md and docs/*.md (exit 1 on a finding)
  docs_figures.py FILE...         check these files (the CTest twin passes a doc with a typed figure)
"""
import glob
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (file, phrase as it stands in the prose, why it is not a measurement)
ALLOWED = [
    ("docs/montecarlo.md", "in `--zeno-window` (1 ms)", "the option's default"),
    ("docs/montecarlo.md", "Target: ≥ 1000 samples/s", "the issue's target"),
    ("docs/reconstruction.md", "within `sim.zeno_window` (1 ms)", "the key's default"),
    ("docs/performance.md", "within 3× the", "the issue's target"),
    ("docs/performance.md", "1.25 × the largest deviation", "the answer files' tolerance rule"),
    ("docs/certify.md", "0.4 × [π]", "a formula: the enclosed frequency"),
]

FIGURE = re.compile(
    r"(?<![\w.])\d[\d.,  ]*(?:e-?\d+)?(?:·10\^-?\d+)?\s?(?:ms|µs|ns|samples/s|executions)\b"
    r"|(?<![\w.])\d[\d.]*\s?×(?!\s?\d)"
    r"|(?<![\w.])\d[\d.]*\s?%\s(?:faster|slower|cheaper|dearer)")
BLOCK_BEGIN = re.compile(r"<!--.*\bbegin\s*-->")
BLOCK_END = re.compile(r"<!--.*\bend\s*-->")


def prose_lines(path):
    """(line number, text) of the prose: generated blocks, fenced code and inline code removed."""
    in_block = in_fence = False
    with open(path, encoding="utf-8") as f:
        for no, line in enumerate(f, 1):
            if BLOCK_BEGIN.search(line):
                in_block = True
                continue
            if BLOCK_END.search(line):
                in_block = False
                continue
            if line.lstrip().startswith("```"):
                in_fence = not in_fence
                continue
            if not in_block and not in_fence:
                yield no, re.sub(r"`[^`]*`", "`…`", line.rstrip("\n")), line.rstrip("\n")


def findings(path, rel):
    allowed = [phrase for f, phrase, _ in ALLOWED if f == rel]
    out = []
    for no, prose, raw in prose_lines(path):
        for m in FIGURE.finditer(prose):
            if any(phrase in raw for phrase in allowed):
                continue
            out.append(f"{rel}:{no}: typed figure '{m.group(0).strip()}' (generate it: scripts/docs_tables.py)")
    return out


def main(argv):
    files = argv or ["README.md"] + sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "docs", "*.md")))
    bad = []
    for f in files:
        path = f if os.path.isabs(f) else os.path.join(ROOT, f)
        bad += findings(path, os.path.relpath(path, ROOT))
    for allowed_file, phrase, _ in ALLOWED:  # a stale allowance hides nothing but is noise
        if not argv and phrase not in open(os.path.join(ROOT, allowed_file), encoding="utf-8").read():
            bad.append(f"{allowed_file}: allowed phrase '{phrase}' no longer in the doc (drop it from ALLOWED)")
    for b in bad:
        print(b)
    print("docs_figures: " + ("ok" if not bad else f"{len(bad)} finding(s)"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
