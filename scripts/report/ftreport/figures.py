"""Figures of the report, drawn by gnuplot (pngcairo) from the runs' CSVs.

The paper's Figures 1-8 (numerical example) and 9-16 (robot arm): x1 against
x_d with the constraint band, x2 against α1 = x2 − e2 with its band, e1 and e2
with their barriers, d and d̂, the observer error d − d̂, the control input u
(held) and ϖ, and the inter-event times.  Then the sweeps (settling time against
the initial error, margin and inter-event histograms), the bounds' θ trade-off
and the sensitivity plots.  The comparison of Section 4.1: Figures 1-6 with every method of the
compare run overlaid, and |e1| on a log scale (compare_figures).  Each figure's data (.dat) and gnuplot script (.gp)
are kept beside its PNG so it can be redrawn.  A figure whose data is missing is
listed with the reason, never drawn from invented numbers.
"""
from __future__ import annotations

import csv
import math
import os
import re
import shutil
import subprocess

from .rules import Missing

MAX_POINTS = 3000


def _q(s: str) -> str:
    return "'" + str(s).replace("'", "''") + "'"


def _thin(xs, ys):
    n = len(xs)
    if n <= MAX_POINTS:
        return xs, ys
    step = math.ceil(n / MAX_POINTS)
    idx = list(range(0, n, step))
    if idx[-1] != n - 1:
        idx.append(n - 1)
    return [xs[i] for i in idx], [ys[i] for i in idx]


class Plotter:
    def __init__(self, fig_dir, note):
        self.dir = fig_dir
        self.note = note
        self.gnuplot = shutil.which("gnuplot")
        self.figs = []

    def missing(self, fid, title, paper_fig, reason, runs):
        self.figs.append({"id": fid, "title": title, "paper_figure": paper_fig, "file": None,
                          "status": "missing", "reason": reason, "runs": runs, "path": None})

    def plot(self, fid, title, paper_fig, runs, series, xlabel="t [s]", ylabel="",
             logy=False, logx=False, kind="lines", xtics=None, extra=()):
        """series: list of (label, xs, ys, style) with style one of lines, dashed,
        points, steps, boxes."""
        if not self.gnuplot:
            return self.missing(fid, title, paper_fig, "gnuplot is not installed", runs)
        dat = os.path.join(self.dir, fid + ".dat")
        png = os.path.join(self.dir, fid + ".png")
        gp = os.path.join(self.dir, fid + ".gp")
        blocks = []
        with open(dat, "w") as f:
            for label, xs, ys, style in series:
                pts = [(x, y) for x, y in zip(xs, ys)
                       if isinstance(x, (int, float)) and isinstance(y, (int, float))
                       and math.isfinite(x) and math.isfinite(y) and (not logy or y > 0)
                       and (not logx or x > 0)]
                if not pts:
                    continue
                xs2, ys2 = _thin([p[0] for p in pts], [p[1] for p in pts])
                f.write("# %s\n" % label)
                for x, y in zip(xs2, ys2):
                    f.write("%.10g %.10g\n" % (x, y))
                f.write("\n\n")
                blocks.append((label, style))
        if not blocks:
            return self.missing(fid, title, paper_fig, "no finite data points to plot", runs)
        styles = {"lines": "with lines lw 1.6", "dashed": "with lines dt 2 lw 1.2",
                  "points": "with points pt 7 ps 0.7", "steps": "with steps lw 1.2",
                  "boxes": "with boxes fs solid 0.6", "impulses": "with impulses lw 1"}
        lines = [
            "reset",  # the scripts run in one gnuplot process (flush): no state from the last one
            "set encoding utf8",
            "set terminal pngcairo size 860,400 font 'DejaVu Sans,10' noenhanced",
            "set output %s" % _q(png),
            "set title %s" % _q(title),
            "set xlabel %s" % _q(xlabel),
            "set ylabel %s" % _q(ylabel),
            "set grid", "set key top right box opaque",
        ]
        if logy:
            lines.append("set logscale y")
        if logx:
            lines.append("set logscale x")
        if xtics:
            lines.append("set xtics (%s) rotate by -20" % ", ".join(
                "%s %d" % (_q(lbl), i) for i, lbl in enumerate(xtics)))
        lines.extend(extra)
        if any(st == "boxes" for _, st in blocks):
            lines.append("set boxwidth 0.9 relative")
        plots = ["%s index %d using 1:2 %s title %s" % (_q(os.path.basename(dat)), i, styles[st], _q(lbl))
                 for i, (lbl, st) in enumerate(blocks)]
        lines.append("plot " + ", \\\n     ".join(plots))
        with open(gp, "w") as f:
            f.write("\n".join(lines) + "\nunset output\n")
        # drawn in one gnuplot process by flush()
        self.figs.append({"id": fid, "title": title, "paper_figure": paper_fig,
                          "file": os.path.join("figures", fid + ".png"), "status": "pending",
                          "reason": None, "runs": runs, "path": png, "gp": gp})

    def flush(self):
        pending = [f for f in self.figs if f["status"] == "pending"]
        if pending:
            try:
                subprocess.run([self.gnuplot] + [os.path.basename(f["gp"]) for f in pending], cwd=self.dir,
                               capture_output=True, text=True, timeout=300)
            except (OSError, subprocess.TimeoutExpired):
                pass
        for f in pending:
            gp = f.pop("gp")
            png = f["path"]
            if not (os.path.isfile(png) and os.path.getsize(png) > 0):
                # redraw alone to learn why (an error stops a batch)
                try:
                    p = subprocess.run([self.gnuplot, os.path.basename(gp)], cwd=self.dir,
                                       capture_output=True, text=True, timeout=60)
                    err = "gnuplot exit %d: %s" % (p.returncode, p.stderr.strip()[-300:])
                except (OSError, subprocess.TimeoutExpired) as exc:
                    err = "gnuplot failed: %s" % exc
                if not (os.path.isfile(png) and os.path.getsize(png) > 0):
                    f.update({"status": "missing", "file": None, "reason": err})
                    continue
            f["status"] = "ok"


