#!/usr/bin/env python3
"""Writes the ftaudit verification report (report/index.html, report.md, report.json).

    python3 scripts/report/generate.py [--quick] [--ftaudit build/ftaudit] [--out report]

Stages (progress on stderr): simulate, lemmas, bounds, sweep, falsify,
sensitivity, claims, figures, write.  The report uses ONLY the outputs of the
ftaudit CLI (JSON on stdout, CSVs under --out).  A command that is missing or
fails makes the claims that need it `untested` with its exit code and stderr;
nothing is invented.  Exit code: 0 when the report was written (whatever the
verdicts), 1 when the registry itself is defective (a malformed rule), 2 for bad
arguments.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import json
import math
import os
import platform
import re
import shlex
import shutil
import subprocess
import sys
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True   # no __pycache__ in the source tree
sys.path.insert(0, HERE)

from ftreport import data, errata, figures, render, rules, runner, schema  # noqa: E402

VERDICTS = ("holds", "holds-after-correction", "fails", "not-reproducible", "untested")
STAGES = ("simulate", "lemmas", "bounds", "sweep", "falsify")
SCHEMA_VERSION = "1.0"


class Progress:
    def __init__(self, n_stages):
        self.n = n_stages
        self.i = 0
        self.t0 = time.monotonic()

    def stage(self, name, what=""):
        self.i += 1
        self.ts = time.monotonic()
        print("[report %d/%d] %-11s %s" % (self.i, self.n, name, what), file=sys.stderr, flush=True)

    def note(self, msg):
        print("               %s" % msg, file=sys.stderr, flush=True)

    def done(self, summary=""):
        dt = time.monotonic() - self.ts
        print("               done in %.1f s %s" % (dt, summary), file=sys.stderr, flush=True)
        return dt


def load_registry(path):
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
    return reg


def expand(argv, profile):
    out = []
    for a in argv:
        if a.startswith("{") and a.endswith("}"):
            key = a[1:-1]
            if key not in profile:
                raise SystemExit("registry: profile has no value for %s" % a)
            out.append(str(profile[key]))
        else:
            out.append(a)
    return out


def sanitize(obj):
    """JSON-safe: non-finite floats become None (recorded by the caller)."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {str(k): sanitize(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [sanitize(v) for v in obj]
    return obj


def tool_versions():
    v = {"python": platform.python_version()}
    gp = shutil.which("gnuplot")
    if gp:
        try:
            v["gnuplot"] = subprocess.run([gp, "--version"], capture_output=True, text=True,
                                          timeout=10).stdout.strip()
        except (OSError, subprocess.TimeoutExpired):
            v["gnuplot"] = "unavailable"
    else:
        v["gnuplot"] = "not installed"
    return v


def git_commit(root):
    try:
        p = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True,
                           text=True, timeout=10)
        if p.returncode == 0:
            commit = p.stdout.strip()
            d = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10)
            return commit + ("-dirty" if d.stdout.strip() else "")
    except (OSError, subprocess.TimeoutExpired):
        pass
    return "unknown"


# ------------------------------------------------------------------ claims
def runs_in(text):
    import ast
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        return []
    return sorted({n.id for n in ast.walk(tree) if isinstance(n, ast.Name)})


