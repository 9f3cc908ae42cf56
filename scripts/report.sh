#!/usr/bin/env bash
# The verification report: `make report` (full profile, <= 10 min on 2 cores) or
# `make report QUICK=--quick` (CI profile, <= 60 s).  Runs every ftaudit command
# the claim registry needs (scripts/report/claims.toml), judges every claim and
# writes report/index.html, report/report.md, report/report.json, report/report.pdf
# (headless Chromium, unless --no-pdf or --no-figures), figures under
# report/figures/ and raw runs under report/runs/.  Progress per stage on stderr.
#
#   bash scripts/report.sh [--quick] [--no-figures] [--out DIR] [--no-pdf] [--check-lock|--write-lock]
#   bash scripts/report.sh --compare OLD NEW   what changed between two reports (Markdown; exit 1 if any)
#   --check-lock: exit 3 with a readable diff when a verdict or grade differs from
#                 scripts/report/verdicts.lock (the profile's section); --write-lock
#                 rewrites that section (after reviewing the change).
#   FTAUDIT=path/to/ftaudit bash scripts/report.sh      (default: build/ftaudit)
#
# A command that is missing or fails does not stop the report: the claims that
# need it are judged `untested` with the exit code and stderr as the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
FTAUDIT="${FTAUDIT:-build/ftaudit}"
OUT="report"
args=()
pdf=(--pdf)
if [[ "${1:-}" == "--compare" ]]; then   # what changed between two reports, as Markdown
  [[ $# -eq 3 ]] || { echo "report.sh: error: --compare OLD NEW (two report directories)" >&2; exit 2; }
  exec python3 scripts/report/compare.py "$2" "$3"
fi
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) args+=(--quick) ;;
    --no-figures) args+=(--no-figures); pdf=() ;;
    --no-pdf) pdf=() ;;
    --check-lock) args+=(--check-lock scripts/report/verdicts.lock) ;;
    --write-lock) args+=(--write-lock scripts/report/verdicts.lock) ;;
    --out) OUT="$2"; shift ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "report.sh: error: unknown argument '$1' (allowed: --quick, --no-figures, --no-pdf, --out DIR, --check-lock, --write-lock)" >&2; exit 2 ;;
  esac
  shift
done
if ! command -v python3 >/dev/null 2>&1; then
  echo "report.sh: error: python3 is required (run scripts/deps.sh)" >&2; exit 1
fi
if ! command -v gnuplot >/dev/null 2>&1; then
  echo "report.sh: warning: gnuplot not found: figures are listed as not made (run scripts/deps.sh)" >&2
fi
if [[ ! -x "$FTAUDIT" ]]; then
  echo "report.sh: warning: $FTAUDIT is not an executable: every claim that needs it will be untested" >&2
fi
echo "report.sh: ftaudit = $FTAUDIT, output = $OUT/, profile = ${args[*]:-full}" >&2
exec python3 scripts/report/generate.py ${args[@]+"${args[@]}"} ${pdf[@]+"${pdf[@]}"} --ftaudit "$FTAUDIT" --out "$OUT"