def _param(summary, names, default):
    """A scenario parameter from a run's JSON (searched in its parameter block)."""
    if not isinstance(summary, dict):
        return default, "paper"
    blocks = [summary]
    for k in ("parameters", "params", "scenario", "config"):
        if isinstance(summary.get(k), dict):
            blocks.append(summary[k])
            for sub in summary[k].values():
                if isinstance(sub, dict):
                    blocks.append(sub)
    for b in blocks:
        for n in names:
            v = b.get(n)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                return float(v), "run"
    return default, "paper"


def example_figures(P, files, summaries, run, prefix, first_fig, example_label, paper_params):
    s = summaries.get(run)
    if s is None:
        for i, t in enumerate(["x1", "x2", "e1", "e2", "d", "dtilde", "u", "events"]):
            P.missing("%s_fig%02d_%s" % (prefix, first_fig + i, t), "%s: Figure %d" % (example_label, first_fig + i),
                      "Figure %d" % (first_fig + i), "run %s failed or is missing" % run, [run])
        return
    ka1, _ = _param(s, ["barrier.ka1", "ka1", "k_a1"], paper_params["ka1"])
    kb1, _ = _param(s, ["barrier.kb1", "kb1", "k_b1"], paper_params["kb1"])
    ka2, _ = _param(s, ["barrier.ka2", "ka2", "k_a2"], paper_params["ka2"])
    kb2, _ = _param(s, ["barrier.kb2", "kb2", "k_b2"], paper_params["kb2"])

    def col(name, kind="traj"):
        return files.table(run, kind).column(name)

    specs = [
        ("x1", "x1 and x_d with the constraint band x_d − k_a1 < x1 < x_d + k_b1",
         lambda: [("x1", col("t"), col("x1"), "lines"), ("x_d", col("t"), col("x_d"), "dashed"),
                  ("x_d − k_a1", col("t"), [v - ka1 for v in col("x_d")], "dashed"),
                  ("x_d + k_b1", col("t"), [v + kb1 for v in col("x_d")], "dashed")], ""),
        ("x2", "x2 and α1 = x2 − e2 with the band α1 − k_a2 < x2 < α1 + k_b2",
         lambda: [("x2", col("t"), col("x2"), "lines"),
                  ("α1", col("t"), [a - b for a, b in zip(col("x2"), col("e2"))], "dashed"),
                  ("α1 − k_a2", col("t"), [a - b - ka2 for a, b in zip(col("x2"), col("e2"))], "dashed"),
                  ("α1 + k_b2", col("t"), [a - b + kb2 for a, b in zip(col("x2"), col("e2"))], "dashed")], ""),
        ("e1", "tracking error e1 with its barrier (−k_a1, k_b1)",
         lambda: [("e1", col("t"), col("e1"), "lines"),
                  ("−k_a1", col("t"), [-ka1] * len(col("t")), "dashed"),
                  ("k_b1", col("t"), [kb1] * len(col("t")), "dashed")], ""),
        ("e2", "error e2 with its barrier (−k_a2, k_b2)",
         lambda: [("e2", col("t"), col("e2"), "lines"),
                  ("−k_a2", col("t"), [-ka2] * len(col("t")), "dashed"),
                  ("k_b2", col("t"), [kb2] * len(col("t")), "dashed")], ""),
        ("d", "disturbance d and its estimate d̂ (FTDO, eq. 18)",
         lambda: [("d", col("t"), col("d"), "lines"), ("d̂", col("t"), col("d_hat"), "dashed")], ""),
        ("dtilde", "observer error d̃ = d − d̂ and the 0.5 % band of max|d|",
         lambda: _dtilde(col), ""),
        ("u", "control input: applied (held) u and ϖ (eq. 47)",
         lambda: [("u (held)", col("t"), col("u"), "steps"), ("ϖ", col("t"), col("varpi"), "dashed")], ""),
        ("events", "inter-event times t_{k+1} − t_k",
         lambda: _intervals(files, run), "inter-event time [s]"),
    ]
    for i, (tag, title, fn, ylabel) in enumerate(specs):
        n = first_fig + i
        fid = "%s_fig%02d_%s" % (prefix, n, tag)
        full_title = "%s (paper Figure %d): %s" % (example_label, n, title)
        try:
            series = fn()
        except Missing as exc:
            P.missing(fid, full_title, "Figure %d" % n, str(exc), [run])
            continue
        P.plot(fid, full_title, "Figure %d" % n, [run], series,
               ylabel=ylabel, xlabel="t [s]" if tag != "events" else "t_k [s]")


def _dtilde(col):
    t, d, dh = col("t"), col("d"), col("d_hat")
    dt = [a - b for a, b in zip(d, dh)]
    band = 0.005 * max(abs(v) for v in d if math.isfinite(v))
    return [("d − d̂", t, dt, "lines"), ("+0.5 % max|d|", t, [band] * len(t), "dashed"),
            ("−0.5 % max|d|", t, [-band] * len(t), "dashed")]


