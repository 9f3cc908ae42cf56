"""Reading the outputs of ftaudit commands: the trajectory and events CSVs
written under --out DIR, and the metric functions rules may call (each computed
from those files, never typed in).  JSON keys are looked up strictly by
rules.lookup_key.

Column names are matched after normalisation (lower case, only [a-z0-9]), with
synonyms, so `d_hat`, `dhat` and `d̂` all name the observer estimate.
"""
from __future__ import annotations

import csv
import glob
import math
import os
import re

from .rules import Missing, Ref, RuleError

# Canonical column -> accepted normalised spellings.
COLUMN_SYNONYMS = {
    "t": ["t", "time", "ts"],
    "x1": ["x1"], "x2": ["x2"],
    "x_d": ["xd", "x1d", "ref", "yd"],
    "e1": ["e1"], "e2": ["e2"],
    "d": ["d", "dist", "disturbance"],
    "d_hat": ["dhat", "d̂", "destimate", "dest"],
    "u": ["u", "uheld", "control"],
    "varpi": ["varpi", "ϖ", "w", "ubar", "varpi1"],
    "V": ["v", "lyapunov"],
    "alpha1": ["alpha1", "α1", "a1"],
    "t_k": ["tk", "t", "time", "eventtime"],
    "u_k": ["uk", "u"],
    "interval": ["interevent", "intereventtime", "interval", "dt", "intereventtimes",
                 "intereventtimes", "intereventtimesec"],
}


def norm(name: str) -> str:
    return re.sub(r"[^a-z0-9ϖα̂]", "", name.strip().lower())


class Table:
    """A numeric CSV as columns."""

    def __init__(self, path: str):
        self.path = path
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(f) if r and not r[0].lstrip().startswith("#")]
        if not rows:
            raise Missing("%s is empty" % path)
        self.header = [h.strip() for h in rows[0]]
        self.cols = {h: [] for h in self.header}
        for r in rows[1:]:
            for h, v in zip(self.header, r):
                try:
                    self.cols[h].append(float(v))
                except ValueError:
                    self.cols[h].append(math.nan)
        self.n = len(rows) - 1

    def column(self, canonical: str) -> list:
        names = {norm(h): h for h in self.header}
        for syn in [norm(canonical)] + COLUMN_SYNONYMS.get(canonical, []):
            if syn in names:
                return self.cols[names[syn]]
        raise Missing("%s has no column %r (columns: %s)"
                      % (self.path, canonical, ", ".join(self.header)))

    def has(self, canonical: str) -> bool:
        try:
            self.column(canonical)
            return True
        except Missing:
            return False


def find_csv(out_dir: str, kind: str) -> str | None:
    """The trajectory ('traj') or events ('event') CSV under a run's --out DIR."""
    if not out_dir or not os.path.isdir(out_dir):
        return None
    # shallowest first: DIR/samples.csv before DIR/baseline/samples.csv
    files = sorted(glob.glob(os.path.join(out_dir, "**", "*.csv"), recursive=True),
                   key=lambda f: (f.count(os.sep), f))
    if kind == "event":
        hits = [f for f in files if "event" in os.path.basename(f).lower()]
    elif kind == "traj":
        hits = [f for f in files if "traj" in os.path.basename(f).lower()]
        if not hits:
            hits = [f for f in files if "event" not in os.path.basename(f).lower()
                    and "sample" not in os.path.basename(f).lower()]
    else:
        hits = [f for f in files if kind in os.path.basename(f).lower()]
    return hits[0] if hits else None


class RunFiles:
    """Lazy access to the CSVs of the runs (run id -> out dir)."""

    def __init__(self, out_dirs: dict):
        self.out_dirs = out_dirs
        self._cache = {}

    def table(self, run: str, kind: str) -> Table:
        key = (run, kind)
        if key not in self._cache:
            path = find_csv(self.out_dirs.get(run), kind)
            if path is None:
                raise Missing("run %s wrote no %s CSV under %s"
                              % (run, kind, self.out_dirs.get(run)))
            self._cache[key] = Table(path)
        return self._cache[key]


