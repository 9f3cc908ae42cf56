"""A small, safe evaluator for the declarative rules of the claim registry.

A rule is a Python *expression* restricted to: numbers, strings, True/False/None,
names (run ids of the registry, resolved to that run's JSON output), attribute
access (`run.key` looks up a JSON key, strictly: no other spelling is tried), subscripts,
arithmetic (+ - * / ** unary -), comparisons (chained), and/or/not, conditional
expressions, lists/tuples, and calls to the whitelisted functions given by the
caller.  Nothing else parses: no imports, no attribute access on Python objects,
no lambdas, no comprehensions.

While evaluating, every value read from a run output is recorded (the evidence),
and every comparison a <= b, a < b, a >= b, a > b is recorded with its two sides
(the slack: how far the run was from making the comparison flip).

A null or absent value (no such entry, column or CSV) raises Missing (the claim
becomes `untested` with the reason); a key that a run's JSON output lacks raises
MissingKey, naming the run and the key (the registry reads a key the producer
does not emit: a defect, never guessed around); a failed stage raises
StageFailed; a malformed rule raises RuleError.
"""
from __future__ import annotations

import ast
import math
import operator
from dataclasses import dataclass, field
from typing import Any


class RuleError(Exception):
    """The rule text is malformed or uses a construct that is not allowed."""


class Missing(Exception):
    """A value the rule needs is absent from the outputs (key, run or column)."""


class MissingKey(Exception):
    """A run's JSON output lacks a key a rule reads (run and key named)."""

    def __init__(self, run: str, key, path: tuple, obj):
        self.run, self.key = run, key
        where = "".join(("[%d]" % p) if isinstance(p, int) else ("." + str(p)) for p in path)
        present = ", ".join(sorted(map(str, obj))) if isinstance(obj, dict) else type(obj).__name__
        super().__init__("the output of run %s has no key %r%s (keys present: %s)"
                         % (run, key, (" under " + run + where) if where else "", present))


def lookup_key(obj, key, run: str, path: tuple):
    """obj[key] of run's output at path; MissingKey when obj has no such key."""
    if isinstance(obj, dict) and key in obj:
        return obj[key]
    raise MissingKey(run, key, path, obj)


class StageFailed(Exception):
    """The run a rule needs failed (its command is missing or exited non-zero)."""


@dataclass
class Ref:
    """A reference into one run's JSON output: run id plus a key path."""
    run: str
    path: tuple
    value: Any

    def describe(self) -> str:
        return self.run + "".join(
            ("[%d]" % p) if isinstance(p, int) else ("." + str(p)) for p in self.path)


@dataclass
class Trace:
    evidence: list = field(default_factory=list)     # dicts: {run, key, value}
    comparisons: list = field(default_factory=list)  # dicts: {op, lhs, rhs, text, result}

    def read(self, ref: Ref) -> None:
        item = {"run": ref.run, "key": ref.describe()[len(ref.run) + 1:], "value": ref.value}
        if item not in self.evidence:
            self.evidence.append(item)


_BINOPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
           ast.Div: operator.truediv, ast.Pow: operator.pow, ast.Mod: operator.mod}
_CMPOPS = {ast.Lt: operator.lt, ast.LtE: operator.le, ast.Gt: operator.gt,
           ast.GtE: operator.ge, ast.Eq: operator.eq, ast.NotEq: operator.ne}
_CMPTEXT = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!="}


def parse(text: str) -> ast.Expression:
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise RuleError("rule %r does not parse: %s" % (text, exc.msg)) from None
    for node in ast.walk(tree):
        if isinstance(node, (ast.Lambda, ast.ListComp, ast.SetComp, ast.DictComp,
                             ast.GeneratorExp, ast.NamedExpr, ast.Await, ast.Yield,
                             ast.YieldFrom, ast.Starred, ast.JoinedStr, ast.FormattedValue)):
            raise RuleError("rule %r uses a construct that is not allowed: %s"
                            % (text, type(node).__name__))
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            raise RuleError("rule %r: attribute %r is not allowed" % (text, node.attr))
        if isinstance(node, ast.Name) and node.id.startswith("_"):
            raise RuleError("rule %r: name %r is not allowed" % (text, node.id))
    return tree


