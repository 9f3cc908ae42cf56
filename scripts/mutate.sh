#!/usr/bin/env bash
# The mutation run (docs/mutation.md): scripts/mutate.py with its arguments.
#   bash scripts/mutate.sh                         every mutant, on a scratch copy (build-mutate/)
#   bash scripts/mutate.sh --subset 2 --rotate commit --in-place   CI's rotating window
#   bash scripts/mutate.sh --validate              the list matches the tree
set -euo pipefail
cd "$(dirname "$0")/.."
exec python3 scripts/mutate.py "$@"