def judge_claim(claim, ev, run_results, errata_list, sens_rows, weak_slack):
    """One claim -> its report entry (verdict, evidence, reason, slack, ...)."""
    entry = {
        "id": claim["id"], "location": claim["location"], "quote": claim["quote"],
        "check": claim["check"], "rule": claim.get("rule"),
        "corrected_rule": claim.get("corrected_rule"),
        "sound_if": claim.get("sound_if"), "counterexample": claim.get("counterexample"),
    }
    used = []
    for key in ("sound_if", "rule", "corrected_rule", "slack"):
        if claim.get(key):
            used += [r for r in runs_in(claim[key]) if r in run_results]
    used += [r for r in claim.get("reproduce_runs", []) if r in run_results]
    used = list(dict.fromkeys(used))
    entry["runs"] = used
    entry["reproduce"] = claim.get("reproduce") or (
        " && ".join(run_results[r].display for r in used) if used else
        "python3 -c %s" % shlex.quote("print(%s)" % claim.get("rule", "")))
    eqs = set(claim.get("equations", []))
    related = [e["id"] for e in errata_list if eqs & set(e.get("equations", []))]
    related += [e for e in claim.get("errata", []) if e not in related]
    entry["errata"] = related
    entry["weak_evidence"] = False
    entry["slack"] = None
    entry["failed_comparison"] = None
    entry["sensitivity"] = None

    def untested(reason, evidence=None):
        entry["verdict"] = "untested"
        entry["reason"] = reason
        entry["evidence"] = evidence or [{"run": None, "key": "untested_reason", "value": reason}]
        return entry

    if claim.get("untested_reason"):
        return untested(claim["untested_reason"])
    trace = rules.Trace()
    try:
        if claim.get("sound_if"):
            sound, _ = ev.evaluate(claim["sound_if"], trace)
            if not sound:
                return untested("the check's precondition is false, so it could not have "
                                "failed: %s" % claim["sound_if"], trace.evidence or None)
        n_pre = len(trace.comparisons)
        ok, _ = ev.evaluate(claim["rule"], trace)
        comps_rule = trace.comparisons[n_pre:]
    except rules.StageFailed as exc:
        return untested("a run it needs failed: %s" % exc)
    except rules.Missing as exc:
        return untested("the outputs lack a value it needs: %s" % exc)
    evidence = trace.evidence
    first_false = next((c for c in comps_rule if not c["result"]), None)
    if ok:
        entry["verdict"] = "holds"
        entry["reason"] = "the rule holds on the runs' outputs"
    else:
        entry["failed_comparison"] = first_false
        verdict, reason = "fails", "the rule is false: %s" % (
            _cmp_text(first_false) if first_false else claim["rule"])
        if claim.get("corrected_rule"):
            t2 = rules.Trace()
            try:
                ok2, _ = ev.evaluate(claim["corrected_rule"], t2)
                for item in t2.evidence:
                    if item not in evidence:
                        evidence.append(item)
                if ok2:
                    verdict = "holds-after-correction"
                    reason = ("as printed it does not hold (%s); with the corrected form it holds%s"
                              % (_cmp_text(first_false) if first_false else "rule false",
                                 (": errata " + ", ".join(related)) if related else
                                 " (no erratum in the docs matches eqs. %s yet)"
                                 % ", ".join(map(str, sorted(eqs)))))
                    comps_rule = t2.comparisons
                else:
                    f2 = next((c for c in t2.comparisons if not c["result"]), None)
                    reason += "; the corrected form fails too: %s" % (_cmp_text(f2) if f2 else "")
            except (rules.StageFailed, rules.Missing) as exc:
                reason += "; the corrected form could not be evaluated: %s" % exc
        if verdict == "fails" and claim.get("unspecified"):
            sens = sensitivity_reach(claim, sens_rows, run_results, ev)
            entry["sensitivity"] = sens
            if sens and sens["reachable"]:
                verdict = "not-reproducible"
                reason = ("under the default reading %s; the number depends on parameters the "
                          "paper does not give: over %d tested readings %s ranges over [%s, %s] "
                          "and the closest reading (%s) gives %s"
                          % (_cmp_text(first_false) if first_false else "the rule is false",
                             sens["n"], sens["metric"], _num(sens["min"]), _num(sens["max"]),
                             sens["closest"]["setting"], _num(sens["closest"]["value"])))
            elif sens:
                reason += ("; no tested reading of the unspecified parameters reaches %s "
                           "(%s over %d readings: [%s, %s])"
                           % (_num(claim["target"]), sens["metric"], sens["n"],
                              _num(sens["min"]), _num(sens["max"])))
        if verdict == "fails" and claim.get("counterexample"):
            # the worst case a command reports (with its replay command), as evidence
            try:
                ev.evaluate(claim["counterexample"], trace)
            except (rules.StageFailed, rules.Missing) as exc:
                reason += "; counterexample not available: %s" % exc
        entry["verdict"] = verdict
        entry["reason"] = reason
    entry["evidence"] = evidence or [
        {"run": None, "key": c["text"], "value": c["lhs"]} for c in comps_rule] or [
        {"run": None, "key": "rule", "value": claim["rule"]}]
    # Slack: how far the pass was from failing.
    if entry["verdict"] in ("holds", "holds-after-correction"):
        sl = None
        if claim.get("slack"):
            try:
                v, _ = ev.evaluate(claim["slack"], rules.Trace())
                if isinstance(v, (int, float)) and math.isfinite(v):
                    sl = {"expression": claim["slack"], "relative": v}
            except (rules.StageFailed, rules.Missing) as exc:
                sl = {"expression": claim["slack"], "relative": None,
                      "note": "not computable: %s" % exc}
        if sl is None:
            s = rules.slack(comps_rule)
            if s:
                sl = {"expression": s["comparison"], "relative": s["relative"],
                      "absolute": s["absolute"]}
        entry["slack"] = sl
        rel = sl.get("relative") if sl else None
        entry["weak_evidence"] = bool(claim.get("weak")) or (
            rel is not None and rel > weak_slack and not claim.get("never_weak"))
        if claim.get("weak"):
            entry["weak_reason"] = "weak by nature: a finite set of runs cannot establish this"
        elif entry["weak_evidence"]:
            entry["weak_reason"] = ("the runs stayed far from the bound (relative slack %.3g > %g)"
                                    % (rel, weak_slack))
    return entry