def _intervals(files, run):
    tab = files.table(run, "event")
    tk = tab.column("t_k")
    if tab.has("interval"):
        iv = tab.column("interval")
    else:
        iv = [math.nan] + [b - a for a, b in zip(tk, tk[1:])]
    return [("inter-event time", tk, iv, "impulses")]


def _hist(values, bins=30):
    vals = [v for v in values if isinstance(v, (int, float)) and math.isfinite(v)]
    if not vals:
        raise Missing("no finite values for the histogram")
    lo, hi = min(vals), max(vals)
    if hi <= lo:
        return [lo], [len(vals)]
    w = (hi - lo) / bins
    counts = [0] * bins
    for v in vals:
        counts[min(bins - 1, int((v - lo) / w))] += 1
    return [lo + (i + 0.5) * w for i in range(bins)], counts


def _find_col(tab, *needles, exclude=()):
    for h in tab.header:
        n = h.lower()
        if all(s in n for s in needles) and not any(x in n for x in exclude):
            return h
    return None


def _sample_tables(files, run):
    """(main per-sample table, baseline table or None) of a sweep's --out DIR."""
    import glob
    d = files.out_dirs.get(run)
    main = files.table(run, "sample")
    base = None
    if d:
        hits = sorted(glob.glob(os.path.join(d, "**", "samples.csv"), recursive=True),
                      key=lambda f: (f.count(os.sep), f))
        hits = [h for h in hits if "baseline" in os.path.relpath(h, d).lower() or "finite" in os.path.relpath(h, d).lower()]
        if hits:
            from .data import Table
            base = Table(hits[0])
    return main, base


def _settle_cols(tab):
    return [h for h in tab.header if "settl" in h.lower() or h.lower().startswith("band_")]


def _init_col(tab):
    return (_find_col(tab, "coord", "e1") or _find_col(tab, "e1", "0", exclude=("margin", "band"))
            or _find_col(tab, "init", "err") or _find_col(tab, "x1", "0"))


def sweep_figures(P, files, run_results):
    for run, label in (("sweep_num", "numerical"), ("sweep_arm", "robot arm")):
        fid = "%s_settling" % run
        title = "%s sweep: settling time against the initial error, proposed design and finite-time baseline" % label
        if run not in run_results or not run_results[run].ok:
            reason = run_results[run].error if run in run_results else "not run"
            P.missing(fid, title, None, "run %s failed: %s" % (run, reason), [run])
            continue
        try:
            tab, base = _sample_tables(files, run)
        except Missing as exc:
            P.missing(fid, title, None, str(exc), [run])
            continue
        xcol = _init_col(tab)
        ycols = _settle_cols(tab)
        pick = [c for c in ycols if "05" in c] or ycols[:1]
        if xcol and pick:
            series = [("proposed: " + pick[0], [abs(v) for v in tab.cols[xcol]], tab.cols[pick[0]], "points")]
            if base is not None:
                bx, by = _init_col(base), [c for c in _settle_cols(base) if c == pick[0]] or _settle_cols(base)[:1]
                if bx and by:
                    series.append(("finite-time baseline: " + by[0], [abs(v) for v in base.cols[bx]],
                                   base.cols[by[0]], "points"))
            P.plot(fid, title, None, [run], series, xlabel="|%s| (initial)" % xcol, ylabel="settling time [s]")
        else:
            P.missing(fid, title, None, "per-sample CSV has no initial-error/settling columns (columns: %s)"
                      % ", ".join(tab.header), [run])
        for tag in ("margin_e1", "margin_e2"):
            h = _find_col(tab, tag, exclude=("t_",))
            if h is None:
                P.missing("%s_hist_%s" % (run, tag), "%s sweep: histogram of %s" % (label, tag), None,
                          "per-sample CSV has no %s column" % tag, [run])
                continue
            xs, cs = _hist(tab.cols[h])
            P.plot("%s_hist_%s" % (run, tag), "%s sweep: histogram of the minimum barrier %s" % (label, tag),
                   None, [run], [(h, xs, cs, "boxes")], xlabel=h, ylabel="samples")
    run = "sweep_num_cont"
    if run in run_results and run_results[run].ok:
        try:
            tab = files.table(run, "sample")
            h = _find_col(tab, "min", "inter") or _find_col(tab, "inter")
            if h is None:
                raise Missing("per-sample CSV has no inter-event column (columns: %s)" % ", ".join(tab.header))
            xs, cs = _hist(tab.cols[h])
            P.plot("sweep_cont_hist_inter_event", "continuous monitoring sweep: histogram of the minimum inter-event time",
                   None, [run], [(h, xs, cs, "boxes")], xlabel=h + " [s]", ylabel="samples")
        except Missing as exc:
            P.missing("sweep_cont_hist_inter_event", "histogram of the minimum inter-event time", None, str(exc), [run])
    else:
        P.missing("sweep_cont_hist_inter_event", "histogram of the minimum inter-event time", None,
                  "run %s failed or missing" % run, [run])


def observer_figure(P, summaries):
    run, fid = "observer_sweep", "observer_sweep_settling"
    title = "observer alone: settling time against |d̃(0)| (12 decades), fixed-time FTDO and finite-time baseline"
    s = summaries.get(run)
    if not isinstance(s, dict):
        return P.missing(fid, title, None, "run %s failed or missing" % run, [run])
    series = []
    for key, label in (("fixed_time", "fixed-time FTDO (eq. 18)"), ("finite_time", "finite-time baseline (c2 = 0)")):
        runs = s.get(key, {}).get("runs") if isinstance(s.get(key), dict) else None
        if isinstance(runs, list):
            xs = [abs(r.get("d0")) for r in runs if isinstance(r.get("d0"), (int, float))]
            ys = [r.get("settle_s") for r in runs if isinstance(r.get("d0"), (int, float))]
            series.append((label, xs, [y if isinstance(y, (int, float)) else math.nan for y in ys], "points"))
    if not series:
        return P.missing(fid, title, None, "the observer sweep output has no fixed_time/finite_time runs", [run])
    P.plot(fid, title, None, [run], series, xlabel="|d̃(0)|", ylabel="settling time [s]", logx=True, logy=True)


