#!/bin/bash
# slurm_cluster.sh — a private one-node Slurm cluster on this machine, for the tests.
# Usage: tests/lib/slurm_cluster.sh start DIR [CPUS]   (prints "export SLURM_CONF=DIR/slurm.conf")
#        tests/lib/slurm_cluster.sh stop DIR
# start creates DIR and puts everything in it: munge key (0400), socket, seed, pid file
# and log; slurm.conf; slurmctld state; slurmd spool; the daemons' pid files and logs.
# It starts munged, slurmctld and slurmd as root (SlurmUser=SlurmdUser=root), for one node
# (this host, NodeAddr=127.0.0.1, CPUs=CPUS, default 2) in partition "iris" (Default=YES),
# and waits up to 30 s for sinfo to show the node idle. Nothing in /etc/slurm, /etc/munge or
# /run/munge is used: the TCP ports are two free ones above 20000, and AuthInfo=socket=
# points slurmctld, slurmd and the client commands at this munged. No cgroups (linuxproc
# proctrack, task/none, no job accounting), so it runs in a container; select/cons_tres
# with CR_CPU so several 1-CPU jobs run side by side; SlurmdParameters=config_overrides
# so CPUS may exceed the real count; ReturnToService=2 so the node comes back by itself;
# MinJobAge=300 so "scontrol show job" keeps ended jobs for 5 minutes; cred_expire=5 and
# sched_interval=1 so a requeued job runs again after ~7 s, not ~3 minutes.
# stop cancels the cluster's jobs, then kills exactly the daemons named by the pid files in
# DIR (and any slurmstepd of this cluster left over): TERM, then KILL after 10 s; it waits
# until they are gone, and succeeds if they are already stopped.
set -u
die() { echo "slurm_cluster.sh: $*" >&2; exit 1; }
usage="usage: slurm_cluster.sh start DIR [CPUS] | stop DIR"
[ $# -ge 2 ] || die "$usage"
cmd=$1 dir=$2 cpus=${3:-2}
case $dir in *[[:space:]]*) die "DIR must not contain white space: $dir" ;; esac
alive() { [ -n "$1" ] && kill -0 "$1" 2>/dev/null && [[ $(ps -o stat= -p "$1") != Z* ]]; }
gone() { local p; for p in "$@"; do alive "$p" && return 1; done; return 0; }
# daemon NAME: the pid in DIR's pid file for NAME (slurmd, slurmctld, munged), if that
# process still runs NAME.
daemon() {
    local f=$dir/$1.pid pid
    [ "$1" = munged ] && f=$dir/munge/munged.pid
    pid=$(cat "$f" 2>/dev/null) && alive "$pid" && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ] && echo "$pid"
}
our_daemons() { daemon slurmd; daemon slurmctld; daemon munged; }

