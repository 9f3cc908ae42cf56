"""Running the ftaudit commands the claim registry needs, and recording them.

Which commands: every [runs.<id>] of claims.toml, in its stage (simulate,
lemmas, bounds, sweep, falsify), with {name} replaced by the profile's value;
then the sensitivity readings (`simulate --set key=value` over the parameters
the paper leaves out).  Each command's exit code, stderr and JSON output are
recorded (runner.RunResult); a failure is recorded, never raised.  Nothing here
judges a claim: judge.py does that from the Record.
"""
from __future__ import annotations

import concurrent.futures
import json
import os
import re
import shlex
from dataclasses import dataclass, field

from . import data, rules, runner

STAGES = ("simulate", "lemmas", "bounds", "sweep", "falsify", "certify", "compare")

# Placeholders inside an argument, resolved when the run starts (after the earlier stages):
# {dir} the run's own directory (created; no --out is added), {out:RID} run RID's --out
# directory, {json:RID:a.b.0} a value of run RID's JSON output (list items by index).
_PLACEHOLDER = re.compile(r"\{(dir|out:[A-Za-z0-9_]+|json:[A-Za-z0-9_]+:[A-Za-z0-9_.]+)\}")


class NotReady(Exception):
    """A placeholder names a run that failed or a value its output lacks: the run is skipped."""


def resolve(argv, rid, tool, rec):
    """(argv with the placeholders replaced, the run's own directory or None); NotReady when a
    placeholder cannot be resolved."""
    own = []

    def one(m):
        ph = m.group(1)
        if ph == "dir":
            d = os.path.join(tool.out_disp, "runs", rid)
            own.append(d)
            return d
        kind, _, rest = ph.partition(":")
        src = rest.split(":", 1)[0]
        res = rec.results.get(src)
        if res is None or not res.ok:
            raise NotReady("run %s %s" % (src, "is not in the registry" if res is None else
                                          "failed (%s)" % (res.error or "no error recorded")))
        if kind == "out":
            if not res.out_dir:
                raise NotReady("run %s has no --out directory" % src)
            return os.path.relpath(res.out_dir, tool.root) if not os.path.isabs(tool.out_disp) else res.out_dir
        v = res.stdout_json
        for part in rest.split(":", 1)[1].split("."):
            if isinstance(v, list) and part.isdigit() and int(part) < len(v):
                v = v[int(part)]
            elif isinstance(v, dict) and part in v:
                v = v[part]
            else:
                raise NotReady("the output of run %s has no %s" % (src, rest.split(":", 1)[1]))
        return str(v)

    out = [_PLACEHOLDER.sub(one, a) for a in argv]
    return out, (own[0] if own else None)


@dataclass
class Tool:
    """How to call ftaudit: the executable, how commands cite it, where they run."""
    exe: str
    display: str
    root: str       # commands run from the repository root
    out: str        # the report's output directory (absolute)
    out_disp: str   # the same as cited (relative to root when inside it)


@dataclass
class Record:
    """Everything the runs produced, in registry order."""
    results: dict = field(default_factory=dict)      # run id -> runner.RunResult
    stages: list = field(default_factory=list)       # report.json `stages`
    sensitivity: list = field(default_factory=list)  # report.json `sensitivity` rows
    outputs: dict = field(default_factory=dict)      # run id -> JSON without timing/provenance
    provenances: list = field(default_factory=list)  # distinct `provenance` objects
    key_errors: list = field(default_factory=list)   # sensitivity metrics a run lacks
    timing: dict = field(default_factory=lambda: {"stages": {}, "runs": {}, "command_timing": {}})

    def files(self) -> data.RunFiles:
        return data.RunFiles({rid: res.out_dir for rid, res in self.results.items()})


