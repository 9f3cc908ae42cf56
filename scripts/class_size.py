#!/usr/bin/env python3
"""No class of ours with more than LIMIT data members (the redesign's rule: a class that holds
more is doing several things).

The count comes from clang's AST (libclang-14, function bodies skipped), not from reading the
text: every struct/class defined in src/, montecarlo/ or lemmas/ (in headers, and in .cpp files
outside a function body: their bodies are not parsed), counting its non-static data members
(FieldDecl). Anonymous structs are counted as part of their own (their members are not the outer
class's). Plain records (aggregates without member functions: run records, parameter lists,
keys) are listed but not bound by the limit.

  class_size.py --check            exit 1 and name every class over the limit
  class_size.py --list             every class with its count, largest first
  class_size.py --self-test        the check must reject a class of LIMIT + 1 members
"""
import argparse
import concurrent.futures
import ctypes
import functools
import glob
import os
import re
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIMIT = 15
OURS = ("src/", "montecarlo/", "lemmas/")
LIBCLANG = next(iter(sorted(glob.glob("/usr/lib/*/libclang-14.so.1")) + sorted(glob.glob("/usr/lib/llvm-14/lib/libclang-14.so.1"))), None)


def ours(f):
    """f relative to ROOT if it is a file of src/, montecarlo/ or lemmas/, else None."""
    if not f:
        return None
    rel = os.path.relpath(os.path.normpath(os.path.join(ROOT, f)), ROOT)
    return rel if rel.startswith(OURS) else None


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


class _Clang:
    """The few calls of libclang's C interface (libclang1-14, a dependency of clang-14) that the
    count needs, through ctypes: parse with function bodies skipped (a class's members are
    declared outside any body), then walk namespaces and records."""

    class Cursor(ctypes.Structure):
        _fields_ = [("kind", ctypes.c_int), ("xdata", ctypes.c_int), ("data", ctypes.c_void_p * 3)]

    class String(ctypes.Structure):
        _fields_ = [("data", ctypes.c_void_p), ("flags", ctypes.c_uint)]

    class Location(ctypes.Structure):
        _fields_ = [("ptr_data", ctypes.c_void_p * 2), ("int_data", ctypes.c_uint)]

    SKIP_FUNCTION_BODIES, KEEP_GOING = 0x40, 0x200
    NAMESPACE, FIELD, METHOD, CONSTRUCTOR, BASE = 22, 6, 21, 24, 44
    RECORDS = (2, 3, 4, 31, 32)  # struct, union, class, class template, partial specialisation
    PUBLIC = 1

    def __init__(self, path):
        c = ctypes.CDLL(path)
        C, S, L, P = self.Cursor, self.String, self.Location, ctypes.c_void_p
        self.Visitor = ctypes.CFUNCTYPE(ctypes.c_int, C, C, P)
        sig = {"clang_createIndex": (P, [ctypes.c_int, ctypes.c_int]),
               "clang_disposeIndex": (None, [P]),
               "clang_parseTranslationUnit": (P, [P, ctypes.c_char_p, ctypes.POINTER(ctypes.c_char_p), ctypes.c_int, P,
                                                  ctypes.c_uint, ctypes.c_uint]),
               "clang_disposeTranslationUnit": (None, [P]),
               "clang_getNumDiagnostics": (ctypes.c_uint, [P]),
               "clang_getDiagnostic": (P, [P, ctypes.c_uint]),
               "clang_getDiagnosticSeverity": (ctypes.c_int, [P]),
               "clang_formatDiagnostic": (S, [P, ctypes.c_uint]),
               "clang_disposeDiagnostic": (None, [P]),
               "clang_getTranslationUnitCursor": (C, [P]),
               "clang_visitChildren": (ctypes.c_uint, [C, self.Visitor, P]),
               "clang_getCursorSpelling": (S, [C]),
               "clang_getCString": (ctypes.c_char_p, [S]),
               "clang_disposeString": (None, [S]),
               "clang_isCursorDefinition": (ctypes.c_uint, [C]),
               "clang_getCursorLocation": (L, [C]),
               "clang_getSpellingLocation": (None, [L, ctypes.POINTER(P), ctypes.POINTER(ctypes.c_uint),
                                                    ctypes.POINTER(ctypes.c_uint), ctypes.POINTER(ctypes.c_uint)]),
               "clang_getFileName": (S, [P]),
               "clang_CXXMethod_isStatic": (ctypes.c_uint, [C]),
               "clang_getCXXAccessSpecifier": (ctypes.c_int, [C]),
               "clang_isVirtualBase": (ctypes.c_uint, [C])}
        for name, (res, args) in sig.items():
            f = getattr(c, name)
            f.restype, f.argtypes = res, args
            setattr(self, name[len("clang_"):], f)

    def text(self, s):
        v = self.getCString(s)
        self.disposeString(s)
        return (v or b"").decode()

    def where(self, cur):
        f, line = ctypes.c_void_p(), ctypes.c_uint()
        self.getSpellingLocation(self.getCursorLocation(cur), ctypes.byref(f), ctypes.byref(line), None, None)
        return (self.text(self.getFileName(f)) if f.value else None), line.value

    def children(self, cur):
        out = []

        def visit(child, parent, data):
            out.append(self.Cursor.from_buffer_copy(child))
            return 1  # CXChildVisit_Continue: this level only

        self.visitChildren(cur, self.Visitor(visit), None)
        return out


