"""The report on the REAL build/ftaudit, quick profile (CTest fixture `report_quick`).

  generate  --ftaudit EXE --dir D   writes the quick report into D (setup)
  schema    --dir D                 report.json validates; every claim judged with evidence
  reproduce --ftaudit EXE --dir D   every claim's `reproduce` command, run again, gives
                                    the cited numbers (the same rule re-evaluated on the
                                    fresh outputs reproduces every evidence item)
  mutated   --dir D                 mutated claims are judged false by the same machinery
Exit 0 pass, 1 fail.
"""
import sys as _sys
_sys.dont_write_bytecode = True
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile

from helpers import ROOT, data, evaluator_for, generate, load, rules, strip_timing, validate  # noqa: F401


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def cmd_generate(a):
    p = generate(a.dir, a.ftaudit, quick=True)
    sys.stderr.write(p.stderr[-4000:])
    if p.returncode != 0:
        fail("generator exit %d" % p.returncode)
    r = load(a.dir)
    print("quick report: %s" % json.dumps(r["summary"]["verdicts"]))
    print("stages: %s" % ", ".join("%s=%s" % (s["id"], s["status"]) for s in r["stages"]))
    print("total %.1f s" % r["timing"]["total_s"])


def cmd_schema(a):
    r = load(a.dir)
    errs = validate(r)
    if errs:
        fail("schema: %s" % errs[:5])
    runs = {x["id"]: x for x in r["runs"]}
    for c in r["claims"]:
        if not c["verdict"] or not c["evidence"]:
            fail("claim %s lacks verdict or evidence" % c["id"])
        if any(runs[x]["status"] != "ok" for x in c["runs"] if x in runs) and c["verdict"] != "untested":
            # a claim may only be judged on runs that succeeded
            bad = [x for x in c["runs"] if runs[x]["status"] != "ok"]
            if any(e["run"] in bad for e in c["evidence"]):
                fail("claim %s is judged %s on a failed run %s" % (c["id"], c["verdict"], bad))
        if c["verdict"] == "untested" and not c["reason"]:
            fail("untested claim %s gives no reason" % c["id"])
    print("schema ok, %d claims judged" % len(r["claims"]))


def cmd_reproduce(a):
    r = load(a.dir)
    runs = {x["id"]: x for x in r["runs"]}
    by_cmd = {x["command"]: x["id"] for x in r["runs"]}
    tmp = tempfile.mkdtemp(prefix="ftreport-repro-")
    fresh_ns, fresh_dirs, done = {}, {}, {}
    checked = 0
    for c in r["claims"]:
        if c["verdict"] == "untested" or not c["runs"]:
            continue
        for part in c["reproduce"].split(" && "):
            rid = by_cmd.get(part)
            if rid is None:
                fail("claim %s: reproduce command %r is not one of the report's runs" % (c["id"], part))
            if rid in done:
                continue
            argv = shlex.split(part)
            argv[0] = a.ftaudit
            if "--out" in argv:
                i = argv.index("--out")
                argv[i + 1] = os.path.join(tmp, rid)
                fresh_dirs[rid] = argv[i + 1]
            p = subprocess.run(argv, capture_output=True, text=True, timeout=300, cwd=ROOT)
            if p.returncode != (runs[rid].get("exit_code") or 0):   # the exit code the report recorded
                fail("claim %s: `%s` exited %d: %s" % (c["id"], part, p.returncode, p.stderr[-500:]))
            out, _ = data_split(json.loads(p.stdout))
            if isinstance(out, dict):
                out.pop("provenance", None)
            if rid in fresh_dirs:   # paths the command prints name its --out: cite the original
                original = shlex.split(part)[shlex.split(part).index("--out") + 1]
                out = replace_str(out, fresh_dirs[rid], original)
            fresh_ns[rid] = out
            done[rid] = True
    for rid, x in runs.items():
        if rid not in fresh_ns and x["status"] != "ok":
            fresh_ns[rid] = rules.StageFailed(x["reason"] or "failed")
    ev = rules.Evaluator(fresh_ns, data.make_functions(data.RunFiles(fresh_dirs)), constants={"True": True, "False": False})
    for c in r["claims"]:
        if c["verdict"] == "untested" or not c["runs"]:
            continue
        tr = rules.Trace()
        for key in ("sound_if", "rule", "corrected_rule", "not_reproducible_if", "counterexample"):
            if c.get(key):
                try:
                    ev.evaluate(c[key], tr)
                except (rules.Missing, rules.StageFailed):
                    pass
        fresh = {(e["run"], e["key"]): e["value"] for e in tr.evidence}
        for e in c["evidence"]:
            if e["run"] is None:
                continue
            k = (e["run"], e["key"])
            if k not in fresh:
                fail("claim %s: evidence %s.%s not reproduced (fresh evidence: %s)" % (c["id"], e["run"], e["key"], sorted(fresh)))
            if fresh[k] != e["value"]:
                fail("claim %s: %s.%s cited %r, reproduced %r" % (c["id"], e["run"], e["key"], e["value"], fresh[k]))
            checked += 1
    if checked == 0:
        fail("no evidence item was checked (every claim untested?)")
    print("reproduced %d cited numbers from %d commands" % (checked, len(done)))


