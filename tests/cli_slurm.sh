#!/usr/bin/env bash
# A single-node Slurm cluster on loopback, started here (nothing under /etc is touched): munged
# with a generated key and its own socket, slurmctld and slurmd with a generated slurm.conf
# (SLURM_CONF) in a temporary directory. scripts/slurm/tide-submit.sh --wait renders a 32x32
# Cornell box as a job array of 4 sample ranges and merges them; the result must equal one
# render bit for bit. The daemons are stopped on exit whatever happens. Exits 77 (skipped)
# when slurm-wlm or munge is not installed. Usage: cli_slurm.sh path/to/tide source-dir
set -u
tide=$(realpath "$1")
src=$(realpath "$2")
for p in munged slurmctld slurmd sbatch scontrol sinfo; do
    command -v "$p" >/dev/null || PATH=$PATH:/usr/sbin command -v "$p" >/dev/null || {
        echo "SKIP: $p not found (install slurm-wlm and munge: scripts/install-deps.sh --test)"
        exit 77
    }
done
export PATH=$PATH:/usr/sbin
tmp=$(mktemp -d /tmp/tide-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
cleanup() {
    [[ -n ${SLURM_CONF:-} ]] && scancel --quiet --user="$(id -un)" 2>/dev/null
    for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
    for pid in "${pids[@]}"; do
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null
    done
    [[ -f $tmp/munged.pid ]] && kill "$(cat "$tmp/munged.pid")" 2>/dev/null
    [[ -n ${KEEP:-} ]] || rm -rf "$tmp"
}
trap cleanup EXIT
trap "exit 1" INT TERM
fail() {
    echo "FAIL: $*"
    for log in "$tmp"/*.log "$tmp"/out/*.log "$tmp"/box.exr.parts/*.log; do
        [[ -f $log ]] && { echo "--- $log"; tail -20 "$log"; }
    done
    exit 1
}

# munge: a generated key, socket and state in $tmp (--force: it may run as root here).
mkdir -p "$tmp/munge"
chmod 755 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --force --key-file="$tmp/munge/munge.key" --socket="$socket" \
    --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/seed" ||
    fail "munged did not start"

# Two free ports on loopback.
read -r port1 port2 < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
user=$(id -un)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=tidetest
SlurmctldHost=$(hostname)(127.0.0.1)
MailProg=/bin/true
SlurmctldPort=$port1
SlurmdPort=$port2
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=30
NodeName=tidenode NodeHostname=$(hostname) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=tide Nodes=tidenode Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -D -i >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N tidenode >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 100); do
    state=$(timeout 5 sinfo -h -n tidenode -o %t 2>/dev/null)
    [[ $state == idle ]] && { up=1; break; }
    sleep 0.2
done
((up)) || fail "the node did not come up (sinfo: ${state:-none})"
echo "ok   single-node cluster up (ports $port1, $port2)"

cd "$tmp" || exit 1
size=(--width 32 --height 32 --max-depth 4)
TIDE=$tide SBATCH_ARGS="--chdir=$tmp" "$src/scripts/slurm/tide-submit.sh" --wait 4 cornell 128 \
    "$tmp/box.exr" "${size[@]}" >submit.out 2>&1 || { cat submit.out; fail "the array or its merge failed"; }
n=$(ls "$tmp"/box.exr.parts/part-*.exr 2>/dev/null | wc -l)
[[ $n -eq 4 ]] || fail "$n parts, want 4"
echo "ok   job array of 4 sample ranges and the merge job ran"
"$tide" render cornell "${size[@]}" --spp 128 --quiet --out "$tmp/single.exr" || fail "single render"
"$tide" compare --exact "$tmp/box.exr" "$tmp/single.exr" >cmp.out || { cat cmp.out; fail "merged != single"; }
echo "ok   merged Slurm array = single render, bit for bit"