def _find_tradeoff(obj, path=""):
    """A list of rows (dicts) with a 'theta' and numeric columns, the longest found."""
    best = None
    if isinstance(obj, list) and len(obj) >= 3 and all(isinstance(r, dict) and "theta" in r for r in obj):
        best = (obj, path)
    if isinstance(obj, dict):
        for k, v in obj.items():
            c = _find_tradeoff(v, path + "." + k)
            if c is None:
                continue
            named, best_named = "trade" in c[1], best is not None and "trade" in best[1]
            if best is None or (named and not best_named) or (named == best_named and len(c[0]) > len(best[0])):
                best = c
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            if isinstance(v, (dict, list)):
                c = _find_tradeoff(v, path + "[%d]" % i)
                if c and best is None:
                    best = c
    return best


def _num_of(v):
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v)
    if isinstance(v, list) and len(v) == 2 and all(isinstance(x, (int, float)) for x in v):
        return float(v[1])   # upper end of an enclosure
    return None


def tradeoff_figures(P, summaries):
    for run, label in (("bounds_num", "numerical"), ("bounds_arm", "robot arm")):
        fid = "%s_theta_tradeoff" % run
        s = summaries.get(run)
        if s is None:
            P.missing(fid, "%s: θ trade-off of the bounds" % label, None, "run %s failed or missing" % run, [run])
            continue
        found = _find_tradeoff(s)
        if not found:
            P.missing(fid, "%s: θ trade-off of the bounds" % label, None,
                      "the bounds output has no table of rows with 'theta'", [run])
            continue
        rows, path = found
        groups = {}
        for r in rows:
            th = _num_of(r.get("theta"))
            if th is None:
                continue
            tag = "/".join(str(r[k]) for k in ("id", "form") if k in r)
            for k, v in r.items():
                if k in ("theta", "id", "form"):
                    continue
                y = _num_of(v)
                if y is None:
                    continue
                name = (tag + ":" if tag else "") + k
                groups.setdefault(name, ([], []))
                groups[name][0].append(th)
                groups[name][1].append(y)
        series = [(n, xs, ys, "lines") for n, (xs, ys) in sorted(groups.items()) if len(xs) >= 2][:10]
        if not series:
            P.missing(fid, "%s: θ trade-off" % label, None, "table %s has no numeric columns" % path, [run])
            continue
        P.plot(fid, "%s: bounds against θ (table %s; upper ends of the enclosures)" % (label, path.lstrip(".")),
               None, [run], series, xlabel="θ", ylabel="bound (log scale)", logy=True)


def sensitivity_figures(P, sens_rows):
    by = {}
    for r in sens_rows:
        by.setdefault((r["example"], r["parameter"], r["label"]), []).append(r)
    for (example, name, label), rows in by.items():
        fid = "sens_%s_%s" % (example.replace("-", "_"), re.sub(r"[^A-Za-z0-9]", "_", name))
        ok = [r for r in rows if r["status"] == "ok"]
        if len(ok) < 1:
            P.missing(fid, "%s: sensitivity to %s" % (example, label), None,
                      "every run was rejected or failed: %s" % (rows[0]["reason"] or "")[:300],
                      [r["run"] for r in rows])
            continue
        xt = [r["value"] for r in rows]
        series = []
        for m in ("events",):
            xs = [i for i, r in enumerate(rows) if r["status"] == "ok" and isinstance(r["metrics"].get(m), (int, float))]
            ys = [rows[i]["metrics"][m] for i in xs]
            series.append(("AETM events", xs, ys, "lines"))
        P.plot(fid, "%s: trigger count against %s (others at their defaults)" % (example, label), None,
               [r["run"] for r in rows], series, xlabel=label, ylabel="events", xtics=xt)
        fid2 = fid + "_settling"
        s2 = []
        for m, lab in (("settling_time_e1_s", "settling e1"), ("observer_settling_s", "observer settling")):
            xs = [i for i, r in enumerate(rows) if r["status"] == "ok" and isinstance(r["metrics"].get(m), (int, float))]
            s2.append((lab, xs, [rows[i]["metrics"][m] for i in xs], "lines"))
        P.plot(fid2, "%s: settling times against %s" % (example, label), None,
               [r["run"] for r in rows], s2, xlabel=label, ylabel="time [s]", xtics=xt)


