#!/usr/bin/env python3
"""Writes the ftaudit verification report (report/index.html, report.md, report.json).

    python3 scripts/report/generate.py [--quick] [--ftaudit build/ftaudit] [--out report]

Stages (progress on stderr): simulate, lemmas, bounds, sweep, falsify, certify, compare,
sensitivity, claims, figures, write.  The report uses ONLY the outputs of the
ftaudit CLI (JSON on stdout, CSVs under --out).  A command that is missing or
fails makes the claims that need it `untested` with its exit code and stderr;
nothing is invented.  Exit code: 0 when the report was written (whatever the
verdicts), 1 when the registry itself is defective (a malformed rule, or a rule
or sensitivity metric reading a key that a run's output lacks: the report is
still written, naming the run and the key, or two claims on one statement and
reading disagree), 2 for bad arguments, 3 when --check-lock finds verdicts that
differ from the lock (the diff on stderr).

Running the commands is ftreport/stages.py, judging the claims ftreport/judge.py,
writing the report ftreport/output.py; this file only composes them.
"""
from __future__ import annotations

import argparse
import os
import shutil
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True   # no __pycache__ in the source tree
sys.path.insert(0, HERE)

from ftreport import errata, figures, judge, lock, output, registry, rules, stages  # noqa: E402
from ftreport.progress import Progress  # noqa: E402


def parse_args(argv):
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
    ap.add_argument("--pdf", action="store_true",
                    help="print report.pdf from index.html with headless Chromium (when installed)")
    ap.add_argument("--check-lock", metavar="LOCK", default=None,
                    help="compare the verdicts with the lock file (exit 3 with a diff when they differ)")
    ap.add_argument("--write-lock", metavar="LOCK", default=None,
                    help="write this profile's verdicts into the lock file")
    ap.add_argument("--profile-set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a value of the profile (tests use it to shrink a run)")
    return ap.parse_args(argv)


def make_tool(args, root):
    out = os.path.abspath(args.out)
    exe = args.ftaudit if os.path.isabs(args.ftaudit) else os.path.join(root, args.ftaudit) \
        if not os.path.exists(args.ftaudit) else os.path.abspath(args.ftaudit)
    out_disp = os.path.relpath(out, root) if out.startswith(root + os.sep) else out
    return stages.Tool(exe=exe, display=args.ftaudit, root=root, out=out, out_disp=out_disp)


def main(argv=None):
    args = parse_args(argv)
    t_start = time.monotonic()
    root = os.path.abspath(args.root)
    reg = registry.load_with_extra(args.registry, args.extra_claims)
    profile_name = "quick" if args.quick else "full"
    profile = registry.profile(reg, profile_name, args.profile_set)
    tool = make_tool(args, root)
    for sub in ("runs", "figures"):
        shutil.rmtree(os.path.join(tool.out, sub), ignore_errors=True)
    os.makedirs(os.path.join(tool.out, "runs"), exist_ok=True)
    prog = Progress(len(stages.STAGES) + 4)

    rec = stages.run_all(reg, profile, tool, prog)

    prog.stage("claims", "%d claims of the registry" % len(reg.get("claim", [])))
    files = rec.files()
    err_list, err_notes = errata.collect(root, reg["report"].get("errata_sources", []))
    err_list = errata.merge_command_errata(err_list, rec.outputs, rec.results)
    claims, registry_errors = judge.judge_all(reg.get("claim", []), judge.evaluator(rec, files), rec,
                                              err_list, float(reg["report"].get("weak_slack", 0.5)))
    registry_errors += errata.attach_impacts(err_list, reg.get("errata_impact", {}), judge.evaluator(rec, files),
                                             rules)
    counts = judge.counts(claims)
    rec.timing["stages"]["claims"] = round(prog.done(" ".join("%s=%d" % kv for kv in counts.items())), 3)

    prog.stage("figures", "gnuplot (pngcairo) from the runs' CSVs")
    fig_dir = os.path.join(tool.out, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    figs = [] if args.no_figures else figures.make_all(fig_dir, files, rec.outputs, rec.results,
                                                       rec.sensitivity, reg, prog.note)
    n_fig = sum(1 for f in figs if f["status"] == "ok")
    rec.timing["stages"]["figures"] = round(prog.done("(%d made, %d not made)" % (n_fig, len(figs) - n_fig)), 3)

    prog.stage("write", tool.out_disp)
    rec.timing["total_s"] = round(time.monotonic() - t_start, 3)
    ctx = {"root": root, "registry": args.registry, "ftaudit": args.ftaudit, "out_disp": tool.out_disp,
           "profile_name": profile_name, "profile": profile}
    report = output.assemble(reg, rec, claims, counts, registry_errors, (err_list, err_notes), figs, ctx)
    schema_error = output.check_schema(report, root)
    if schema_error:
        registry_errors.append(schema_error)
    output.write(report, figs, tool.out)
    prog.done("report.json, report.md, index.html (%d figures embedded)" % n_fig)
    if not args.pdf and os.path.exists(os.path.join(tool.out, "report.pdf")):
        os.remove(os.path.join(tool.out, "report.pdf"))  # never leave a PDF of an older report beside this one
    if args.pdf:
        note = output.write_pdf(tool.out)
        print("[report] %s" % note, file=sys.stderr)
    print("[report] %s in %.1f s: %s" % (tool.out_disp, time.monotonic() - t_start,
                                         ", ".join("%d %s" % (n, v) for v, n in counts.items() if n)),
          file=sys.stderr)
    for e in registry_errors:
        print("report: error: %s" % e, file=sys.stderr)
    if registry_errors:
        return 1
    if args.write_lock:
        lock.write(args.write_lock, profile_name, claims)
        print("[report] verdict lock %s [%s] written" % (args.write_lock, profile_name), file=sys.stderr)
    if args.check_lock:
        diff = lock.check(args.check_lock, profile_name, claims)
        if diff:
            print("report: error: %s" % diff, file=sys.stderr)
            return 3
        print("[report] verdicts equal the lock %s [%s]" % (args.check_lock, profile_name), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
