"""The words of the report: each claim's plain-language finding (a template of
claims.toml filled from the runs), its evidence grade and its margin in words,
and the ranked Findings section.  No number is typed in: every number of a
finding is an expression of the rule language evaluated on the runs.

Templates: text with `{expr}` or `{expr:spec}` (spec a Python format spec such
as `.3g`, `.0f`, `.1%`); `{{` and `}}` are literal braces.  A claim's template is
`finding_<verdict>` (verdict with `-` as `_`, e.g. `finding_holds_after_correction`)
when it has one, else `finding`.  A key a template reads that the run's output
lacks is a registry defect (rules.MissingKey, raised); a null value prints as
"n/a" and the sentence says so.
"""
from __future__ import annotations

import math
import re

from . import rules

SEVERITIES = ("theorem", "headline", "cosmetic")
SEVERITY_WORDS = {"theorem": "changes a theorem", "headline": "changes a headline number",
                  "cosmetic": "a cosmetic erratum"}
GRADES = ("proved", "proved-on-horizon", "exhaustive", "swept", "single-run", "arithmetic", "formula-enclosure",
          "none")
GRADE_WORDS = {
    "proved": "proved (outward-rounded interval arithmetic over the whole stated domain; "
              "the prover refutes mutated twins of the statement)",
    "proved-on-horizon": "proved on [0, T] (validated enclosure of the sampled closed loop, `ftaudit certify`: "
                         "every barrier margin's lower bound is positive over every step)",
    "exhaustive": "exhaustive over a box (every point of a bounded box covered by interval enclosures)",
    "swept": "swept",
    "single-run": "single run (one simulation at the paper's settings)",
    "arithmetic": "arithmetic on the paper's own numbers",
    "formula-enclosure": "formula enclosure (the paper's bound formulas evaluated in interval "
                         "arithmetic at its parameters)",
    "none": "no evidence (the claim is not tested)",
}
FINDING_VERDICTS = ("fails", "holds-after-correction", "not-reproducible")
_SPEC = re.compile(r"^[<>^=]?[+-]?#?0?\d*,?(\.\d+)?[eEfFgGd%]$")


class TemplateError(Exception):
    """A malformed template (unbalanced brace): a registry defect."""


def _split_spec(field):
    """(expression, format spec) of one {field}: the spec after the last top-level ':'."""
    depth, quote, cut = 0, None, None
    for i, ch in enumerate(field):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == ":" and depth == 0:
            cut = i
    if cut is not None and _SPEC.match(field[cut + 1:].strip()):
        return field[:cut], field[cut + 1:].strip()
    return field, ""


def _fmt(v, spec):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        if spec:
            return format(v, spec)
        if isinstance(v, int):
            return str(v)
        return "%.3g" % v
    if isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v) and len(v) == 2:
        return "[%s, %s]" % (_fmt(v[0], spec), _fmt(v[1], spec))
    return str(v)


def fill(template, ev):
    """The template with every {expr[:spec]} replaced by its value on the runs.
    Raises rules.MissingKey / rules.RuleError (registry defects) and TemplateError."""
    out, i, n = [], 0, len(template)
    while i < n:
        ch = template[i]
        if ch == "{" and template.startswith("{{", i):
            out.append("{")
            i += 2
            continue
        if ch == "}" and template.startswith("}}", i):
            out.append("}")
            i += 2
            continue
        if ch == "}":
            raise TemplateError("template %r: unbalanced '}' at %d" % (template, i))
        if ch != "{":
            out.append(ch)
            i += 1
            continue
        j = template.find("}", i + 1)
        if j < 0:
            raise TemplateError("template %r: unbalanced '{' at %d" % (template, i))
        expr, spec = _split_spec(template[i + 1:j])
        try:
            v, _ = ev.evaluate(expr, rules.Trace())
        except (rules.StageFailed, rules.Missing):
            v = None
        except (TypeError, ValueError, ArithmeticError):
            v = None
        out.append(_fmt(v, spec))
        i = j + 1
    return "".join(out)


def template_for(claim, verdict):
    key = "finding_" + verdict.replace("-", "_")
    return claim.get(key) or claim.get("finding")


def finding(claim, entry, ev):
    """The claim's one-sentence finding for its verdict."""
    if entry["verdict"] == "untested" and (claim.get("untested_reason") or not template_for(claim, "untested")):
        return "Not tested: %s." % entry["reason"].rstrip(".")
    tpl = template_for(claim, entry["verdict"])
    if not tpl:
        return entry["reason"]
    reach = entry.get("sensitivity") or rules.StageFailed("no sensitivity readings for this claim")
    return fill(tpl, rules.Evaluator(dict(ev.runs, reach=reach), ev.functions, ev.constants))


# ------------------------------------------------------------------ grades
def upper_95(bad, n):
    """One-sided 95 % Clopper-Pearson upper bound on a rate with `bad` of `n` seen
    (none seen: 1 - 0.05^(1/n), about 3/n)."""
    if n <= 0:
        return 1.0
    if bad >= n:
        return 1.0
    if bad == 0:
        return 1.0 - 0.05 ** (1.0 / n)

    def cdf(p):   # P(X <= bad) for X ~ Bin(n, p), in logs for large n
        total, lp, lq = 0.0, math.log(p), math.log1p(-p)
        for k in range(bad + 1):
            total += math.exp(math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)
                              + k * lp + (n - k) * lq)
        return total
    lo, hi = bad / n, 1.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if cdf(mid) > 0.05:
            lo = mid
        else:
            hi = mid
    return hi


