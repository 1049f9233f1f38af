#!/bin/sh
# A real one-node Slurm cluster on this machine: munged, slurmctld and slurmd
# started by hand on loopback with a configuration written under a temporary
# directory, a batch study run as a 4-task job array plus a dependent merge
# job (the scripts of docs/cluster.md), the merged table compared byte for
# byte with the single-process run, and the daemons stopped by their pids.
#   test_slurm.sh FDCRUN SOURCE_DIR
# Without root, or without Slurm and munge installed, it says so and exits
# 77 (ctest's SKIP_RETURN_CODE).
set -u
fdcrun=$1
src=$2
if [ "$(id -u)" -ne 0 ]; then
  echo "skipped: starting slurmctld, slurmd and munged needs root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch squeue; do
  if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
    echo "skipped: $tool is not installed (tools/install-deps.sh installs slurm-wlm and munge)"
    exit 77
  fi
done
PATH=$PATH:/usr/sbin
tmp=$(mktemp -d /tmp/fdc-slurm-XXXXXX)
pids=""
stop() {
  for p in $pids; do kill "$p" 2>/dev/null; done
  for p in $pids; do
    i=0
    while kill -0 "$p" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    kill -9 "$p" 2>/dev/null
  done
}
fail() {
  echo "FAIL: $*"
  for f in "$tmp"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  stop
  exit 1
}
trap 'stop' EXIT

# munge: a key of our own and a socket in the temporary directory.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/out"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" \
  --seed-file="$tmp/munge/seed" || fail "munged did not start"
i=0
while [ ! -s "$tmp/munge/munged.pid" ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
pids="$(cat "$tmp/munge/munged.pid")"

# Ports out of the usual range, different per run.
base=$((20000 + $$ % 20000))
cat >"$tmp/slurm.conf" <<CONF
ClusterName=fdctest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SlurmdTimeout=30
NodeName=fdcnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=2 State=UNKNOWN
PartitionName=fdc Nodes=fdcnode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
pids="$pids $!"
slurmd -D -N fdcnode -f "$SLURM_CONF" >>"$tmp/slurmd.log" 2>&1 &
pids="$pids $!"
i=0
until sinfo -h -o %T 2>/dev/null | grep -q idle; do
  i=$((i + 1))
  [ $i -gt 300 ] && fail "the node did not come up"
  sleep 0.1
done

# A small study: the elevator step over mass and c.g., trimmed per case.
plan="$tmp/study.xml"
sed -e "s|diagram=\"../examples/elevator_step.xml\"|diagram=\"$src/diagrams/examples/elevator_step.xml\"|" \
  -e 's|draws="200"|draws="10"|' -e 's|stop="30"|stop="5"|' \
  "$src/diagrams/studies/elevator_step_mc.xml" >"$plan"
FDC_LIB_PATH="$src/lib" "$fdcrun" batch "$plan" --threads 1 -o "$tmp/single.csv" ||
  fail "the single-process run failed"

export FDCRUN="$fdcrun" FDC_LIB_PATH="$src/lib"
cd "$tmp/out" || fail "no output directory"
array=$(sbatch --parsable --array=1-4 "$src/tests/cluster/slurm_array.sh" "$plan" "$tmp/out") ||
  fail "sbatch of the array failed"
array=${array%%;*}
sbatch --wait --dependency="afterok:$array" "$src/tests/cluster/slurm_merge.sh" \
  "$tmp/out" 4 "$tmp/merged.csv" >/dev/null || fail "the merge job failed"
for k in 1 2 3 4; do
  [ -s "$tmp/out/part-$k.csv" ] || fail "array task $k wrote no part"
done
cmp "$tmp/single.csv" "$tmp/merged.csv" || fail "the merged table differs from the single run"
echo "ok: 4 array tasks and the merge job give the single-process table, byte for byte"
stop
trap - EXIT
rm -rf "$tmp"
exit 0
