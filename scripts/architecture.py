#!/usr/bin/env python3
"""The include graph of ftaudit's libraries: layer rules, cycles, file sizes, and the picture
in docs/architecture.md.

Modules are folders: src/<part> (core, model, control, scenario, solvers, observer, sim, cli,
app), lemmas/<part>, montecarlo. Each module has a layer; a file may include headers of its own
module or of a lower layer only, so the data flow goes one way:

    core -> model -> control -> scenario -> solvers -> observer -> sim -> cli, lemmas -> montecarlo -> app

(an arrow: "is included by"). Checked here:
  1. every `#include "src/..."`, `"lemmas/..."`, `"montecarlo/..."` of src/, lemmas/, montecarlo/
     points to an existing file of the same or a lower layer (so no file under src/control or
     src/model includes the scenario layer or the simulator);
  2. the file-level include graph has no cycle;
  3. no file under src/ is longer than MAX_LINES lines;
  4. docs/architecture.md holds the module graph this script generates (--write refreshes it).

  architecture.py --check           exit 1 with one line per violation
  architecture.py --write           regenerate the graph in docs/architecture.md
  architecture.py --self-test       the mutated twins: a tree with a control header that
                                    includes the scenario, one with a cycle, one with a long
                                    file; each must be rejected
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAX_LINES = 400
LAYERS = {
    "src/core": 0,
    "src/model": 1,
    "src/control": 2,
    "src/scenario": 3,
    "src/solvers": 4,
    "src/observer": 5,
    "src/sim": 6,
    "src/cli": 7,
    "lemmas/interval": 7,
    "lemmas/prover": 8,
    "lemmas/reach": 8,
    "lemmas/proofs": 9,
    "lemmas/bounds": 9,
    "lemmas": 10,
    "montecarlo": 11,
    "src/app": 12,
}
SCANNED = ("src", "lemmas", "montecarlo")
INCLUDE = re.compile(r'^\s*#\s*include\s+"((?:src|lemmas|montecarlo)/[^"]+)"', re.M)
BEGIN, END = "<!-- architecture.py: begin -->", "<!-- architecture.py: end -->"


def module_of(path):
    parts = path.split("/")
    if parts[0] == "montecarlo":
        return "montecarlo"
    if len(parts) >= 3 and "/".join(parts[:2]) in LAYERS:
        return "/".join(parts[:2])
    return parts[0]


def sources(root):
    for top in SCANNED:
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in sorted(files):
                if f.endswith((".hpp", ".cpp", ".h")):
                    yield os.path.relpath(os.path.join(d, f), root).replace(os.sep, "/")


def graph(root):
    edges = {}
    for f in sources(root):
        with open(os.path.join(root, f), encoding="utf-8") as fh:
            edges[f] = INCLUDE.findall(fh.read())
    return edges


def find_cycle(edges):
    state, stack = {}, []

    def dfs(u):
        state[u] = 1
        stack.append(u)
        for v in edges.get(u, []):
            if state.get(v) == 1:
                return stack[stack.index(v):] + [v]
            if v in edges and not state.get(v):
                c = dfs(v)
                if c:
                    return c
        stack.pop()
        state[u] = 2
        return None

    for u in sorted(edges):
        if not state.get(u):
            c = dfs(u)
            if c:
                return c
    return None


def violations(root):
    edges = graph(root)
    out = []
    for f, incs in sorted(edges.items()):
        mf = module_of(f)
        if mf not in LAYERS:
            out.append(f"{f}: module {mf} has no layer (add it to scripts/architecture.py)")
            continue
        for inc in incs:
            if not os.path.exists(os.path.join(root, inc)):
                out.append(f"{f}: includes {inc}, which does not exist")
                continue
            mi = module_of(inc)
            if mi == mf:
                continue
            if mi not in LAYERS or LAYERS[mi] >= LAYERS[mf]:
                out.append(f"{f}: includes {inc} ({mi}, layer {LAYERS.get(mi)}), "
                           f"not below {mf} (layer {LAYERS[mf]})")
    cyc = find_cycle(edges)
    if cyc:
        out.append("include cycle: " + " -> ".join(cyc))
    for f in edges:
        if f.startswith("src/"):
            with open(os.path.join(root, f), encoding="utf-8") as fh:
                n = sum(1 for _ in fh)
            if n > MAX_LINES:
                out.append(f"{f}: {n} lines (at most {MAX_LINES})")
    return out


def mermaid(root):
    edges = graph(root)
    deps = set()
    for f, incs in edges.items():
        for inc in incs:
            a, b = module_of(f), module_of(inc)
            if a != b:
                deps.add((b, a))
    mods = sorted({m for e in deps for m in e}, key=lambda m: (LAYERS.get(m, 99), m))
    ident = {m: m.replace("/", "_") for m in mods}
    lines = ["```mermaid", "flowchart LR"]
    for m in mods:
        lines.append(f'  {ident[m]}["{m}"]')
    for a, b in sorted(deps, key=lambda e: (LAYERS.get(e[0], 99), e[0], LAYERS.get(e[1], 99), e[1])):
        lines.append(f"  {ident[a]} --> {ident[b]}")
    lines.append("```")
    return "\n".join(lines)


def doc_block(root):
    return (f"{BEGIN}\n<!-- generated by scripts/architecture.py --write from the #include graph; "
            f"an arrow: is included by -->\n{mermaid(root)}\n{END}")


def check_doc(root):
    path = os.path.join(root, "docs", "architecture.md")
    if not os.path.exists(path):
        return ["docs/architecture.md is missing (scripts/architecture.py --write)"]
    text = open(path, encoding="utf-8").read()
    if BEGIN not in text or END not in text:
        return ["docs/architecture.md has no generated graph block"]
    cur = text[text.index(BEGIN):text.index(END) + len(END)]
    return [] if cur == doc_block(root) else [
        "docs/architecture.md: the module graph is out of date (scripts/architecture.py --write)"]


def write_doc(root):
    path = os.path.join(root, "docs", "architecture.md")
    text = open(path, encoding="utf-8").read()
    i, j = text.index(BEGIN), text.index(END) + len(END)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text[:i] + doc_block(root) + text[j:])


def self_test():
    """Each mutated tree must show a violation the unmutated copy does not."""
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        def fresh(name):
            d = os.path.join(tmp, name)
            for top in SCANNED:
                shutil.copytree(os.path.join(ROOT, top), os.path.join(d, top))
            return d

        def append(d, f, text):
            with open(os.path.join(d, f), "a", encoding="utf-8") as fh:
                fh.write(text)

        base = set(violations(fresh("base")))

        def new(d):
            return [v for v in violations(d) if v not in base]

        d = fresh("upward")
        append(d, "src/control/trigger.hpp", '\n#include "src/scenario/scenario.hpp"\n')
        if not any("src/control/trigger.hpp: includes src/scenario" in v for v in new(d)):
            print("self-test: a control header including the scenario was not rejected")
            failures += 1
        d = fresh("cycle")
        append(d, "src/core/text.hpp", '\n#include "src/core/stats.hpp"\n')
        append(d, "src/core/stats.hpp", '\n#include "src/core/text.hpp"\n')
        if not any(v.startswith("include cycle") for v in new(d)):
            print("self-test: an include cycle was not rejected")
            failures += 1
        d = fresh("long")
        append(d, "src/core/text.hpp", "//\n" * (MAX_LINES + 1))
        if not any("src/core/text.hpp:" in v and "lines" in v for v in new(d)):
            print("self-test: a file longer than the limit was not rejected")
            failures += 1
    print("self-test:", "ok" if not failures else f"{failures} twin(s) not rejected")
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser()
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--check", action="store_true")
    g.add_argument("--write", action="store_true")
    g.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if a.write:
        write_doc(ROOT)
        return 0
    bad = violations(ROOT) + check_doc(ROOT)
    for v in bad:
        print("architecture:", v)
    print(f"architecture: {len(bad)} violation(s)" if bad else "architecture: ok")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
