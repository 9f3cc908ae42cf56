#!/usr/bin/env python3
"""Record one run of the benchmarks behind docs/performance.md's figures (builds nothing).

Runs the same-run summaries of BUILD/bench/bench_simulate, bench_sweep and bench_order_n (their
Google Benchmark cases filtered out, except the six sweeps that bench_sweep's summary needs) and
writes a record: the commit (and whether the tree was dirty), the date, the machine (CPUs, CPU
model, load average at the start), the compiler and build type of BUILD/CMakeCache.txt, each
exact command line, each program's raw stdout and stderr, and the figures parsed from the
stdout. scripts/docs_tables.py (block bench-figures) renders the doc's table from the record
alone, re-parsing the raw stdout with figures() below.

  bench_record.py [--build build] [--out bench/results/current.json]

Run it under `nice -n 5` on a shared machine.
"""
import argparse
import datetime
import glob
import hashlib
import json
import os
import platform
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORD = os.path.join("bench", "results", "current.json")
# program, arguments: the summaries only (bench_sweep's summary is printed from its six sweeps:
# the numerical example with the defaults and the reference solver, the motor-arm, the chain n = 3,
# and the chain n = 3 and the motor-arm where their runs reach t_end)
PROGRAMS = [("bench_simulate", ["--benchmark_filter=^$"]),
            ("bench_sweep", ["--benchmark_filter=^BM_Sweep(Sampled(Reference)?|MotorArm|Chain3|Chain3Full|MotorArmFull)/"]),
            ("bench_order_n", ["--benchmark_filter=^$"])]
NUM = r"([-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|nan|inf))"


def _fig(name, value, unit, ratio=None, ratio_of=None, **extra):
    f = {"name": name, "value": float(value), "unit": unit}
    if ratio is not None:
        f["ratio"] = float(ratio)
        f["ratio_of"] = ratio_of
    f.update(extra)
    return f


def _search(pat, out, what):
    m = re.search(pat, out)
    if not m:
        raise ValueError(f"bench_record: no {what} in the output")
    return m


