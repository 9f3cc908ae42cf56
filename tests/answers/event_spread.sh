#!/usr/bin/env bash
# Spread of the event count over solver settings that all meet the requested accuracy
# (sim.solver x sim.lmm x rtol 1e-8 / 1e-10), for every example x monitor x trigger of
# the answer files. Writes tests/answers/event_spread.json; the answer files' event
# tolerance is derived from it (docs/performance.md, "Event counts are not converged").
# Usage: tests/answers/event_spread.sh [build/ftaudit]
set -euo pipefail
ft=${1:-build/ftaudit}
here=$(cd "$(dirname "$0")" && pwd)
{
  echo "{"
  first=1
  for ex in numerical robot-arm; do
    for mon in continuous sampled; do
      for tr in aetm fixed; do
        counts=()
        for solver in "sim.solver=cvode --set sim.lmm=adams" "sim.solver=cvode --set sim.lmm=bdf" "sim.solver=erk"; do
          for tol in "1e-8 1e-10" "1e-10 1e-12"; do
            set -- $tol
            # shellcheck disable=SC2086
            n=$("$ft" simulate --example "$ex" --monitor "$mon" --trigger "$tr" --set $solver \
                  --set sim.rtol="$1" --set sim.atol="$2" --json |
                python3 -c 'import json,sys; print(json.load(sys.stdin)["events"])')
            counts+=("$n")
          done
        done
        [ $first -eq 1 ] || echo ","
        first=0
        printf '  "%s_%s_%s": [%s]' "$ex" "$mon" "$tr" "$(IFS=,; echo "${counts[*]}")"
      done
    done
  done
  echo
  echo "}"
} > "$here/event_spread.json"
cat "$here/event_spread.json"