@functools.lru_cache(maxsize=None)
def _clang():
    """The one binding of libclang (its signatures set once, for every translation unit)."""
    if not LIBCLANG:
        raise RuntimeError("libclang-14 not found (clang-14 depends on libclang1-14; scripts/deps.sh installs it)")
    return _Clang(LIBCLANG)


def records_of(tu, skip_bodies=True, anywhere=False):
    """(qualified name, file, line, field count, plain record) of every record defined in our
    files (anywhere: in every file) of the translation unit tu; with skip_bodies, outside
    function bodies. A plain record is an aggregate without member functions (data described
    elsewhere, e.g. by a field table or a parameter list): no user-declared constructor or
    (non-operator, non-static) method, every field public, every base public and not virtual.
    The limit does not bind it."""
    cl = _clang()
    args = ["-x", "c++", "-std=c++20", "-I", ROOT, "-I", "/usr/include/eigen3", "-I",
            os.path.join(ROOT, "build", "generated"), "-Wno-everything"]
    argv = (ctypes.c_char_p * len(args))(*[x.encode() for x in args])
    index = cl.createIndex(0, 0)
    unit = cl.parseTranslationUnit(index, tu.encode(), argv, len(args), None, 0,
                                   (cl.SKIP_FUNCTION_BODIES if skip_bodies else 0) | cl.KEEP_GOING)
    try:
        if not unit:
            raise RuntimeError(f"libclang could not parse {tu}")
        errors = []
        for k in range(cl.getNumDiagnostics(unit)):
            d = cl.getDiagnostic(unit, k)
            if cl.getDiagnosticSeverity(d) >= 3:  # error, fatal
                errors.append(cl.text(cl.formatDiagnostic(d, 0)))
            cl.disposeDiagnostic(d)
        if errors:
            raise RuntimeError(f"clang failed on {tu}:\n" + "\n".join(errors[:20]))
        out = []

        def walk(cur, scope):
            for c in cl.children(cur):
                f, line = cl.where(c)
                if not (anywhere or ours(f)):
                    continue
                if c.kind == cl.NAMESPACE:
                    walk(c, scope + [cl.text(cl.getCursorSpelling(c)) or "(anonymous)"])
                elif c.kind in cl.RECORDS and cl.isCursorDefinition(c):
                    name = cl.text(cl.getCursorSpelling(c))
                    anonymous = not name or name.startswith("(")
                    sub = scope if anonymous else scope + [name]
                    members = cl.children(c)
                    fields = sum(1 for m in members if m.kind == cl.FIELD)
                    methods = sum(1 for m in members if m.kind in (cl.METHOD, cl.CONSTRUCTOR)
                                  and not (m.kind == cl.METHOD and cl.CXXMethod_isStatic(m))
                                  and not cl.text(cl.getCursorSpelling(m)).startswith("operator"))
                    public = all(cl.getCXXAccessSpecifier(m) == cl.PUBLIC for m in members if m.kind == cl.FIELD)
                    bases = all(cl.getCXXAccessSpecifier(m) == cl.PUBLIC and not cl.isVirtualBase(m)
                                for m in members if m.kind == cl.BASE)
                    out.append(("::".join(sub), f, line, fields, methods == 0 and public and bases))
                    walk(c, sub)
                else:  # functions and their bodies (parsed in headers), linkage specifications
                    walk(c, scope)

        walk(cl.getTranslationUnitCursor(unit), [])
        return out
    finally:
        if unit:
            cl.disposeTranslationUnit(unit)
        cl.disposeIndex(index)


def collect(units):
    seen = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as ex:
        # The headers with their inline functions' bodies, the .cpp files without theirs.
        for recs in ex.map(records_of, units, [False] + [True] * (len(units) - 1)):
            for name, f, line, n, record in recs:  # in our files alone (records_of)
                seen[(name, ours(f), line)] = (n, record)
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
    if not LIBCLANG:
        print("class_size.py: libclang-14 not found (scripts/deps.sh installs clang-14, which needs libclang1-14)",
              file=sys.stderr)
        return 2
    if a.self_test:
        with tempfile.TemporaryDirectory(dir=os.path.join(ROOT, "build") if os.path.isdir(os.path.join(ROOT, "build")) else None) as d:
            big = os.path.join(d, "big.cpp")
            members = "".join(f"  double m{i};\n" for i in range(LIMIT + 1))
            with open(big, "w") as f:
                f.write("namespace ftaudit { struct TooBig {\n" + members + "  double sum() const;\n}; struct Fine {\n"
                        + "".join(f"  int m{i};\n" for i in range(LIMIT)) + "}; }\n")
            found = {name: n for name, _, _, n, _ in records_of(big, anywhere=True)}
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
