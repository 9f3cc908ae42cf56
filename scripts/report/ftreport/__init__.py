"""ftreport: the verification report generator of ftaudit (Python 3 stdlib only).

It consumes only the CLI outputs of `build/ftaudit` (JSON on stdout, CSVs under
--out DIR), judges every claim of the registry (claims.toml) with declarative
rules (rules.py), and writes report/index.html, report/report.md and
report/report.json (schema: docs/report-schema.json).
"""
