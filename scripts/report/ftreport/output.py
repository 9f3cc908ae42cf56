"""Assembling report.json from the Record of the runs and the judged claims, and
writing report.json, report.md and index.html (validated against
docs/report-schema.json when the repository has it)."""
from __future__ import annotations

import json
import math
import os
import platform
import shutil
import subprocess
import sys

from . import plain, render, schema

SCHEMA_VERSION = "1.0"


def sanitize(obj):
    """JSON-safe: non-finite floats become None."""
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
            d = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10)
            return p.stdout.strip() + ("-dirty" if d.stdout.strip() else "")
    except (OSError, subprocess.TimeoutExpired):
        pass
    return "unknown"


def seed_of(argv):
    if "--seed" in argv:
        i = argv.index("--seed")
        if i + 1 < len(argv):
            return argv[i + 1]
    return None


def runs_list(reg, rec, out_disp):
    out = []
    for rid, res in rec.results.items():
        if res.out_dir and "/sens/" not in res.out_dir:
            od = os.path.join(out_disp, "runs", rid)
        else:
            od = os.path.join(out_disp, "runs", "sens", rid) if res.out_dir else None
        out.append({"id": rid, "stage": reg["runs"].get(rid, {}).get("stage", "sensitivity"),
                    "command": res.display, "status": "ok" if res.ok else "failed",
                    "exit_code": res.rc, "reason": res.error, "out_dir": od,
                    "summary": rec.outputs.get(rid)})
    return out


def provenance(reg, rec, ctx):
    """ctx: root, registry, ftaudit (as cited), profile_name, profile."""
    root, registry = ctx["root"], ctx["registry"]
    prov = {
        "repository_commit": git_commit(root),
        "commands": rec.provenances,
        "tools": tool_versions(),
        "ftaudit": ctx["ftaudit"],
        "profile": ctx["profile_name"],
        "profile_parameters": ctx["profile"],
        "registry": os.path.relpath(registry, root) if registry.startswith(root) else registry,
        "seeds": {rid: seed_of(spec["argv"]) for rid, spec in reg["runs"].items()
                  if seed_of(spec["argv"]) is not None},
    }
    if rec.provenances:
        p0 = rec.provenances[0]
        for k in ("commit", "compiler", "build_type", "libraries", "version"):
            if k in p0:
                prov[k] = p0[k]
    return prov


def assemble(reg, rec, claims, counts, registry_errors, errata, figs, ctx):
    """The report.json object (sanitized)."""
    return sanitize({
        "schema_version": SCHEMA_VERSION,
        "paper": reg["report"]["paper"],
        "profile": ctx["profile_name"],
        "summary": {"claims": len(claims), "verdicts": counts,
                    "weak_evidence": sum(1 for c in claims if c["weak_evidence"]),
                    "findings": [c["id"] for c in plain.ranked_findings(claims)],
                    "registry_errors": registry_errors},
        "claims": claims,
        "errata": errata[0],
        "errata_notes": errata[1],
        "stages": rec.stages,
        "runs": runs_list(reg, rec, ctx["out_disp"]),
        "sensitivity": rec.sensitivity,
        "figures": [{k: v for k, v in f.items() if k != "path"} for f in figs],
        "provenance": provenance(reg, rec, ctx),
        "timing": rec.timing,
    })


def check_schema(report, root):
    """A registry error when report does not validate against the repository's schema
    (printed on stderr), else None."""
    sch_path = os.path.join(root, "docs", "report-schema.json")
    if not os.path.isfile(sch_path):
        return None
    with open(sch_path) as f:
        errs = schema.validate(report, json.load(f))
    if errs:
        print("report: report.json does not validate against docs/report-schema.json:", file=sys.stderr)
        for e in errs[:20]:
            print("  " + e, file=sys.stderr)
        return "schema: %d error(s), first: %s" % (len(errs), errs[0])
    return None


def write(report, figs, out):
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(report, f, indent=1, sort_keys=True, ensure_ascii=False, allow_nan=False)
        f.write("\n")
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write(render.markdown(report))
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(render.html(report, figs))


CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--no-pdf-header-footer"]


def write_pdf(out, timeout=180):
    """report.pdf printed from index.html by headless Chromium (a fresh profile);
    returns a line saying what was done (no Chromium: not made, never an error)."""
    import tempfile
    exe = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome")
                if shutil.which(n)), None)
    if exe is None:
        return "report.pdf not made: chromium is not installed (scripts/deps.sh)"
    pdf = os.path.join(out, "report.pdf")
    prof = tempfile.mkdtemp(prefix="ftreport-chromium-")
    try:
        p = subprocess.run([exe] + CHROMIUM_FLAGS + ["--user-data-dir=" + prof, "--print-to-pdf=" + pdf,
                                                     "file://" + os.path.abspath(os.path.join(out, "index.html"))],
                           capture_output=True, text=True, timeout=timeout)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return "report.pdf not made: %s" % exc
    finally:
        shutil.rmtree(prof, ignore_errors=True)
    if p.returncode != 0 or not os.path.isfile(pdf):
        return "report.pdf not made: chromium exit %d: %s" % (p.returncode, p.stderr[-300:])
    return "report.pdf printed by headless Chromium (%d bytes)" % os.path.getsize(pdf)
