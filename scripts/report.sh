#!/usr/bin/env bash
# Placeholder until the report issue: runs both paper examples through
# `ftaudit simulate` and writes their outputs under report/.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p report
for ex in numerical robot-arm; do
  build/ftaudit simulate --example "$ex" --out "report/$ex" --json > "report/$ex.json"
done
