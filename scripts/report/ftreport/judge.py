"""Judging the claims: from the recorded run outputs (stages.Record) and the
claims of claims.toml to one report entry per claim (verdict, reason, evidence,
slack, weak evidence, sensitivity).  Runs nothing.

A key that a run's output lacks (rules.MissingKey) is a registry defect: the
claim is `untested` with the run and key named, and the defect is returned with
the registry errors (the generator exits 1), so it cannot go unnoticed.
"""
from __future__ import annotations

import ast
import math
import shlex

from . import consistency, data, plain, rules

VERDICTS = ("holds", "holds-after-correction", "fails", "not-reproducible", "untested")


def evaluator(rec, files):
    """The rule evaluator over the runs' outputs (a failed run raises StageFailed)."""
    ns = {rid: rec.outputs[rid] if res.ok else rules.StageFailed("%s: %s" % (rid, res.error))
          for rid, res in rec.results.items()}
    return rules.Evaluator(ns, data.make_functions(files), constants={"True": True, "False": False})


def judge_all(claims, ev, rec, errata_list, weak_slack):
    """(entries, registry errors) for the claims, in registry order."""
    entries, errors = [], ["%s" % e for e in rec.key_errors]
    for c in claims:
        entry = _header(c, rec.results, errata_list)
        try:
            _judge(c, entry, ev, rec, weak_slack)
        except rules.MissingKey as exc:
            errors.append("%s: %s" % (c["id"], exc))
            _untested(entry, "registry defect: a key it reads is missing: %s" % exc)
        except (rules.RuleError, TypeError, ValueError, ArithmeticError, AttributeError) as exc:
            # RuleError is a registry defect (exit 1); the others mean an output had an
            # unexpected shape (e.g. a string where a number was expected): untested.
            defect = isinstance(exc, rules.RuleError)
            if defect:
                errors.append("%s: %s" % (c["id"], exc))
            _untested(entry, ("registry defect: %s" % exc) if defect else (
                "the outputs have an unexpected shape for this rule: %s: %s" % (type(exc).__name__, exc)))
            entry.update({"reproduce": "", "runs": [], "errata": []})
        _words(c, entry, ev, errors)
        entries.append(entry)
    errors += consistency.check_declared(claims) + consistency.check_verdicts(entries)
    return entries, errors


def _words(claim, entry, ev, errors):
    """The plain-language fields: title, finding, grade, margin, severity, reading."""
    entry["title"] = claim.get("title") or claim["id"]
    entry["severity"] = claim.get("severity", "cosmetic")
    entry["reading"] = claim.get("reading")
    entry["statement"] = consistency.statement_of(claim)
    entry["figures"] = list(claim.get("figures", []))
    try:
        entry["finding"] = plain.finding(claim, entry, ev)
        entry["grade"] = plain.grade(claim, entry, ev)
    except (rules.MissingKey, rules.RuleError, plain.TemplateError) as exc:
        errors.append("%s: finding template: %s" % (claim["id"], exc))
        entry["finding"] = "(the finding could not be written: %s)" % exc
        entry["grade"] = {"kind": claim.get("grade", "none"), "text": claim.get("grade", "none")}
    entry["margin"] = plain.margin_words(claim, entry)


def counts(entries):
    return {v: sum(1 for c in entries if c["verdict"] == v) for v in VERDICTS}


def runs_in(text):
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError:
        return []
    return sorted({n.id for n in ast.walk(tree) if isinstance(n, ast.Name)})


def _header(claim, results, errata_list):
    """The entry's fields that do not depend on the verdict."""
    entry = {k: claim.get(k) for k in ("id", "location", "quote", "check", "rule", "corrected_rule",
                                       "not_reproducible_if", "sound_if", "counterexample")}
    used = []
    for key in ("sound_if", "rule", "corrected_rule", "not_reproducible_if", "slack"):
        if claim.get(key):
            used += [r for r in runs_in(claim[key]) if r in results]
    used += [r for r in claim.get("reproduce_runs", []) if r in results]
    used = list(dict.fromkeys(used))
    entry["runs"] = used
    entry["reproduce"] = claim.get("reproduce") or (
        " && ".join(results[r].display for r in used) if used else
        "python3 -c %s" % shlex.quote("print(%s)" % claim.get("rule", "")))
    eqs = set(claim.get("equations", []))
    related = [e["id"] for e in errata_list if eqs & set(e.get("equations", []))]
    entry["errata"] = related + [e for e in claim.get("errata", []) if e not in related]
    entry.update({"weak_evidence": False, "slack": None, "failed_comparison": None, "sensitivity": None})
    return entry


def _untested(entry, reason, evidence=None):
    entry.update({"verdict": "untested", "reason": reason, "weak_evidence": False, "slack": None,
                  "failed_comparison": None, "sensitivity": None,
                  "evidence": evidence or [{"run": None, "key": "untested_reason", "value": reason}]})
    entry.pop("weak_reason", None)


