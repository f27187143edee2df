#!/usr/bin/env bash
# A real Slurm job array renders an animation: this script starts munged, slurmctld and
# slurmd on loopback (ports of its own, every file in a temporary folder), submits a 4-task
# array in which each task runs `rasterpipe animate` with no --shard (the shard comes from
# SLURM_ARRAY_TASK_ID), waits for it, and checks that every frame equals the single-process
# render bit for bit. It stops the three daemons it started, by their process ids.
#
# Skips (exit 77) only when the daemons cannot run here: a missing slurmctld/slurmd/munged
# binary or a slurmctld that does not come up; the reason is printed. Everything after that
# is a test failure (exit 1).
set -euo pipefail
rasterpipe=$1
root=$2
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAIL: $*"; for log in "$work"/*.log; do echo "--- $log"; tail -20 "$log"; done; exit 1; }

for tool in munged slurmctld slurmd sbatch scontrol; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (Debian: munge, slurm-wlm; tools/bootstrap installs them)"
done
work=$(mktemp -d /tmp/rasterpipe-slurm.XXXXXX)
chmod 700 "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: a key of our own, its socket in our folder (never the system's).
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge.key"
munged --force --key-file="$work/munge.key" --socket="$work/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munged.seed" 2> "$work/munged.err" ||
  skip "munged does not start: $(cat "$work/munged.err")"
for _ in $(seq 50); do [ -s "$work/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/munged.pid")")

# Ports from the process id, away from Slurm's defaults (6817, 6818) and from other runs.
base=$((20000 + ($$ % 20000) * 2))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=rasterpipe-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

slurmctld -D -i -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 100); do
  if scontrol ping 2> /dev/null | grep -q "is UP"; then up=1; break; fi
  kill -0 "${pids[-1]}" 2> /dev/null || break
  sleep 0.2
done
[ $up = 1 ] || skip "slurmctld does not come up here: $(tail -5 "$work/slurmctld.log" "$work/slurmctld.out" 2> /dev/null | tr '\n' ' ')"

slurmd -D -N localhost -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  state=$(scontrol show node localhost 2> /dev/null | sed -n 's/.*State=\([A-Z+]*\).*/\1/p')
  case "$state" in IDLE*|MIXED*|ALLOCATED*) break ;; esac
  sleep 0.2
done
case "$state" in IDLE*|MIXED*|ALLOCATED*) ;; *) fail "slurmd did not register (node state '$state')" ;; esac

scene=$root/scenes/animation/skin.gltf
options=(--fps 4 --width 96 --height 72 --threads 1 -q)
mkdir "$work/single" "$work/array"
"$rasterpipe" animate "$scene" -o "$work/single/%04d.png" "${options[@]}"

# The array: four tasks, the shard from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT.
cat > "$work/render.sbatch" <<JOB
#!/bin/bash
#SBATCH --array=0-3
#SBATCH --output=$work/task-%a.out
#SBATCH --cpus-per-task=1
exec "$rasterpipe" animate "$scene" -o "$work/array/%04d.png" ${options[*]/-q/}
JOB
timeout 300 sbatch --wait "$work/render.sbatch" > "$work/sbatch.out" 2>&1 || fail "the job array failed: $(cat "$work/sbatch.out" "$work"/task-*.out 2> /dev/null)"

# Each task rendered its own shard, and only that: frames f with f mod 4 = task.
for task in 0 1 2 3; do
  log=$work/task-$task.out
  grep -q "shard $task/4 (Slurm array)" "$log" || fail "task $task did not take its shard from Slurm: $(cat "$log")"
  written=$(grep -o "written: .*" "$log" | sed 's/.*\///; s/\.png//' | sed 's/^0*\([0-9]\)/\1/' | tr '\n' ' ')
  expected=$(for f in $(seq 0 12); do if [ $((f % 4)) = $task ]; then printf '%d ' $f; fi; done)
  [ "$written" = "$expected" ] || fail "task $task wrote frames '$written', expected '$expected'"
done
count=$(ls "$work/single" | wc -l)
[ "$(ls "$work/array" | wc -l)" = "$count" ] || fail "the array wrote $(ls "$work/array" | wc -l) frames, expected $count"
for f in "$work"/single/*.png; do
  cmp -s "$f" "$work/array/$(basename "$f")" || fail "frame $(basename "$f") differs from the single-process render"
done
echo "slurm array: $count frames from 4 tasks, identical to the single-process render"
