#!/usr/bin/env python3
"""Compare the benchmarks of two builds (e.g. before and after a refactoring), interleaved.

Runs OLD/bench/bench_simulate and NEW/bench/bench_simulate (their same-run summaries only), then
OLD/bench/bench_sweep and NEW/bench/bench_sweep (the sweep defaults and the reference solver),
alternating old and new for --rounds rounds so that the shared machine's slow phases fall on
both alike. Prints, for each figure, the median over the rounds for old and new and new/old. The
ratios each benchmark prints against its in-run baseline (naive loop; reference solver) are
compared the same way: a refactoring that keeps the design's speed keeps those ratios.

  bench_compare.py OLD_BUILD NEW_BUILD [--rounds 4]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

SIM_FIGURES = {
    "naive ms": r"naive BDF \+ full re-init ([\d.]+)",
    "continuous dopri5+radau5 ms": r"dopri5 \+ radau5 ([\d.]+) \(x([\d.]+)\) \| \+ libmvec",
    "continuous 2 threads ms": r"two threads .*?: dopri5 \+ radau5 ([\d.]+) \(x([\d.]+)\)",
    "sampled sweep settings ms": r"sweep settings ([\d.]+) \(x([\d.]+)\)",
}
SWEEP = r"([\d.]+) samples/s with the sweep defaults.*?, ([\d.]+) with the reference solver, ratio ([\d.]+)"


def run(path, args):
    res = subprocess.run([path] + args, capture_output=True, text=True)
    if res.returncode != 0:
        raise SystemExit(f"bench_compare: {path} failed ({res.returncode}): {res.stderr[-2000:]}")
    return res.stdout


def sim_figures(out):
    got = {}
    for name, pat in SIM_FIGURES.items():
        m = re.search(pat, out)
        if not m:
            raise SystemExit(f"bench_compare: no '{name}' in bench_simulate's output")
        got[name] = float(m.group(1))
        if m.lastindex and m.lastindex >= 2:
            got[name.replace(" ms", " ratio to naive")] = float(m.group(2))
    return got


def sweep_figures(out):
    m = re.search(SWEEP, out)
    if not m:
        raise SystemExit("bench_compare: no summary line in bench_sweep's output")
    return {"sweep samples/s": float(m.group(1)), "reference samples/s": float(m.group(2)),
            "sweep ratio to reference": float(m.group(3))}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=4)
    a = ap.parse_args()
    if a.rounds < 1:
        print(f"bench_compare: error: --rounds = {a.rounds}: allowed >= 1", file=sys.stderr)
        return 2
    rows = {"old": {}, "new": {}}
    for k in range(a.rounds):
        order = ("old", "new") if k % 2 == 0 else ("new", "old")
        for which in order:
            d = a.old if which == "old" else a.new
            f = sim_figures(run(os.path.join(d, "bench", "bench_simulate"), ["--benchmark_filter=^$"]))
            f.update(sweep_figures(run(os.path.join(d, "bench", "bench_sweep"), ["--benchmark_filter=BM_SweepSampled"])))
            for name, v in f.items():
                rows[which].setdefault(name, []).append(v)
            print(f"round {k + 1} {which}: " + ", ".join(f"{n} {v:g}" for n, v in f.items()), file=sys.stderr,
                  flush=True)
    print(f"| figure (median of {a.rounds} interleaved rounds) | old | new | new / old |")
    print("|---|---|---|---|")
    for name in rows["old"]:
        o, n = statistics.median(rows["old"][name]), statistics.median(rows["new"][name])
        print(f"| {name} | {o:.4g} | {n:.4g} | {n / o:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