def reader_figures(P, files, summaries, paper_events):
    """The figures a reader needs beyond the paper's: |e1| on a log scale (where convergence and
    the differences between runs live), the first second zoomed, and an event raster."""
    runs = [r for r in ("num_sampled", "num_cont") if r in summaries]
    labels = {"num_sampled": "sampled (Ts = 0.01 s)", "num_cont": "continuous monitoring",
              "arm_sampled": "robot arm, sampled", "arm_cont": "robot arm, continuous"}
    if not runs:
        P.missing("num_log_abs_e1", "numerical example: |e1| on a log scale", None, "no numerical run", [])
    else:
        try:
            series = []
            for r in runs:
                t, e1 = files.table(r, "traj").column("t"), files.table(r, "traj").column("e1")
                series.append(("|e1|, " + labels[r], t, [abs(v) for v in e1], "lines"))
            xd = files.table(runs[0], "traj").column("x_d")
            band = 0.005 * max(abs(v) for v in xd if math.isfinite(v))
            t0 = files.table(runs[0], "traj").column("t")
            series.append(("0.5 % of max|x_d|", t0, [band] * len(t0), "dashed"))
            P.plot("num_log_abs_e1", "numerical example: |e1| on a log scale with the 0.5 % band", None, runs,
                   series, ylabel="|e1| (log scale)", logy=True)
        except Missing as exc:
            P.missing("num_log_abs_e1", "numerical example: |e1| on a log scale", None, str(exc), runs)
        try:
            r = runs[0]
            t = files.table(r, "traj").column("t")
            keep = [i for i, v in enumerate(t) if v <= 1.0]
            e1, e2 = files.table(r, "traj").column("e1"), files.table(r, "traj").column("e2")
            P.plot("num_first_second", "numerical example, the first second: e1 and e2 (%s)" % labels[r], None, [r],
                   [("e1", [t[i] for i in keep], [e1[i] for i in keep], "lines"),
                    ("e2", [t[i] for i in keep], [e2[i] for i in keep], "lines")], ylabel="error")
        except Missing as exc:
            P.missing("num_first_second", "numerical example, the first second", None, str(exc), runs)
    raster_runs = [r for r in ("num_sampled", "num_cont", "arm_sampled", "arm_cont") if r in summaries]
    series = []
    for i, r in enumerate(raster_runs):
        try:
            tk = files.table(r, "event").column("t_k")
        except Missing:
            continue
        series.append(("%s: %d events" % (labels[r], len(tk)), tk, [i + 1] * len(tk), "points"))
    if series:
        note = "" if paper_events is None else "; the paper prints %s for the numerical example" % paper_events
        P.plot("event_raster", "control updates t_k of each run (one row per run%s)" % note, None, raster_runs,
               series, xlabel="t_k [s]", ylabel="run", extra=("set yrange [0.5:%g]" % (len(series) + 1.5),
                                                              "set ytics 1"))
    else:
        P.missing("event_raster", "event raster", None, "no event tables", raster_runs)


def tornado_figure(P, sens_rows, summaries, metric="events", example="numerical", paper_value=None):
    """Each unstated parameter's one-at-a-time range of the trigger count (others at their
    defaults), as horizontal bars against the default run's count and the paper's."""
    by = {}
    for r in sens_rows:
        if r["example"] != example or r["status"] != "ok":
            continue
        v = r["metrics"].get(metric)
        if isinstance(v, (int, float)) and math.isfinite(v):
            by.setdefault(r["label"], []).append(v)
    fid = "tornado_%s_%s" % (example.replace("-", "_"), metric)
    title = "%s: %s over each unstated parameter's range (one at a time)" % (example, metric)
    if not by or not P.gnuplot:
        return P.missing(fid, title, None, "no sensitivity rows" if by == {} else "gnuplot is not installed", [])
    bars = sorted(((min(v), max(v), k) for k, v in by.items()), key=lambda b: b[1] - b[0])
    base = summaries.get("num_sampled", {}).get(metric) if example == "numerical" else None
    dat = os.path.join(P.dir, fid + ".dat")
    png = os.path.join(P.dir, fid + ".png")
    gp = os.path.join(P.dir, fid + ".gp")
    with open(dat, "w") as f:
        for i, (lo, hi, _) in enumerate(bars):
            f.write("%d %.10g %.10g\n" % (i, lo, hi))
    lines = ["reset", "set encoding utf8", "set terminal pngcairo size 860,%d font 'DejaVu Sans,10' noenhanced" %
             (160 + 28 * len(bars)), "set output %s" % _q(png), "set title %s" % _q(title),
             "set xlabel %s" % _q(metric), "set grid x", "set key bottom right box opaque",
             "set ytics (%s)" % ", ".join("%s %d" % (_q(k), i) for i, (_, _, k) in enumerate(bars)),
             "set yrange [-0.7:%g]" % (len(bars) - 0.3), "set style fill solid 0.6"]
    marks = [v for v in (base, paper_value) if isinstance(v, (int, float))]
    lo_x, hi_x = min([b[0] for b in bars] + marks), max([b[1] for b in bars] + marks)
    pad = 0.05 * (hi_x - lo_x or 1.0)
    lines.append("set xrange [%g:%g]" % (lo_x - pad, hi_x + pad))  # the paper's value is always in view
    plots = ["%s using (($2+$3)/2):1:2:3:($1-0.35):($1+0.35) with boxxyerror title 'one-at-a-time range'"
             % _q(os.path.basename(dat))]
    for val, lab, dt in ((base, "default run", 2), (paper_value, "paper", 3)):
        if isinstance(val, (int, float)):
            lines.append("set arrow from %g, graph 0 to %g, graph 1 nohead dt %d lw 1.5" % (val, val, dt))
            plots.append("NaN title %s" % _q("%s: %g (dashed line)" % (lab, val)))
    lines.append("plot " + ", \\\n     ".join(plots))
    with open(gp, "w") as f:
        f.write("\n".join(lines) + "\nunset output\n")
    P.figs.append({"id": fid, "title": title, "paper_figure": None, "file": os.path.join("figures", fid + ".png"),
                   "status": "pending", "reason": None, "runs": [r["run"] for r in sens_rows], "path": png, "gp": gp})


