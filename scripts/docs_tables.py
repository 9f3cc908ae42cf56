#!/usr/bin/env python3
"""Tables of numbers in docs/, generated from runs of the build, never typed.

Each generated block sits between `<!-- docs_tables.py: NAME begin -->` and
`<!-- docs_tables.py: NAME end -->` in a doc; this script computes it from `ftaudit simulate`
runs (and from the recorded spread tests/answers/event_spread.json, and, for the benchmark
figures, from the committed record bench/results/current.json) and either writes it or checks
that the doc holds exactly what the build gives.

  docs_tables.py --ftaudit build/ftaudit --write    refresh every block
  docs_tables.py --ftaudit build/ftaudit --check    exit 1 when a block differs (CTest)
  docs_tables.py ... --check --perturb              the mutated twin: every block computed with its
                                                    own perturbation (below); the last line says
                                                    whether each block differs from the doc, as it must

Blocks:
  reconstruction-results   docs/reconstruction.md: events per example x monitor x trigger,
                           the spread over solver settings and rounding-level moves of x1(0),
                           the 0.5 % band time, constraint margins and the FTDO settling time.
  order-n-results          docs/reconstruction.md: the order-n examples (chain n = 2..6,
                           motor-arm) under sampled monitoring at Ts = 0.01 and 0.001.
  order-n-tolerance        docs/reconstruction.md: the order-n examples from the gentle start
                           (e2(0) = 0.1) at Ts = 0.001 for sim.rtol = 1e-6, 1e-8, 1e-8 (1 + 1e-7), 1e-10.
  order-n-continuous       docs/reconstruction.md: the same under continuous monitoring (events located
                           by CVODE root finding) for sim.rtol = 1e-6, 1e-8, 1e-10, and the chain of order 4.
  order-n-regularised      docs/reconstruction.md: the order-n examples from the gentle start under the
                           opt-in regularisation control.sig_eps (a departure), both monitors.
  parameter-keys           docs/reconstruction.md: every scenario key, grouped by table
                           (`ftaudit simulate --help-keys`).
  sign-patterns            docs/reconstruction.md: the AETM run for each of the 256 sign patterns of
                           the numerical example's f1, g1, f2, g2 (plant.sign_flips).
  reconstruction-kick      docs/reconstruction.md: the sampled-monitoring kick at a zero crossing
                           of e1 (sample 78426 of the 1e5 sweep), replayed.
  baselines-defaults       docs/baselines.md: every key of the comparison baselines with its default
                           and range (`ftaudit simulate --help-keys`); --perturb lists the trigger's
                           keys too.
  baselines-documented     docs/baselines.md: the documented comparison protocol, both examples
                           (`ftaudit compare --json`); --perturb leaves out proposed-ttm.
  baselines-tuned          docs/baselines.md: the tuned-at-equal-effort protocol for the baselines,
                           both examples, budget 40 (`ftaudit compare --protocol tuned --json`);
                           --perturb tunes at budget 2.
  baselines-sweep          docs/baselines.md: the over-initial-states protocol for the baselines,
                           both examples, 64 Sobol states (`ftaudit compare --protocol sweep --json`);
                           --perturb tunes at budget 2 and sweeps 4 states.
  bounds-n-table           docs/bounds.md: Theorem 2 for n = 2..16, r = 1, 2 (`ftaudit bounds
                           --n-table`), between `<!-- bounds n-table begin -->` and `... end -->`;
                           --perturb moves k22 by 1e-7.
  bounds-numbers           docs/bounds.md: Theorem 2's T, rho, V* of Xi and the |e1| bound at theta = 0.5,
                           printed and corrected (`ftaudit bounds --example numerical --json`).
  bounds-theorem1          docs/bounds.md: D1, vartheta, T1 printed and corrected, the |d~| bound
                           (`ftaudit bounds --example numerical --json`); --perturb moves observer.kd.
  bounds-closed-loop       docs/bounds.md: `ftaudit bounds --simulate` on both examples, the verdicts
                           and the observed reaching times against the bounds; --perturb moves k11.
  bounds-theta-table       docs/bounds.md: the theta trade-off (`ftaudit bounds --table`, corrected
                           forms, upper ends); --perturb moves observer.kd.
  lemma5-constant          docs/lemmas.md: Lemma 5's certified sharp constant and the printed
                           constant's margin over it; --perturb prints the margin to 3 digits.
  event-spread             docs/performance.md: the event counts over solver settings and rounding-level
                           moves of x1(0), from the recorded spread tests/answers/event_spread.json and
                           the answer files (no runs); --perturb moves one recorded count by 1.
  bench-figures            docs/performance.md: the benchmark figures, rendered from the committed record
                           bench/results/current.json alone (scripts/bench_record.py writes it; no
                           benchmark runs); --perturb moves the naive loop's median by 10 %.
  bench-targets            docs/performance.md: the two performance targets, as the recorded benchmarks
                           print them (`target 2 ms`, `target 1000`, in bench/results/current.json);
                           --perturb moves the single-run target by 1 ms.
  order-n-event-counts     docs/performance.md: the event counts of the bench's regularised continuous
                           runs of the chain of order 2 and 3 over CVODE and dopri5 at rtol 1e-8..1e-14,
                           split by when the events fall; --perturb moves one run's rtol by 1e-7.
  order3-whole-run-steps   docs/performance.md: the plant steps, events and law evaluations of one run
                           of bench_sweep's order-3 sweeps of whole runs (8 samples each, replayed at
                           rtol 1e-6, 1e-8, 1e-10); --perturb moves one run's rtol by 1e-7.
  event-checks             docs/performance.md: continuous runs with the root functions also sampled
                           inside each step (sim.event_checks = 0, 4, 8, 16) on the paper's examples,
                           and dopri5 on the regularised chain of order 3; --perturb moves one run's rtol.
  zeno-evidence            docs/reconstruction.md: the paper's examples under continuous monitoring
                           (events, smallest inter-event time, crossings of e1, the grid estimate of
                           max |varpi'|), the 5-s run over rtol, and the burst at the smallest interval;
                           --perturb runs the 5-s row of rtol 1e-6 at 3e-7.
  certify-results          docs/certify.md: `ftaudit certify --t-end 20` at the defaults for the
                           numerical example and the robot arm, aetm and fixed thresholds (about a
                           minute each); --perturb certifies at cheaper settings. Slow: checked by
                           its own CTest (label slow), skipped unless named by --block or --all.

  docs_tables.py ... --block NAME                   only that block (repeatable; slow blocks too)
  docs_tables.py ... --all                          every block, the slow ones too
"""
import argparse
import concurrent.futures
import decimal
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPREAD = os.path.join(ROOT, "tests", "answers", "event_spread.json")
EXAMPLES = [("numerical", "numerical"), ("robot-arm", "arm")]
MONITORS = [("continuous", "continuous"), ("sampled", "sampled"), ("fixed-step", "fixed-step RK4")]


def run(ftaudit, tmp, ex, mon, trig, extra=()):
    out = os.path.join(tmp, f"{ex}-{mon}-{trig}")
    cmd = [ftaudit, "simulate", "--example", ex, "--monitor", mon, "--trigger", trig, "--json", "--out", out,
           *extra]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def fmt(x, digits=2):
    return f"{x:.{digits}g}"


def reconstruction_results(ftaudit, perturb):
    with open(SPREAD) as f:
        spread = json.load(f)
    rows, margins1, margins2 = [], [], []
    lo_hi = {}
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for ex, _ in EXAMPLES:
            for mon, _ in MONITORS:
                for trig in ("aetm", "fixed", "ttm"):
                    extra = ("--set", "sim.rtol=1.0000001e-8") if perturb and (ex, mon, trig) == (
                        "numerical", "sampled", "aetm") else ()
                    runs[ex, mon, trig] = run(ftaudit, tmp, ex, mon, trig, extra)
    for ex, exname in EXAMPLES:
        for mon, monname in MONITORS:
            cells = []
            for trig in ("aetm", "fixed"):
                n = runs[ex, mon, trig]["events"]
                sp = spread.get(f"{ex}_{mon}_{trig}", [])
                counts = sp + [n]
                lo_hi.setdefault(ex, []).extend(counts)
                cells.append(f"{n} ({min(counts)}–{max(counts)})" if sp else f"{n}")
            ttm = runs[ex, mon, "ttm"]["events"]
            band = runs[ex, mon, "aetm"]["band_05pct_s"]
            rows.append(f"| {exname} / {monname} | {cells[0]} | {cells[1]} | {ttm} | "
                        f"{'never' if band is None else fmt(band) + ' s'} |")
            for trig in ("aetm", "fixed", "ttm"):
                margins1.append(runs[ex, mon, trig]["margin_e1"])
                margins2.append(runs[ex, mon, trig]["margin_e2"])
    ttm_updates = runs["numerical", "sampled", "aetm"]["ttm_updates"]

    def saving(n):
        return 100.0 * (1.0 - n / ttm_updates)

    num, arm = lo_hi["numerical"], lo_hi["robot-arm"]
    cont = runs["numerical", "continuous", "aetm"]
    rk4 = runs["numerical", "fixed-step", "aetm"]
    lines = [
        "| example / monitor | aetm events | fixed (ρ=.2, h=.4) | ttm | e1 in 0.5 % band (aetm) from |",
        "|---|---|---|---|---|",
        *rows,
        "",
        "Reference solver (`sim.solver = cvode`), rtol 1e-8; in parentheses the range over the settings of",
        "`tests/answers/event_spread.json` (CVODE Adams and BDF, ARKODE ERK and dopri5 at rtol 1e-8 and",
        "1e-10, and x1(0) moved by ±1e-15 and ±1e-13): event counts are not converged in the solver",
        "settings (docs/performance.md).",
        "",
        f"At the defaults of the parameters the paper leaves out, the paper's 715 AETM triggers (64.25 %",
        f"saving) are **not** reproduced by any mode or solver setting: the numerical example gives",
        f"{min(num)}–{max(num)} events ({saving(max(num)):.0f}–{saving(min(num)):.0f} % saving) and the arm "
        f"{min(arm)}–{max(arm)}. A joint search over those parameters",
        "(`ftaudit inverse`, docs/montecarlo.md) does reach 715; the report's claims `s41_triggers_aetm` and",
        "`s41_saving` cite the setting.",
        f"Constraints hold in every mode at the paper's initial state (smallest margin_e1 = {fmt(min(margins1), 3)},",
        f"smallest margin_e2 = {fmt(min(margins2), 3)}). The FTDO enters its 0.5 % band at "
        f"{fmt(cont['observer_settling_s'])} s under CVODE (paper: 0.2 s)"
        + (" but never under fixed-step RK4 at Ts = 0.01." if rk4["observer_settling_s"] is None else
           f" and at {fmt(rk4['observer_settling_s'])} s under fixed-step RK4 at Ts = 0.01."),
        f"Eq. 57 holds wherever eq. 50 does (worst normalised residual {fmt(cont['worst_eq57_residual'], 1)},",
        "numerical example, continuous monitoring); the mutated ū (flipped cross term) violates it.",
    ]
    return "\n".join(lines)