class Evaluator:
    """Evaluates rules against a namespace of runs.

    runs: run id -> JSON output (dict/list), or an Exception (StageFailed) for a run
          that failed.
    functions: name -> callable(trace, *args, **kwargs) (the trace first, so
          functions can record evidence they compute).
    constants: extra names (e.g. paper numbers).
    """

    def __init__(self, runs: dict, functions: dict, constants: dict | None = None):
        self.runs = runs
        self.functions = functions
        self.constants = constants or {}

    def evaluate(self, text: str, trace: Trace | None = None) -> tuple[Any, Trace]:
        trace = trace or Trace()
        tree = parse(text)
        value = self._unwrap(self._eval(tree.body, trace, text), trace)
        return value, trace

    # -- internals -------------------------------------------------------
    def _unwrap(self, v, trace):
        if isinstance(v, Ref):
            trace.read(v)
            return v.value
        return v

    def _segment(self, node, text):
        seg = ast.get_source_segment(text, node)
        return seg if seg is not None else ast.dump(node)

    def _eval(self, node, trace, text):
        ev = lambda n: self._eval(n, trace, text)  # noqa: E731
        val = lambda n: self._unwrap(ev(n), trace)  # noqa: E731
        if isinstance(node, ast.Constant):
            if isinstance(node.value, (int, float, str, bool)) or node.value is None:
                return node.value
            raise RuleError("constant %r not allowed" % (node.value,))
        if isinstance(node, ast.Name):
            if node.id in self.constants:
                return self.constants[node.id]
            if node.id in self.runs:
                out = self.runs[node.id]
                if isinstance(out, Exception):
                    raise out
                return Ref(node.id, (), out)
            if node.id in ("inf",):
                return math.inf
            raise RuleError("unknown name %r in rule %r" % (node.id, text))
        if isinstance(node, ast.Attribute):
            base = ev(node.value)
            if not isinstance(base, Ref):
                raise RuleError("attribute .%s on a non-run value in %r" % (node.attr, text))
            value = lookup_key(base.value, node.attr, base.run, base.path)
            return Ref(base.run, base.path + (node.attr,), value)
        if isinstance(node, ast.Subscript):
            base = ev(node.value)
            key = val(node.slice)
            if isinstance(base, Ref):
                obj = base.value
                if isinstance(obj, dict):
                    return Ref(base.run, base.path + (key,),
                               lookup_key(obj, key, base.run, base.path))
                try:
                    value = obj[key]
                except (KeyError, IndexError, TypeError):
                    raise Missing("%s has no element %r" % (base.describe(), key)) from None
                return Ref(base.run, base.path + (key,), value)
            try:
                return base[key]
            except (KeyError, IndexError, TypeError):
                raise Missing("no element %r" % (key,)) from None
        if isinstance(node, ast.BinOp):
            op = _BINOPS.get(type(node.op))
            if op is None:
                raise RuleError("operator %s not allowed" % type(node.op).__name__)
            a, b = val(node.left), val(node.right)
            _need_numbers(a, b, self._segment(node, text))
            try:
                return op(a, b)
            except ZeroDivisionError:
                return math.nan
        if isinstance(node, ast.UnaryOp):
            a = val(node.operand)
            if isinstance(node.op, ast.Not):
                return not _truth(a)
            _need_numbers(a, 0, self._segment(node, text))
            if isinstance(node.op, ast.USub):
                return -a
            if isinstance(node.op, ast.UAdd):
                return +a
            raise RuleError("unary operator not allowed")
        if isinstance(node, ast.BoolOp):
            if isinstance(node.op, ast.And):
                result = True
                for v in node.values:
                    result = val(v)
                    if not _truth(result):
                        return False
                return True
            for v in node.values:
                if _truth(val(v)):
                    return True
            return False
        if isinstance(node, ast.Compare):
            left = val(node.left)
            for op_node, right_node in zip(node.ops, node.comparators):
                right = val(right_node)
                op = _CMPOPS.get(type(op_node))
                if op is None:
                    raise RuleError("comparison %s not allowed" % type(op_node).__name__)
                if left is None or right is None:
                    ok = False if not isinstance(op_node, (ast.Eq, ast.NotEq)) else op(left, right)
                elif isinstance(left, (int, float)) and isinstance(right, (int, float)):
                    ok = bool(op(left, right)) and not (
                        _isnan(left) or _isnan(right))
                else:
                    ok = bool(op(left, right))
                trace.comparisons.append({
                    "op": _CMPTEXT[type(op_node)], "lhs": left, "rhs": right,
                    "text": self._segment(node, text), "result": ok})
                if not ok:
                    return False
                left = right
            return True
        if isinstance(node, ast.IfExp):
            return ev(node.body) if _truth(val(node.test)) else ev(node.orelse)
        if isinstance(node, (ast.List, ast.Tuple)):
            return [val(e) for e in node.elts]
        if isinstance(node, ast.Call):
            if not isinstance(node.func, ast.Name) or node.func.id not in self.functions:
                raise RuleError("call of %r not allowed in %r"
                                % (self._segment(node.func, text), text))
            args = [ev(a) for a in node.args]
            kwargs = {k.arg: val(k.value) for k in node.keywords}
            return self.functions[node.func.id](trace, *args, **kwargs)
        raise RuleError("construct %s not allowed in rule %r" % (type(node).__name__, text))


def _isnan(x):
    return isinstance(x, float) and math.isnan(x)


def _truth(v):
    if v is None:
        return False
    if _isnan(v):
        return False
    return bool(v)


def _need_numbers(a, b, where):
    for x in (a, b):
        if x is None:
            raise Missing("%s: a value is null (the output reports no number)" % where)
        if isinstance(x, bool) or not isinstance(x, (int, float)):
            raise RuleError("%s: arithmetic on a non-number %r" % (where, x))


def slack(comparisons: list) -> dict | None:
    """The tightest satisfied inequality: relative distance to flipping.

    For a <= b (or a < b): (b - a) / max(|a|, |b|); for a >= b: (a - b) / max(...).
    Returns None when no numeric inequality was evaluated.
    """
    best = None
    for c in comparisons:
        a, b, op = c["lhs"], c["rhs"], c["op"]
        if op not in ("<", "<=", ">", ">=") or not c["result"]:
            continue
        if not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (a, b)):
            continue
        if not (math.isfinite(a) and math.isfinite(b)):
            continue
        gap = (b - a) if op in ("<", "<=") else (a - b)
        scale = max(abs(a), abs(b))
        rel = gap / scale if scale > 0 else 0.0
        if best is None or rel < best["relative"]:
            best = {"comparison": c["text"], "lhs": a, "rhs": b, "absolute": gap, "relative": rel}
    return best
