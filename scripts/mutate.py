#!/usr/bin/env python3
"""The mutation run: every mutant of tests/mutation/mutants.toml applied, built and tested.

Each mutant replaces one exact snippet (`find`, which must occur exactly once) of one file. On a
scratch copy of the tree (default build-mutate/; --in-place: this tree and its build/, restored
after each mutant) the run
  1. builds the unmutated copy and runs every selected mutant's tests once (a mutant is only
     killed relative to a green baseline),
  2. for each mutant: applies it, builds its targets, runs its CTest regex; if every test passes
     and the mutant has `report = true`, runs the quick report with --check-lock (exit 3: a
     verdict moved); restores the file,
  3. prints the mutation score (killed / (killed + survived); a mutant that does not compile is
     `stillborn`, counted apart) with the survivors, and writes --json.

  mutate.py --validate                  every `find` occurs exactly once (no build)
  mutate.py [--only ID ...] [--subset K --rotate N] [--in-place] [--json FILE]
  mutate.py --write-doc RUN.json [LATER.json ...]   docs/mutation.md's table (later runs' rows replace)
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIST = os.path.join(ROOT, "tests", "mutation", "mutants.toml")
DOC = os.path.join(ROOT, "docs", "mutation.md")
BEGIN, END = "<!-- mutate.py: results begin -->", "<!-- mutate.py: results end -->"


def load(path):
    with open(path, "rb") as f:
        data = tomllib.load(f)
    defaults = data.get("defaults", {})
    out, seen = [], set()
    for m in data.get("mutant", []):
        for key in ("id", "file", "find", "replace", "breaks", "tests"):
            if key not in m:
                raise SystemExit(f"mutate: {path}: a mutant lacks '{key}': {m.get('id', m)}")
        if m["id"] in seen:
            raise SystemExit(f"mutate: {path}: duplicate id {m['id']}")
        seen.add(m["id"])
        m.setdefault("targets", defaults.get("targets", ["ftaudit"]))
        m.setdefault("report", False)
        out.append(m)
    return out


def validate(mutants, root):
    bad = []
    for m in mutants:
        p = os.path.join(root, m["file"])
        if not os.path.isfile(p):
            bad.append(f"{m['id']}: {m['file']} does not exist")
            continue
        with open(p) as f:
            n = f.read().count(m["find"])
        if n != 1:
            bad.append(f"{m['id']}: `find` occurs {n} times in {m['file']} (must be exactly once)")
        if m["find"] == m["replace"]:
            bad.append(f"{m['id']}: replace equals find")
    return bad


def run(cmd, cwd, log, timeout=None):
    with open(log, "a") as f:
        f.write(f"$ {' '.join(cmd)}\n")
        f.flush()
        try:
            return subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            f.write("timeout\n")
            return 124


def scratch_copy(dest):
    """The tracked and untracked-but-not-ignored files of this tree. A file whose bytes are
    already there is left alone; a changed one is written with the current time (not the
    source's, which may be older than the copy's objects), so the build sees every change."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, files):
        src, dst = os.path.join(ROOT, rel), os.path.join(dest, rel)
        if not os.path.isfile(src):
            continue
        if os.path.isfile(dst):
            with open(src, "rb") as a, open(dst, "rb") as b:
                if a.read() == b.read():
                    continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copyfile(src, dst)
        shutil.copymode(src, dst)


def build(tree, bdir, targets, log):
    if not os.path.isfile(os.path.join(bdir, "CMakeCache.txt")):
        if run(["cmake", "-S", tree, "-B", bdir, "-DCMAKE_BUILD_TYPE=Release", "-DFTAUDIT_BUILD_BENCH=OFF"], tree,
               log) != 0:
            raise SystemExit(f"mutate: cmake failed (see {log})")
    cmd = ["cmake", "--build", bdir, "-j", str(os.cpu_count() or 2)]
    for t in targets:
        cmd += ["--target", t]
    return run(cmd, tree, log)


def tests_pass(bdir, regex, log):
    return run(["ctest", "--test-dir", bdir, "-R", regex, "-j", "2", "--timeout", "600", "--output-on-failure"], bdir,
               log) == 0


def failed_tests(log_text):
    """The names in CTest's closing list ("  331 - name (Failed)")."""
    names = []
    for line in log_text.splitlines():
        m = re.match(r"^\s*\d+ - (\S+) \((Failed|Timeout|SEGFAULT|Subprocess aborted|Exception|Not Run)[^)]*\)", line)
        if m:
            names.append(m.group(1))
    return sorted(set(names))


