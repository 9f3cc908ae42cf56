#!/usr/bin/env bash
# clang-format (Debian 12's, version 14; .clang-format) over the C++ sources of the repository.
#   scripts/format.sh           reformat every tracked C++ file in place
#   scripts/format.sh --check   exit 1 naming each file that differs from its formatted form
#   scripts/format.sh --check FILE...   the same for the given files only
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z "$cf" ]]; then
  echo "format: error: clang-format not found (scripts/deps.sh installs it)" >&2
  exit 2
fi
mode=fix
if [[ "${1:-}" == "--check" ]]; then mode=check; shift; fi
if [[ $# -gt 0 ]]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' | grep -E '^(src|lemmas|montecarlo|tests|properties|bench)/')
fi
if [[ "$mode" == fix ]]; then
  "$cf" -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! "$cf" --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "format: $f differs from clang-format's layout (scripts/format.sh fixes it)"
    bad=$((bad + 1))
  fi
done
if [[ $bad -gt 0 ]]; then
  echo "format: $bad of ${#files[@]} files not formatted"
  exit 1
fi
echo "format: all ${#files[@]} files formatted"