def _judge(claim, entry, ev, rec, weak_slack):
    """Fills entry's verdict, reason, evidence and slack."""
    if claim.get("untested_reason"):
        return _untested(entry, claim["untested_reason"])
    trace = rules.Trace()
    try:
        if claim.get("sound_if"):
            sound, _ = ev.evaluate(claim["sound_if"], trace)
            if not sound:
                return _untested(entry, "the check's precondition is false, so it could not have "
                                 "failed: %s" % claim["sound_if"], trace.evidence or None)
        n_pre = len(trace.comparisons)
        ok, _ = ev.evaluate(claim["rule"], trace)
        comps = trace.comparisons[n_pre:]
    except rules.StageFailed as exc:
        return _untested(entry, "a run it needs failed: %s" % exc)
    except rules.Missing as exc:
        return _untested(entry, "the outputs lack a value it needs: %s" % exc)
    evidence = trace.evidence
    if ok:
        entry["verdict"], entry["reason"] = "holds", "the rule holds on the runs' outputs"
    else:
        comps = _judge_false(claim, entry, ev, rec, trace, comps)
    entry["evidence"] = evidence or [
        {"run": None, "key": c["text"], "value": c["lhs"]} for c in comps] or [
        {"run": None, "key": "rule", "value": claim["rule"]}]
    if entry["verdict"] in ("holds", "holds-after-correction"):
        _slack(claim, entry, ev, comps, weak_slack)


def _judge_false(claim, entry, ev, rec, trace, comps):
    """The verdict of a claim whose rule is false; returns the comparisons that decided it."""
    evidence = trace.evidence
    first_false = next((c for c in comps if not c["result"]), None)
    entry["failed_comparison"] = first_false
    printed = _cmp_text(first_false) if first_false else None
    verdict, reason = "fails", "the rule is false: %s" % (printed or claim["rule"])
    if claim.get("corrected_rule"):
        t2 = rules.Trace()
        try:
            ok2, _ = ev.evaluate(claim["corrected_rule"], t2)
            for item in t2.evidence:
                if item not in evidence:
                    evidence.append(item)
            if ok2:
                related, eqs = entry["errata"], set(claim.get("equations", []))
                verdict = "holds-after-correction"
                reason = ("as printed it does not hold (%s); with the corrected form it holds%s"
                          % (printed or "rule false",
                             (": errata " + ", ".join(related)) if related else
                             " (no erratum in the docs matches eqs. %s yet)"
                             % ", ".join(map(str, sorted(eqs)))))
                comps = t2.comparisons
            else:
                f2 = next((c for c in t2.comparisons if not c["result"]), None)
                reason += "; the corrected form fails too: %s" % (_cmp_text(f2) if f2 else "")
        except (rules.StageFailed, rules.Missing) as exc:
            reason += "; the corrected form could not be evaluated: %s" % exc
    if verdict == "fails" and claim.get("not_reproducible_if"):
        verdict, reason = _not_reproducible_if(claim, ev, trace, verdict, reason)
    if verdict == "fails" and claim.get("unspecified"):
        sens = sensitivity_reach(claim, rec.sensitivity)
        entry["sensitivity"] = sens
        if sens and sens["reachable"]:
            verdict = "not-reproducible"
            reason = ("under the default reading %s; the number depends on parameters the "
                      "paper does not give: over %d tested readings %s ranges over [%s, %s] "
                      "and the closest reading (%s) gives %s"
                      % (printed or "the rule is false", sens["n"], sens["metric"], _num(sens["min"]),
                         _num(sens["max"]), sens["closest"]["setting"], _num(sens["closest"]["value"])))
        elif sens:
            reason += ("; no tested reading of the unspecified parameters reaches %s "
                       "(%s over %d readings: [%s, %s])"
                       % (_num(claim["target"]), sens["metric"], sens["n"],
                          _num(sens["min"]), _num(sens["max"])))
    if claim.get("inverse") and verdict in ("fails", "not-reproducible"):
        verdict, reason = inverse_decision(claim, rec.results.get(claim["inverse"]),
                                           rec.outputs.get(claim["inverse"]), verdict, reason, entry)
    if verdict == "fails" and claim.get("counterexample"):
        # the worst case a command reports (with its replay command), as evidence
        try:
            ev.evaluate(claim["counterexample"], trace)
        except (rules.StageFailed, rules.Missing) as exc:
            reason += "; counterexample not available: %s" % exc
    entry["verdict"], entry["reason"] = verdict, reason
    return comps