def lock_holds(tree, bdir, log):
    out = os.path.join(bdir, "mutate-report")
    shutil.rmtree(out, ignore_errors=True)
    rc = run(["python3", "scripts/report/generate.py", "--quick", "--no-figures", "--ftaudit",
              os.path.join(bdir, "ftaudit"), "--out", out, "--check-lock", "scripts/report/verdicts.lock"], tree, log,
             timeout=900)
    return rc == 0, rc


def select(mutants, only, subset, rotate):
    if only:
        chosen = [m for m in mutants if m["id"] in only]
        missing = set(only) - {m["id"] for m in chosen}
        if missing:
            raise SystemExit(f"mutate: no mutant {', '.join(sorted(missing))} (see --list)")
        return chosen
    if subset:
        k = min(subset, len(mutants))
        start = (rotate * k) % len(mutants)
        return [mutants[(start + i) % len(mutants)] for i in range(k)]
    return mutants


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--list-file", default=LIST)
    ap.add_argument("--validate", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--only", nargs="+")
    ap.add_argument("--subset", type=int, default=0, help="run K mutants (a rotating window, see --rotate)")
    ap.add_argument("--rotate", default="0",
                    help="window index N (mutants N*K .. N*K+K-1, cyclic); 'commit' uses the commit count")
    ap.add_argument("--in-place", action="store_true",
                    help="mutate this tree and build/ (refused with uncommitted changes to a mutated file)")
    ap.add_argument("--scratch", default=os.path.join(ROOT, "build-mutate"))
    ap.add_argument("--no-baseline", action="store_true",
                    help="skip step 1 (only where the whole suite, the quick report's lock test included, "
                    "has just passed on this build: CI after make test)")
    ap.add_argument("--skip-final-build", action="store_true",
                    help="leave the build tree as the last mutant built it (CI, where nothing uses build/ after the "
                    "window): the restored sources are newer than the mutant's objects, so the next build "
                    "recompiles them")
    ap.add_argument("--json", default=None)
    ap.add_argument("--write-doc", metavar="RUN_JSON", nargs="+", default=None)
    a = ap.parse_args()
    mutants = load(a.list_file)
    if a.write_doc:
        return write_doc(a.write_doc)
    bad = validate(mutants, ROOT)
    if a.validate or bad:
        for b in bad:
            print(f"mutate: {b}", file=sys.stderr)
        if not bad:
            print(f"mutate: {len(mutants)} mutants, each `find` exactly once")
        return 1 if bad else 0
    if a.list:
        for m in mutants:
            print(f"{m['id']:55s} {m['file']}")
        return 0
    if a.subset < 0:
        print(f"mutate: error: --subset = {a.subset}: allowed 1..{len(mutants)}", file=sys.stderr)
        return 2
    if a.rotate == "commit":
        rotate = int(subprocess.run(["git", "rev-list", "--count", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                                    check=True).stdout)
    else:
        try:
            rotate = int(a.rotate)
        except ValueError:
            print(f"mutate: error: --rotate = {a.rotate!r}: allowed a whole number or 'commit'", file=sys.stderr)
            return 2
    chosen = select(mutants, a.only, a.subset, rotate)
    # The commit the run is about: taken before the copy (a run takes half an hour; HEAD may move).
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                            text=True).stdout.strip()
    if subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True,
                      text=True).stdout.strip():
        commit += "+uncommitted"
    if a.in_place:
        tree, bdir = ROOT, os.path.join(ROOT, "build")
        dirty = subprocess.run(["git", "status", "--porcelain", "--"] + sorted({m["file"] for m in chosen}), cwd=ROOT,
                               capture_output=True, text=True).stdout.strip()
        if dirty:
            print(f"mutate: error: --in-place with uncommitted changes to mutated files:\n{dirty}", file=sys.stderr)
            return 2
    else:
        tree, bdir = os.path.join(a.scratch, "src"), os.path.join(a.scratch, "build")
        scratch_copy(tree)
    os.makedirs(bdir, exist_ok=True)
    log = os.path.join(bdir, "mutate.log")
    open(log, "w").close()
    targets = sorted({t for m in chosen for t in m["targets"]} | {"ftaudit"})
    regex = "|".join(f"({m['tests']})" for m in chosen)
    t0 = time.time()
    print(f"mutate: {len(chosen)} of {len(mutants)} mutants; baseline build and tests in {bdir}", flush=True)
    if build(tree, bdir, targets, log) != 0 or (not a.no_baseline and not tests_pass(bdir, regex, log)):
        print(f"mutate: error: the unmutated tree fails its build or tests (see {log})", file=sys.stderr)
        return 1
    if any(m["report"] for m in chosen) and not a.no_baseline:
        ok, rc = lock_holds(tree, bdir, log)
        if not ok:
            print(f"mutate: error: the unmutated tree's quick report fails --check-lock (exit {rc}; {log})",
                  file=sys.stderr)
            return 1
    results = []
    for m in chosen:
        path = os.path.join(tree, m["file"])
        with open(path) as f:
            original = f.read()
        mlog = os.path.join(bdir, f"mutant-{m['id']}.log")
        open(mlog, "w").close()
        t1 = time.time()
        status, killer = "survived", []
        try:
            with open(path, "w") as f:
                f.write(original.replace(m["find"], m["replace"], 1))
            if build(tree, bdir, m["targets"] + ["ftaudit"], mlog) != 0:
                status = "stillborn"
            elif not tests_pass(bdir, m["tests"], mlog):
                status = "killed"
                with open(mlog) as f:
                    killer = failed_tests(f.read())
            elif m["report"]:
                ok, rc = lock_holds(tree, bdir, mlog)
                if not ok:
                    status, killer = "killed", [f"report --check-lock (exit {rc})"]
        finally:
            # Restored with the current time: newer than the mutant's objects, so the next build
            # recompiles them (an older time would leave the mutant compiled into later runs).
            with open(path, "w") as f:
                f.write(original)
        r = {"id": m["id"], "file": m["file"], "status": status, "killed_by": killer, "breaks": m["breaks"],
             "seconds": round(time.time() - t1, 1)}
        results.append(r)
        print(f"  {status:9s} {m['id']}  ({r['seconds']:.0f} s){'  by ' + ', '.join(killer[:3]) if killer else ''}",
              flush=True)
    if not a.skip_final_build:
        build(tree, bdir, targets, log)  # the build tree matches the restored sources again
    killed = sum(r["status"] == "killed" for r in results)
    survived = [r for r in results if r["status"] == "survived"]
    stillborn = sum(r["status"] == "stillborn" for r in results)
    scored = killed + len(survived)
    score = killed / scored if scored else float("nan")
    summary = {"commit": commit, "mutants": len(results), "killed": killed, "survived": len(survived),
               "stillborn": stillborn, "score": score, "seconds": round(time.time() - t0, 1), "results": results}
    print(f"mutate: score {killed}/{scored} = {score:.3f} ({stillborn} stillborn) in {summary['seconds']:.0f} s; "
          f"survivors: {', '.join(r['id'] for r in survived) or 'none'}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(summary, f, indent=1)
    return 1 if survived else 0


def write_doc(run_jsons):
    """The results table of docs/mutation.md from one run's JSON, or several: a later run's rows
    replace those of the mutants it re-ran (each row names the commit it was run at); rows of ids
    no longer in tests/mutation/mutants.toml are left out."""
    runs = []
    for path in run_jsons:
        with open(path) as f:
            runs.append(json.load(f))
    rows = {}
    for s in runs:
        for r in s["results"]:
            rows[r["id"]] = dict(r, commit=s["commit"])
    order = [r["id"] for r in runs[0]["results"]] + [i for s in runs[1:] for i in (r["id"] for r in s["results"])
                                                     if i not in {r["id"] for r in runs[0]["results"]}]
    current = {m["id"] for m in load(LIST)}  # a mutant since renamed or removed has no row
    res = [rows[i] for i in dict.fromkeys(order) if i in current]
    killed = sum(r["status"] == "killed" for r in res)
    survived = sum(r["status"] == "survived" for r in res)
    stillborn = sum(r["status"] == "stillborn" for r in res)
    commits = ", ".join(dict.fromkeys(s["commit"] for s in runs))
    minutes = sum(s["seconds"] for s in runs) / 60
    lines = [BEGIN, "<!-- generated by scripts/mutate.py --write-doc from the runs' JSON -->",
             f"Mutation score **{killed}/{killed + survived}** ({stillborn} stillborn), {len(res)} mutants, "
             f"{minutes:.0f} min on this machine's 2 cores, at commit(s) {commits}.",
             "", "| mutant | file | outcome | killed by | commit | what it would let through |",
             "|---|---|---|---|---|---|"]
    for r in res:
        names = [k for k in r["killed_by"] if not k.isdigit()]  # a test's name, not CTest's number
        by = ", ".join(f"`{k}`" for k in names[:3]) + (" …" if len(names) > 3 else "")
        lines.append(f"| `{r['id']}` | `{r['file']}` | {r['status']} | {by or '—'} | {r['commit']} | {r['breaks']} |")
    lines.append(END)
    with open(DOC) as f:
        doc = f.read()
    i, j = doc.index(BEGIN), doc.index(END) + len(END)
    with open(DOC, "w") as f:
        f.write(doc[:i] + "\n".join(lines) + doc[j:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
