#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for running the sweep workflow
# through Snakemake's Slurm executor without a real cluster
# (workflow/tests/test_workflow_slurm.py; README, "Sweeps"):
#
#   workflow/slurm/one_node.sh start    # munged, slurmctld, slurmd; then a test job
#   workflow/slurm/one_node.sh status
#   workflow/slurm/one_node.sh stop [DAEMON...]   # the daemons (default: all three)
#
# `start` prints on standard output the daemons it started (one name a
# line; none when all were running), its messages go to standard error, so
# that a caller stops only those: `stop $(one_node.sh start)`. `stop`
# cancels every job first when it stops slurmctld.
#
# Needs Debian's slurmctld, slurmd, slurm-client and munge (as root:
# `apt-get install slurmctld slurmd slurm-client munge`); no systemd. One
# node (this machine, by its short host name, at 127.0.0.1) with the CPUs
# and memory `slurmd -C` finds, in one partition `one_node` (the default).
# No cgroups (proctrack/linuxproc, task/none), no accounting: no slurmdbd,
# so `sacct`, `sacctmgr` and `sshare` answer nothing: Snakemake's executor
# must be told to query job states with `squeue` (`--slurm-status-command
# squeue`; its default is `sacct` wherever that program is installed, and
# with it the executor saw no job end, minutes after they had), which it
# may (MinJobAge, how long slurmctld keeps a finished job, is 300 s, above
# the executor's 120 s); an account it is given is accepted unchecked.
#
# Files it writes: /etc/slurm/slurm.conf (only if it has none, or one it
# wrote itself: a real cluster's is never touched), /etc/munge/munge.key
# when the package left none, the daemons' pid files in /run, their state
# in /var/lib/slurm and logs in /var/log/slurm/ and /var/log/munge/.
# `stop` leaves these files (only the pid files go). Idempotent: a daemon
# that answers is left as it is. Bounded: every wait gives up after
# ONE_NODE_TIMEOUT seconds (default 60), saying which daemon did not come
# up and the end of its log; the script then exits 1.
set -euo pipefail

TIMEOUT=${ONE_NODE_TIMEOUT:-60}
CONF=/etc/slurm/slurm.conf
MARK="# Written by janus workflow/slurm/one_node.sh"
PARTITION=one_node
CTLD_PID=/run/slurmctld.pid
SLURMD_PID=/run/slurmd.pid
MUNGE_PID=/run/munge/munged.pid

say() { echo "one_node.sh: $*" >&2; }

fail() {
    say "FAILED: $1"
    if [ -n "${2:-}" ] && [ -f "$2" ]; then
        say "last lines of $2:"
        tail -n 20 "$2" >&2
    fi
    exit 1
}

# bounded COMMAND...: COMMAND (a program or one of the functions below,
# exported) killed after 10 s
bounded() { timeout 10 bash -c '"$@"' _ "$@"; }

# wait_for WHAT LOG COMMAND...: runs COMMAND (bounded) once a second until it
# succeeds, or fails after $TIMEOUT s naming WHAT and LOG
wait_for() {
    local what=$1 log=$2 start=$SECONDS
    shift 2
    until bounded "$@" >/dev/null 2>&1; do
        if ((SECONDS - start >= TIMEOUT)); then
            fail "$what (not within ${TIMEOUT} s)" "$log"
        fi
        sleep 1
    done
}

# running PIDFILE NAME: the process of PIDFILE is alive and is NAME
running() {
    local pid
    [ -f "$1" ] || return 1
    pid=$(cat "$1")
    [ -n "$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$2" ]
}

munge_works() { munge -n | unmunge; }

controller_up() { scontrol ping | grep -q 'is UP'; }

# the node takes jobs: idle, mixed or allocated (not down, drained, unknown)
node_ready() { sinfo -h -N -n "$HOST" -o %t | grep -q -E '^(idle|mix|alloc)$'; }

export -f munge_works controller_up node_ready