# ------------------------------------------------- the comparison of Section 4.1 (Figures 1-6)
COMPARE_RUN = "compare_tuned"
# (example as in the CSV names, figure-id prefix, label, the paper's figure numbers or None)
COMPARE_EXAMPLES = (("numerical", "cmp_num", "numerical example", 1),
                    ("robot-arm", "cmp_arm", "robot arm", None))
COMPARE_TAGS = ("fig01_x1", "fig02_x2", "fig03_e1", "fig04_e2", "fig05_d", "fig06_dtilde", "log_abs_e1")


def compare_figure_ids(prefix):
    """The ids of one example's comparison figures (Figures 1-6 and the log-scale |e1| panel)."""
    return ["%s_%s" % (prefix, t) for t in COMPARE_TAGS]


def _compare_methods(summaries, out_dir, example):
    """The methods of the compare run, in its order, and the trajectory CSV of each (None when
    the run wrote none for it)."""
    import glob
    s = summaries.get(COMPARE_RUN)
    methods = list(s.get("methods", [])) if isinstance(s, dict) else []
    if not methods and out_dir:
        pre = "trajectory_%s_" % example
        methods = sorted(os.path.basename(f)[len(pre):-4] for f in glob.glob(os.path.join(out_dir, pre + "*.csv")))
    paths = {}
    for m in methods:
        f = os.path.join(out_dir, "trajectory_%s_%s.csv" % (example, m)) if out_dir else None
        paths[m] = f if f and os.path.isfile(f) else None
    return methods, paths


def compare_figures(P, files, summaries, paper_params):
    """Figures 1-6 as the paper draws them, every method of the compare run overlaid, from its
    documented-protocol trajectories (DIR/trajectory_<example>_<method>.csv), and |e1| on a log
    scale. Each method's series is labelled `<method>: ...`, so that compare_figure_problems can
    check that none is missing. A method without a trajectory is left out and named in the title
    (the check then rejects the figure)."""
    from .data import Table
    out_dir = files.out_dirs.get(COMPARE_RUN)
    ka1, kb1 = paper_params["ka1"], paper_params["kb1"]
    ka2, kb2 = paper_params["ka2"], paper_params["kb2"]
    for example, prefix, label, first in COMPARE_EXAMPLES:
        ids = compare_figure_ids(prefix)
        methods, paths = _compare_methods(summaries, out_dir, example)
        tabs = {}
        for m in methods:
            if paths[m]:
                try:
                    tabs[m] = Table(paths[m])
                except (OSError, Missing):
                    pass
        if not tabs:
            for fid in ids:
                P.missing(fid, "%s: comparison figure %s" % (label, fid), None,
                          "run %s wrote no trajectory for %s" % (COMPARE_RUN, example), [COMPARE_RUN])
            continue
        absent = [m for m in methods if m not in tabs]
        note = "" if not absent else " (no trajectory: %s)" % ", ".join(absent)
        ref = tabs[next(m for m in methods if m in tabs)]

        def per_method(fn, style="lines"):
            out = []
            for m in methods:
                if m in tabs:
                    lab, xs, ys = fn(m, tabs[m])
                    out.append(("%s: %s" % (m, lab), xs, ys, style))
            return out

        def estimate(m, t):
            dh = t.column("d_hat")
            if all(v == 0.0 for v in dh):
                return "no estimate (d̂ = 0)", t.column("t"), dh
            return "d̂", t.column("t"), dh

        def obs_error(m, t):
            dt = [abs(a - b) for a, b in zip(t.column("d"), t.column("d_hat"))]
            no = all(v == 0.0 for v in t.column("d_hat"))
            return ("|d| (no estimate)" if no else "|d − d̂|"), t.column("t"), dt

        t0, xd = ref.column("t"), ref.column("x_d")
        band05 = 0.005 * max(abs(v) for v in xd if math.isfinite(v))
        specs = [
            ("x1 of each method, x_d and the constraint band x_d − k_a1 < x1 < x_d + k_b1",
             lambda: per_method(lambda m, t: ("x1", t.column("t"), t.column("x1"))) +
             [("x_d", t0, xd, "dashed"), ("x_d − k_a1", t0, [v - ka1 for v in xd], "dashed"),
              ("x_d + k_b1", t0, [v + kb1 for v in xd], "dashed")], "x1", False),
            ("x2 of each method", lambda: per_method(lambda m, t: ("x2", t.column("t"), t.column("x2"))), "x2", False),
            ("tracking error e1 of each method with its barrier (−k_a1, k_b1)",
             lambda: per_method(lambda m, t: ("e1", t.column("t"), t.column("e1"))) +
             [("−k_a1", t0, [-ka1] * len(t0), "dashed"), ("k_b1", t0, [kb1] * len(t0), "dashed")], "e1", False),
            ("error e2 of each method (its own x2 − α1) with the barrier (−k_a2, k_b2)",
             lambda: per_method(lambda m, t: ("e2", t.column("t"), t.column("e2"))) +
             [("−k_a2", t0, [-ka2] * len(t0), "dashed"), ("k_b2", t0, [kb2] * len(t0), "dashed")], "e2", False),
            ("disturbance d and each method's estimate",
             lambda: [("d", t0, ref.column("d"), "lines")] + per_method(estimate, "dashed"), "d, d̂", False),
            ("observer error |d − d̂| of each method (log scale)", lambda: per_method(obs_error),
             "|d − d̂| (log scale)", True),
            ("|e1| of each method on a log scale with the 0.5 % band of max|x_d|",
             lambda: per_method(lambda m, t: ("|e1|", t.column("t"), [abs(v) for v in t.column("e1")])) +
             [("0.5 % of max|x_d|", t0, [band05] * len(t0), "dashed")], "|e1| (log scale)", True),
        ]
        for i, (fid, (title, fn, ylabel, logy)) in enumerate(zip(ids, specs)):
            paper = "Figure %d" % (first + i) if first is not None and i < 6 else None
            full = "%s, %s: %s%s" % (label, "paper " + paper if paper else "comparison", title, note)
            try:
                series = fn()
            except Missing as exc:
                P.missing(fid, full, paper, str(exc), [COMPARE_RUN])
                continue
            P.plot(fid, full, paper, [COMPARE_RUN], series, ylabel=ylabel, logy=logy)


