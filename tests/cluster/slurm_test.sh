#!/usr/bin/env bash
# A sweep on a real single-node Slurm cluster: munged + slurmctld + slurmd on
# localhost, configured under a temporary directory; scripts/slurm/sweep-array.sh submits a
# 4-shard array of a 2 000-sample sweep and a merge job with --dependency=afterok; the merged
# samples.csv and summary.json must be byte-identical to a single-machine run; a shard
# cancelled with scancel and resubmitted resumes from its manifest to the same bytes.
#   slurm_test.sh path/to/ftaudit SOURCE_DIR WORK_DIR
# Exit 77 (CTest SKIP_RETURN_CODE) when slurm-wlm/munge are absent or we are not root, unless
# the environment variable CI is set: then a missing cluster is a failure.
set -euo pipefail
ftaudit=$(realpath "$1") src=$(realpath "$2") work="$3"
skip() {
  if [[ -n "${CI:-}" ]]; then echo "slurm_test: FAIL (CI is set, so no skip): $*" >&2; exit 1; fi
  echo "slurm_test: SKIP: $* (bash scripts/deps.sh --cluster installs slurm-wlm and munge)"; exit 77
}
for c in munged slurmctld slurmd sbatch squeue sinfo scancel; do command -v "$c" >/dev/null || skip "$c not found"; done
[[ $(id -u) -eq 0 ]] || skip "not root (the test cluster runs SlurmUser=root)"
id munge >/dev/null 2>&1 || skip "no munge user"

rm -rf "$work"; mkdir -p "$work"
T=$(realpath "$work")
mkdir -p "$T/state" "$T/spool" "$T/log" "$T/run"
# munged runs as the munge user, which may not traverse the build tree (a clone under a
# 0700 directory such as mktemp -d's): its files live in a directory of their own in /tmp.
M=$(mktemp -d /tmp/ftaudit-munge.XXXXXX)
pids=()
cleanup() {
  set +e
  [[ -n "${SLURM_CONF:-}" ]] && scancel --quiet -u root 2>/dev/null
  for f in "$T/run/slurmd.pid" "$T/run/slurmctld.pid" "$M/munged.pid"; do
    [[ -f "$f" ]] && kill "$(cat "$f")" 2>/dev/null
  done
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 0.5
  for f in "$T/run/slurmd.pid" "$T/run/slurmctld.pid" "$M/munged.pid"; do
    [[ -f "$f" ]] && kill -9 "$(cat "$f")" 2>/dev/null
  done
  rm -rf "$M"
}
trap cleanup EXIT
fail() { echo "slurm_test: FAIL: $*" >&2; for l in "$T"/log/*.log; do echo "--- $l"; tail -20 "$l"; done >&2; exit 1; }

# munge: a 1 KiB key, run as the munge user with everything under $M.
dd if=/dev/urandom of="$M/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$M"; chmod 700 "$M"; chmod 400 "$M/munge.key"
runuser -u munge -- munged --force --key-file="$M/munge.key" --socket="$M/munge.socket" \
  --pid-file="$M/munged.pid" --log-file="$M/munged.log" --seed-file="$M/munged.seed" \
  || fail "munged did not start"

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
host=$(hostname -s)
cpus=$(nproc)
cat > "$T/slurm.conf" <<CONF
ClusterName=ftaudit
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$M/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" -i || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 1 60); do
  state=$(sinfo -h -N -o '%T' 2>/dev/null | head -1 || true)
  [[ "$state" == idle* ]] && break
  sleep 0.5
done
[[ "${state:-}" == idle* ]] || fail "the node is not idle after 30 s (state '${state:-}')"

SWEEP=(--n 2000 --seed 7 --sampler sobol --set sim.t_end=2)
"$ftaudit" sweep "${SWEEP[@]}" --threads 1 --out "$T/single" >/dev/null || fail "single-machine sweep failed"
timeout 150 bash "$src/scripts/slurm/sweep-array.sh" --shards 4 --out "$T/cluster" --ftaudit "$ftaudit" --wait \
  -- "${SWEEP[@]}" || fail "the array + merge did not complete"
for f in samples.csv summary.json sweep.json scenario.toml; do
  cmp -s "$T/single/$f" "$T/cluster/merged/$f" || fail "merged $f differs from the single-machine run"
done
for i in 0 1 2 3; do
  grep -q '"status": "complete"' "$T/cluster/shard_$i/manifest.json" || fail "shard $i has no complete manifest"
done
# Mutated twin: a merge missing one shard is refused, so the comparison above can fail.
if "$ftaudit" merge --out "$T/twin" "$T/cluster/shard_0" "$T/cluster/shard_1" "$T/cluster/shard_2" >/dev/null 2>&1; then
  fail "a merge of 3 of 4 shards was accepted"
fi

# scancel + resubmit: a shard cancelled mid-way (SIGTERM) saves its rows and the same
# submission again resumes it; the merged result equals a single-machine run.
LONG=(--n 30000 --seed 9 --sampler sobol --set sim.t_end=1)
sub=$(bash "$src/scripts/slurm/sweep-array.sh" --shards 1 --out "$T/cancel" --ftaudit "$ftaudit" -- "${LONG[@]}") \
  || fail "submission of the sweep to cancel failed"
array=$(awk '/^array/ {print $2}' <<<"$sub")
for _ in $(seq 1 100); do
  grep -q '"status": "running"' "$T/cancel/shard_0/manifest.json" 2>/dev/null && break
  sleep 0.1
done
sleep 1
scancel "$array"
for _ in $(seq 1 100); do squeue -h 2>/dev/null | grep -q . || break; sleep 0.2; done
grep -q '"status": "interrupted"' "$T/cancel/shard_0/manifest.json" ||
  fail "the cancelled shard did not save an interrupted manifest: $(grep status "$T/cancel/shard_0/manifest.json" 2>&1)"
timeout 120 bash "$src/scripts/slurm/sweep-array.sh" --shards 1 --out "$T/cancel" --ftaudit "$ftaudit" --wait \
  -- "${LONG[@]}" || fail "the resubmitted sweep did not complete"
grep -q resuming "$T/cancel/logs/shard_0.out" || fail "the resubmitted shard did not resume"
"$ftaudit" sweep "${LONG[@]}" --threads 2 --out "$T/single_long" >/dev/null || fail "single-machine sweep failed"
for f in samples.csv summary.json; do
  cmp -s "$T/single_long/$f" "$T/cancel/merged/$f" || fail "cancelled-and-resumed $f differs from the single run"
done
echo "slurm_test: passed (4 shards on $host, merged == single run; a cancelled shard resumed to the same bytes)"