def expand(argv, profile):
    """argv with each {name} replaced by the profile's value."""
    out = []
    for a in argv:
        if re.fullmatch(r"\{[A-Za-z0-9_]+\}", a):
            key = a[1:-1]
            if key not in profile:
                raise SystemExit("registry: profile has no value for %s" % a)
            out.append(str(profile[key]))
        else:
            out.append(a)
    return out


def _run(tool, rid, argv, od, timeout, accept_exit=(0,)):
    # the out dir is passed as cited (relative to the repository when inside it;
    # commands run from the repository root), so outputs do not depend on the
    # checkout's location
    if argv and argv[0] == "simulate" and od is None and "--out" not in argv and "--no-files" not in argv:
        # without --out a simulation writes to the default out/simulate, which two reports (or a
        # report and a reproduce check) running at once would contend for: write no files
        argv = argv + ["--no-files"]
    res = runner.run_command(rid, tool.exe, tool.display, argv, od, timeout=timeout, cwd=tool.root,
                             accept_exit=tuple(accept_exit))
    res.out_dir = os.path.join(tool.root, od) if od and not os.path.isabs(od) else od
    return res


def run_registry(reg, profile, tool, prog, rec):
    """The [runs.*] commands, stage by stage."""
    timeout = int(profile.get("timeout_s", 300))
    for stage in STAGES:
        ids = [rid for rid, spec in reg["runs"].items() if spec.get("stage") == stage]
        prog.stage(stage, "%d command(s) with %s" % (len(ids), tool.display))
        n_ok = n_skip = 0
        for rid in ids:
            spec = reg["runs"][rid]
            od = os.path.join(tool.out_disp, "runs", rid) if spec.get("out") else None
            try:
                argv, own = resolve(expand(spec["argv"], profile), rid, tool, rec)
            except NotReady as exc:
                res = runner.RunResult(rid, [], " ".join(spec["argv"]), None)
                res.error = "not run: %s" % exc
                rec.results[rid] = res
                rec.timing["runs"][rid] = 0.0
                prog.note("SKIP   %-16s %s" % (rid, res.error[:160]))
                n_skip += 1
                continue
            if own:
                os.makedirs(own if os.path.isabs(own) else os.path.join(tool.root, own), exist_ok=True)
            res = _run(tool, rid, argv, od, timeout, spec.get("accept_exit", [0]))
            if own:
                res.out_dir = own if os.path.isabs(own) else os.path.join(tool.root, own)
            rec.results[rid] = res
            rec.timing["runs"][rid] = round(res.wall_s, 3)
            if res.ok:
                n_ok += 1
                with open(os.path.join(tool.out, "runs", rid + ".json"), "w") as f:
                    json.dump(res.stdout_json, f, indent=1, sort_keys=True)
                prog.note("ok     %-16s %.2f s" % (rid, res.wall_s))
            else:
                prog.note("FAILED %-16s %s" % (rid, res.error.splitlines()[0][:160]))
        # a skipped run (its input is not there: e.g. a sweep without a violating sample to
        # certify) is neither ok nor failed
        n_fail = len(ids) - n_ok - n_skip
        rec.timing["stages"][stage] = round(prog.done(
            "(%d ok, %d failed%s)" % (n_ok, n_fail, ", %d skipped" % n_skip if n_skip else "")), 3)
        rec.stages.append({"id": stage, "runs": ids, "ok": n_ok, "failed": n_fail,
                           "status": "ok" if n_fail == 0 else ("partial" if n_ok else "failed")})


def _values(p, k):
    values = p["values"]
    if k == 1:
        return values[:1]
    if k == 2 and len(values) > 2:
        return [values[0], values[-1]]
    if k and k < len(values):
        return values[:k]
    return values