def figure_series(fig_dir, fid):
    """The labels of the series a drawn figure's data file holds (each with at least one point)."""
    path = os.path.join(fig_dir, fid + ".dat")
    labels, cur, n = [], None, 0
    with open(path) as f:
        for line in f:
            if line.startswith("# "):
                if cur is not None and n:
                    labels.append(cur)
                cur, n = line[2:].rstrip("\n"), 0
            elif line.strip():
                n += 1
    if cur is not None and n:
        labels.append(cur)
    return labels


def compare_figure_problems(figs, fig_dir, methods, prefix):
    """What is wrong with one example's comparison figures: a figure not drawn, or a method of
    `methods` without a series in it. Empty: every figure exists and overlays every method."""
    by = {f["id"]: f for f in figs}
    problems = []
    for fid in compare_figure_ids(prefix):
        f = by.get(fid)
        if f is None or f.get("status") != "ok" or not os.path.isfile(os.path.join(fig_dir, fid + ".png")):
            problems.append("%s: not drawn (%s)" % (fid, (f or {}).get("reason") or "absent"))
            continue
        carried = {lab.split(":", 1)[0] for lab in figure_series(fig_dir, fid) if ":" in lab}
        for m in methods:
            if m not in carried:
                problems.append("%s: no series for %s" % (fid, m))
    return problems


def compare_sensitivity_figures(P, summaries):
    """Per baseline: the IAE ratio (baseline / proposed) at every feasible setting the tuned
    protocol evaluated (the search for each objective, in its order; evaluation 1 is the
    documented default), per example. Above 1 the proposed method tracks better."""
    s = summaries.get(COMPARE_RUN)
    results = (s.get("tuned") or {}).get("results") if isinstance(s, dict) else None
    records = s.get("records", []) if isinstance(s, dict) else []
    for b in ("rbfnn", "fts", "fteso"):
        fid = "cmp_sens_%s" % b
        title = "%s: IAE ratio %s / proposed at every feasible setting the tuned protocol evaluated" % (b, b)
        if not isinstance(results, list):
            P.missing(fid, title, None, "run %s has no tuned results" % COMPARE_RUN, [COMPARE_RUN])
            continue
        series, xs_all = [], []
        for r in results:
            if r.get("method") != b or not isinstance(r.get("evaluated"), list):
                continue
            ex = r.get("example")
            p = next((q.get("iae_e1") for q in records if q.get("method") == "proposed" and q.get("example") == ex),
                     None)
            if not isinstance(p, (int, float)) or p <= 0:
                continue
            pts = [(i + 1, e["iae_e1"] / p) for i, e in enumerate(r["evaluated"])
                   if e.get("feasible") and isinstance(e.get("iae_e1"), (int, float))]
            if not pts:
                continue
            xs_all += [x for x, _ in pts]
            wins = sum(1 for _, q in pts if q > 1.0)
            series.append(("%s, search on %s: proposed wins at %d of %d" % (ex, r.get("objective"), wins, len(pts)),
                           [x for x, _ in pts], [q for _, q in pts], "points"))
        if not series:
            P.missing(fid, title, None, "no feasible evaluation of %s in run %s" % (b, COMPARE_RUN), [COMPARE_RUN])
            continue
        series.append(("ratio 1 (above: the proposed method wins)", [1, max(xs_all)], [1.0, 1.0], "dashed"))
        P.plot(fid, title, None, [COMPARE_RUN], series, xlabel="evaluation of the search (1: documented default)",
               ylabel="IAE %s / IAE proposed (log scale)" % b, logy=True,
               extra=("set offsets 0.5, 0.5, graph 0.08, graph 0.08", "set key below"))


def certify_figures(P, files, run_results, run="certify_num"):
    """The certified tube of the paper's run (`ftaudit certify --tube`): per sampling period the
    enclosure of e1 and of e2 over the whole period (lower and upper bounds as steps) with the
    barriers, over the certified horizon."""
    for e, (ka, kb) in (("e1", ("ka1", "kb1")), ("e2", ("ka2", "kb2"))):
        fid = "certify_tube_%s" % e
        title = "certified tube of %s (enclosure over each sampling period) and its barrier" % e
        if run not in run_results or not run_results[run].ok:
            reason = run_results[run].error if run in run_results else "not run"
            P.missing(fid, title, None, "run %s failed: %s" % (run, reason), [run])
            continue
        try:
            tab = files.table(run, "tube")
            t = tab.column("t_s")
            lo, hi = tab.column("%s_period_lo" % e), tab.column("%s_period_hi" % e)
            a, b = tab.column(ka), tab.column(kb)
        except Missing as exc:
            P.missing(fid, title, None, str(exc), [run])
            continue
        P.plot(fid, title, None, [run],
               [("%s: lower bound" % e, t, lo, "steps"), ("%s: upper bound" % e, t, hi, "steps"),
                ("−%s" % ka, t, [-v for v in a], "dashed"), (kb, t, b, "dashed")],
               ylabel=e, extra=("set offsets 0, 0, %g, %g" % (0.1 * max(b, default=1), 0.1 * max(a, default=1)),))