def _run_id(x) -> str:
    if isinstance(x, Ref) and not x.path:
        return x.run
    if isinstance(x, str):
        return x
    raise RuleError("expected a run name, got %r" % (x,))


def _finite(xs):
    return [x for x in xs if not math.isnan(x)]


def settle_time(t, y, band):
    """First time after which |y| <= band at every remaining sample; None if the
    last sample is outside the band."""
    if not t:
        return None
    last_out = None
    for i in range(len(t)):
        if not (abs(y[i]) <= band):
            last_out = i
    if last_out is None:
        return t[0]
    if last_out == len(t) - 1:
        return None
    return t[last_out + 1]


def make_functions(files: RunFiles):
    """The functions rules may call.  Each records what it computed as evidence."""

    def rec(trace, run, what, value):
        item = {"run": run, "key": what, "value": value}
        if item not in trace.evidence:
            trace.evidence.append(item)
        return value

    def col(trace, run, name, kind="traj"):
        rid = _run_id(run)
        return files.table(rid, kind).column(name)

    def f_max_abs(trace, run, name, after=None, kind="traj", before=None):
        rid = _run_id(run)
        tab = files.table(rid, kind)
        y = tab.column(name)
        if after is not None or before is not None:
            t = tab.column("t" if kind == "traj" else "t_k")
            y = [yy for tt, yy in zip(t, y) if (after is None or tt >= after)
                 and (before is None or tt < before)]
        y = _finite(y)
        if not y:
            raise Missing("no samples of %s in run %s" % (name, rid))
        what = "csv:max_abs(%s%s%s)" % (name, "" if after is None else ", t>=%g" % after,
                                       "" if before is None else ", t<%g" % before)
        return rec(trace, rid, what, max(abs(v) for v in y))

    def f_diff_max_abs(trace, run, a, b, after=None):
        rid = _run_id(run)
        tab = files.table(rid, "traj")
        t, ya, yb = tab.column("t"), tab.column(a), tab.column(b)
        y = [p - q for tt, p, q in zip(t, ya, yb) if after is None or tt >= after]
        y = _finite(y)
        if not y:
            raise Missing("no samples of %s-%s in run %s" % (a, b, rid))
        what = "csv:max_abs(%s-%s%s)" % (a, b, "" if after is None else ", t>=%g" % after)
        return rec(trace, rid, what, max(abs(v) for v in y))

    def f_settle(trace, run, name, band, minus=None):
        rid = _run_id(run)
        tab = files.table(rid, "traj")
        t = tab.column("t")
        y = tab.column(name)
        if minus is not None:
            y = [p - q for p, q in zip(y, tab.column(minus))]
        what = "csv:settle_time(%s%s, band=%.6g)" % (name, "" if minus is None else "-" + minus, band)
        return rec(trace, rid, what, settle_time(t, y, band))

    def f_t_end(trace, run):
        rid = _run_id(run)
        t = files.table(rid, "traj").column("t")
        return rec(trace, rid, "csv:t_end", t[-1] if t else None)

    def f_count(trace, run, kind="event"):
        rid = _run_id(run)
        return rec(trace, rid, "csv:rows(%s)" % kind, files.table(rid, kind).n)

    def f_min_interval(trace, run):
        rid = _run_id(run)
        tab = files.table(rid, "event")
        if tab.has("interval"):
            y = _finite(tab.column("interval"))
            y = [v for v in y if v > 0] or y
        else:
            tk = tab.column("t_k")
            y = [b - a for a, b in zip(tk, tk[1:])]
        return rec(trace, rid, "csv:min_inter_event", min(y) if y else None)

    def f_entry(trace, run, ident, **match):
        """The element with id == ident (and other fields == match) of a run whose
        output is a list of entries, or has an 'entries'/'lemmas'/'bounds' list."""
        if not isinstance(run, Ref):
            raise RuleError("entry() needs a run")
        obj, path = run.value, run.path
        if isinstance(obj, dict):
            for k in ("entries", "lemmas", "bounds", "results"):
                if isinstance(obj.get(k), list):
                    obj, path = obj[k], path + (k,)
                    break
        if not isinstance(obj, list):
            raise Missing("output of %s has no list of entries" % run.describe())
        for i, e in enumerate(obj):
            if not isinstance(e, dict) or e.get("id") != ident:
                continue
            # A field the entry does not carry does not exclude it (theta on a
            # bound that has no theta).
            if all(k not in e or e[k] is None or _match(e[k], v) for k, v in match.items()):
                return Ref(run.run, path + (i,), e)
        ids = sorted({str(e.get("id")) for e in obj if isinstance(e, dict)})
        raise Missing("output of %s has no entry id=%r%s (ids present: %s)"
                      % (run.describe(), ident,
                         "".join(", %s=%r" % kv for kv in match.items()), ", ".join(ids)))

    def f_has_entry(trace, run, ident, **match):
        try:
            f_entry(trace, run, ident, **match)
            return True
        except Missing:
            return False

    def f_lo(trace, x):
        v = x.value if isinstance(x, Ref) else x
        if isinstance(x, Ref):
            trace.read(x)
        if not (isinstance(v, list) and len(v) == 2):
            raise Missing("expected an enclosure [lo, hi], got %r" % (v,))
        return v[0]

    def f_hi(trace, x):
        v = x.value if isinstance(x, Ref) else x
        if isinstance(x, Ref):
            trace.read(x)
        if not (isinstance(v, list) and len(v) == 2):
            raise Missing("expected an enclosure [lo, hi], got %r" % (v,))
        return v[1]

    def unref(trace, x):
        if isinstance(x, Ref):
            trace.read(x)
            return x.value
        return x

    def f_abs(trace, x):
        v = unref(trace, x)
        if v is None:
            raise Missing("abs() of a null value")
        return abs(v)

    def f_min(trace, *xs):
        vals = [unref(trace, x) for x in xs]
        if len(vals) == 1 and isinstance(vals[0], list):
            vals = vals[0]
        if any(v is None for v in vals):
            raise Missing("min() of a null value")
        return min(vals)

    def f_max(trace, *xs):
        vals = [unref(trace, x) for x in xs]
        if len(vals) == 1 and isinstance(vals[0], list):
            vals = vals[0]
        if any(v is None for v in vals):
            raise Missing("max() of a null value")
        return max(vals)

    def f_finite(trace, x):
        v = unref(trace, x)
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    def f_exists(trace, x):
        return unref(trace, x) is not None

    def f_len(trace, x):
        v = unref(trace, x)
        return len(v)

    def f_n_entries(trace, run, prefix, **match):
        """How many entries have an id starting with prefix (and fields == match)."""
        if not isinstance(run, Ref):
            raise RuleError("n_entries() needs a run")
        obj = run.value
        if isinstance(obj, dict):
            for k in ("entries", "lemmas", "bounds", "results"):
                if isinstance(obj.get(k), list):
                    obj = obj[k]
                    break
        if not isinstance(obj, list):
            raise Missing("output of %s has no list of entries" % run.describe())
        n = sum(1 for e in obj if isinstance(e, dict) and str(e.get("id", "")).startswith(prefix)
                and all(_match(e.get(k), v) for k, v in match.items()))
        what = "count(id^=%s%s)" % (prefix, "".join(",%s=%s" % kv for kv in match.items()))
        return rec(trace, run.run, what, n)

    return {
        "n_entries": f_n_entries,
        "max_abs": f_max_abs, "diff_max_abs": f_diff_max_abs, "settle": f_settle,
        "t_end": f_t_end, "rows": f_count, "min_interval": f_min_interval,
        "entry": f_entry, "has_entry": f_has_entry, "lo": f_lo, "hi": f_hi,
        "abs": f_abs, "min": f_min, "max": f_max, "finite": f_finite,
        "exists": f_exists, "len": f_len,
    }


def _match(actual, wanted):
    if isinstance(wanted, float) and isinstance(actual, (int, float)):
        return abs(actual - wanted) <= 1e-12 * max(1.0, abs(wanted))
    return actual == wanted
