#!/usr/bin/env bash
# The verification report: `make report` (full profile, <= 10 min on 2 cores) or
# `make report QUICK=--quick` (CI profile, <= 60 s).  Runs every ftaudit command
# the claim registry needs (scripts/report/claims.toml), judges every claim and
# writes report/index.html, report/report.md, report/report.json, figures under
# report/figures/ and raw runs under report/runs/.  Progress per stage on stderr.
#
#   bash scripts/report.sh [--quick] [--no-figures] [--out DIR]
#   FTAUDIT=path/to/ftaudit bash scripts/report.sh      (default: build/ftaudit)
#
# A command that is missing or fails does not stop the report: the claims that
# need it are judged `untested` with the exit code and stderr as the reason.
set -euo pipefail
cd "$(dirname "$0")/.."
FTAUDIT="${FTAUDIT:-build/ftaudit}"
OUT="report"
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --quick) args+=(--quick) ;;
    --no-figures) args+=(--no-figures) ;;
    --out) OUT="$2"; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "report.sh: error: unknown argument '$1' (allowed: --quick, --no-figures, --out DIR)" >&2; exit 2 ;;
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
exec python3 scripts/report/generate.py ${args[@]+"${args[@]}"} --ftaudit "$FTAUDIT" --out "$OUT"