def figures(program, out):
    """The figures of one program's same-run summary (stdout), as a list of dicts."""
    if program == "bench_simulate":
        head = _search(r"numerical, rtol (\S+), medians over (\d+) interleaved rounds", out, "summary header")
        naive = _search(r"naive BDF \+ full re-init " + NUM, out, "naive loop")
        one = _search(r"\| dopri5 \+ radau5 " + NUM + r" \(x" + NUM + r"\) \| \+ libmvec", out, "dopri5 + radau5")
        two = _search(r"two threads .*?: dopri5 \+ radau5 " + NUM + r" \(x" + NUM + r"\)", out, "two threads")
        smp = _search(r"sweep settings " + NUM + r" \(x" + NUM + r"\)", out, "sampled, sweep settings")
        nhead = _search(r"order n, gentle start .*?medians over (\d+) interleaved rounds", out, "order-n header")
        figs = [_fig("simulate_rounds", head.group(2), "rounds", rtol=head.group(1)),
                _fig("naive_ms", naive.group(1), "ms", 1.0, "naive / naive"),
                _fig("continuous_dopri5_radau5_ms", one.group(1), "ms", one.group(2), "naive / row"),
                _fig("continuous_dopri5_radau5_2threads_ms", two.group(1), "ms", two.group(2), "naive / row"),
                _fig("sampled_sweep_settings_ms", smp.group(1), "ms", smp.group(2), "naive / row"),
                _fig("order_n_rounds", nhead.group(1), "rounds")]
        for n in (2, 3):
            m = _search(rf"chain n = {n}, continuous +{NUM} ms +reached t = {NUM} +s \((\w+), (\d+) events"
                        rf"(?:, (\d+) solver steps)?(?:, (\d+) law evaluations)?\)", out, f"chain n = {n}, continuous")
            extra = {"steps": int(m.group(5))} if m.group(5) else {}
            if m.group(6):
                extra["law_evals"] = int(m.group(6))
            figs.append(_fig(f"order_n_continuous_chain{n}_ms", m.group(1), "ms", horizon_s=float(m.group(2)),
                             status=m.group(3), events=int(m.group(4)), **extra))
        r = _search(r"chain n = 3 / n = 2, continuous: whole runs x" + NUM + r" .*?same horizon x" + NUM +
                    r";.*?per event x" + NUM + r"(?:; per solver step x" + NUM + r")?", out, "order-n ratios")
        figs += [_fig("order_n_continuous_3_over_2_whole", r.group(1), "ratio"),
                 _fig("order_n_continuous_3_over_2_same_horizon", r.group(2), "ratio"),
                 _fig("order_n_continuous_3_over_2_per_event", r.group(3), "ratio")]
        if r.group(4):
            figs.append(_fig("order_n_continuous_3_over_2_per_step", r.group(4), "ratio"))
        # the same continuous runs under the opt-in regularisation control.sig_eps, then under dopri5
        # (recorded since they exist)
        for solver, suffix, rows in (("", "", (("chain2", "chain n = 2"), ("chain3", "chain n = 3"),
                                               ("motor_arm", "motor-arm"))),
                                     (", dopri5", "_dopri5", (("chain2", "chain n = 2"), ("chain3", "chain n = 3")))):
            for name, label in rows:
                m = re.search(re.escape(label) + r", continuous, sig_eps = ([^ ,]+)" + re.escape(solver) + " +" + NUM +
                              r" ms +reached t = " + NUM + r" +s \((\w+), (\d+) events, (\d+) solver steps"
                              r"(?:, (\d+) law evaluations)?\)", out)
                if m:
                    extra = {"law_evals": int(m.group(7))} if m.group(7) else {}
                    figs.append(_fig(f"order_n_continuous_reg_{name}{suffix}_ms", m.group(2), "ms",
                                     sig_eps=float(m.group(1)), horizon_s=float(m.group(3)), status=m.group(4),
                                     events=int(m.group(5)), steps=int(m.group(6)), **extra))
            r = re.search(r"chain n = 3 / n = 2, continuous, sig_eps = [^ ,]+" + re.escape(solver) +
                          r" \(a departure\): whole runs x" + NUM + r" .*?per event x" + NUM + r"; per solver step x" +
                          NUM + r"(?:; law evaluations x" + NUM + r" .*?; per law evaluation x" + NUM + r")?", out)
            if r:
                figs += [_fig(f"order_n_continuous_reg{suffix}_3_over_2_whole", r.group(1), "ratio"),
                         _fig(f"order_n_continuous_reg{suffix}_3_over_2_per_event", r.group(2), "ratio"),
                         _fig(f"order_n_continuous_reg{suffix}_3_over_2_per_step", r.group(3), "ratio")]
                if r.group(4):
                    figs += [_fig(f"order_n_continuous_reg{suffix}_3_over_2_law_evals", r.group(4), "ratio"),
                             _fig(f"order_n_continuous_reg{suffix}_3_over_2_per_law_eval", r.group(5), "ratio")]
        return figs
    if program == "bench_sweep":
        m = _search(NUM + r" samples/s with the sweep defaults.*?, " + NUM + r" with the reference solver, ratio "
                    + NUM, out, "sweep summary")
        figs = [_fig("sweep_defaults_samples_per_s", m.group(1), "samples/s", m.group(3), "defaults / reference"),
                _fig("sweep_reference_samples_per_s", m.group(2), "samples/s")]
        o = re.search(r"sweep order 3, sampled, 2 threads: motor-arm " + NUM + r", chain " + NUM +
                      r" samples/s \(target " + NUM + r"\), ratio to the numerical example " + NUM + r" and " + NUM +
                      r"(?: \(mean horizon " + NUM + r" s and " + NUM + r" s; (\d+) of (\d+) and (\d+) of (\d+) runs reach "
                      r"t_end\))?", out)
        if o:  # recorded since they exist; their horizons since they are printed
            h = {}
            if o.group(6):
                h = [{"mean_horizon_s": float(o.group(6)), "reach_end": int(o.group(8)), "samples": int(o.group(9))},
                     {"mean_horizon_s": float(o.group(7)), "reach_end": int(o.group(10)), "samples": int(o.group(11))}]
            figs += [_fig("sweep_motor_arm_samples_per_s", o.group(1), "samples/s", o.group(4), "row / numerical",
                          **(h[0] if h else {})),
                     _fig("sweep_chain3_samples_per_s", o.group(2), "samples/s", o.group(5), "row / numerical",
                          **(h[1] if h else {}))]
        for w in re.finditer(r"sweep order 3, whole runs, sampled, 2 threads: (.*?): " + NUM + r" samples/s \(target " +
                             NUM + r"\), mean horizon " + NUM + r" s, (\d+) of (\d+) runs reach t_end", out):
            name = "motor_arm" if w.group(1).startswith("motor-arm") else "chain3"
            figs.append(_fig(f"sweep_{name}_whole_runs_samples_per_s", w.group(2), "samples/s", case=w.group(1),
                             mean_horizon_s=float(w.group(4)), reach_end=int(w.group(5)), samples=int(w.group(6))))
        for w in re.finditer(r"floor of the whole-run sweep: (.*?): over (\d+) of its runs, " + NUM +
                             r" right-hand sides at " + NUM + r" us and " + NUM + r" law evaluations per run, " + NUM +
                             r" of them full at " + NUM + r" us \(one per sampling instant\) and the others of the "
                             r"errors alone at " + NUM + r" us, take " + NUM + r" ms of CPU per run: at most " + NUM +
                             r" samples/s on (\d+) threads", out):
            name = "motor_arm" if w.group(1).startswith("motor-arm") else "chain3"
            figs.append(_fig(f"sweep_{name}_whole_runs_floor_samples_per_s", w.group(10), "samples/s",
                             case=w.group(1), runs=int(w.group(2)), rhs_per_run=float(w.group(3)),
                             rhs_us=float(w.group(4)), laws_per_run=float(w.group(5)),
                             full_per_run=float(w.group(6)), full_us=float(w.group(7)), errors_us=float(w.group(8)),
                             cpu_ms=float(w.group(9)), threads=int(w.group(11))))
        return figs
    if program == "bench_order_n":
        head = _search(r"order-n laws, median over (\d+) interleaved rounds", out, "laws header")
        figs = [_fig("laws_rounds", head.group(1), "rounds")]
        for n, us, q in re.findall(r" n=(\d+) " + NUM + r" \(x" + NUM + r"\)", out):
            figs.append(_fig(f"laws_n{n}_us", us, "us", q, "row / n = 2"))
        m = _search(r"order-n loop \(chain, n = 2\) " + NUM + r" ms \| n = 2 loop " + NUM + r" ms \| ratio " + NUM, out,
                    "order-n loop")
        figs += [_fig("order_n_loop_chain2_sampled_ms", m.group(1), "ms", m.group(3), "order-n loop / n = 2 loop"),
                 _fig("n2_loop_sampled_ms", m.group(2), "ms")]
        return figs
    raise ValueError(f"bench_record: unknown program {program}")


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], check=True, capture_output=True, text=True).stdout.strip()