def _not_reproducible_if(claim, ev, trace, verdict, reason):
    """A claim whose rule is false but whose outcome depends on what the paper leaves out (e.g.
    a comparison the proposed method wins at the baseline's documented settings but not tuned,
    or the reverse): `not_reproducible_if` true -> not-reproducible, its values as evidence."""
    t2 = rules.Trace()
    try:
        ok, _ = ev.evaluate(claim["not_reproducible_if"], t2)
    except (rules.StageFailed, rules.Missing) as exc:
        return verdict, reason + "; not_reproducible_if could not be evaluated: %s" % exc
    for item in t2.evidence:
        if item not in trace.evidence:
            trace.evidence.append(item)
    if not ok:
        return verdict, reason
    why = claim.get("not_reproducible_reason") or claim["not_reproducible_if"]
    return "not-reproducible", "%s; the outcome depends on what the paper does not give: %s" % (reason, why)


def _slack(claim, entry, ev, comps, weak_slack):
    """How far the pass was from failing, and whether that makes it weak evidence."""
    sl = None
    if claim.get("slack"):
        try:
            v, _ = ev.evaluate(claim["slack"], rules.Trace())
            if isinstance(v, (int, float)) and math.isfinite(v):
                sl = {"expression": claim["slack"], "relative": v}
        except (rules.StageFailed, rules.Missing) as exc:
            sl = {"expression": claim["slack"], "relative": None, "note": "not computable: %s" % exc}
    if sl is None:
        s = rules.slack(comps)
        if s:
            sl = {"expression": s["comparison"], "relative": s["relative"], "absolute": s["absolute"]}
    entry["slack"] = sl
    rel = sl.get("relative") if sl else None
    entry["weak_evidence"] = bool(claim.get("weak")) or (
        rel is not None and rel > weak_slack and not claim.get("never_weak"))
    if claim.get("weak"):
        entry["weak_reason"] = "weak by nature: a finite set of runs cannot establish this"
    elif entry["weak_evidence"]:
        entry["weak_reason"] = ("the runs stayed far from the bound (relative slack %.3g > %g)"
                                % (rel, weak_slack))


def inverse_decision(claim, result, record, verdict, reason, entry):
    """The verdict of an unspecified number after the joint inverse search (`ftaudit inverse`,
    the claim's `inverse` run): reproduced within the printed precision -> not-reproducible
    (a setting of the unstated parameters gives the number), not reproduced -> fails with the
    closest value, whatever the one-at-a-time sensitivity said. The record must search for the
    claim's number (`inverse_target`, default `target`); else nothing changes and the reason
    says why."""
    want = claim.get("inverse_target", claim.get("target"))
    if result is None or not getattr(result, "ok", False) or not isinstance(record, dict):
        return verdict, reason + "; the inverse search %s did not run" % claim["inverse"]
    if record.get("target") != want:
        return verdict, reason + ("; the inverse search %s looks for %s, not %s: not used"
                                  % (claim["inverse"], _num(record.get("target")), _num(want)))
    closest = record.get("closest") or {}
    entry["inverse"] = {"run": claim["inverse"], "verdict": record.get("verdict"),
                        "simulations": record.get("simulations"), "tolerance": record.get("tolerance"),
                        "closest": closest.get("value"), "setting": closest.get("set"),
                        "replay": closest.get("replay")}
    where = ("a joint search over %s (%s simulations: %s and a Sobol sweep)"
             % (", ".join(p["name"] for p in record.get("space", [])), record.get("simulations"),
                record.get("algorithm")))
    setting = ", ".join("%s = %s" % kv for kv in sorted((closest.get("set") or {}).items()))
    if record.get("verdict") == "reproduced":
        return "not-reproducible", (
            "%s; the number depends on parameters the paper does not give: %s reproduces %s = %s "
            "(within %s) at %s (replay: %s)"
            % (reason.split("; ")[0], where, record.get("metric"), _num(closest.get("value")),
               _num(record.get("tolerance")), setting, closest.get("replay")))
    if record.get("verdict") == "not_reproduced":
        return "fails", ("%s; %s finds no setting within %s of %s: the closest is %s at %s"
                         % (reason.split("; ")[0], where, _num(record.get("tolerance")), _num(want),
                            _num(closest.get("value")), setting))
    return verdict, reason + "; the inverse search was inconclusive (%s)" % record.get("basis")


def sensitivity_reach(claim, sens_rows):
    """Range of the claim's sensitivity metric over the ok readings, and whether its
    target lies in it; None without readings."""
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
    reachable = lo <= target if claim.get("target_is_upper_bound") else lo <= target <= hi
    return {"metric": metric, "target": target, "n": len(vals), "min": lo, "max": hi,
            "reachable": reachable,
            "closest": {"setting": closest[0], "value": closest[1], "run": closest[2]}}


def _num(x):
    return "%.6g" % x if isinstance(x, float) else str(x)


def _cmp_text(c):
    if not c:
        return ""
    return "%s (%s %s %s)" % (c["text"], _num(c["lhs"]), c["op"], _num(c["rhs"]))