def sensitivity_reach(claim, sens_rows, run_results, ev):
    metric = claim.get("sensitivity_metric")
    target = claim.get("target")
    example = claim.get("sensitivity_example", "numerical")
    vals = []
    for row in sens_rows:
        if row["example"] != example or row["status"] != "ok":
            continue
        v = row["metrics"].get(metric)
        if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v):
            vals.append(("%s=%s" % (row["parameter"], row["value"]), v, row["run"]))
    if not vals or metric is None or target is None:
        return None
    lo = min(v for _, v, _ in vals)
    hi = max(v for _, v, _ in vals)
    closest = min(vals, key=lambda x: abs(x[1] - target))
    if claim.get("target_is_upper_bound"):
        reachable = lo <= target
    else:
        reachable = lo <= target <= hi
    return {"metric": metric, "target": target, "n": len(vals), "min": lo, "max": hi,
            "reachable": reachable,
            "closest": {"setting": closest[0], "value": closest[1], "run": closest[2]}}


def _num(x):
    if isinstance(x, float):
        return "%.6g" % x
    return str(x)


def _cmp_text(c):
    if not c:
        return ""
    return "%s (%s %s %s)" % (c["text"], _num(c["lhs"]), c["op"], _num(c["rhs"]))


# ------------------------------------------------------------------ main
def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small CI profile (<= 60 s)")
    ap.add_argument("--ftaudit", default=os.environ.get("FTAUDIT", "build/ftaudit"),
                    help="the ftaudit executable (default $FTAUDIT or build/ftaudit)")
    ap.add_argument("--out", default="report", help="output directory (default report)")
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(HERE)),
                    help="repository root (for docs/ and git)")
    ap.add_argument("--registry", default=os.path.join(HERE, "claims.toml"))
    ap.add_argument("--extra-claims", default=None,
                    help="a TOML file with more [[claim]] entries (tests use it for mutated claims)")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--profile-set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a value of the profile (tests use it to shrink a run)")
    args = ap.parse_args(argv)

    t_start = time.monotonic()
    root = os.path.abspath(args.root)
    reg = load_registry(args.registry)
    if args.extra_claims:
        extra = load_registry(args.extra_claims)
        reg["claim"] = reg.get("claim", []) + extra.get("claim", [])
    profile_name = "quick" if args.quick else "full"
    profile = dict(reg["profile"][profile_name])
    for kv in args.profile_set:
        k, _, v = kv.partition("=")
        try:
            profile[k] = json.loads(v)
        except json.JSONDecodeError:
            profile[k] = v
    timeout = int(profile.get("timeout_s", 300))
    out = os.path.abspath(args.out)
    exe = args.ftaudit if os.path.isabs(args.ftaudit) else os.path.join(root, args.ftaudit) \
        if not os.path.exists(args.ftaudit) else os.path.abspath(args.ftaudit)
    display_exe = args.ftaudit
    out_disp = os.path.relpath(out, root) if out.startswith(root + os.sep) else out

    prog = Progress(len(STAGES) + 4)
    timing = {"stages": {}, "runs": {}, "command_timing": {}}
    for sub in ("runs", "figures"):
        shutil.rmtree(os.path.join(out, sub), ignore_errors=True)
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)

    # ---- command stages
    run_results = {}
    stage_info = []
    for stage in STAGES:
        ids = [rid for rid, spec in reg["runs"].items() if spec.get("stage") == stage]
        prog.stage(stage, "%d command(s) with %s" % (len(ids), display_exe))
        n_ok = 0
        for rid in ids:
            spec = reg["runs"][rid]
            a = expand(spec["argv"], profile)
            # the out dir is passed as cited (relative to the repository when inside it;
            # commands run from the repository root), so outputs do not depend on the
            # checkout's location
            od = os.path.join(out_disp, "runs", rid) if spec.get("out") else None
            res = runner.run_command(rid, exe, display_exe, a, od, timeout=timeout, cwd=root)
            res.out_dir = os.path.join(root, od) if od and not os.path.isabs(od) else od
            run_results[rid] = res
            timing["runs"][rid] = round(res.wall_s, 3)
            if res.ok:
                n_ok += 1
                with open(os.path.join(out, "runs", rid + ".json"), "w") as f:
                    json.dump(res.stdout_json, f, indent=1, sort_keys=True)
                prog.note("ok     %-16s %.2f s" % (rid, res.wall_s))
            else:
                prog.note("FAILED %-16s %s" % (rid, res.error.splitlines()[0][:160]))
        dt = prog.done("(%d ok, %d failed)" % (n_ok, len(ids) - n_ok))
        timing["stages"][stage] = round(dt, 3)
        stage_info.append({"id": stage, "runs": ids, "ok": n_ok, "failed": len(ids) - n_ok,
                           "status": "ok" if n_ok == len(ids) else
                           ("partial" if n_ok else "failed")})

    # ---- sensitivity
    sens_cfg = reg.get("sensitivity", {})
    sens_rows = []
    prog.stage("sensitivity", "ftaudit simulate --set over the parameters the paper leaves out")
    n_ok = n_all = 0
    jobs = []   # (row without results, argv, out dir), in registry order
    for example in profile.get("examples_sensitivity", ["numerical"]):
        only = profile.get("sensitivity_parameters") or []
        for p in sens_cfg.get("parameter", []):
            if only and p["name"] not in only:
                continue
            values = p["values"]
            k = int(profile.get("sensitivity_points", 0))
            if k == 1:
                values = values[:1]
            elif k == 2 and len(values) > 2:
                values = [values[0], values[-1]]
            elif k and k < len(values):
                values = values[:k]
            for i, v in enumerate(values):
                rid = "sens_%s_%s_%d" % (example.replace("-", "_"), re.sub(r"[^A-Za-z0-9]", "_", p["name"]), i)
                a = ["simulate", "--example", example]
                if p.get("option"):
                    base = [b for b in sens_cfg.get("base", [])]
                    extra = shlex.split(v)
                    # an option of the value replaces the base's own (--monitor, --trigger)
                    for flag in [x for x in extra if x.startswith("--") and x != "--set"]:
                        while flag in base:
                            j = base.index(flag)
                            del base[j:j + 2]
                    a += base + extra + ["--json"]
                else:
                    a += list(sens_cfg.get("base", [])) + ["--set", "%s=%s" % (p["name"], v), "--json"]
                od = os.path.join(out_disp, "runs", "sens", rid)
                row = {"example": example, "parameter": p["name"], "label": p.get("label", p["name"]),
                       "value": v, "run": rid}
                jobs.append((row, a, od))
    sens_timeout = int(profile.get("sensitivity_timeout_s", timeout))
    n_workers = max(1, int(profile.get("threads", 1)))

    def one(job):
        row, a, od = job
        res = runner.run_command(row["run"], exe, display_exe, a, od, timeout=sens_timeout, cwd=root)
        res.out_dir = os.path.join(root, od) if not os.path.isabs(od) else od
        prog.note("%s %-40s %.2f s" % ("ok    " if res.ok else "FAILED", row["run"], res.wall_s))
        return res

    with concurrent.futures.ThreadPoolExecutor(max_workers=n_workers) as pool:
        results = list(pool.map(one, jobs))   # map keeps the registry order
    lookup = data.make_lookup(reg.get("aliases", {}))
    for (row, _, _), res in zip(jobs, results):
        rid = row["run"]
        run_results[rid] = res
        timing["runs"][rid] = round(res.wall_s, 3)
        n_all += 1
        row["command"] = res.display
        if res.ok:
            n_ok += 1
            row["status"] = "ok"
            row["reason"] = None
            clean, _ = runner.split_timing(res.stdout_json)
            row["metrics"] = {}
            for m in sens_cfg.get("metrics", []):
                try:
                    val, _ = lookup(clean, m, rid, ())
                except rules.Missing:
                    val = None
                row["metrics"][m] = val if not isinstance(val, (dict, list)) else None
        else:
            row["status"] = "rejected" if res.rc == 2 else "failed"
            row["reason"] = res.error
            row["metrics"] = {m: None for m in sens_cfg.get("metrics", [])}
        sens_rows.append(row)
    timing["stages"]["sensitivity"] = round(prog.done("(%d ok, %d rejected/failed)" % (n_ok, n_all - n_ok)), 3)

    # ---- claims
    prog.stage("claims", "%d claims of the registry" % len(reg.get("claim", [])))
    runs_ns, out_dirs, summaries = {}, {}, {}
    provenances = []
    for rid, res in run_results.items():
        if res.ok:
            clean, tim = runner.split_timing(res.stdout_json)
            if isinstance(clean, dict) and "provenance" in clean:
                prov = clean.pop("provenance")
                if prov not in provenances:
                    provenances.append(prov)
            runs_ns[rid] = clean
            summaries[rid] = clean
            if tim is not None:
                timing["command_timing"][rid] = tim
        else:
            runs_ns[rid] = rules.StageFailed("%s: %s" % (rid, res.error))
        out_dirs[rid] = res.out_dir
    files = data.RunFiles(out_dirs)
    ev = rules.Evaluator(runs_ns, data.make_lookup(reg.get("aliases", {})),
                         data.make_functions(files), constants={"True": True, "False": False})
    err_list, err_notes = errata.collect(root, reg["report"].get("errata_sources", []))
    err_list = errata.merge_command_errata(err_list, summaries, run_results)
    weak_slack = float(reg["report"].get("weak_slack", 0.5))
    claims, registry_errors = [], []
    for c in reg.get("claim", []):
        try:
            claims.append(judge_claim(c, ev, run_results, err_list, sens_rows, weak_slack))
        except (rules.RuleError, TypeError, ValueError, ArithmeticError, AttributeError) as exc:
            # RuleError is a registry defect (exit 1); the others mean an output had an
            # unexpected shape (e.g. a string where a number was expected): untested.
            defect = isinstance(exc, rules.RuleError)
            if defect:
                registry_errors.append("%s: %s" % (c["id"], exc))
            why = ("registry defect: %s" % exc) if defect else (
                "the outputs have an unexpected shape for this rule: %s: %s" % (type(exc).__name__, exc))
            e = {"id": c["id"], "location": c["location"], "quote": c["quote"],
                 "check": c["check"], "rule": c.get("rule"), "corrected_rule": c.get("corrected_rule"),
                 "sound_if": c.get("sound_if"), "counterexample": c.get("counterexample"),
                 "verdict": "untested", "reason": why,
                 "evidence": [{"run": None, "key": "untested_reason", "value": why}],
                 "reproduce": "", "runs": [], "errata": [], "slack": None, "weak_evidence": False,
                 "failed_comparison": None, "sensitivity": None}
            claims.append(e)
    counts = {v: sum(1 for c in claims if c["verdict"] == v) for v in VERDICTS}
    timing["stages"]["claims"] = round(prog.done(" ".join("%s=%d" % kv for kv in counts.items())), 3)

    # ---- figures
    prog.stage("figures", "gnuplot (pngcairo) from the runs' CSVs")
    fig_dir = os.path.join(out, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    if args.no_figures:
        figs = []
    else:
        figs = figures.make_all(fig_dir, files, summaries, run_results, sens_rows, reg, prog.note)
    n_fig_ok = sum(1 for f in figs if f["status"] == "ok")
    timing["stages"]["figures"] = round(prog.done("(%d made, %d not made)" % (n_fig_ok, len(figs) - n_fig_ok)), 3)

    # ---- write
    prog.stage("write", out_disp)
    runs_list = []
    for rid, res in run_results.items():
        runs_list.append({
            "id": rid, "stage": reg["runs"].get(rid, {}).get("stage", "sensitivity"),
            "command": res.display, "status": "ok" if res.ok else "failed",
            "exit_code": res.rc, "reason": res.error,
            "out_dir": (os.path.join(out_disp, "runs", rid) if res.out_dir and "/sens/" not in res.out_dir
                        else (os.path.join(out_disp, "runs", "sens", rid) if res.out_dir else None)),
            "summary": summaries.get(rid),
        })
    commit = git_commit(root)
    prov = {
        "repository_commit": commit,
        "commands": provenances,
        "tools": tool_versions(),
        "ftaudit": display_exe,
        "profile": profile_name,
        "profile_parameters": profile,
        "registry": os.path.relpath(args.registry, root) if args.registry.startswith(root) else args.registry,
        "seeds": {rid: _seed_of(reg["runs"][rid]["argv"]) for rid in reg["runs"]
                  if _seed_of(reg["runs"][rid]["argv"]) is not None},
    }
    if provenances:
        p0 = provenances[0]
        for k in ("commit", "compiler", "build_type", "libraries", "version"):
            if k in p0:
                prov[k] = p0[k]
    timing["total_s"] = round(time.monotonic() - t_start, 3)
    report = {
        "schema_version": SCHEMA_VERSION,
        "paper": reg["report"]["paper"],
        "profile": profile_name,
        "summary": {"claims": len(claims), "verdicts": counts,
                    "weak_evidence": sum(1 for c in claims if c["weak_evidence"]),
                    "registry_errors": registry_errors},
        "claims": claims,
        "errata": err_list,
        "errata_notes": err_notes,
        "stages": stage_info,
        "runs": runs_list,
        "sensitivity": sens_rows,
        "figures": [{k: v for k, v in f.items() if k != "path"} for f in figs],
        "provenance": prov,
        "timing": timing,
    }
    report = sanitize(report)
    sch_path = os.path.join(root, "docs", "report-schema.json")
    if os.path.isfile(sch_path):
        with open(sch_path) as f:
            errs = schema.validate(report, json.load(f))
        if errs:
            print("report: report.json does not validate against docs/report-schema.json:",
                  file=sys.stderr)
            for e in errs[:20]:
                print("  " + e, file=sys.stderr)
            registry_errors.append("schema: %d error(s), first: %s" % (len(errs), errs[0]))
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(report, f, indent=1, sort_keys=True, ensure_ascii=False, allow_nan=False)
        f.write("\n")
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(render.markdown(report))
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(render.html(report, figs))
    prog.done("report.json, report.md, index.html (%d figures embedded)" % n_fig_ok)
    print("[report] %s in %.1f s: %s" % (out_disp, time.monotonic() - t_start,
                                         ", ".join("%d %s" % (n, v) for v, n in counts.items() if n)),
          file=sys.stderr)
    if registry_errors:
        for e in registry_errors:
            print("report: error: %s" % e, file=sys.stderr)
        return 1
    return 0


def _seed_of(argv):
    if "--seed" in argv:
        i = argv.index("--seed")
        if i + 1 < len(argv):
            return argv[i + 1]
    return None


if __name__ == "__main__":
    sys.exit(main())