def cmake_cache(build):
    got = {}
    try:
        with open(os.path.join(build, "CMakeCache.txt")) as f:
            for line in f:
                m = re.match(r"(CMAKE_BUILD_TYPE|CMAKE_CXX_COMPILER|CMAKE_CXX_FLAGS(?:_RELEASE)?)(?::\w+)?=(.*)",
                             line.strip())
                if m:
                    got[m.group(1)] = m.group(2)
    except OSError:
        return None
    for path in glob.glob(os.path.join(build, "CMakeFiles", "*", "CMakeCXXCompiler.cmake")):
        with open(path) as f:
            for line in f:
                m = re.match(r'set\((CMAKE_CXX_COMPILER_ID|CMAKE_CXX_COMPILER_VERSION) "(.*)"\)', line.strip())
                if m:
                    got[m.group(1)] = m.group(2)
    return got


def machine():
    model = None
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"nproc": len(os.sched_getaffinity(0)), "cpu_count": os.cpu_count(), "cpu_model": model,
            "loadavg_at_start": list(os.getloadavg()), "kernel": platform.release(), "niceness": os.nice(0)}


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build", help="the build directory (default build)")
    ap.add_argument("--out", default=RECORD, help=f"the record file (default {RECORD})")
    a = ap.parse_args()
    build = os.path.relpath(os.path.abspath(a.build), ROOT)
    rec = {"record": "bench_record.py", "command": ["scripts/bench_record.py", *sys.argv[1:]],
           "commit": git("rev-parse", "HEAD"), "dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
           "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
           "machine": machine(), "build": {"dir": build, "cmake_cache": cmake_cache(os.path.join(ROOT, build))},
           "python": platform.python_version(), "runs": []}
    for program, args in PROGRAMS:
        exe = os.path.join(build, "bench", program)
        if not os.access(os.path.join(ROOT, exe), os.X_OK):
            print(f"bench_record: error: {exe} is not built (cmake --build {build} --target {program})",
                  file=sys.stderr)
            return 2
        print(f"bench_record: {exe} {' '.join(args)}", file=sys.stderr, flush=True)
        t0 = datetime.datetime.now(datetime.timezone.utc)
        res = subprocess.run([exe, *args], cwd=ROOT, capture_output=True, text=True)
        wall = (datetime.datetime.now(datetime.timezone.utc) - t0).total_seconds()
        if res.returncode != 0:
            print(f"bench_record: error: {exe} exited {res.returncode}: {res.stderr[-2000:]}", file=sys.stderr)
            return 1
        rec["runs"].append({"program": program, "command": [exe, *args], "sha256": sha256(os.path.join(ROOT, exe)),
                            "wall_s": round(wall, 1), "stdout": res.stdout, "stderr": res.stderr,
                            "figures": figures(program, res.stdout)})
    out = os.path.join(ROOT, a.out) if not os.path.isabs(a.out) else a.out
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w", encoding="utf-8") as f:
        json.dump(rec, f, indent=1, ensure_ascii=False)
        f.write("\n")
    print(f"bench_record: wrote {os.path.relpath(out, ROOT)} (commit {rec['commit'][:7]}"
          f"{', dirty' if rec['dirty'] else ''})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