stop() {
    local f pids=() conf=$dir/slurm.conf
    # Cancel this cluster's jobs first: slurmstepd then ends each job with its processes.
    if [ -n "$(daemon slurmctld)" ]; then
        SLURM_CONF=$conf timeout 20 scancel --partition=iris 2>/dev/null
        for _ in $(seq 50); do
            f=$(SLURM_CONF=$conf timeout 10 squeue -h 2>/dev/null) || break
            [ -n "$f" ] || break
            sleep 0.2
        done
    fi
    # Left over (slurmctld was dead): this slurmd's slurmstepds and job processes, known
    # by the SLURM_CONF they inherited (job processes also have a SLURM_JOB_ID).
    for f in /proc/[0-9]*; do
        grep -qzx "SLURM_CONF=$conf" "$f/environ" 2>/dev/null || continue
        [ "$(cat "$f/comm" 2>/dev/null)" = slurmstepd ] || grep -qz '^SLURM_JOB_ID=' "$f/environ" &&
            [ "${f#/proc/}" != $$ ] && pids+=("${f#/proc/}")
    done
    mapfile -t -O ${#pids[@]} pids < <(our_daemons)
    [ ${#pids[@]} -gt 0 ] && kill -TERM "${pids[@]}" 2>/dev/null
    for _ in $(seq 100); do gone "${pids[@]}" && break; sleep 0.1; done
    gone "${pids[@]}" || kill -KILL "${pids[@]}" 2>/dev/null
    for _ in $(seq 50); do gone "${pids[@]}" && break; sleep 0.1; done
    gone "${pids[@]}" || die "could not stop pid(s) ${pids[*]}"
    rm -f "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"
}

# free_port: a random TCP port in 20000-59999 nobody listens on (and not $1).
free_port() {
    local p
    for _ in $(seq 50); do
        p=$((20000 + RANDOM % 40000))
        [ "$p" != "${1:-}" ] || continue
        [ -z "$(ss -Htan "sport = :$p" 2>/dev/null)" ] && ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null &&
            { echo "$p"; return 0; }
    done
    return 1
}

fail_start() {
    echo "slurm_cluster.sh: $*" >&2
    for f in munge/munged.log slurmctld.log slurmd.log; do
        echo "--- $dir/$f" >&2; tail -n 20 "$dir/$f" >&2 2>/dev/null
    done
    stop; exit 1
}

case $cmd in
stop) [ -d "$dir" ] || exit 0; dir=$(cd "$dir" && pwd); stop; exit 0 ;;
start) ;;
*) die "$usage" ;;
esac
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "CPUS must be a positive integer: $cpus"
[ "$(id -u)" = 0 ] || die "start must run as root (the daemons and SlurmUser are root)"
export PATH=$PATH:/usr/sbin:/sbin
for b in munged slurmctld slurmd sinfo ss timeout; do command -v "$b" >/dev/null || die "$b not found"; done
mkdir -p "$dir" || die "cannot create $dir"
dir=$(cd "$dir" && pwd)
[ -z "$(our_daemons)" ] || die "a cluster is already running in $dir (stop it first)"
# Fresh state each time: no jobs, nodes or job ids left over from an earlier run.
rm -rf "$dir/state" "$dir/spool" "$dir/munge" "$dir"/*.log "$dir/slurm.conf"
mkdir -p "$dir/state" "$dir/spool" "$dir/munge" || die "cannot create directories in $dir"
chmod 0755 "$dir/munge" # the socket must be reachable; the key stays 0400
# munged checks that its dirs are not writable by others: keep DIR itself 0755 at most.
chmod go-w "$dir"
sock=$dir/munge/munge.socket
mungekey --create --keyfile="$dir/munge/munge.key" 2>/dev/null ||
    dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none || die "cannot create the munge key"
chmod 0400 "$dir/munge/munge.key"
munged --force --socket="$sock" --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" ||
    fail_start "munged did not start"
for _ in $(seq 50); do [ -S "$sock" ] && break; sleep 0.1; done
[ -S "$sock" ] || fail_start "munged made no socket $sock"

ctlport=$(free_port) || fail_start "no free TCP port found above 20000"
dport=$(free_port "$ctlport") || fail_start "no free TCP port found above 20000"
host=$(hostname -s)
cat >"$dir/slurm.conf" <<EOF
# Written by tests/lib/slurm_cluster.sh: a private one-node cluster, all of it in $dir.
ClusterName=iristest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctlport
SlurmdPort=$dport
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# cred_expire: a requeued job waits cred_expire+1 s before it may run again (default 120).
AuthInfo=socket=$sock,cred_expire=5
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SwitchType=switch/none
SchedulerType=sched/backfill
# A full scheduling pass every second (default 60), so an eligible requeued job starts soon.
SchedulerParameters=sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# Trust CPUs= below even beyond the real CPU count (tests may ask for more slots).
SlurmdParameters=config_overrides
MinJobAge=300
InactiveLimit=0
KillWait=5
Waittime=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=iris Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -c || fail_start "slurmctld did not start"
slurmd -c || fail_start "slurmd did not start"
for _ in $(seq 60); do
    state=$(sinfo -h -n "$host" -o %T 2>/dev/null)
    [ "$state" = idle ] && { echo "export SLURM_CONF=$dir/slurm.conf"; exit 0; }
    sleep 0.5
done
fail_start "node $host not idle after 30 s (sinfo says: ${state:-nothing})"
