#!/usr/bin/env bash
# Runs every Google Benchmark executable in build/bench/ and prints its ratios.
set -euo pipefail
cd "$(dirname "$0")/.."
shopt -s nullglob
for b in build/bench/bench_*; do
  [[ -x "$b" ]] || continue
  echo "== $b"
  "$b" "$@"
done