config() {
    local cpus mem
    cpus=$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p')
    mem=$(slurmd -C | sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p')
    [ -n "$cpus" ] && [ -n "$mem" ] || fail "slurmd -C did not give this machine's CPUs and memory"
    cat <<EOF
$MARK (one node, no accounting).
ClusterName=one_node
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=slurm
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=/var/lib/slurm/slurmctld
SlurmdSpoolDir=/var/lib/slurm/slurmd
SlurmctldPidFile=$CTLD_PID
SlurmdPidFile=$SLURMD_PID
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=300
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$PARTITION Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF
}

# stop_daemon PIDFILE NAME: SIGTERM, then SIGKILL after $TIMEOUT s
stop_daemon() {
    local pid start=$SECONDS
    if ! running "$1" "$2"; then
        say "$2 not running"
        return 0
    fi
    pid=$(cat "$1")
    kill "$pid"
    while kill -0 "$pid" 2>/dev/null; do
        if ((SECONDS - start >= TIMEOUT)); then
            say "$2 ($pid) ignored SIGTERM for ${TIMEOUT} s: SIGKILL"
            kill -9 "$pid" 2>/dev/null || true
            break
        fi
        sleep 1
    done
    rm -f "$1"
    say "$2 ($pid) stopped"
}

# start_daemon PIDFILE NAME: starts the Slurm daemon NAME (its log
# /var/log/slurm/NAME.log) unless it runs; prints NAME when it started it
start_daemon() {
    if running "$1" "$2"; then
        say "$2 already running"
    else
        "$2" || fail "$2 did not start" "/var/log/slurm/$2.log"
        say "$2 started"
        echo "$2"
    fi
}

start() {
    local tool
    for tool in munged munge unmunge mungekey slurmctld slurmd scontrol sinfo squeue srun sbatch; do
        command -v "$tool" >/dev/null ||
            fail "$tool not installed (as root: apt-get install slurmctld slurmd slurm-client munge)"
    done
    [ "$(id -u)" = 0 ] || fail "start needs root (it starts munged, slurmctld and slurmd)"

    if [ ! -s /etc/munge/munge.key ]; then
        mungekey --create --keyfile=/etc/munge/munge.key
        chown munge:munge /etc/munge/munge.key
        chmod 600 /etc/munge/munge.key
    fi
    if bounded munge_works >/dev/null 2>&1; then
        say "munged already running"
    else
        install -d -o munge -g munge -m 0755 /run/munge
        runuser -u munge -- munged || fail "munged did not start" /var/log/munge/munged.log
        wait_for "munged (munge -n | unmunge)" /var/log/munge/munged.log munge_works
        say "munged started"
        echo munged
    fi

    local new
    new=$(config)
    if [ -f "$CONF" ] && ! head -n 1 "$CONF" | grep -q -F "$MARK"; then
        fail "$CONF exists and was not written by this script: a real cluster's? Not touched"
    fi
    if [ ! -f "$CONF" ] || [ "$(cat "$CONF")" != "$new" ]; then
        if running "$CTLD_PID" slurmctld || running "$SLURMD_PID" slurmd; then
            say "$CONF changes: restarting slurmctld and slurmd"
            stop_daemon "$SLURMD_PID" slurmd
            stop_daemon "$CTLD_PID" slurmctld
        fi
        printf '%s\n' "$new" >"$CONF"
        say "wrote $CONF"
    fi
    install -d -o slurm -g slurm /var/lib/slurm/slurmctld /var/log/slurm
    install -d /var/lib/slurm/slurmd

    start_daemon "$CTLD_PID" slurmctld
    wait_for "slurmctld (scontrol ping)" /var/log/slurm/slurmctld.log controller_up
    start_daemon "$SLURMD_PID" slurmd
    wait_for "node $HOST ready (sinfo: idle, mix or alloc)" /var/log/slurm/slurmd.log node_ready

    # a job, end to end (munge credentials, slurmstepd), in bounded time
    local out
    out=$(timeout "$TIMEOUT" srun --immediate="$TIMEOUT" -p "$PARTITION" -N 1 -n 1 -t 1 hostname 2>&1) ||
        fail "test job (srun hostname) did not run: $out" /var/log/slurm/slurmd.log
    say "up: partition $PARTITION, node $HOST ($(sinfo -h -N -o '%c CPUs, %m MB'), test job ran on $out)"
}

# stop [DAEMON...]: the named daemons (default all three), slurmd before
# slurmctld before munged
stop() {
    local jobs start=$SECONDS name
    local -A which=()
    (($#)) || set -- munged slurmctld slurmd
    for name; do
        case $name in
        munged | slurmctld | slurmd) which[$name]=1 ;;
        *) fail "stop: no daemon $name (munged, slurmctld or slurmd)" ;;
        esac
    done
    if [ -n "${which[slurmctld]:-}" ] && running "$CTLD_PID" slurmctld && bounded controller_up 2>/dev/null; then
        jobs=$(timeout 10 squeue -h -o %i || true)
        if [ -n "$jobs" ]; then
            say "cancelling jobs $(echo $jobs)"
            # shellcheck disable=SC2086
            timeout 10 scancel $jobs || true
            while [ -n "$(timeout 10 squeue -h -t RUNNING,COMPLETING,PENDING -o %i || true)" ]; do
                if ((SECONDS - start >= TIMEOUT)); then
                    say "jobs still there after ${TIMEOUT} s: stopping the daemons anyway"
                    break
                fi
                sleep 1
            done
        fi
    fi
    [ -z "${which[slurmd]:-}" ] || stop_daemon "$SLURMD_PID" slurmd
    [ -z "${which[slurmctld]:-}" ] || stop_daemon "$CTLD_PID" slurmctld
    [ -z "${which[munged]:-}" ] || stop_daemon "$MUNGE_PID" munged
}

status() {
    local name pidfile state=0
    for name in munged:$MUNGE_PID slurmctld:$CTLD_PID slurmd:$SLURMD_PID; do
        pidfile=${name#*:}
        name=${name%%:*}
        if running "$pidfile" "$name"; then
            say "$name running ($(cat "$pidfile"))"
        else
            say "$name not running"
            state=1
        fi
    done
    if ((state == 0)); then
        timeout 10 sinfo -N -l >&2 || state=1
    fi
    return $state
}

HOST=$(hostname -s)
export HOST
case "${1:-}" in
start) start ;;
stop)
    shift
    stop "$@"
    ;;
status) status ;;
*)
    echo "usage: $0 start | stop [munged|slurmctld|slurmd]... | status" >&2
    exit 2
    ;;
esac
