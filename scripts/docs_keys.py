#!/usr/bin/env python3
"""Every scenario key and command-line option the docs name is one the tool has:
  - a `section.name` in README.md or docs/*.md (sections plant, barrier, control, rbfnn, fteso,
    reference, observer, trigger, disturbance, init, sim) must be one that
    `ftaudit simulate --help-keys` lists;
  - an option `--name` written after `ftaudit COMMAND` on a line must be one that
    `ftaudit COMMAND --help` lists;
so a renamed or mistyped key or option in the prose fails a test instead of sending a reader
to an error.

Not keys: a file name (`barrier.hpp`), a pattern with braces (`control.k{i}1`) and the
placeholders of PLACEHOLDERS, each with what it stands for.

  docs_keys.py --ftaudit build/ftaudit            check README.md and docs/*.md (exit 1 on a finding)
  docs_keys.py --ftaudit build/ftaudit FILE...    check these files (the CTest twin: a doc with
                                                  mistyped keys and options, each must be found)
"""
import argparse
import glob
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SECTIONS = "plant|barrier|control|rbfnn|fteso|reference|observer|trigger|disturbance|init|sim"
KEY = re.compile(r"(?<![\w./-])(?:" + SECTIONS + r")\.[A-Za-z_][A-Za-z_0-9]*(?![\w{(])(?!\.\w)")
FILE_EXTENSIONS = {"hpp", "cpp", "h", "py", "md", "toml", "json", "csv", "txt", "sh"}
PLACEHOLDERS = {
    "init.en": "e_n(0) of order n, in `init.e3` … `init.en`",
    "init.e_i": "e_i(0) of step i",
}


def known_keys(ftaudit):
    p = subprocess.run([ftaudit, "simulate", "--help-keys"], capture_output=True, text=True, check=True)
    keys = set(re.findall(r"^\s+([a-z_0-9]+\.[A-Za-z_0-9]+) = ", p.stdout, re.M))
    if len(keys) < 50:
        sys.exit(f"docs_keys: `{ftaudit} simulate --help-keys` lists {len(keys)} keys; expected the full table")
    return keys


COMMAND = re.compile(r"ftaudit (\w+)([^`|;)\n]*)")
OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def command_options(ftaudit):
    """{command: its options} from `ftaudit --help` and each command's --help."""
    top = subprocess.run([ftaudit, "--help"], capture_output=True, text=True, check=True).stdout
    commands = re.findall(r"^  ([a-z]+)\s{2,}", top.split("Subcommands:", 1)[1], re.M)
    if len(commands) < 5:
        sys.exit(f"docs_keys: `{ftaudit} --help` lists {len(commands)} commands; expected every subcommand")
    opts = {}
    for c in commands:
        h = subprocess.run([ftaudit, c, "--help"], capture_output=True, text=True, check=True).stdout
        opts[c] = set(re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", h.split("Options:", 1)[-1]))
    return opts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ftaudit", required=True)
    ap.add_argument("files", nargs="*")
    a = ap.parse_args()
    keys = known_keys(a.ftaudit)
    options = command_options(a.ftaudit)
    files = a.files or [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    findings = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            for no, line in enumerate(f, 1):
                for m in KEY.finditer(line):
                    k = m.group(0)
                    if k.rsplit(".", 1)[1] in FILE_EXTENSIONS:
                        continue
                    if k not in keys and k not in PLACEHOLDERS:
                        findings.append(f"{os.path.relpath(path, ROOT)}:{no}: `{k}` is not a scenario key "
                                        f"(`ftaudit simulate --help-keys`)")
                for m in COMMAND.finditer(line):
                    c = m.group(1)
                    for o in OPTION.findall(m.group(2)) if c in options else []:
                        if o not in options[c]:
                            findings.append(f"{os.path.relpath(path, ROOT)}:{no}: `ftaudit {c} {o}`: {c} has no "
                                            f"option {o} (`ftaudit {c} --help`)")
    for x in findings:
        print(x)
    print(f"docs_keys: {len(findings)} finding(s) in {len(files)} file(s), {len(keys)} known keys, "
          f"{len(options)} commands")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
