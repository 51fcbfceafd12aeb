#!/usr/bin/env bash
# A real one-node Slurm cluster on loopback, started by hand (no systemd), running a
# sharded sweep: an array of 4 over a grid of 8 cells (two tasks x two methods x two
# seeds), merged and compared byte for byte (wall time aside) with a local `mpc sweep` of
# the same grid; then one array task cancelled midway, `mpc merge` refusing the
# incomplete grid, the array submitted again (it resumes) and the result identical again;
# last, a grid of task files as an array of 2, merged and compared the same way.
# Stops every daemon it started, by pid, also when a step fails.
#
#   MPC=target/release/mpc tools/slurm/ci-cluster.sh     (as root; .ci/run installs Slurm and munge)
set -euo pipefail
cd "$(dirname "$0")/../.."
mpc=$(realpath "${MPC:?MPC names the mpc binary}")
# Cells of about a second each on an idle core: long enough that a cancel lands mid-cell.
grid=(--tasks cartpole,particle --methods cem,mppi --seeds 0,1 --steps 100 --samples 128)

root=$(mktemp -d /tmp/mpc-slurm.XXXXXX)
chmod 755 "$root"
pids=()
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
}
on_exit() {
  local rc=$?
  stop_daemons
  if [ "$rc" -ne 0 ]; then
    echo "ci-cluster: failed ($rc); the daemons' logs:" >&2
    tail -n 20 "$root"/*.log "$root"/logs/* >&2 || true
  fi
  rm -rf "$root"
}
trap on_exit EXIT

# munge: run as its own user, its socket in a folder every user can reach.
install -d -o munge -g munge -m 700 "$root/munge-etc" "$root/munge-lib"
install -d -o munge -g munge -m 755 "$root/munge-run"
dd if=/dev/urandom of="$root/munge-etc/munge.key" bs=1024 count=1 status=none
chown munge:munge "$root/munge-etc/munge.key"
chmod 400 "$root/munge-etc/munge.key"
socket="$root/munge-run/munge.socket.2"
runuser -u munge -- munged --foreground --force --socket="$socket" --key-file="$root/munge-etc/munge.key" \
  --pid-file="$root/munge-run/munged.pid" --seed-file="$root/munge-lib/munged.seed" \
  --log-file="$root/munged.log" >"$root/munged.out" 2>&1 &
pids+=($!)

host=$(hostname)
mkdir -p "$root/state" "$root/spool" "$root/logs" "$root/shards"
export SLURM_CONF="$root/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=mpcci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdParameters=config_overrides
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$root/state
SlurmdSpoolDir=$root/spool
SlurmctldPidFile=$root/slurmctld.pid
SlurmdPidFile=$root/slurmd.pid
SlurmctldLogFile=$root/slurmctld.log
SlurmdLogFile=$root/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=ci Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || { echo "munged did not start" >&2; exit 1; }
slurmctld -D -i -f "$SLURM_CONF" >"$root/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$root/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo
sinfo -h -o %T | grep -qE '^idle' || { echo "the node did not come up" >&2; exit 1; }

shards="$root/shards"
submit() { MPC="$mpc" MPC_SWEEP_DIR="$shards" sbatch --parsable --cpus-per-task=1 --output="$root/logs/%A_%a.out" "$@"; }
strip_wall() { sed -E 's/"wall_s":[-0-9.eE+]+/"wall_s":_/' "$@"; }
same() { # the merge equals the local sweep, table and JSON lines (wall time aside)
  "$mpc" merge "$shards" >"$root/merged.txt"
  "$mpc" merge "$shards" --json >"$root/merged.jsonl"
  cmp "$root/local.txt" "$root/merged.txt"
  cmp <(strip_wall "$root/local.jsonl") <(strip_wall "$root/merged.jsonl")
  echo "merged == local: table and $(wc -l <"$root/merged.jsonl") JSON lines, byte for byte (wall_s aside)"
}

echo "== the local sweep of the grid"
"$mpc" sweep "${grid[@]}" --threads 1 >"$root/local.txt" &
table=$!
"$mpc" sweep "${grid[@]}" --threads 1 --json >"$root/local.jsonl"
wait "$table"
cat "$root/local.txt"

echo "== the grid as an array of 4 on Slurm"
start=$(date +%s)
submit --wait --array=0-3 tools/slurm/sweep.sbatch "${grid[@]}" >/dev/null
echo "array done in $(($(date +%s) - start)) s"
same

echo "== cancel one array task midway: merge refuses the incomplete grid, a resubmission completes it"
rm -f "$shards"/*.jsonl
job=$(submit --array=0-3 tools/slurm/sweep.sbatch "${grid[@]}")
for _ in $(seq 600); do
  [ -s "$shards/shard-0.jsonl" ] && break
  sleep 0.1
done
scancel "${job}_0"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job")" ] || { echo "the array did not finish" >&2; exit 1; }
lines=$(cat "$shards"/*.jsonl | wc -l)
echo "after the cancel: $lines of 8 cells on disk"
[ "$lines" -lt 8 ] || { echo "the cancel came too late to leave a cell undone" >&2; exit 1; }
if "$mpc" merge "$shards" >"$root/refused.txt" 2>"$root/refused.err"; then
  echo "merge accepted an incomplete grid" >&2
  exit 1
fi
cat "$root/refused.err"
grep -q "cells missing" "$root/refused.err"
rm -f "$root"/logs/*
submit --wait --array=0-3 tools/slurm/sweep.sbatch "${grid[@]}" >/dev/null
grep -h "already complete" "$root"/logs/*
same

echo "== a task file's grid (walker-file, go1-stand) as an array of 2: its shards merge too"
# Each array task is its own process that loads the files itself: the grid's identity
# must not depend on where a process holds the model (it once hashed an address).
grid=(--tasks walker-file,go1-stand --methods ps --seeds 0,1 --steps 3)
rm -f "$shards"/*.jsonl "$root"/logs/*
"$mpc" sweep "${grid[@]}" --threads 1 >"$root/local.txt"
"$mpc" sweep "${grid[@]}" --threads 1 --json >"$root/local.jsonl"
submit --wait --array=0-1 tools/slurm/sweep.sbatch "${grid[@]}" >/dev/null
same
echo "ci-cluster: passed"
