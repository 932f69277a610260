#!/usr/bin/env bash
# A small sweep on a real scheduler: installs Slurm and munge from Debian's packages if they are
# missing, starts a single-node cluster on 127.0.0.1 (as root, state in a scratch folder),
# submits sim/scripts/sweep.sbatch as an array job of four shards, waits for it, merges the
# shards with `kirchhoff sweep-merge` and compares the merged sweep.csv with the unsharded
# sweep's, byte for byte. Exits non-zero on any difference or failure; stops what it started.
#
#   bash sim/scripts/slurm-sweep-test.sh        (KIRCHHOFF=path to use a built command)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
bin=${KIRCHHOFF:-$root/target/release/kirchhoff}
if [ ! -x "$bin" ]; then
    cargo build --release --locked -p kirchhoff-sim --bin kirchhoff
fi
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi

work=$(mktemp -d)
chmod 755 "$work"   # munged, running as munge, reaches its own folder inside
daemons=()          # the PIDs this script started, read from the daemons' own pid files

# running: the process exists and is not a zombie (a zombie has exited; only its entry is left)
alive() {
    local state
    state=$(sed -n 's/.*) \(.\) .*/\1/p' "/proc/$1/stat" 2>/dev/null) || return 1
    [ -n "$state" ] && [ "$state" != Z ]
}
# the PID in a daemon's pid file, once the daemon has written it and is running
started() {
    local file=$1 pid=""
    for _ in $(seq 100); do
        pid=$(cat "$file" 2>/dev/null || true)
        if [ -n "$pid" ] && alive "$pid"; then
            daemons+=("$pid")
            return 0
        fi
        sleep 0.1
    done
    echo "$(basename "$file" .pid) did not start" >&2
    return 1
}
logs() {
    for f in "$work/slurmctld.log" "$work/slurmd.log" "$work/munge/munged.log"; do
        if [ -s "$f" ]; then
            echo "== the last lines of $f" >&2
            tail -n 20 "$f" >&2
        fi
    done
}
# stops the daemons started here, newest first, and waits until each has exited before
# anything is removed (slurmctld saves its state when it stops)
cleanup() {
    local status=$? pid i
    set +e
    [ "$status" -ne 0 ] && logs
    for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
        pid=${daemons[i]}
        kill -TERM "$pid" 2>/dev/null
        for _ in $(seq 300); do alive "$pid" || break; sleep 0.1; done
        if alive "$pid"; then
            kill -KILL "$pid" 2>/dev/null
            for _ in $(seq 50); do alive "$pid" || break; sleep 0.1; done
        fi
    done
    rm -rf "$work" || echo "could not remove $work" >&2
    exit "$status"
}
trap cleanup EXIT

# munge: a daemon of this test's own, with its key, socket, pid file and log in the scratch
# folder (no system munged is used or touched)
mkdir -p "$work/munge"
head -c 1024 /dev/urandom > "$work/munge/munge.key"
chown -R munge:munge "$work/munge"
chmod 755 "$work/munge"   # clients reach the socket; the key itself is 400
chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
runuser -u munge -- munged --socket="$socket" --key-file="$work/munge/munge.key" \
    --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
    --seed-file="$work/munge/munged.seed"
started "$work/munge/munged.pid"

host=$(hostname)
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=kirchhoff-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
started "$work/slurmctld.pid"
slurmd -f "$SLURM_CONF"
started "$work/slurmd.pid"
state=""
for _ in $(seq 120); do
    state=$(sinfo -h -o %t 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 0.5
done
if [ "$state" != idle ]; then
    echo "the node did not come up (state '$state')" >&2
    exit 1
fi

# the sweep: 48 samples of 10 s with position errors, in four shards
cat > "$work/small.toml" <<SPEC
samples = 48
seed = 3
horizon = 10.0
max_position = 1.0
SPEC
shards=4
mkdir -p "$work/shards"
job=$(SPEC="$work/small.toml" SHARDS=$shards KIRCHHOFF="$bin" OUT="$work/shards" \
    sbatch --parsable --array=0-$((shards - 1)) --output="$work/shards/slurm-%a.out" \
    --export=ALL sim/scripts/sweep.sbatch)
echo "submitted array job $job ($shards tasks)"
# waits for the array (sbatch --wait polls at growing intervals, up to half a minute)
for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
    sleep 0.5
done
if [ -n "$(squeue -h -j "$job" 2>/dev/null)" ]; then
    echo "the array job did not finish in 10 minutes" >&2
    exit 1
fi
for k in $(seq 0 $((shards - 1))); do
    if [ ! -s "$work/shards/$k/sweep.csv" ]; then
        echo "task $k wrote no shard:" >&2
        cat "$work/shards/slurm-$k.out" >&2 || true
        exit 1
    fi
done
"$bin" sweep-merge --no-plots --out "$work/merged" "$work/shards"/[0-9]* >/dev/null
"$bin" sweep --spec "$work/small.toml" --no-plots --out "$work/whole" >/dev/null
if ! cmp "$work/merged/sweep.csv" "$work/whole/sweep.csv"; then
    echo "the merged shards differ from the unsharded sweep" >&2
    exit 1
fi
echo "slurm: $shards array tasks merged into $(($(wc -l < "$work/whole/sweep.csv") - 1)) rows, byte for byte the unsharded sweep.csv"