def sensitivity_jobs(reg, profile, out_disp):
    """(row without results, argv, out dir) per reading, in registry order."""
    cfg = reg.get("sensitivity", {})
    only = profile.get("sensitivity_parameters") or []
    k = int(profile.get("sensitivity_points", 0))
    jobs = []
    for example in profile.get("examples_sensitivity", ["numerical"]):
        for p in cfg.get("parameter", []):
            if only and p["name"] not in only:
                continue
            for i, v in enumerate(_values(p, k)):
                rid = "sens_%s_%s_%d" % (example.replace("-", "_"),
                                         re.sub(r"[^A-Za-z0-9]", "_", p["name"]), i)
                a = ["simulate", "--example", example]
                if p.get("option"):
                    base = list(cfg.get("base", []))
                    extra = shlex.split(v)
                    # an option of the value replaces the base's own (--monitor, --trigger)
                    for flag in [x for x in extra if x.startswith("--") and x != "--set"]:
                        while flag in base:
                            j = base.index(flag)
                            del base[j:j + 2]
                    a += base + extra + ["--json"]
                else:
                    a += list(cfg.get("base", [])) + ["--set", "%s=%s" % (p["name"], v), "--json"]
                row = {"example": example, "parameter": p["name"], "label": p.get("label", p["name"]),
                       "value": v, "run": rid}
                jobs.append((row, a, os.path.join(out_disp, "runs", "sens", rid)))
    return jobs


def run_sensitivity(reg, profile, tool, prog, rec):
    """The sensitivity readings (in parallel) and their rows of metrics."""
    metrics = reg.get("sensitivity", {}).get("metrics", [])
    prog.stage("sensitivity", "ftaudit simulate --set over the parameters the paper leaves out")
    jobs = sensitivity_jobs(reg, profile, tool.out_disp)
    timeout = int(profile.get("sensitivity_timeout_s", profile.get("timeout_s", 300)))

    def one(job):
        row, a, od = job
        res = _run(tool, row["run"], a, od, timeout)
        prog.note("%s %-40s %.2f s" % ("ok    " if res.ok else "FAILED", row["run"], res.wall_s))
        return res

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, int(profile.get("threads", 1)))) as pool:
        results = list(pool.map(one, jobs))   # map keeps the registry order
    n_ok = 0
    for (row, _, _), res in zip(jobs, results):
        rid = row["run"]
        rec.results[rid] = res
        rec.timing["runs"][rid] = round(res.wall_s, 3)
        row["command"] = res.display
        if res.ok:
            n_ok += 1
            row["status"], row["reason"] = "ok", None
            clean, _ = runner.split_timing(res.stdout_json)
            row["metrics"] = {m: _metric(clean, m, rid, rec) for m in metrics}
        else:
            row["status"] = "rejected" if res.rc == 2 else "failed"
            row["reason"] = res.error
            row["metrics"] = {m: None for m in metrics}
        rec.sensitivity.append(row)
    rec.timing["stages"]["sensitivity"] = round(
        prog.done("(%d ok, %d rejected/failed)" % (n_ok, len(jobs) - n_ok)), 3)


def _metric(clean, m, rid, rec):
    try:
        val = rules.lookup_key(clean, m, rid, ())
    except rules.MissingKey as exc:
        rec.key_errors.append("sensitivity metric %r: %s" % (m, exc))
        return None
    return val if not isinstance(val, (dict, list)) else None


def record_outputs(rec):
    """Each ok run's JSON without its timing keys and provenance (kept aside)."""
    for rid, res in rec.results.items():
        if not res.ok:
            continue
        clean, tim = runner.split_timing(res.stdout_json)
        if isinstance(clean, dict) and "provenance" in clean:
            prov = clean.pop("provenance")
            if prov not in rec.provenances:
                rec.provenances.append(prov)
        rec.outputs[rid] = clean
        if tim is not None:
            rec.timing["command_timing"][rid] = tim


def run_all(reg, profile, tool, prog):
    """Runs every command the registry needs; returns the Record."""
    rec = Record()
    run_registry(reg, profile, tool, prog, rec)
    run_sensitivity(reg, profile, tool, prog, rec)
    record_outputs(rec)
    return rec
