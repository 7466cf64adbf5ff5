#!/usr/bin/env bash
# A real one-node Slurm on this machine, for the cluster test and CI
# (tests/test_slurm.py, benchmarks/bench_slurm.py).
#
#   workflow/scripts/local-slurm.sh start    install if missing, configure, start, wait for idle
#   workflow/scripts/local-slurm.sh stop     stop the daemons this script started (PID files)
#   workflow/scripts/local-slurm.sh status   print the node state
#
# Installs Debian's slurmctld slurmd slurm-client munge with apt-get when they are missing
# (needs root). Writes a one-node slurm.conf: this host (short hostname as NodeName,
# address 127.0.0.1), all its CPUs, its real memory; proctrack/linuxproc and task/none so
# no cgroups are needed; no accounting database (so sacct does not work: the Snakemake
# profile polls with `squeue`); MinJobAge left at its default (the plugin falls back to
# sacct if MinJobAge < 3 x its first status delay). There is no systemd here: munged,
# slurmctld and slurmd are started directly and stopped by their PID files.
#
# Environment: LOCAL_SLURM_DIR (state, logs, PID files; default /tmp/replicate-slurm).
set -euo pipefail

DIR=${LOCAL_SLURM_DIR:-/tmp/replicate-slurm}
CONF=/etc/slurm/slurm.conf
MARK="# written by replicate workflow/scripts/local-slurm.sh"
NODE=$(hostname -s)
PKGS=(slurmctld slurmd slurm-client munge)

log() { echo "local-slurm: $*" >&2; }
die() { log "error: $*"; exit 1; }

install_missing() {
    local missing=()
    for p in "${PKGS[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if ((${#missing[@]})); then
        [[ $(id -u) == 0 ]] || die "packages ${missing[*]} missing and not root (apt-get needs root)"
        log "installing ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq >&2
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
    fi
}

write_conf() {
    if [[ -f $CONF ]] && ! grep -qF "$MARK" "$CONF"; then
        die "$CONF exists and was not written by this script; not overwriting it"
    fi
    local cpus mem
    cpus=$(nproc)
    # RealMemory a little under MemTotal so slurmd never reports less than configured
    mem=$(awk '/^MemTotal:/ {printf "%d", $2 / 1024 * 0.95}' /proc/meminfo)
    mkdir -p /etc/slurm "$DIR"/{state,spool,log}
    cat >"$CONF" <<EOF
$MARK
ClusterName=replicate
SlurmctldHost=$NODE(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
MpiDefault=none
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
}

alive() { [[ -f $1 ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

start_munge() {
    local pid=/run/munge/munged.pid
    alive "$pid" && return 0
    mkdir -p /run/munge /var/log/munge /var/lib/munge /etc/munge
    if [[ ! -s /etc/munge/munge.key ]]; then
        if command -v mungekey >/dev/null; then mungekey --create --keyfile=/etc/munge/munge.key
        else dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null; fi
    fi
    chown -R munge:munge /run/munge /var/log/munge /var/lib/munge /etc/munge
    chmod 0700 /etc/munge /var/log/munge /var/lib/munge
    chmod 0755 /run/munge
    chmod 0400 /etc/munge/munge.key
    runuser -u munge -- /usr/sbin/munged
    for _ in $(seq 50); do alive "$pid" && return 0; sleep 0.1; done
    die "munged did not start (see /var/log/munge/munged.log)"
}

node_state() {
    alive "$DIR/slurmctld.pid" || { echo down; return 0; }
    timeout 5 sinfo -h -N -n "$NODE" -o %T 2>/dev/null | head -n1 || true
}

start() {
    install_missing
    write_conf
    start_munge
    alive "$DIR/slurmctld.pid" || /usr/sbin/slurmctld -f "$CONF"
    alive "$DIR/slurmd.pid" || /usr/sbin/slurmd -f "$CONF"
    local s=""
    for _ in $(seq 300); do
        s=$(node_state)
        case $s in
            idle|mixed|allocated) log "node $NODE is $s"; return 0 ;;
            down*|drain*) scontrol update NodeName="$NODE" State=RESUME >/dev/null 2>&1 || true ;;
        esac
        sleep 0.1
    done
    die "node $NODE not idle after 30 s (state '${s}'); logs in $DIR/log"
}

stop_pid() {
    local name=$1 pidfile=$2
    if alive "$pidfile"; then
        local pid
        pid=$(cat "$pidfile")
        kill "$pid"
        for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -0 "$pid" 2>/dev/null && { log "$name ($pid) ignored SIGTERM; sending SIGKILL"; kill -9 "$pid"; }
        log "stopped $name ($pid)"
    fi
    rm -f "$pidfile"
}

stop() {
    stop_pid slurmd "$DIR/slurmd.pid"
    stop_pid slurmctld "$DIR/slurmctld.pid"
    stop_pid munged /run/munge/munged.pid
    # start() writes slurm.conf anew. Without a controller, a slurm.conf left behind makes
    # every `scontrol` wait out its 9 s message timeout, and the Slurm executor plugin calls
    # scontrol when Snakemake loads it: every snakemake start would pay 9 s.
    rm -f "$CONF"
}

case ${1:-} in
    start) start ;;
    stop) stop ;;
    status) s=$(node_state); echo "${s:-down}" ;;
    *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