KICK_INIT = ("0.70065360074113148", "-6.7715734454254539", "-0.26024817138378165")  # sample 78426


def reconstruction_kick(ftaudit, perturb):
    """Sample 78426 of the 1e5-sample sweep (seed 1), replayed from its initial state."""
    sets = ["sim.solver=dopri5", "sim.observer_solver=radau5", "sim.observer_splice=true",
            f"init.x1={KICK_INIT[0]}", f"init.x2={KICK_INIT[1]}", f"init.dhat={KICK_INIT[2]}"]
    if perturb:
        sets.append("sim.rtol=1.0000001e-8")
    extra = [a for kv in sets for a in ("--set", kv)]
    with tempfile.TemporaryDirectory() as tmp:
        j = run(ftaudit, tmp, "numerical", "sampled", "aetm", extra)
        paper = run(ftaudit, os.path.join(tmp, "paper"), "numerical", "sampled", "aetm",
                    ["--set", "sim.solver=dopri5", "--set", "sim.observer_solver=radau5",
                     "--set", "sim.observer_splice=true"])
        with open(os.path.join(tmp, "numerical-sampled-aetm", "trajectory.csv")) as f:
            head = f.readline().strip().split(",")
            rows = [dict(zip(head, map(float, line.split(",")))) for line in f]
        with open(os.path.join(tmp, "numerical-sampled-aetm", "events.csv")) as f:
            f.readline()
            updates = {float(line.split(",")[0]): float(line.split(",")[1]) for line in f}
    late = [r for r in rows if r["t"] >= 17.0]
    quiet = [r for r in rows if 10.0 <= r["t"] < 17.0]
    top = max(late, key=lambda r: abs(r["e1"]))
    # The sampling instant before the kick nearest to a zero of e1 (the output grid is the
    # sampling grid here), the input held before it and the update it makes.
    near = min((r for r in late if r["t"] <= top["t"]), key=lambda r: abs(r["e1"]))
    kick = updates.get(near["t"])
    cmd = ("build/ftaudit simulate --example numerical --monitor sampled " +
           " ".join(f"--set {kv}" for kv in sets if not kv.startswith("sim.rtol")) + " --json")
    return "\n".join([
        f"- at the sampling instant t = {fmt(near['t'], 4)} s, |e1| = {fmt(abs(near['e1']))}; the input held "
        f"before it is {fmt(near['u'])}, the update there sets u = "
        f"{fmt(kick, 3) if kick is not None else 'nothing (no update at that instant)'};",
        f"- 1 %-band settling time {fmt(j['band_1pct_s'], 4)} s ({fmt(paper['band_1pct_s'])} s from the paper's "
        "initial state with the same settings);",
        f"- |e1| reaches {fmt(abs(top['e1']))} at t = {fmt(top['t'], 4)} s, |e2| up to "
        f"{fmt(max(abs(r['e2']) for r in late))} after t = 17 s, against at most "
        f"{fmt(max(abs(r['e2']) for r in quiet))} over 10–17 s;",
        f"- |u| up to {fmt(max(abs(r['u']) for r in late), 3)} after t = 17 s, against at most "
        f"{fmt(max(abs(r['u']) for r in quiet))} over 10–17 s.",
        "",
        f"Replay: `{cmd}`.",
    ])


def run_order_n(ftaudit, tmp, ex, sets):
    out = os.path.join(tmp, ex + "-" + "-".join(x.replace("=", "") for x in sets))
    cmd = [ftaudit, "simulate", "--example", ex, "--json", "--no-files"]
    for kv in sets:
        cmd += ["--set", kv]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode not in (0, 1):
        raise RuntimeError(f"{' '.join(cmd)}: exit {res.returncode}: {res.stderr}")
    return json.loads(res.stdout), " ".join(["ftaudit simulate --example", ex] + [f"--set {kv}" for kv in sets])


def stop_cell(j):
    """An order-n run's stop: '—' where it reached its horizon, else the time it stopped."""
    return "—" if j["status"] == "ok" else fmt(j["fail_t"], 3) + " s"


def opt_cell(x, unit=""):
    """An optional figure of a run ('—' where the run has none)."""
    return "—" if x is None else fmt(x) + unit


def inside_cell(j):
    """Whether the run stayed inside every barrier (every margin_e > 0)."""
    return "yes" if min(j["margin_e"]) > 0 else "no"