BOX_COLOURS = {"safe": "#2ca02c", "violating": "#d62728", "undecided": "#9a9a9a"}


def certify_box_figure(P, run_results, run="certify_box"):
    """Box mode (`ftaudit certify --box-around HW --boxes-csv`): the (e1(0), e2(0)) plane around
    the paper's initial state, each box coloured by its outcome (the box centres as points carry
    the legend)."""
    fid = "certify_box_plane"
    title = "certify --box: boxes of initial errors around the paper's state, by outcome over 0.2 s"
    res = run_results.get(run)
    if res is None or not res.ok:
        return P.missing(fid, title, None, "run %s failed: %s" % (run, res.error if res else "not run"), [run])
    path = os.path.join(res.out_dir or "", "boxes.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        b = [[float(r[k]) for k in ("e1_lo", "e1_hi", "e2_lo", "e2_hi")] + [r["outcome"]] for r in rows]
    except (OSError, KeyError, ValueError) as exc:
        return P.missing(fid, title, None, "run %s wrote no boxes CSV: %s" % (run, exc), [run])
    # the offsets from the box's centre (the plane spans a few 1e-6: absolute values would not
    # resolve in the tics)
    x0 = 0.5 * (min(r[0] for r in b) + max(r[1] for r in b))
    y0 = 0.5 * (min(r[2] for r in b) + max(r[3] for r in b))
    extra = ["set object %d rect from %.17g,%.17g to %.17g,%.17g fc rgb '%s' fs solid 0.5 border lc rgb 'black'"
             % (i, r[0] - x0, r[2] - y0, r[1] - x0, r[3] - y0, BOX_COLOURS.get(r[4], "#000000"))
             for i, r in enumerate(b, start=1)]
    hx = 0.55 * (max(r[1] for r in b) - min(r[0] for r in b)) or 1e-12
    hy = 0.55 * (max(r[3] for r in b) - min(r[2] for r in b)) or 1e-12
    extra += ["set xrange [%.17g:%.17g]" % (-hx, hx), "set yrange [%.17g:%.17g]" % (-hy, hy)]
    series = []
    for name in ("safe", "violating", "undecided"):
        pts = [r for r in b if r[4] == name]
        series.append(("%s (%d)" % (name, len(pts)), [0.5 * (r[0] + r[1]) - x0 for r in pts],
                       [0.5 * (r[2] + r[3]) - y0 for r in pts], "points"))
    P.plot(fid, title, None, [run], series, xlabel="e1(0) − %.10g" % x0, ylabel="e2(0) − %.10g" % y0,
           extra=extra)


def order_n_figures(P, run_results):
    """The chain of order n = 2..6 from the gentle start, sampled and continuous: the horizon
    each run reached, and its wall time (the run's own wall_s; machine-dependent)."""
    series_h, series_c = [], []
    runs = []
    for mon in ("sampled", "continuous"):
        ns, hs, cs = [], [], []
        for n in range(2, 7):
            rid = "cost_chain%d_%s" % (n, mon)
            runs.append(rid)
            res = run_results.get(rid)
            j = res.stdout_json if res is not None and res.ok else None
            if not isinstance(j, dict):
                continue
            h = j.get("t_final") if j.get("status") == "ok" else j.get("fail_t")
            w = j.get("wall_s")
            if isinstance(h, (int, float)) and isinstance(w, (int, float)):
                ns.append(n)
                hs.append(h)
                cs.append(1e3 * w)
        series_h.append((mon, ns, hs, "lines"))
        series_c.append((mon, ns, cs, "lines"))
    xt = ["set xtics 1"]
    P.plot("order_n_horizon", "chain of order n from e2(0) = 0.1, Ts = 0.001: the horizon each run reaches (20 s: the "
           "whole run)", None, runs, series_h, xlabel="n", ylabel="t reached [s]", logy=True, extra=xt)
    P.plot("order_n_cost", "chain of order n from e2(0) = 0.1, Ts = 0.001: wall time of the run to that horizon "
           "(this machine)", None, runs, series_c, xlabel="n", ylabel="wall time [ms]", logy=True, extra=xt)


def make_all(fig_dir, files, summaries, run_results, sens_rows, reg, note):
    P = Plotter(fig_dir, note)
    pp = reg.get("paper_params", {"ka1": 0.9, "kb1": 0.9, "ka2": 6.0, "kb2": 6.0})
    example_figures(P, files, summaries, "num_sampled", "num", 1, "numerical example", pp)
    example_figures(P, files, summaries, "arm_sampled", "arm", 9, "robot arm", pp)
    sweep_figures(P, files, run_results)
    certify_figures(P, files, run_results)
    certify_box_figure(P, run_results)
    observer_figure(P, summaries)
    tradeoff_figures(P, summaries)
    sensitivity_figures(P, sens_rows)
    paper_events = reg.get("paper_numbers", {}).get("events")
    reader_figures(P, files, summaries, paper_events)
    tornado_figure(P, sens_rows, summaries, paper_value=paper_events)
    compare_figures(P, files, summaries, pp)
    compare_sensitivity_figures(P, summaries)
    order_n_figures(P, run_results)
    P.flush()
    for f in P.figs:
        f.pop("gp", None)
        if f["status"] != "ok":
            note("figure %s not made: %s" % (f["id"], (f["reason"] or "")[:140]))
    return P.figs