def _pct(x):
    if x >= 0.1:
        return "%.0f %%" % (100 * x)
    if x >= 0.001:
        return "%.2g %%" % (100 * x)
    return "%.2g %%" % (100 * x)


def grade(claim, entry, ev):
    """The evidence grade object of a claim: kind, text and, for sweeps, n, sampler,
    bad and rate_upper_95."""
    kind = claim.get("grade", "none")
    if entry["verdict"] == "untested":
        kind = "none" if claim.get("untested_reason") else kind
    g = {"kind": kind, "text": GRADE_WORDS.get(kind, kind)}
    if claim.get("grade_proved_if") and entry["verdict"] in ("holds", "holds-after-correction"):
        on = _proved_on(claim, ev)
        if on is not None:
            return {"kind": "proved-on-horizon", "horizon_s": on,
                    "text": "proved on [0, %.3g s] under sampled monitoring (validated enclosure of the "
                            "sampled closed loop, `ftaudit certify`: every barrier margin's lower bound is "
                            "positive over every step); beyond %.3g s, and under continuous monitoring: %s"
                            % (on, on, GRADE_WORDS.get(kind, kind))}
    if kind != "swept":
        return g
    vals = {}
    for k in ("n", "sampler", "bad"):
        expr = claim.get("grade_" + k)
        v = None
        if expr:
            try:
                v, _ = ev.evaluate(expr, rules.Trace())
            except (rules.StageFailed, rules.Missing):
                v = None
        vals[k] = v
    n, bad, sampler = vals["n"], vals["bad"], vals["sampler"]
    g.update({"n": n, "sampler": sampler, "bad": bad, "rate_upper_95": None})
    what = claim.get("grade_bad_words", "bad samples")
    if isinstance(n, int) and n > 0 and isinstance(bad, int):
        ub = upper_95(bad, n)
        g["rate_upper_95"] = ub
        if bad == 0:
            g["text"] = ("swept: %d %s samples, no %s: the rate of %s is below %s at 95 %% "
                         "confidence (about 3/N); rarer failures are beyond this sweep's reach"
                         % (n, sampler or "", what, what, _pct(ub)))
        else:
            g["text"] = ("swept: %d %s samples, %d %s (%s; 95 %% upper bound %s)"
                         % (n, sampler or "", bad, what, _pct(bad / n), _pct(ub)))
    else:
        g["text"] = "swept (%s samples, sampler %s; the count of %s is not available)" % (
            n if n is not None else "n/a", sampler or "n/a", what)
    g["text"] = re.sub(r"  +", " ", g["text"])
    return g


def _proved_on(claim, ev):
    """The certified horizon T > 0 where grade_proved_if is true (the certifier proved the
    constraints on [0, T], T = grade_proved_on), else None (the run failed, proved nothing, or
    its horizon is 0)."""
    try:
        proved, _ = ev.evaluate(claim["grade_proved_if"], rules.Trace())
        on, _ = ev.evaluate(claim["grade_proved_on"], rules.Trace())
    except (rules.StageFailed, rules.Missing):
        return None
    if proved is True and isinstance(on, (int, float)) and not isinstance(on, bool) and math.isfinite(on) and on > 0:
        return float(on)
    return None


def margin_words(claim, entry):
    """How far a pass was from failing, in words (replaces the label 'weak evidence')."""
    if entry["verdict"] not in ("holds", "holds-after-correction"):
        return None
    if claim.get("margin"):
        return claim["margin"]
    parts = []
    sl = entry.get("slack") or {}
    rel = sl.get("relative")
    if claim.get("never_weak"):
        parts.append("a tolerance test: the value lies within the stated tolerance of the printed number")
    elif rel is not None:
        if rel <= 0:
            parts.append("passes with no margin: the two sides are equal up to rounding")
        elif rel < 0.05:
            parts.append("passes narrowly (%s margin): a small change could flip it" % _pct(rel))
        elif rel <= 0.5:
            parts.append("passes with %s margin" % _pct(rel))
        else:
            parts.append("passes with %s margin: the run never came near the bound, so it does "
                         "not probe how tight the bound is" % _pct(min(rel, 1.0)))
    if claim.get("weak"):
        parts.append("a finite set of runs can only fail to contradict this, never establish it")
    return "; ".join(parts) or None


# ------------------------------------------------------------------ findings
def ranked_findings(entries):
    """The claims the Findings section lists (failed, corrected or not reproducible),
    ranked by declared severity, then registry order."""
    order = {s: i for i, s in enumerate(SEVERITIES)}
    chosen = [(order.get(c.get("severity"), len(order)), i, c) for i, c in enumerate(entries)
              if c["verdict"] in FINDING_VERDICTS]
    return [c for _, _, c in sorted(chosen, key=lambda t: (t[0], t[1]))]