def gentle_start(ftaudit):
    """--set init.x2=... that gives e2(0) = 0.1 on the order-n examples (alpha_1(0) from the
    first row of the order-2 chain's trajectory: every example of order n has the same alpha_1(0))."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "two")
        subprocess.run([ftaudit, "simulate", "--example", "chain", "--set", "plant.n=2", "--out", out],
                       check=True, capture_output=True)
        with open(os.path.join(out, "trajectory.csv")) as f:
            head = f.readline().strip().split(",")
            first = dict(zip(head, map(float, f.readline().split(","))))
    return f"init.x2={first['x2'] - first['e2'] + 0.1!r}"


def order_n_results(ftaudit, perturb):
    """The order-n examples under sampled monitoring at the paper's Ts and at Ts / 10."""
    # x2(0) = 0 puts e2(0) = -alpha_1(0) near its barrier; the gentle start has e2(0) = 0.1 too
    gentle = gentle_start(ftaudit)
    cases = [("chain", [f"plant.n={n}"]) for n in range(2, 7)] + [("motor-arm", [])]
    cases += [("chain", [f"plant.n={n}", gentle]) for n in (3, 4)] + [("motor-arm", [gentle])]
    lines = ["| example | Ts | status | stops at t | why | events | min \\|e1\\| at a sample | max \\|alpha_{n-1}\\| | max \\|u\\| |",
             "|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets in cases:
            for ts in ("0.01", "0.001"):
                extra = list(sets) + [f"sim.Ts={ts}"]
                if perturb and ex == "motor-arm" and ts == "0.001":
                    extra.append("sim.rtol=1.0000001e-8")
                j, _ = run_order_n(ftaudit, tmp, ex, extra)
                n = j["n"]
                name = f"{ex} (n = {n})" + (", e2(0) = 0.1" if gentle in sets else "")
                why = "—" if j["status"] == "ok" else j["message"].split(" (")[0]
                amax = j["max_abs_alpha"][-1] if j["max_abs_alpha"] else float("nan")
                lines.append(f"| {name} | {ts} | {j['status']} | {stop_cell(j)} | {why} | {j['events']} | "
                             f"{opt_cell(j['min_abs_e1_at_sample'])} | {fmt(amax, 3)} | {fmt(j['max_abs_u'], 3)} |")
    lines += ["", "Replay: `ftaudit simulate --example chain --set plant.n=N --set sim.Ts=TS --json` "
              "(`--example motor-arm` for the arm; the gentle start adds " f"`--set {gentle}`); "
              "defaults otherwise (`ftaudit simulate --help-keys`)."]
    return "\n".join(lines)


def order_n_tolerance(ftaudit, perturb):
    """The order-n examples from the gentle start at Ts = 0.001 for three plant tolerances."""
    gentle = gentle_start(ftaudit)
    lines = ["| example | sim.rtol | status | stops at t | events | e1 sign changes | min \\|e1\\| at a sample | "
             "max \\|alpha_{n-1}\\| | max \\|u\\| |",
             "|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets in (("chain", ["plant.n=3"]), ("motor-arm", [])):
            for rtol in ("1e-6", "1e-8", "1.0000001e-8", "1e-10"):  # the second: 1e-8 moved by 1e-7 relative
                r = "1.0000002e-8" if perturb and rtol == "1.0000001e-8" else rtol
                j, _ = run_order_n(ftaudit, tmp, ex, sets + [gentle, "sim.Ts=0.001", f"sim.rtol={r}"])
                lines.append(f"| {ex} (n = {j['n']}) | {rtol} | {j['status']} | {stop_cell(j)} | {j['events']} | "
                             f"{j['e1_sign_changes']} | {opt_cell(j['min_abs_e1_at_sample'])} | "
                             f"{fmt(j['max_abs_alpha'][-1], 3)} | {fmt(j['max_abs_u'], 3)} |")
    lines += ["", "Replay: `ftaudit simulate --example chain --set plant.n=3 "
              f"--set {gentle} --set sim.Ts=0.001 --set sim.rtol=RTOL --json` (`--example motor-arm` for the arm)."]
    return "\n".join(lines)


def order_n_continuous(ftaudit, perturb):
    """The order-n examples from the gentle start under continuous monitoring (grid Ts = 0.001)."""
    gentle = gentle_start(ftaudit)
    lines = ["| example | sim.rtol | status | stops at t | events | e1 sign changes | min \\|e1\\| at an event | "
             "min inter-event | max \\|alpha_{n-1}\\| | max \\|e_n\\| | max \\|u\\| | inside every barrier (margin_e > 0) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    cases = [(ex, sets, rtol) for ex, sets in (("chain", ["plant.n=3"]), ("motor-arm", []))
             for rtol in ("1e-6", "1e-8", "1e-10")] + [("chain", ["plant.n=4"], "1e-8")]
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets, rtol in cases:
            r = "1.0000001e-8" if perturb and ex == "motor-arm" and rtol == "1e-8" else rtol
            j, _ = run_order_n(ftaudit, tmp, ex, sets + [gentle, "sim.Ts=0.001", f"sim.rtol={r}",
                                                          "sim.monitor=continuous"])
            lines.append(f"| {ex} (n = {j['n']}) | {rtol} | {j['status']} | {stop_cell(j)} | {j['events']} | "
                         f"{j['e1_sign_changes']} | {opt_cell(j['min_abs_e1_at_event'])} | "
                         f"{opt_cell(j['min_inter_event_s'], ' s')} | {fmt(j['max_abs_alpha'][-1], 3)} | "
                         f"{fmt(j['max_abs_e'][-1], 3)} | {fmt(j['max_abs_u'], 3)} | {inside_cell(j)} |")
    lines += ["", "Replay: `ftaudit simulate --example chain --set plant.n=3 "
              f"--set {gentle} --set sim.Ts=0.001 --set sim.rtol=RTOL --monitor continuous --json` "
              "(`--example motor-arm` for the arm)."]
    return "\n".join(lines)


def baselines_defaults(ftaudit, perturb):
    out = subprocess.run([ftaudit, "simulate", "--help-keys"], check=True, capture_output=True, text=True).stdout
    rows = ["| key | default | meaning and range |", "|---|---|---|"]
    for line in out.splitlines():
        line = line.strip()
        if not line.startswith(("rbfnn.", "fteso.") + (("trigger.",) if perturb else ())):
            continue
        key, rest = line.split(" = ", 1)
        val, help_ = rest.split("  -- ", 1)
        rows.append(f"| `{key}` | {val} | {help_} |")
    return "\n".join(rows)


COMPARE_COLUMNS = [("band_1pct_s", "1 % band [s]"), ("band_05pct_s", "0.5 % band [s]"), ("iae_e1", "IAE"),
                   ("rms_e1_5_20s", "RMS e1 5-20 s"), ("max_abs_e1_after_1s", "max abs e1 after 1 s"),
                   ("max_abs_u", "max abs u"), ("int_u2", "int u^2"), ("updates", "updates"),
                   ("max_abs_dtilde_after_1s", "max abs d~ after 1 s")]


def baselines_documented(ftaudit, perturb):
    with tempfile.TemporaryDirectory() as tmp:
        methods = "proposed,rbfnn,fts,fteso" if perturb else "proposed,proposed-ttm,rbfnn,fts,fteso"
        out = subprocess.run([ftaudit, "compare", "--methods", methods, "--json",
                              "--out", os.path.join(tmp, "compare")], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    head = "| example | method | trigger | " + " | ".join(c[1] for c in COMPARE_COLUMNS) + " |"
    rows = [head, "|" + "---|" * (3 + len(COMPARE_COLUMNS))]
    for r in j["records"]:
        cells = []
        for k, _ in COMPARE_COLUMNS:
            v = r[k]
            cells.append("never" if v is None and k.startswith("band") else ("-" if v is None else
                         (str(v) if isinstance(v, int) else fmt(v, 3))))
        rows.append(f"| {r['example']} | {r['method']} | {r['trigger']} | " + " | ".join(cells) + " |")
    rows.append("")
    rows.append("Against the proposed method (AETM), the ranked metrics each side wins, the rest tied (of "
                f"{len(j['comparisons'][0]['metrics'])} ranked: the bands, IAE, ITAE, RMS, max abs e1 after 1 s, max abs e2):")
    rows.append("")
    for c in j["comparisons"]:
        lost = [k for k, v in c["metrics"].items() if v["winner"] == "baseline"]
        rows.append(f"- {c['example']}, {c['baseline']}: proposed {c['proposed_wins']}, baseline {c['baseline_wins']}"
                    + (f" ({', '.join('`' + k + '`' for k in lost)})" if lost else ""))
    return "\n".join(rows)


def baselines_tuned(ftaudit, perturb):
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([ftaudit, "compare", "--methods", "proposed,rbfnn,fts,fteso", "--protocol", "tuned",
                              "--budget", "2" if perturb else "40", "--seed", "1", "--json",
                              "--out", os.path.join(tmp, "compare")],
                             check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    rows = ["| example | baseline | objective | tuned gains | baseline | proposed | ratio | proposed wins | "
            "settings evaluated: feasible, proposed wins, ratio range |",
            "|---|---|---|---|---|---|---|---|---|"]
    for r in j["tuned"]["results"]:
        gains = ", ".join(f"`{k}` = {fmt(v, 3)}" for k, v in r["gains"].items())
        b = "never" if r["baseline"] is None else fmt(r["baseline"], 3)
        ratio = "-" if r["ratio"] is None else fmt(r["ratio"], 3)
        feas = "" if r["feasible"] else " (no feasible gains)"
        e = r["evaluated_summary"]
        rng = "-" if e["ratio_min"] is None else f"{fmt(e['ratio_min'], 3)}–{fmt(e['ratio_max'], 3)}"
        rows.append(f"| {r['example']} | {r['method']} | `{r['objective']}` | {gains}{feas} | {b} | "
                    f"{fmt(r['proposed'], 3)} | {ratio} | {'yes' if r['proposed_wins'] else 'no'} | "
                    f"{e['feasible']}, {e['proposed_wins']}, {rng} |")
    rows += ["", "The proposed method wins (IAE and 1 % band) at the documented settings and tuned (both objectives); "
             "`settings_disagree` is the claims' not-reproducible outcome:", ""]
    for ex, by in j["summary"].items():
        for b, v in by.items():
            yn = {True: "yes", False: "no"}
            rows.append(f"- {ex.replace('_', '-')}, {b}: documented {yn[v['documented_wins']]}, tuned "
                        f"{yn[v['tuned_wins']]}, settings disagree {yn[v['settings_disagree']]}")
    return "\n".join(rows)


def baselines_sweep(ftaudit, perturb):
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([ftaudit, "compare", "--methods", "proposed,rbfnn,fts,fteso", "--protocol", "sweep",
                              "--budget", "2" if perturb else "40", "--objective", "iae_e1",
                              "--n", "4" if perturb else "64", "--seed", "1", "--json",
                              "--out", os.path.join(tmp, "compare")], check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    metrics = ["band_1pct_s", "iae_e1", "rms_e1_5_20s", "max_abs_e1_after_1s"]
    rows = ["| example | baseline | states refused / failed (proposed failed) | " +
            " | ".join(f"`{m}`: proposed wins (95 % CI)" for m in metrics) + " |",
            "|" + "---|" * (3 + len(metrics))]
    for s in j["sweep"]:
        for b, e in s["baselines"].items():
            cells = []
            for m in metrics:
                r = e[m]
                if r["compared"] == 0:
                    cells.append("-")
                else:
                    cells.append(f"{r['proposed_wins']}/{r['compared']} ({fmt(r['ci95'][0], 2)}–{fmt(r['ci95'][1], 2)})")
            rows.append(f"| {s['example']} | {b} | {e['refused_states']} / {e['failed_runs']} ({s['proposed_failed']}) | "
                        + " | ".join(cells) + " |")
    return "\n".join(rows)


def bounds_n_table(ftaudit, perturb):
    """The order-n table of Theorem 2, as `ftaudit bounds --n-table` prints it (numerical example)."""
    cmd = [ftaudit, "bounds", "--example", "numerical", "--n-table"]
    if perturb:
        cmd += ["--set", "control.k22=4.0000001"]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.rstrip("\n")
    return out + "\n\nReproduce: `ftaudit bounds --example numerical --n-table` (`--json` for the full enclosures)."


SIGN_TERMS = ["sin x1 of f1", "0.1 cos x1 of f1", "0.3 sin x1 of g1", "0.5 cos x1 of g1",
              "0.3 sin x2 of f2", "0.2 cos x2 of f2", "0.2 sin x2 of g2", "0.4 cos x2 of g2"]
FAST = ["--set", "sim.solver=dopri5", "--set", "sim.observer_solver=radau5", "--set", "sim.observer_splice=true"]


def sign_patterns(ftaudit, perturb):
    """The AETM run (sampled, the paper's initial state) for each of the 256 sign patterns of
    the numerical example's f1, g1, f2, g2 (plant.sign_flips): every one keeps Assumption 1."""
    import concurrent.futures

    tmp = tempfile.mkdtemp(prefix="ftaudit_signs_")

    def one(flips):  # each run owns its output directory (two at once: one lock each)
        cmd = [ftaudit, "simulate", "--example", "numerical", "--monitor", "sampled", "--trigger", "aetm", "--json",
               "--out", os.path.join(tmp, str(flips)), "--set", f"plant.sign_flips={flips}", *FAST]
        if perturb and flips == 0:
            cmd += ["--set", "trigger.lambda3=0.41"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        j = json.loads(p.stdout) if p.stdout.strip() else {}
        if p.returncode == 2 and "invalid init.x" in p.stderr:  # refused before the run
            j = {"status": "inadmissible: " + p.stderr.split("invalid ")[1].split(" =")[0]}
        return flips, p.returncode, j

    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            res = sorted(pool.map(one, range(256)), key=lambda r: r[0])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    ok = [(f, j) for f, rc, j in res if j.get("status") == "ok"]
    failed = [(f, j.get("status") or f"exit {rc}") for f, rc, j in res if j.get("status") != "ok"]
    viol = [f for f, j in ok if j.get("constraints_ok") is False]
    ev = sorted(j["events"] for _, j in ok)
    med = ev[len(ev) // 2] if ev else None
    near = [(f, j["events"]) for f, j in ok if abs(j["events"] - 715) <= 0.01 * 715]
    closest = min(ok, key=lambda fj: abs(fj[1]["events"] - 715)) if ok else None

    def flipped(f):
        return ", ".join(SIGN_TERMS[k] for k in range(8) if (f >> k) & 1) or "none (as printed)"

    by = {f: j for f, _, j in res}
    lines = ["| sign_flips | negated terms | status | events | saving | margin_e1 | band_05pct_s |",
             "|---|---|---|---|---|---|---|"]
    for f in (0, 1, 16, 17):  # the leading terms of f1 and f2 (g's leading term is the constant 1)
        j = by[f]
        sav = j.get("saving_percent")
        lines.append(f"| {f} | {flipped(f)} | {j.get('status')} | {j.get('events')} | "
                     f"{'—' if sav is None else fmt(sav, 3) + ' %'} | {fmt(j['margin_e1'], 3) if j.get('margin_e1') is not None else '—'} | "
                     f"{'—' if j.get('band_05pct_s') is None else fmt(j['band_05pct_s'], 3)} |")
    lines += [
        "",
        f"Over all 256 patterns: {len(ok)} runs end ok; "
        f"{sum(st.startswith('inadmissible') for _, st in failed)} make the paper's initial state inadmissible "
        "(x2(0) = 0 puts e2(0) = −α1(0) outside (−k_a2, k_b2), so Theorem 2 does not apply and the run is "
        f"refused); {sum(not st.startswith('inadmissible') for _, st in failed)} stop early otherwise"
        + (" (" + ", ".join(sorted(set(st for _, st in failed if not st.startswith("inadmissible")))) + ")"
           if any(not st.startswith("inadmissible") for _, st in failed) else "")
        + f"; {len(viol)} of the ok runs violate a barrier; the AETM count ranges over "
        f"[{ev[0]}, {ev[-1]}] (median {med}). {len(near)} pattern(s) give 715 within 1 %"
        + (f"; the closest is {closest[1]['events']} (sign_flips = {closest[0]}: {flipped(closest[0])})."
           if closest else "."),
        "",
        "Replay: `ftaudit simulate --example numerical --monitor sampled --trigger aetm --set plant.sign_flips=K "
        + " ".join(FAST) + " --json`.",
    ]
    return "\n".join(lines)


BENCH_RECORD = os.path.join(ROOT, "bench", "results", "current.json")


def order_n_regularised(ftaudit, perturb):
    """The order-n examples from the gentle start under control.sig_eps (a departure from the
    paper), sampled and continuous monitoring, Ts = 0.001."""
    gentle = gentle_start(ftaudit)
    lines = ["| example | monitor | control.sig_eps | status | stops at t | events | e1 sign changes | "
             "min inter-event | max \\|alpha_{n-1}\\| | max \\|u\\| | inside every barrier (margin_e > 0) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    cases = [(ex, sets, mon, eps) for ex, sets in (("chain", ["plant.n=3"]), ("motor-arm", []), ("chain", ["plant.n=4"]))
             for mon in ("sampled", "continuous") for eps in ("0.1", "0.01", "0.001")]
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets, mon, eps in cases:
            extra = sets + [gentle, "sim.Ts=0.001", f"sim.monitor={mon}", f"control.sig_eps={eps}"]
            if perturb and ex == "motor-arm" and mon == "continuous" and eps == "0.01":
                extra.append("sim.rtol=1.0000001e-8")
            j, _ = run_order_n(ftaudit, tmp, ex, extra)
            if not j["departures"]:
                raise SystemExit(f"docs_tables: {ex} with control.sig_eps={eps} lists no departure")
            lines.append(f"| {ex} (n = {j['n']}) | {mon} | {eps} | {j['status']} | {stop_cell(j)} | {j['events']} | "
                         f"{j['e1_sign_changes']} | {opt_cell(j['min_inter_event_s'], ' s')} | "
                         f"{fmt(j['max_abs_alpha'][-1], 3)} | {fmt(j['max_abs_u'], 3)} | {inside_cell(j)} |")
    lines += ["", "Replay: `ftaudit simulate --example chain --set plant.n=3 "
              f"--set {gentle} --set sim.Ts=0.001 --set control.sig_eps=EPS --monitor MONITOR --json` "
              "(`--example motor-arm` for the arm)."]
    return "\n".join(lines)


def order_n_event_counts(ftaudit, perturb):
    """docs/performance.md: the event counts of the bench's regularised continuous runs (chain of
    order 2 and 3, gentle start, control.sig_eps = 0.01, grid Ts = 0.001) over plant solvers and
    tolerances, split by when the events fall."""
    gentle = gentle_start(ftaudit)
    tols = {"cvode": ("1e-8", "1e-10", "1e-12"), "dopri5": ("1e-8", "1e-10", "1e-12", "1e-14")}
    lines = ["| n | sim.solver | sim.rtol (sim.atol) | events | in [0, 0.1 s) | in [2 s, 20 s] | solver steps |",
             "|---|---|---|---|---|---|---|"]
    counts = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in (2, 3):
            for solver, rtols in tols.items():
                for rtol in rtols:
                    atol = f"1e{int(rtol[2:]) - 2}"  # two decades below rtol
                    r = "1.0000001e-8" if perturb and n == 3 and solver == "dopri5" and rtol == "1e-8" else rtol
                    out = os.path.join(tmp, f"n{n}-{solver}-{rtol}")
                    cmd = [ftaudit, "simulate", "--example", "chain", "--monitor", "continuous", "--json", "--out", out]
                    for kv in (f"plant.n={n}", gentle, "sim.Ts=0.001", "control.sig_eps=0.01", f"sim.solver={solver}",
                               f"sim.rtol={r}", f"sim.atol={atol}"):
                        cmd += ["--set", kv]
                    j = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
                    if j["status"] != "ok":
                        raise SystemExit(f"docs_tables: {' '.join(cmd)} ended {j['status']}")
                    with open(os.path.join(out, "events.csv")) as f:
                        ts = [float(line.split(",")[0]) for line in f.readlines()[1:]]
                    if len(ts) != j["events"]:
                        raise SystemExit(f"docs_tables: {out}/events.csv has {len(ts)} events, the summary {j['events']}")
                    early, late = sum(t < 0.1 for t in ts), sum(t >= 2.0 for t in ts)
                    counts[(n, solver, rtol)] = (j["events"], early, late)
                    lines.append(f"| {n} | {solver} | {rtol} ({atol}) | {j['events']} | {early} | {late} | {j['steps']} |")
    tight = {n: counts[(n, "cvode", "1e-12")] for n in (2, 3)}
    share = tight[3][1] / tight[3][0]
    found = counts[(3, "dopri5", "1e-8")][0] / tight[3][0]
    lines += ["",
              f"At CVODE's tightest tolerance the order-3 run has {tight[3][0] / tight[2][0]:.1f}× the order-2 run's events "
              f"over the 20 s, {100 * share:.0f} % of them in its first 0.1 s, and {tight[3][2] / tight[2][2]:.1f}× over "
              f"[2 s, 20 s]. dopri5 at rtol 1e-8 gives {100 * found:.0f} % of that count for the order-3 run, and its "
              "count approaches CVODE's as the tolerance tightens.",
              "",
              f"Replay: `ftaudit simulate --example chain --monitor continuous --set plant.n=N --set {gentle} "
              "--set sim.Ts=0.001 --set control.sig_eps=0.01 --set sim.solver=SOLVER --set sim.rtol=RTOL "
              "--set sim.atol=ATOL --out DIR` (the events in DIR/events.csv)."]
    return "\n".join(lines)


WHOLE_RUN_SWEEPS = [("motor-arm", ["control.sig_eps=0.01", "sim.Ts=0.005"]),
                    ("chain", ["plant.n=3", "control.sig_eps=0.01"])]  # bench_sweep's sweeps of whole runs
WHOLE_RUN_BOX = ["e1=-0.05:0.05", "e2=-0.1:0.1", "e3=-0.1:0.1", "init.dhat=off"]  # their --range specs


def order3_whole_run_steps(ftaudit, perturb):
    """docs/performance.md: what one run of bench_sweep's order-3 sweeps of whole runs costs in plant
    steps, events and law evaluations (8 samples of each sweep replayed at three tolerances)."""
    rtols = ("1e-6", "1e-8", "1e-10")
    lines = ["| sweep of whole runs | sim.rtol | plant steps | events | law evaluations | right-hand sides | "
             "runs that reach 20 s |", "|---|---|---|---|---|---|---|"]
    mean = {}
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets in WHOLE_RUN_SWEEPS:
            d = os.path.join(tmp, ex)
            cmd = [ftaudit, "sweep", "--example", ex, "--n", "8", "--threads", "2", "--out", d]
            for kv in sets:
                cmd += ["--set", kv]
            for rg in WHOLE_RUN_BOX:
                cmd += ["--range", rg]
            subprocess.run(cmd, check=True, capture_output=True, text=True)
            with open(os.path.join(d, "scenario.toml"), encoding="utf-8") as f:
                toml = f.read()
            solver = re.search(r'^solver = "(\w+)"', toml, re.M).group(1)
            for rtol in rtols:
                tot = {"steps": 0, "events": 0, "law_evals": 0, "rhs_evals": 0}
                whole = 0
                for k in range(8):
                    r = "1.0000001e-8" if perturb and ex == "motor-arm" and rtol == "1e-8" and k == 0 else rtol
                    run = [ftaudit, "simulate", "--replay", f"{d}:{k}", "--set", f"sim.rtol={r}", "--no-files", "--json"]
                    j = json.loads(subprocess.run(run, capture_output=True, text=True).stdout)
                    whole += j["status"] == "ok" and j["t_final"] == 20.0
                    for key in tot:
                        tot[key] += j[key]
                mean[(ex, rtol)] = {key: v / 8 for key, v in tot.items()}
                m = mean[(ex, rtol)]
                lines.append(f"| {ex} ({', '.join(sets)}, {solver}) | {rtol} | {m['steps']:.0f} | {m['events']:.0f} | "
                             f"{m['law_evals']:.0f} | {m['rhs_evals']:.0f} | {whole} of 8 |")
            if ex == "motor-arm":
                lr = float(re.search(r"^motor_L = (\S+)", toml, re.M).group(1)) / \
                    float(re.search(r"^motor_R = (\S+)", toml, re.M).group(1))
    arm, chain = mean[("motor-arm", "1e-8")], mean[("chain", "1e-8")]
    lines += ["",
              f"At the sweeps' rtol 1e-8 a motor-arm run takes {arm['steps'] / chain['steps']:.1f}× the plant steps of a "
              f"chain run and {arm['steps'] / arm['events']:.0f} steps per event. A hundred times looser (1e-6) cuts its "
              f"steps {arm['steps'] / mean[('motor-arm', '1e-6')]['steps']:.1f}×, a hundred times tighter (1e-10) "
              f"multiplies them by {mean[('motor-arm', '1e-10')]['steps'] / arm['steps']:.1f}×, while the events stay "
              f"within {100 * max(abs(mean[('motor-arm', r)]['events'] / arm['events'] - 1) for r in rtols):.0f} %: "
              "the step is set by the accuracy of the fifth-order plant solver, not by the events (the arm's "
              f"electrical time constant L/R is {lr * 1000:g} ms).",
              "",
              "Replay: `ftaudit sweep --example EXAMPLE --n 8 --set KEY=VALUE ... "
              + " ".join(f"--range {rg}" for rg in WHOLE_RUN_BOX)
              + " --out DIR`, then `ftaudit simulate --replay DIR:K --set sim.rtol=RTOL --json` for K = 0..7."]
    return "\n".join(lines)


def event_checks(ftaudit, perturb):
    """docs/performance.md: continuous monitoring with the root functions also sampled inside
    each solver step (sim.event_checks = K): the paper's examples at K = 0, 4, 8, 16 and the
    regularised chain of order 3 (the bench's pair) under dopri5 at K = 0 and 8."""
    lines = ["| run | sim.solver | sim.event_checks | status | stops at t | events | found inside a step | "
             "min inter-event |",
             "|---|---|---|---|---|---|---|---|"]
    gentle = gentle_start(ftaudit)
    cases = [(ex, [], "cvode", k) for ex in ("numerical", "robot-arm") for k in (0, 4, 8, 16)]
    cases += [("chain", ["plant.n=3", gentle, "sim.Ts=0.001", "control.sig_eps=0.01"], solver, k)
              for solver, k in (("cvode", 0), ("dopri5", 0), ("dopri5", 8))]
    with tempfile.TemporaryDirectory() as tmp:
        for ex, sets, solver, k in cases:
            extra = sets + [f"sim.solver={solver}", "sim.monitor=continuous"]
            if k:
                extra.append(f"sim.event_checks={k}")
            if perturb and ex == "robot-arm" and k == 4:
                extra.append("sim.rtol=1.0000001e-8")
            j, _ = run_order_n(ftaudit, tmp, ex, extra)
            inside = j.get("interior_roots", 0)
            if k == 0 and "interior_roots" in j:
                raise SystemExit(f"docs_tables: {ex} without event checks reports interior_roots")
            name = ex if ex != "chain" else "chain n = 3, control.sig_eps = 0.01, gentle start"
            stop = "—" if j["status"] == "ok" else f"{fmt(j['fail_t'], 3)} s ({j['status']})"
            lines.append(f"| {name} | {solver} | {k} | {j['status']} | {stop} | {j['events']} | {inside} | "
                         f"{opt_cell(j['min_inter_event_s'], ' s')} |")
    lines += ["", "Replay: `ftaudit simulate --example EXAMPLE --monitor continuous --set sim.event_checks=K --json` "
              f"(the chain: `--example chain --set plant.n=3 --set {gentle} --set sim.Ts=0.001 --set "
              "control.sig_eps=0.01 --set sim.solver=SOLVER`)."]
    return "\n".join(lines)


def zeno_evidence(ftaudit, perturb):
    """docs/reconstruction.md, "Zeno": the paper's examples under continuous monitoring at the
    defaults (aetm and fixed thresholds, 20 s), the numerical example's 5-s run at rtol 1e-6..1e-12,
    and the burst of events around the numerical example's smallest inter-event time."""
    lines = ["| run (continuous monitoring, CVODE) | events | smallest inter-event time (at t) | "
             "transversal zero crossings of e1 | grid estimate of max \\|ϖ̇\\| | r(v − 1) |",
             "|---|---|---|---|---|---|"]

    def smallest(out):
        with open(os.path.join(out, "events.csv")) as f:
            rows = [line.split(",") for line in f.read().splitlines()[1:]]
        t = [float(r[0]) for r in rows]
        u = [float(r[1]) for r in rows]
        k = min(range(1, len(t)), key=lambda i: t[i] - t[i - 1])
        return t, u, k

    premise = []
    with tempfile.TemporaryDirectory() as tmp:
        burst = None
        cases = [(ex, trig, "20", "1e-8") for ex in ("numerical", "robot-arm") for trig in ("aetm", "fixed")]
        cases += [("numerical", "aetm", "5", rtol) for rtol in ("1e-6", "1e-8", "1e-10", "1e-12")]
        for ex, trig, t_end, rtol in cases:
            sets = ["--set", f"sim.t_end={t_end}", "--set", f"sim.rtol={rtol}"]
            if perturb and (t_end, rtol) == ("5", "1e-6"):
                sets += ["--set", "sim.rtol=3e-7"]  # the later --set wins
            j = run(ftaudit, os.path.join(tmp, f"{t_end}-{rtol}"), ex, "continuous", trig, sets)
            t, u, k = smallest(os.path.join(tmp, f"{t_end}-{rtol}", f"{ex}-continuous-{trig}"))
            if (ex, trig, t_end) == ("numerical", "aetm", "20"):
                burst = (t, u, k)
            p = j["parameters"]
            premise.append({"crossings": j["e1_transversal_crossings"], "rv": p["control.r"] * (p["control.v"] - 1)})
            name = ("numerical" if ex == "numerical" else "arm") + f", {trig}, {t_end} s, rtol {rtol}"
            lines.append(f"| {name} | {j['events']} | {fmt(j['min_inter_event_s'])} s (t = {t[k]:.4g} s) | "
                         f"{j['e1_transversal_crossings']} | {fmt(j['max_abs_varpi_dot'])} | "
                         f"{p['control.r'] * (p['control.v'] - 1):.3g} |")
    t, u, k = burst
    failing = all(c["crossings"] > 0 and c["rv"] < 0 for c in premise)
    a = k
    while a > 1 and t[a] - t[a - 1] < 1e-3:
        a -= 1
    b = k
    while b + 1 < len(t) and t[b + 1] - t[b] < 1e-3:
        b += 1
    seq = u[a:b + 1]
    crosses = min(seq) < 0 < max(seq)
    lines += ["",
              f"Around the numerical example's smallest inter-event time (aetm, 20 s) the events come in a burst: "
              f"{b - a + 1} events, each within 1 ms of the one before, over t = {t[a]:.5g}–{t[b]:.5g} s, "
              f"u from {fmt(seq[0], 3)} to {fmt(seq[-1], 3)} "
              + ("through 0" if crosses else "without a sign change")
              + f", the smallest \\|u\\| of the burst {fmt(min(abs(x) for x in seq))}.",
              "",
              ("Every run has r(v − 1) < 0 and transversal zero crossings of e1: the premise fails on each."
               if failing else "Not every run has both r(v − 1) < 0 and a transversal zero crossing of e1."),
              "",
              "Replay: `ftaudit simulate --example EXAMPLE --monitor continuous --trigger TRIGGER "
              "--set sim.t_end=T --set sim.rtol=RTOL` (the events in events.csv, the rest with `--json`)."]
    return "\n".join(lines)


def parameter_keys(ftaudit, perturb):
    """Every scenario key, grouped by its table, in key_help()'s order (`simulate --help-keys`)."""
    out = subprocess.run([ftaudit, "simulate", "--help-keys"], check=True, capture_output=True, text=True).stdout
    groups = {}
    for line in out.splitlines():
        if not line.startswith("  ") or " = " not in line:
            continue
        key = line.strip().split(" = ")[0]
        table, _, name = key.rpartition(".")
        groups.setdefault(table, []).append(name)
    if perturb:
        groups.setdefault("sim", []).append("moved")
    parts = [f"`{names[0]}`" if not table else f"`{table}.{{{','.join(names)}}}`" for table, names in groups.items()]
    return "; ".join(parts) + "."


def bounds_json(ftaudit, example, extra=()):
    """`ftaudit bounds --example EXAMPLE --json` with extra arguments, parsed."""
    cmd = [ftaudit, "bounds", "--example", example, "--json", *extra]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def bounds_numbers(ftaudit, perturb):
    """Theorem 2's numbers at theta = 0.5 for the numerical example, printed and corrected: each
    enclosure's upper end for a printed bound and lower end for a corrected one (the ends the
    report compares), to 4 significant digits; --perturb moves k22 to 4.1."""
    d = bounds_json(ftaudit, "numerical", ["--set", "control.k22=4.1"] if perturb else [])
    enc = {(e["id"], e["form"]): e["enclosure"] for e in d["entries"] if e.get("theta") == 0.5}

    def p(i):
        return f"{enc[(i, 'printed')][1]:.4g}"

    def c(i):
        return f"{enc[(i, 'corrected')][0]:.4g}"

    return (f"Numbers (numerical example, θ = 0.5): T printed {p('theorem2_T')} s, corrected {c('theorem2_T')} s; "
            f"ϱ printed {p('theorem2_rho')}, corrected {c('theorem2_rho')}; V* printed {p('theorem2_Xi')}, "
            f"corrected {c('theorem2_Xi')}, |e₁| ≤ {c('theorem2_e1_bound')} on Ξ (corrected; "
            "`ftaudit bounds --example numerical --json`).")


def outward(enclosure, digits):
    """[lo, hi] printed to `digits` significant digits, rounded outward (lo down, hi up): the
    printed interval contains the enclosure."""
    lo, hi = (decimal.Decimal(x) for x in enclosure)

    def rounded(x, mode):
        q = decimal.Decimal(1).scaleb(x.adjusted() - digits + 1)
        return x.quantize(q, rounding=mode)

    return f"[{rounded(lo, decimal.ROUND_FLOOR):E}, {rounded(hi, decimal.ROUND_CEILING):E}]".replace("E", "e")


def bounds_theorem1(ftaudit, perturb):
    """docs/bounds.md: D1 (branch and bound), vartheta, T1 printed and corrected and the |d~| bound
    after T1 at theta = 0.5 for the numerical example; --perturb moves observer.kd to 15.1."""
    d = bounds_json(ftaudit, "numerical", ["--set", "observer.kd=15.1"] if perturb else [])
    by = {(e["id"], e["form"]): e for e in d["entries"] if e.get("theta") in (None, 0.5)}
    D1 = by["theorem1_D1", "derived"]
    vt = by["theorem1_vartheta", "derived"]["enclosure"]
    T1p, T1c = by["theorem1_T1", "printed"]["enclosure"], by["theorem1_T1", "corrected"]["enclosure"]
    db = by["theorem1_error_bound", "corrected"]["enclosure"]
    lo, hi = D1["enclosure"]
    pi = decimal.Decimal("3.14159265358979323846264338327950288")  # 0.11 pi to 35 digits, exact enough
    holds = decimal.Decimal(lo) <= decimal.Decimal("0.11") * pi <= decimal.Decimal(hi)
    return (f"Result: **D₁ ∈ [{lo!r}, {hi!r}]**" + (" ∋ 0.11π" if holds else " ∌ 0.11π")
            + f", {D1['parameters']['evaluations']} evaluations; attained at t = {fmt(D1['parameters']['t_argmax_s'], 4)} s."
            f" Numbers (numerical example, ε = 0.5): ϑ ∈ {outward(vt, 12)}; T₁ printed "
            f"{fmt(T1p[1], 4)} s, corrected {fmt(T1c[0], 4)} s at θ = 0.5 (corrected / printed = "
            f"{fmt(T1c[0] / T1p[1], 4)}); |d̃| ≤ {fmt(db[1], 3)} after T₁ (`ftaudit bounds --example numerical "
            "--json`).")


def bounds_closed_loop(ftaudit, perturb):
    """docs/bounds.md: `ftaudit bounds --simulate` on both examples: per example the verdicts over
    theta, the latest observed reaching times and the shortest bounds they are compared with;
    --perturb moves control.k11 to 5.5."""
    lines = ["| example | verdicts over θ ∈ {0.25, 0.5, 0.75, 0.9} | observer in its set from (latest) | "
             "shortest T₁ | tracking error in Ξ from (latest) | shortest T₁ + T |",
             "|---|---|---|---|---|---|"]
    for ex, name in EXAMPLES:
        d = bounds_json(ftaudit, ex, ["--simulate"] + (["--set", "control.k11=5.5"] if perturb else []))
        (c,) = d["closed_loop"]
        ch = c["checks"]
        verdicts = sorted({x["observer"]["verdict"] for x in ch} | {x["controller"]["verdict"] for x in ch})
        lines.append(f"| {name} | {', '.join(verdicts)} | {fmt(max(x['observer']['t_reach_s'] for x in ch))} s | "
                     f"{fmt(min(x['observer']['T1_hi_s'] for x in ch))} s | "
                     f"{fmt(max(x['controller']['t_reach_s'] for x in ch))} s | "
                     f"{fmt(min(x['controller']['T_total_hi_s'] for x in ch))} s |")
    lines += ["", "Replay: `ftaudit bounds --example EXAMPLE --simulate --json` (`closed_loop[].checks`)."]
    return "\n".join(lines)


def lemma5_constant(ftaudit, perturb):
    """docs/lemmas.md: the certified sharp constant of Lemma 5 and the margin of the printed
    0.2785 over it (`ftaudit lemmas --only lemma5 --json`); --perturb prints one digit fewer."""
    cmd = [ftaudit, "lemmas", "--only", "lemma5", "--json"]
    (e,) = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)["entries"]
    lo, hi = e["sharp_constant"]
    m = e["margin_0.2785_minus_sharp"]
    exceeds = e["constant_0.2785_exceeds_sharp"] and e["sharp_constant_certified"]
    return (f"Result: c* ∈ [{lo!r}, {hi!r}] (width {hi - lo:.2g}), so **0.2785 "
            + ("exceeds" if exceeds else "does not exceed")
            + f" the sharp constant** by {outward(m, 3 if perturb else 4)}"
            + (": Lemma 5 is true, with little slack." if exceeds else ".")
            + " (`ftaudit lemmas --only lemma5 --json`)")


def bounds_theta_table(ftaudit, perturb):
    """docs/bounds.md: the theta trade-off of the numerical example (corrected forms, upper ends),
    from `ftaudit bounds --example numerical --table`; --perturb moves observer.kd to 15.1."""
    cmd = [ftaudit, "bounds", "--example", "numerical", "--table"] + (["--set", "observer.kd=15.1"] if perturb else [])
    rows = [line.split("\t") for line in subprocess.run(cmd, check=True, capture_output=True,
                                                         text=True).stdout.splitlines()]
    head, body = rows[0], rows[1:]
    col = {name: i for i, name in enumerate(head)}
    keys = ["theorem1_T1_hi", "theorem1_error_bound_hi", "theorem2_T_hi", "theorem2_T_total_hi", "theorem2_Xi_hi",
            "theorem2_e1_bound_hi"]
    lines = ["| θ | T₁ (s) | \\|d̃\\| bound | T (s) | T₁+T (s) | V* | \\|e₁\\| bound |", "|---|---|---|---|---|---|---|"]
    for r in body:
        if float(r[col["theta"]]) in (0.05, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99):
            lines.append("| " + " | ".join([fmt(float(r[col["theta"]]), 3)] + [fmt(float(r[col[k]]), 4) for k in keys])
                         + " |")
    return "\n".join(lines)


def event_spread(ftaudit, perturb):
    """docs/performance.md's spread table, from tests/answers/event_spread.json (written by
    tests/answers/event_spread.sh) and the answer files' unperturbed fixed-step counts."""
    with open(SPREAD, encoding="utf-8") as f:
        spread = json.load(f)
    if perturb:
        spread["numerical_sampled_aetm"] = spread["numerical_sampled_aetm"] + [max(spread["numerical_sampled_aetm"]) + 1]

    def span(case):
        v = spread[case]
        return f"{min(v)} – {max(v)}"

    def unperturbed(case):
        with open(os.path.join(ROOT, "tests", "answers", case + ".json"), encoding="utf-8") as f:
            return json.load(f)["events"]["value"]

    lines = ["| case | event counts over the settings |", "|---|---|"]
    for mon, label in (("continuous", "continuous"), ("sampled", "sampled")):
        for trig, tl in (("aetm", "AETM"), ("fixed", "fixed thresholds")):
            lines.append(f"| {label}, {tl} | {span(f'numerical_{mon}_{trig}')} |")
    for trig, tl in (("aetm", "AETM (x1(0) perturbations only)"), ("fixed", "fixed thresholds")):
        case = f"numerical_fixed-step_{trig}"
        lines.append(f"| fixed-step RK4, {tl} | {span(case)}, and {unperturbed(case)} unperturbed |")
    arm = {k: span(f"robot-arm_{k}") for k in ("sampled_aetm", "sampled_fixed", "continuous_aetm", "continuous_fixed")}
    lines += ["", f"The robot arm's counts: sampled {arm['sampled_aetm']} (AETM) and {arm['sampled_fixed']} (fixed "
              f"thresholds), continuous {arm['continuous_aetm']} and {arm['continuous_fixed']}."]
    return "\n".join(lines)


def record_figures():
    """The committed record bench/results/current.json and its figures by name, re-parsed from its
    raw stdout by scripts/bench_record.py; they must equal the record's own."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import bench_record

    with open(BENCH_RECORD, encoding="utf-8") as f:
        rec = json.load(f)
    figs = {}
    for r in rec["runs"]:
        parsed = bench_record.figures(r["program"], r["stdout"])
        if parsed != r["figures"]:
            raise SystemExit(f"docs_tables: {os.path.relpath(BENCH_RECORD, ROOT)}: the figures of {r['program']} "
                             "differ from its recorded stdout")
        figs.update({x["name"]: x for x in parsed})
    return rec, figs


def bench_figures(ftaudit, perturb):
    """docs/performance.md's figures, from the committed record bench/results/current.json alone
    (record_figures(); no benchmark runs here: timings do not repeat); --perturb moves the naive
    loop's median by 10 %."""
    rec, figs = record_figures()
    if perturb:
        figs["naive_ms"] = dict(figs["naive_ms"], value=figs["naive_ms"]["value"] * 1.1)

    def sig3(x):  # three significant digits, no exponent
        return f"{x:.0f}" if abs(x) >= 100 else fmt(x, 3)

    def v(name):
        return sig3(figs[name]["value"])

    def q(name, decimals=1):  # as the bench prints it
        return f"{figs[name]['ratio']:.{decimals}f}×"

    def x(name, decimals=1):
        return f"{figs[name]['value']:.{decimals}f}×"

    def rate(x):
        return f"{x:,.0f}".replace(",", " ")

    def run_cell(f, counts=False):  # a timed order-n run: its median, horizon, stop and events
        why = "" if f["status"] == "ok" else f["status"].replace("_", " ").replace("zeno", "Zeno") + ", "
        more = ""
        if counts:  # and its solver steps and law evaluations
            more = f", {f['steps']} solver steps" + (f", {f['law_evals']} law evaluations" if "law_evals" in f else "")
        return f"{sig3(f['value'])} ms to {fmt(f['horizon_s'], 3)} s ({why}{f['events']} events{more})"

    def status(n):
        return run_cell(figs[f"order_n_continuous_chain{n}_ms"])

    m = rec["machine"]
    cache = (rec.get("build") or {}).get("cmake_cache") or {}
    compiler = " ".join(x for x in (cache.get("CMAKE_CXX_COMPILER_ID"), cache.get("CMAKE_CXX_COMPILER_VERSION")) if x)
    sweep = figs["sweep_defaults_samples_per_s"]
    commit = rec["commit"][:7] + (" (dirty tree)" if rec["dirty"] else "")
    lines = [
        f"| run — commit {commit}, {rec['date'][:10]}, {m['nproc']} × {m['cpu_model']}, load "
        f"{m['loadavg_at_start'][0]:.2f} at the start | median | ratio to the naive loop / reference |",
        "|---|---|---|",
        f"| naive loop (`bench_simulate`) | {v('naive_ms')} ms | 1 |",
        f"| continuous, `dopri5` + `radau5`, one thread | {v('continuous_dopri5_radau5_ms')} ms | "
        f"{q('continuous_dopri5_radau5_ms')} |",
        f"| continuous, `dopri5` + `radau5`, two threads | {v('continuous_dopri5_radau5_2threads_ms')} ms | "
        f"{q('continuous_dopri5_radau5_2threads_ms')} |",
        f"| sampled, the sweep's settings | {v('sampled_sweep_settings_ms')} ms | {q('sampled_sweep_settings_ms')} |",
        f"| sweep defaults, 2 threads (`bench_sweep`) | {rate(sweep['value'])} samples/s | "
        f"{q('sweep_defaults_samples_per_s')} the reference solver "
        f"({rate(figs['sweep_reference_samples_per_s']['value'])} samples/s) |",
    ] + ([
        f"| order-3 sweeps, the same settings (`bench_sweep`) | motor-arm "
        f"{rate(figs['sweep_motor_arm_samples_per_s']['value'])} samples/s, chain n = 3 "
        f"{rate(figs['sweep_chain3_samples_per_s']['value'])} samples/s"
        + (f"; their runs stop early: mean horizon {fmt(figs['sweep_motor_arm_samples_per_s']['mean_horizon_s'])} s and "
           f"{fmt(figs['sweep_chain3_samples_per_s']['mean_horizon_s'])} s, "
           f"{figs['sweep_motor_arm_samples_per_s']['reach_end']} of {figs['sweep_motor_arm_samples_per_s']['samples']}"
           f" and {figs['sweep_chain3_samples_per_s']['reach_end']} of {figs['sweep_chain3_samples_per_s']['samples']}"
           " runs reach 20 s" if "mean_horizon_s" in figs["sweep_chain3_samples_per_s"] else "")
        + f" | {q('sweep_motor_arm_samples_per_s', 2)} and "
        f"{q('sweep_chain3_samples_per_s', 2)} the numerical example's sweep |"] if "sweep_chain3_samples_per_s" in figs
        else []) + [
        f"| order-3 sweep of whole runs (`bench_sweep`): {figs[k]['case']} | "
        f"{rate(figs[k]['value'])} samples/s; mean horizon {fmt(figs[k]['mean_horizon_s'], 3)} s, "
        f"{figs[k]['reach_end']} of {figs[k]['samples']} runs reach 20 s | target 500 samples/s"
        + (f"; the runs' evaluations alone allow at most {rate(figs[fk]['value'])} samples/s"
           if (fk := k.replace("_samples_per_s", "_floor_samples_per_s")) in figs else "") + " |"
        for k in ("sweep_chain3_whole_runs_samples_per_s", "sweep_motor_arm_whole_runs_samples_per_s") if k in figs] + [
        f"| order-n laws, one evaluation (`bench_order_n`) | n = 2: {v('laws_n2_us')} µs, n = 3: {v('laws_n3_us')} µs, "
        f"n = 6: {v('laws_n6_us')} µs | {q('laws_n3_us')} (n = 3), {q('laws_n6_us')} (n = 6) the cost at n = 2 |",
        f"| order-n loop, chain of order 2, sampled 20 s | {v('order_n_loop_chain2_sampled_ms')} ms | "
        f"{q('order_n_loop_chain2_sampled_ms', 2)} the n = 2 loop on the same system and solver (CVODE, "
        f"{v('n2_loop_sampled_ms')} ms) |",
        f"| order-n loop, continuous, gentle start (`bench_simulate`) | chain n = 2: {status(2)}; n = 3: {status(3)} | "
        f"n = 3 / n = 2: {x('order_n_continuous_3_over_2_whole')} whole runs, "
        f"{x('order_n_continuous_3_over_2_same_horizon', 0)} the same horizon, "
        f"{x('order_n_continuous_3_over_2_per_event')} per event"
        + (f", {x('order_n_continuous_3_over_2_per_step')} per solver step" if "order_n_continuous_3_over_2_per_step"
           in figs else "") + " |",
    ]
    if "order_n_continuous_reg_3_over_2_whole" in figs:
        def reg(name):
            return run_cell(figs[f"order_n_continuous_reg_{name}_ms"], counts=True)

        def split(suffix):  # the whole-run ratio as law evaluations times time per law evaluation
            key = f"order_n_continuous_reg{suffix}_3_over_2"
            if f"{key}_law_evals" not in figs:
                return ""
            return (f", {x(f'{key}_law_evals', 2)} the law evaluations, {x(f'{key}_per_law_eval', 2)} per law "
                    "evaluation")
        eps = figs["order_n_continuous_reg_chain3_ms"]["sig_eps"]
        lines.append(
            f"| the same, `control.sig_eps = {eps:g}` (a departure) | chain n = 2: {reg('chain2')}; n = 3: "
            f"{reg('chain3')}; motor-arm: {reg('motor_arm')} | n = 3 / n = 2: "
            f"{x('order_n_continuous_reg_3_over_2_whole')} whole runs (the same 20 s), "
            f"{x('order_n_continuous_reg_3_over_2_per_event', 2)} per event, "
            f"{x('order_n_continuous_reg_3_over_2_per_step')} per solver step{split('')} |")
    if "order_n_continuous_reg_dopri5_3_over_2_whole" in figs:
        lines.append(
            f"| the same, `sim.solver = dopri5` | chain n = 2: {reg('chain2_dopri5')}; n = 3: {reg('chain3_dopri5')} | "
            f"n = 3 / n = 2: {x('order_n_continuous_reg_dopri5_3_over_2_whole')} whole runs (the same 20 s), "
            f"{x('order_n_continuous_reg_dopri5_3_over_2_per_event', 2)} per event, "
            f"{x('order_n_continuous_reg_dopri5_3_over_2_per_step')} per solver step{split('_dopri5')} |")
    lines += [
        "",
        f"Numerical example, rtol {figs['simulate_rounds']['rtol']}. Each time is the median over interleaved rounds "
        "in one process",
        f"({v('simulate_rounds')} for `bench_simulate`'s single runs, {v('order_n_rounds')} for its order-n runs, "
        f"{v('laws_rounds')} for `bench_order_n`), each",
        "ratio the median of the rounds' ratios; the sweep row is one sweep with each solver. Built",
        (f"by {compiler}, " if compiler else "") + f"{cache.get('CMAKE_BUILD_TYPE') or 'build type unknown'}; "
        "the commands, raw outputs and machine are in `bench/results/current.json`.",
    ]
    return "\n".join(lines)


def bench_targets(ftaudit, perturb):
    """docs/performance.md's targets, as the benchmarks of the committed record printed them."""
    with open(BENCH_RECORD, encoding="utf-8") as f:
        out = {r["program"]: r["stdout"] for r in json.load(f)["runs"]}

    def match(program, pattern, what):
        m = re.search(pattern, out.get(program, ""))
        if not m:
            raise SystemExit(f"docs_tables: bench-targets: no {what} in the recorded {program} output")
        return m

    def grab(program, pattern, what):
        return match(program, pattern, what).group(1)

    rtol = grab("bench_simulate", r"numerical, rtol (\S+),", "tolerance")
    ms = float(grab("bench_simulate", r"target ([0-9.]+) ms", "single-run target")) + (1.0 if perturb else 0.0)
    rate = float(grab("bench_sweep", r"with the sweep defaults \(target ([0-9.]+)\)", "sweep target"))
    rate3 = float(grab("bench_sweep", r"samples/s \(target ([0-9.]+)\), ratio", "order-3 sweep target"))
    # The recorded figures the first two targets are met or missed by: the fastest single run
    # (two threads, libmvec) and the sweep with its defaults.
    _, figs = record_figures()
    fastest = float(grab("bench_simulate", r"two threads .*?\+ libmvec ([0-9.]+) \(x", "fastest single run"))
    sweep_rate = figs["sweep_defaults_samples_per_s"]["value"]
    # The order-3 target of #15 against the regularised pair (the runs of both orders that reach
    # 20 s) and the floor its law evaluations set: their count times one evaluation's cost.
    pair = r"chain n = {n}, continuous, sig_eps = 0.01 +([0-9.]+) ms .*?\(\w+, (\d+) events, \d+ solver steps, (\d+) law"
    t2, ev2, _ = (float(x) for x in match("bench_simulate", pair.format(n=2), "order-2 regularised run").groups())
    t3, ev3, laws3 = (float(x) for x in match("bench_simulate", pair.format(n=3), "order-3 regularised run").groups())
    whole = float(grab("bench_simulate", r"sig_eps = 0\.01 \(a departure\): whole runs x([0-9.]+)", "regularised ratio"))
    law_us = float(grab("bench_order_n", r"n=3 ([0-9.]+) \(x", "order-3 law cost"))
    floor_ms = laws3 * law_us / 1000.0
    # The order-3 sweeps of whole runs (their runs reach 20 s; the example defaults' runs stop early).
    w_chain, w_arm = (figs[f"sweep_{k}_whole_runs_samples_per_s"] for k in ("chain3", "motor_arm"))
    # Whole runs per second: the runs that reach 20 s over the sweep's wall time, which holds the
    # early stops' time as well (they add to the rate of samples, not to this one).
    def whole_rate(w):
        return w["value"] * w["reach_end"] / w["samples"]

    def verdict(w):
        return "met" if whole_rate(w) >= rate3 else "not met"

    met3 = "met" if all(verdict(w) == "met" for w in (w_chain, w_arm)) else "not met"
    ts_arm = float(re.search(r"sim\.Ts = ([0-9.]+),", w_arm["case"]).group(1))

    def sweep_cell(w):
        stops = w["samples"] - w["reach_end"]
        return (f"sweeps at {w['value']:.0f} samples/s, {whole_rate(w):.0f} whole runs/s ({w['reach_end']} of "
                f"{w['samples']} runs reach 20 s" + (f"; the other {stops} stop early" if stops else "") +
                f"): {verdict(w)}")
    # What the runs' evaluations alone allow (bench_sweep's floor of each whole-run sweep).
    floors = []
    for k, what in (("chain3", "the chain's"), ("motor_arm", "the motor-arm's")):
        f = figs.get(f"sweep_{k}_whole_runs_floor_samples_per_s")
        if f:
            floors.append((what, f))
    floor_lines = []
    if floors:
        floor_lines = ["  - the runs' evaluations alone bound these rates (`bench_sweep`'s floor: per run, its",
                       "    right-hand sides and law evaluations at their cost measured in the same run, one full",
                       "    evaluation per sampling instant and the others at the cheaper cost of the errors",
                       "    alone): " + "; ".join(
                           f"{what} {f['rhs_per_run']:.0f} right-hand sides and {f['laws_per_run']:.0f} law evaluations "
                           f"({f['full_per_run']:.0f} full) per run take {f['cpu_ms']:.3g} ms of CPU, at most "
                           f"{f['value']:.0f} samples/s on {f['threads']} threads" for what, f in floors)
                       + ";"]
        short = [what for what, f in floors if f["value"] < rate3]
        if short:
            floor_lines.append(f"    below {rate3:g} for {' and '.join(short)} sweep: there the target needs fewer "
                               "evaluations per run (fewer plant steps at the tolerance), not a faster loop;")
    return "\n".join([
        f"- a 20-s run of the numerical example under continuous monitoring at rtol {rtol} in ≤ {ms:g} ms",
        "  median, measured against a naive CVODE loop in the same run: "
        f"{'met' if fastest <= ms else 'not met'} at the record (the fastest",
        f"  setting, two threads and `sim.trig = libmvec`: {fastest:g} ms);",
        f"- ≥ {rate:g} samples/s on 2 cores for sampled-monitoring sweeps (1e5 samples in {1e5 / rate:g} s):",
        f"  {'met' if sweep_rate >= rate else 'not met'} at the record ({sweep_rate:.0f} samples/s with the sweep's "
        "defaults),",
        f"  and ≥ {rate3:g} samples/s for the sweeps of the examples of order 3: {met3} for whole runs (the runs",
        "  that reach 20 s over the sweep's wall time). From the examples' own defaults their runs stop at",
        "  a barrier in the transient; under the regularisation (a departure), from a small box:",
        f"  - the chain of order 3 {sweep_cell(w_chain)};",
        f"  - the motor-arm at Ts = {ts_arm:g} s {sweep_cell(w_arm)};",
        *floor_lines,
        f"- an order-3 continuous run within 3× the order-2 run's time (#15): {'met' if whole <= 3 else 'not met'}. "
        "The regularised",
        f"  pair, whose runs both reach 20 s, is at {whole:g}× ({fmt(t3, 3)} ms against {fmt(t2, 3)} ms),",
        f"  with {ev3 / ev2:.1f}× the events ({ev3:.0f} against {ev2:.0f}).",
        f"  The order-3 run's {laws3:.0f} law evaluations alone, at {law_us:g} µs each (`bench_order_n`),",
        f"  take {floor_ms:.0f} ms, {floor_ms / t2:.1f}× the order-2 run, before any solver work."])


CERTIFY_CASES = [("numerical", "aetm"), ("numerical", "fixed"), ("robot-arm", "aetm"), ("robot-arm", "fixed")]


def certify_results(ftaudit, perturb):
    """`ftaudit certify --t-end 20` at the defaults, both examples, both triggers (two at a time)."""
    cheap = ["--order", "10", "--substeps", "8", "--observer-substeps", "100"] if perturb else []

    def one(case):
        ex, trig = case
        cmd = [ftaudit, "certify", "--example", ex, "--trigger", trig, "--t-end", "20", *cheap, "--json"]
        return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(one, CERTIFY_CASES))

    def iv(x, digits=3):
        return f"[{fmt(x[0], digits)}, {fmt(x[1], digits)}]"

    lines = ["| example | trigger | certified horizon | events | stop: sample, instant, cause | "
             "condition at the stop | widths at the horizon (x1, x2, d̃) | e1 at the horizon | min margins (e1, e2) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for (ex, trig), j in zip(CERTIFY_CASES, runs):
        st = j["stop"]
        horizon = fmt(j["certified_horizon_s"], 4) + " s" + (" (reached)" if j["reached_t_end"] else "")
        stop = "—" if st is None else f"{st['sample']}, {fmt(st['t_s'], 4)} s, {st['cause']}"
        cond = "—" if st is None or st["cause"] != "undecided_trigger" else iv(st["condition"])
        h = j["at_horizon"]
        widths = f"{fmt(h['width_x1'])}, {fmt(h['width_x2'])}, {fmt(h['width_d_tilde'])}"
        m = j["min_margin_lower"]
        # e1 = x1 - sin t at the horizon, from the midpoint of x1's enclosure (x_d = sin t)
        e1 = (h["x1"][0] + h["x1"][1]) / 2 - math.sin(j["certified_horizon_s"])
        lines.append(f"| {ex} | {trig} | {horizon} | {j['events']} | {stop} | {cond} | {widths} | {fmt(e1)} | "
                     f"{fmt(m['e1'], 4)}, {fmt(m['e2'], 4)} |")
    lines += ["", "Replay: `ftaudit certify --example EXAMPLE --trigger TRIGGER --t-end 20 --json` (the defaults: "
              "order 12, 16 plant and 1000 FTDO steps per sampling period)."]
    return "\n".join(lines)


BLOCKS = {"reconstruction-results": ("docs/reconstruction.md", reconstruction_results),
          "sign-patterns": ("docs/reconstruction.md", sign_patterns),
          "baselines-defaults": ("docs/baselines.md", baselines_defaults),
          "baselines-documented": ("docs/baselines.md", baselines_documented),
          "baselines-tuned": ("docs/baselines.md", baselines_tuned),
          "baselines-sweep": ("docs/baselines.md", baselines_sweep),
          "reconstruction-kick": ("docs/reconstruction.md", reconstruction_kick),
          "order-n-results": ("docs/reconstruction.md", order_n_results),
          "order-n-tolerance": ("docs/reconstruction.md", order_n_tolerance),
          "order-n-continuous": ("docs/reconstruction.md", order_n_continuous),
          "order-n-regularised": ("docs/reconstruction.md", order_n_regularised),
          "parameter-keys": ("docs/reconstruction.md", parameter_keys),
          "bounds-n-table": ("docs/bounds.md", bounds_n_table),
          "certify-results": ("docs/certify.md", certify_results),
          "bounds-numbers": ("docs/bounds.md", bounds_numbers),
          "event-spread": ("docs/performance.md", event_spread),
          "bench-figures": ("docs/performance.md", bench_figures),
          "bench-targets": ("docs/performance.md", bench_targets),
          "order-n-event-counts": ("docs/performance.md", order_n_event_counts),
          "event-checks": ("docs/performance.md", event_checks),
          "order3-whole-run-steps": ("docs/performance.md", order3_whole_run_steps),
          "zeno-evidence": ("docs/reconstruction.md", zeno_evidence),
          "bounds-theorem1": ("docs/bounds.md", bounds_theorem1),
          "bounds-closed-loop": ("docs/bounds.md", bounds_closed_loop),
          "bounds-theta-table": ("docs/bounds.md", bounds_theta_table),
          "lemma5-constant": ("docs/lemmas.md", lemma5_constant)}
SLOW_BLOCKS = {"certify-results"}  # run only when named by --block, or with --all
MARKERS = {"bounds-n-table": ("<!-- bounds n-table begin -->", "<!-- bounds n-table end -->")}


def markers(name):
    if name in MARKERS:
        return MARKERS[name]
    return f"<!-- docs_tables.py: {name} begin -->", f"<!-- docs_tables.py: {name} end -->"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ftaudit", required=True)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--check", action="store_true")
    g.add_argument("--write", action="store_true")
    ap.add_argument("--perturb", action="store_true")
    ap.add_argument("--block", action="append", choices=sorted(BLOCKS), help="only this block (repeatable)")
    ap.add_argument("--all", action="store_true", help="every block, the slow ones (%s) too" % ", ".join(sorted(SLOW_BLOCKS)))
    a = ap.parse_args()
    ftaudit = os.path.abspath(a.ftaudit)
    bad, checked, unmoved = 0, 0, []
    for name, (doc, make) in BLOCKS.items():
        if a.block and name not in a.block:
            continue
        if not a.block and not a.all and name in SLOW_BLOCKS:
            print(f"docs_tables: skipped the slow block {name} (--block {name} or --all)")
            continue
        path = os.path.join(ROOT, doc)
        begin, end = markers(name)
        if not all(m in open(path, encoding="utf-8").read() for m in (begin, end)):
            print(f"docs_tables: {doc} has no block {name}")
            bad += 1
            unmoved.append(name)
            continue
        want = "\n" + make(ftaudit, a.perturb) + "\n"
        text = open(path, encoding="utf-8").read()  # read after the runs: edits made meanwhile stay
        i, j = text.index(begin) + len(begin), text.index(end)
        checked += 1
        if a.write:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text[:i] + want + text[j:])
            print(f"docs_tables: wrote {name} in {doc}")
        elif text[i:j] != want:
            source = "the record's numbers (bench/results/current.json)" if name.startswith("bench-") else \
                "the build's numbers"
            print(f"docs_tables: {doc}: block {name} differs from {source} (scripts/docs_tables.py --write)")
            for k, (x, y) in enumerate(zip(text[i:j].splitlines(), want.splitlines())):
                if x != y:
                    print(f"  line {k}: doc   {x}\n  line {k}: build {y}")
            bad += 1
        elif a.perturb:
            unmoved.append(name)
    if not a.write:
        print("docs_tables: " + ("ok" if not bad else f"{bad} block(s) differ"))
    if a.check and a.perturb:  # the twin's verdict: CTest passes the twin on this line alone
        if unmoved:
            print(f"docs_tables: under --perturb these blocks hold the doc's text: {', '.join(unmoved)}")
        elif checked:
            print(f"docs_tables: every block differs under --perturb ({checked} of {checked})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
