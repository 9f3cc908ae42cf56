#!/usr/bin/env bash
# A sweep as a Slurm job array of shards plus a dependent merge (docs/montecarlo.md).
#
#   scripts/slurm/sweep-array.sh --shards N --out DIR [--ftaudit PATH] [--threads T] [--wait]
#                                [--sbatch "EXTRA OPTIONS"] -- SWEEP OPTIONS...
#
# Submits one array job (tasks 0..N-1): task i runs
#   ftaudit sweep SWEEP OPTIONS --shard i/N --threads T --out DIR/shard_i
# (a shard already complete is kept, an interrupted one -- scancel sends SIGTERM, and the
# sweep saves its rows -- continues with `ftaudit sweep --resume`, so resubmitting the same
# command after a cancellation redoes only what is missing) and one merge job with
# --dependency=afterok:<array job>:
#   ftaudit merge --out DIR/merged DIR/shard_*
# Prints "array <id>" and "merge <id>"; with --wait, waits for the merge and exits with its
# status. Logs: DIR/logs/. SWEEP OPTIONS must not contain --shard or --out.
set -euo pipefail
shards= out= ftaudit=ftaudit threads=1 wait=0 extra=
while [[ $# -gt 0 ]]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --ftaudit) ftaudit="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --sbatch) extra="$2"; shift 2 ;;
    --wait) wait=1; shift ;;
    --) shift; break ;;
    *) echo "sweep-array.sh: error: unknown argument '$1' (allowed: --shards N --out DIR [--ftaudit PATH] [--threads T] [--sbatch OPTS] [--wait] -- SWEEP OPTIONS)" >&2; exit 2 ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "sweep-array.sh: error: invalid --shards = '$shards' (allowed: an integer >= 1)" >&2; exit 2; }
[[ -n "$out" ]] || { echo "sweep-array.sh: error: --out DIR is required" >&2; exit 2; }
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "sweep-array.sh: error: invalid --threads = '$threads' (allowed: an integer >= 1)" >&2; exit 2; }
for a in "$@"; do
  case "$a" in --shard|--shard=*|--out|--out=*) echo "sweep-array.sh: error: SWEEP OPTIONS must not contain $a" >&2; exit 2 ;; esac
done
command -v sbatch >/dev/null || { echo "sweep-array.sh: error: sbatch not found (Slurm client commands)" >&2; exit 2; }
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
q() { printf '%q ' "$@"; }
# A shard whose manifest says complete is kept; one that says interrupted (scancel sends
# SIGTERM: the sweep saves its rows) resumes; any other starts afresh.
d="$(printf '%q' "$out")/shard_\${SLURM_ARRAY_TASK_ID}"
sweep_cmd="d=$d; m=\"\$d/manifest.json\";
if grep -q '\"status\": \"complete\"' \"\$m\" 2>/dev/null; then echo shard complete; exit 0; fi;
if grep -q '\"status\": \"interrupted\"' \"\$m\" 2>/dev/null; then echo resuming; exec $(q "$ftaudit") sweep --resume \"\$d\" --threads $threads; fi;
exec $(q "$ftaudit" sweep "$@") --threads $threads --shard \${SLURM_ARRAY_TASK_ID}/$shards --out \"\$d\"; "
merge_inputs=""
for ((i = 0; i < shards; ++i)); do merge_inputs+="$(q "$out/shard_$i")"; done
merge_cmd="$(q "$ftaudit" merge --out "$out/merged") $merge_inputs"
# shellcheck disable=SC2086
array=$(sbatch --parsable $extra --job-name=ftaudit-sweep --array=0-$((shards - 1)) --cpus-per-task="$threads" \
  --output="$out/logs/shard_%a.out" --wrap="$sweep_cmd")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable $extra --job-name=ftaudit-merge --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge.out" --wrap="$merge_cmd")
merge=${merge%%;*}
echo "array $array"
echo "merge $merge"
if [[ $wait -eq 1 ]]; then
  while squeue -h -j "$merge" 2>/dev/null | grep -q .; do sleep 1; done
  [[ -f "$out/merged/manifest.json" ]] && grep -q '"status": "complete"' "$out/merged/manifest.json" || {
    echo "sweep-array.sh: merge job $merge did not complete (see $out/logs/)" >&2; exit 1; }
fi