def replace_str(obj, a, b):
    if isinstance(obj, str):
        return obj.replace(a, b)
    if isinstance(obj, dict):
        return {k: replace_str(v, a, b) for k, v in obj.items()}
    if isinstance(obj, list):
        return [replace_str(v, a, b) for v in obj]
    return obj


def data_split(obj):
    from ftreport import runner
    return runner.split_timing(obj)


MUTANTS = [
    ("x1 error within 0.05 %", "settle(num_sampled, 'e1', 0.0005 * max_abs(num_sampled, 'x_d')) <= 0.5 * t_end(num_sampled)",
     "s41_x1_error"),
    # "no more than 300 triggers" is no mutant here: this reconstruction triggers 299 times
    # (it is used on the synthetic fixture, test_report_fake.py).  Its real-run twin negates
    # the paper's resource claim instead:
    ("the AETM triggers more often than the TTM", "num_sampled.events > num_sampled.ttm_updates",
     "s41_fewer_resources"),
    ("the observer settles by 0.002 s", "settle(num_sampled, 'd', 0.005 * max_abs(num_sampled, 'd'), minus='d_hat') <= 0.002",
     "s41_observer_02s"),
    ("barrier margin of e1 above 0.9 (the whole barrier)", "num_sampled.margin_e1 > 0.9", "s41_constraints"),
]


def cmd_mutated(a):
    r = load(a.dir)
    ev = evaluator_for(a.dir, r)
    v = {c["id"]: c for c in r["claims"]}
    for text, rule, original in MUTANTS:
        try:
            ok, tr = ev.evaluate(rule)
        except (rules.Missing, rules.StageFailed) as exc:
            fail("mutant %r could not be judged (%s); original %s is %s" % (text, exc, original, v[original]["verdict"]))
        if ok:
            fail("mutant %r was judged to hold: evidence %s" % (text, tr.evidence))
        print("mutant %-45s judged false (evidence %s)" % (repr(text), tr.evidence))


def cmd_consistency(a):
    """On the real runs: the quick report has no consistency defect, and the registry
    with the old s41_event_intervals rule (continuous-time reading) makes the
    generator exit 1 naming the contradiction with theorem2_no_zeno."""
    from test_consistency import registry_with_old_rule
    r = load(a.dir)
    bad = [e for e in r["summary"]["registry_errors"] if "consistency" in e]
    if bad:
        fail("the quick report has consistency defects: %s" % bad)
    tmp = tempfile.mkdtemp(prefix="ftreport-cons-")
    reg = registry_with_old_rule(os.path.join(tmp, "old.toml"))
    p = generate(os.path.join(tmp, "rep"), a.ftaudit, quick=True, extra=["--registry", reg, "--no-figures"])
    want = "consistency: s41_event_intervals is holds but theorem2_no_zeno is fails"
    if p.returncode != 1 or want not in p.stderr:
        fail("the old rule did not fail the consistency check (exit %d): %s" % (p.returncode, p.stderr[-1500:]))
    print("consistency: the new registry passes; the old s41_event_intervals rule fails the check")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["generate", "schema", "reproduce", "mutated", "consistency"])
    ap.add_argument("--ftaudit")
    ap.add_argument("--dir", required=True)
    a = ap.parse_args()
    {"generate": cmd_generate, "schema": cmd_schema, "reproduce": cmd_reproduce, "mutated": cmd_mutated,
     "consistency": cmd_consistency}[a.what](a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
