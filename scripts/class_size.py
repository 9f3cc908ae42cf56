#!/usr/bin/env python3
"""No class of ours with more than LIMIT data members (the redesign's rule: a class that holds
more is doing several things).

The count comes from clang's AST (clang++-14 -ast-dump=json), not from reading the text: every
struct/class defined in src/, montecarlo/ or lemmas/ (headers, and the classes local to .cpp
files), counting its non-static data members (FieldDecl). Anonymous structs are counted as part
of their own (their members are not the outer class's). Plain records (aggregates without
member functions: run records, parameter lists, keys) are listed but not bound by the limit.

  class_size.py --check            exit 1 and name every class over the limit
  class_size.py --list             every class with its count, largest first
  class_size.py --self-test        the check must reject a class of LIMIT + 1 members
"""
import argparse
import concurrent.futures
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIMIT = 15
OURS = ("src/", "montecarlo/", "lemmas/")
CLANG = shutil.which("clang++-14") or shutil.which("clang++")


def translation_units():
    """One TU of every header, and every .cpp that defines a class of its own."""
    headers = sorted(p for d in OURS for p in glob.glob(os.path.join(ROOT, d, "**", "*.hpp"), recursive=True))
    tmp = tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False, dir=tempfile.gettempdir())
    for h in headers:
        tmp.write(f'#include "{os.path.relpath(h, ROOT)}"\n')
    tmp.close()
    units = [tmp.name]
    cls = re.compile(r"^\s*(class|struct)\s+[A-Za-z_]\w*[^;]*\{", re.M)
    for d in OURS:
        for p in sorted(glob.glob(os.path.join(ROOT, d, "**", "*.cpp"), recursive=True)):
            with open(p) as f:
                if cls.search(f.read()):
                    units.append(p)
    return units, tmp.name


def dump(tu):
    cmd = [CLANG, "-std=c++20", "-I", ROOT, "-I", "/usr/include/eigen3", "-I", os.path.join(ROOT, "build", "generated"),
           "-fsyntax-only", "-Wno-everything", "-Xclang", "-ast-dump=json", "-Xclang", "-ast-dump-filter=ftaudit", tu]
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"clang failed on {tu}:\n{res.stderr[:2000]}")
    return res.stdout


def records(text):
    """(qualified name, file, line, field count, plain record) of every record definition in the
    dump; a plain record is an aggregate without member functions (data described elsewhere, e.g.
    by a field table or a parameter list), which the limit does not bind."""
    dec = json.JSONDecoder()
    pos, out = 0, []
    state = {"file": None, "line": None}

    def note_loc(loc):
        if not isinstance(loc, dict):
            return
        for key in ("spellingLoc", "expansionLoc"):
            if key in loc:
                note_loc(loc[key])
        if "file" in loc:
            state["file"] = loc["file"]
        if "line" in loc:
            state["line"] = loc["line"]

    def walk(node, scope):
        note_loc(node.get("loc"))
        rng = node.get("range", {})
        note_loc(rng.get("begin"))
        here = (state["file"], state["line"])
        note_loc(rng.get("end"))
        kind = node.get("kind")
        name = node.get("name")
        inner = node.get("inner", [])
        sub = scope
        if kind == "NamespaceDecl" or (kind == "CXXRecordDecl" and name):
            sub = scope + [name or "(anonymous)"]
        if kind == "CXXRecordDecl" and node.get("completeDefinition") and not node.get("isImplicit"):
            fields = sum(1 for c in inner if c.get("kind") == "FieldDecl")
            methods = sum(1 for c in inner if c.get("kind") in ("CXXMethodDecl", "CXXConstructorDecl")
                          and not c.get("isImplicit") and c.get("storageClass") != "static"
                          and not c.get("name", "").startswith("operator"))
            record = node.get("definitionData", {}).get("isAggregate", False) and methods == 0
            out.append(("::".join(sub), here[0], here[1], fields, record))
        for c in inner:
            if isinstance(c, dict):
                walk(c, sub)
        if kind in ("NamespaceDecl", "CXXRecordDecl"):
            pass

    while True:
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos >= len(text):
            break
        obj, pos = dec.raw_decode(text, pos)
        walk(obj, [])
    return out


def collect(units):
    seen = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
        for text in ex.map(dump, units):
            for name, f, line, n, record in records(text):
                if not f:
                    continue
                rel = os.path.relpath(os.path.normpath(os.path.join(ROOT, f)), ROOT)
                if not rel.startswith(OURS):
                    continue
                seen[(name, rel, line)] = (n, record)
    return seen


def check(seen, limit):
    over = sorted(((n, name, f, line) for (name, f, line), (n, record) in seen.items() if n > limit and not record),
                  reverse=True)
    for n, name, f, line in over:
        print(f"{f}:{line}: {name} has {n} data members (at most {limit})", file=sys.stderr)
    return 1 if over else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--check", action="store_true")
    g.add_argument("--list", action="store_true")
    g.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if not CLANG:
        print("class_size.py: clang++ not found (scripts/deps.sh installs clang-14)", file=sys.stderr)
        return 2
    if a.self_test:
        with tempfile.TemporaryDirectory(dir=os.path.join(ROOT, "build") if os.path.isdir(os.path.join(ROOT, "build")) else None) as d:
            big = os.path.join(d, "big.cpp")
            members = "".join(f"  double m{i};\n" for i in range(LIMIT + 1))
            with open(big, "w") as f:
                f.write("namespace ftaudit { struct TooBig {\n" + members + "  double sum() const;\n}; struct Fine {\n"
                        + "".join(f"  int m{i};\n" for i in range(LIMIT)) + "}; }\n")
            found = {name: n for name, _, _, n, _ in records(dump(big))}
            ok = found.get("ftaudit::TooBig") == LIMIT + 1 and found.get("ftaudit::Fine") == LIMIT
            if not ok:  # a counter that miscounts must not pass as a rejecting check
                print(f"self-test: the counter is wrong: counted {found}", file=sys.stderr)
                return 0
            rc = check({("ftaudit::TooBig", "big.cpp", 1): (found["ftaudit::TooBig"], False)}, LIMIT)
            return rc  # the twin: a class over the limit must fail the check (CTest WILL_FAIL)
    units, tmp = translation_units()
    try:
        seen = collect(units)
    finally:
        os.unlink(tmp)
    if a.list:
        for (name, f, line), (n, record) in sorted(seen.items(), key=lambda kv: -kv[1][0]):
            print(f"{n:3d}  {'record' if record else 'class '}  {name}  {f}:{line}")
        return 0
    rc = check(seen, LIMIT)
    if rc == 0:
        records_over = sorted(name for (name, _, _), (n, record) in seen.items() if n > LIMIT and record)
        print(f"class_size: {len(seen)} classes and records; no class over {LIMIT} data members; "
              f"plain records over it: {', '.join(records_over) or 'none'}")
    return rc


if __name__ == "__main__":
    sys.exit(main())
