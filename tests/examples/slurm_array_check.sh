#!/usr/bin/env bash
# The Slurm recipe of docs/scaling.md run for real: a one-node cluster on
# localhost (munged, slurmctld, slurmd from Debian's munge and slurm-wlm),
# private to this script (its config, state, ports and munge key in WORK_DIR,
# no systemd, no cgroups), takes examples/cluster/bench_array.slurm as an
# array job; the slices merged equal one unsplit run, byte for byte.
# Usage: slurm_array_check.sh HAPTIC SOURCE_DIR WORK_DIR
# OPERATORS and ARRAY_SIZE default to the recipe's 200 and 32 (the test sets
# small ones). Exit 77 (skipped) only when the cluster cannot start, with why.
set -euo pipefail
haptic=$(realpath "$1") source_dir=$(realpath "$2") work=$3
operators=${OPERATORS:-200} array_size=${ARRAY_SIZE:-32}

skip() { echo "SKIP: $*"; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch scontrol sinfo squeue scancel; do
  PATH=$PATH:/usr/sbin command -v "$tool" >/dev/null || skip "$tool not found (Debian: apt-get install slurm-wlm munge)"
done
export PATH=$PATH:/usr/sbin

rm -rf "$work"
mkdir -p "$work"
work=$(realpath "$work")
# munged wants its folders private to their owner.
chmod 700 "$work"
mkdir -m 700 "$work/munge" "$work/state" "$work/spool" "$work/logs"
user=$(id -un) host=$(hostname -s)

pids=()
# Ours: the daemons this script started, and the job steps (slurmstepd,
# each ends with its job) of its slurmd, which have its SLURM_CONF.
ours() {
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && echo "$p"; done
  for p in $(pgrep -x slurmstepd -u "$user"); do
    { tr '\0' '\n' <"/proc/$p/environ"; } 2>/dev/null | grep -qxF "SLURM_CONF=$work/slurm.conf" && echo "$p"
  done
  true
}
cleanup() {
  local rc=$?
  set +e
  [ -f "$work/slurm.conf" ] && SLURM_CONF=$work/slurm.conf timeout 10 scancel --quiet --user "$user" 2>/dev/null
  # Reverse order: slurmd, slurmctld, then munged (the others use it to the end).
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  local deadline=$((SECONDS + 15)) left
  until left=$(ours) && [ -z "$left" ] || [ $SECONDS -ge $deadline ]; do sleep 0.2; done
  if [ -n "$left" ]; then
    echo "killing what did not end in 15 s: $(ps -o pid=,comm= -p "$(echo $left | tr ' ' ,)")"
    kill -9 $left 2>/dev/null
    sleep 1
  fi
  left=$(ours)
  if [ -n "$left" ]; then echo "FAIL: still running: $(ps -o pid=,comm= -p "$(echo $left | tr ' ' ,)")"; rc=1; fi
  [ $rc -ne 0 ] && [ $rc -ne 77 ] && tail -n 20 "$work"/logs/*.log 2>/dev/null
  exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Free TCP ports for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')

# A munge key and munged on a private socket.
mungekey --create --keyfile="$work/munge/munge.key" --force >/dev/null
chmod 400 "$work/munge/munge.key"
munged --foreground --force --socket="$work/munge/munge.socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/logs/munged.log" --seed-file="$work/munge/munged.seed" \
  >"$work/logs/munged.out" 2>&1 &
pids+=($!)

cpus=$(nproc)
cpus_per_task=$((cpus < 2 ? cpus : 2))  # the recipe asks for 2
slurmd_user=root; [ "$(id -u)" -ne 0 ] && slurmd_user=$user
cat > "$work/slurm.conf" <<CONF
ClusterName=hapticcheck
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$slurmd_user
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=check Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

# Bounded waits: each condition gets its own deadline, and a wait on a
# daemon ends when the daemon does.
wait_for() {
  local seconds=$1 what=$2 pid=$3
  shift 3
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -ge $deadline ] && return 1
    [ "$pid" = - ] || kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.3
  done
  echo "$what after $((SECONDS - deadline + seconds)) s"
}
# Why a daemon did not come up: the end of its log and of what it printed.
why() { tail -q -n 3 "$work/logs/$1.log" "$work/logs/$1.out" 2>/dev/null | tr '\n' ' '; }
wait_for 15 "munged up" "${pids[-1]}" test -S "$work/munge/munge.socket" || skip "munged did not start: $(why munged)"

slurmctld -D -c -f "$work/slurm.conf" >"$work/logs/slurmctld.out" 2>&1 &
pids+=($!)
wait_for 30 "slurmctld up" "${pids[-1]}" scontrol ping || skip "slurmctld did not start: $(why slurmctld)"
slurmd -D -f "$work/slurm.conf" -N "$host" >"$work/logs/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { [ "$(sinfo -h -n "$host" -o %T)" = idle ]; }
wait_for 30 "node $host idle" "${pids[-1]}" node_idle \
  || skip "slurmd did not join: $(why slurmd) (node state: $(sinfo -h -o %T 2>&1))"

# The recipe, as docs/scaling.md submits it, from the source tree; its slices
# into WORK_DIR. (sbatch --wait polls at up to 32 s; squeue is asked here.)
mkdir -p "$work/slices"
cd "$source_dir"
job=$(timeout 60 sbatch --parsable --array=1-"$array_size" --cpus-per-task="$cpus_per_task" \
  --output="$work/slices/slice_%a.log" --export=ALL,HAPTIC="$haptic",OPERATORS="$operators",SLICES="$work/slices" \
  examples/cluster/bench_array.slurm)
job_done() { [ -z "$(squeue -h -j "$job" -o %i 2>/dev/null)" ] && ! squeue -h -j "$job" 2>&1 | grep -q error; }
if ! wait_for 600 "job $job done" - job_done; then
  echo "FAIL: the array job did not end in 600 s"
  exit 1
fi
# Completed jobs stay known to slurmctld for MinJobAge (300 s): every task's state and exit code.
states=$(timeout 30 scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]* .*ExitCode=[0-9:]*' | sed 's/ .*ExitCode=/ ExitCode=/')
if [ "$(grep -c 'JobState=COMPLETED ExitCode=0:0' <<<"$states")" -ne "$array_size" ]; then
  echo "FAIL: not every task of the array job completed:"
  echo "$states"
  tail -n 5 "$work"/slices/*.log 2>/dev/null || true
  exit 1
fi
echo "the array job ran $array_size tasks"
"$haptic" bench merge "$work/merged.json" "$work"/slices/slice_*.json | tail -n 1
"$haptic" bench scenes/paper/flat_surface.json --operators "$operators" --no-progress --json "$work/single.json" >/dev/null
if ! cmp "$work/merged.json" "$work/single.json"; then
  echo "FAIL: the merged slices differ from the unsplit run"
  exit 1
fi
echo "$array_size slices of a Slurm array job merged into the unsplit report, byte for byte"
