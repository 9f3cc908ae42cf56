#!/usr/bin/env bash
# Spread of the event count over settings that all meet the requested accuracy, for
# every example x monitor x trigger of the answer files:
#  - continuous, sampled: sim.solver (cvode adams, cvode bdf, erk, dopri5) x rtol 1e-8 / 1e-10;
#  - every monitor (fixed-step included): x1(0) moved by +-1e-15 and +-1e-13, i.e. by
#    rounding-level amounts (each event is a threshold decision, and one flipped
#    decision propagates: docs/performance.md, "Event counts are not converged").
# Writes tests/answers/event_spread.json; the answer files' event tolerance is derived
# from it (tests/sim/simulate_test.cpp). Usage: tests/answers/event_spread.sh [build/ftaudit]
set -euo pipefail
ft=${1:-build/ftaudit}
here=$(cd "$(dirname "$0")" && pwd)
events() {
  # shellcheck disable=SC2068
  "$ft" simulate $@ --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["events"])'
}
{
  echo "{"
  first=1
  for ex in numerical robot-arm; do
    x1=$("$ft" simulate --example "$ex" --json | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["parameters"]["init.x1"]))')
    for mon in continuous sampled fixed-step; do
      for tr in aetm fixed; do
        base="--example $ex --monitor $mon --trigger $tr"
        counts=()
        if [ "$mon" != fixed-step ]; then
          for solver in "sim.solver=cvode --set sim.lmm=adams" "sim.solver=cvode --set sim.lmm=bdf" "sim.solver=erk" \
                        "sim.solver=dopri5"; do
            for tol in "1e-8 1e-10" "1e-10 1e-12"; do
              set -- $tol
              counts+=("$(events $base --set $solver --set sim.rtol="$1" --set sim.atol="$2")")
            done
          done
        fi
        for dx in 1e-15 -1e-15 1e-13 -1e-13; do
          x=$(python3 -c "print(repr($x1 + $dx))")
          counts+=("$(events $base --set init.x1="$x")")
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
