"""ftreport: the verification report generator of ftaudit (Python 3 stdlib only).

It consumes only the CLI outputs of `build/ftaudit` (JSON on stdout, CSVs under
--out DIR) and works in two separate parts:

- stages.py runs the commands the registry (claims.toml, read by registry.py)
  needs and records each one's exit code, stderr and outputs (runner.py);
- judge.py judges every claim from those records with declarative rules
  (rules.py; CSV metrics in data.py), JSON keys looked up strictly.

output.py assembles and writes report/index.html, report/report.md and
report/report.json (schema: docs/report-schema.json; render.py, figures.py,
errata.py supply its parts).
"""
