#!/usr/bin/env bash
# A real one-node Slurm cluster runs packaging/slurm/amplify.sbatch (label farm): munge,
# slurmctld and slurmd start on this machine with a generated config on free ports; a 4-task
# array writes 2,000 variants; `merge` gives a manifest byte for byte the single-machine run's,
# with the same files. Then a file is deleted and another truncated: `merge` refuses and names
# both and the array task; that task alone is run again and the merge is identical once more.
# The daemons are stopped by their own pid files whatever happens. Skipped (exit 77) only when
# the Slurm and munge programs are not installed.
# Usage: slurm_array.sh MOTIONEVO_CLI PROJECT SBATCH_SCRIPT
set -euo pipefail
cli=$1 project=$2 script=$3
for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
    if ! command -v "$tool" >/dev/null; then
        echo "SKIP: $tool is not installed (Debian packages slurm-wlm and munge; packaging/install-deps test installs them)"
        exit 77
    fi
done
T=$(mktemp -d /tmp/motionevo-farm.XXXXXX)
stop() {
    for pid in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
        [ -s "$pid" ] && kill "$(cat "$pid")" 2>/dev/null || true
    done
    sleep 1
    for pid in "$T/slurmd.pid" "$T/slurmctld.pid" "$T/munge/munged.pid"; do
        [ -s "$pid" ] && kill -9 "$(cat "$pid")" 2>/dev/null || true
    done
    rm -rf "$T"
}
trap stop EXIT
fail() {
    echo "FAIL: $*"
    for log in "$T"/slurmctld.log "$T"/slurmd.log "$T"/logs/*.out; do
        [ -f "$log" ] && { echo "--- $log"; tail -20 "$log"; }
    done
    exit 1
}
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

mkdir -p "$T/state" "$T/spool" "$T/munge" "$T/logs"
chmod 700 "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" --force >/dev/null
chmod 400 "$T/munge/munge.key"
munged --socket="$T/munge/munge.socket" --key-file="$T/munge/munge.key" --pid-file="$T/munge/munged.pid" \
    --log-file="$T/munge/munged.log" --seed-file="$T/munge/munged.seed" --force
host=$(hostname -s)
cat >"$T/slurm.conf" <<CONF
ClusterName=motionevo-test
SlurmctldHost=$host
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=motionevo Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 60); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && break
    sleep 0.5
done
sinfo -h -o %T | grep -q idle || fail "the node did not come up"

count=2000 seed=7
"$cli" amplify "$project" --count $count --seed $seed --out "$T/single" >/dev/null 2>&1 || fail "the single-machine amplify failed"
export MOTIONEVO_CLI="$cli"
sbatch --wait --quiet --output="$T/logs/%A_%a.out" --array=1-4 "$script" "$project" "$T/farm" $count $seed \
    || fail "the 4-task array failed"
same() {
    cmp -s "$T/farm/manifest.json" "$T/single/manifest.json" || fail "the merged manifest differs from the single run's"
    for f in "$T"/single/variant_*; do
        cmp -s "$f" "$T/farm/$(basename "$f")" || fail "$(basename "$f") differs from the single run's"
    done
    [ "$(ls "$T"/farm/variant_* | wc -l)" -eq $count ] || fail "the farm wrote other files than the single run"
}
"$cli" merge "$T/farm" >/dev/null || fail "merge refused the farm's shards"
same
echo "4-task array: merged manifest and all $count files identical to one amplify"

# Shard 3 of 4 holds variants 1001-1500 (blocks of 25).
rm "$T/farm/variant_1100.bvh"
truncate -s 100 "$T/farm/variant_1400.bvh"
rm "$T/farm/manifest.json"
set +e
report=$("$cli" merge "$T/farm")
status=$?
set -e
[ $status -eq 1 ] || fail "merge of a damaged farm exited $status, not 1"
echo "$report" | grep -q "shard 3/4 (array task 3): variant_1100.bvh: missing" || fail "merge did not name the deleted file: $report"
echo "$report" | grep -q "shard 3/4 (array task 3): variant_1400.bvh: damaged" || fail "merge did not name the truncated file: $report"
echo "$report" | grep -q "re-run array task(s) 3," || fail "merge did not name the task to re-run: $report"
[ ! -e "$T/farm/manifest.json" ] || fail "merge wrote a manifest for a damaged farm"
touch -d '2000-01-01' "$T/farm/variant_1101.bvh"
MOTIONEVO_SHARDS=4 sbatch --wait --quiet --output="$T/logs/%A_%a.out" --array=3 "$script" "$project" "$T/farm" $count $seed \
    || fail "re-running task 3 failed"
[ "$(date -r "$T/farm/variant_1101.bvh" +%Y)" = 2000 ] || fail "re-running task 3 rewrote an intact file"
"$cli" merge "$T/farm" >/dev/null || fail "merge refused the mended farm"
same
echo "damaged farm: merge named both files and task 3; after re-running task 3 alone, identical again"
