#!/bin/sh
# povray.sh — runs POV-Ray the way every Iris script and test does.
#
# Debian's POV-Ray only reads and writes files in permitted folders (povray.conf), and the
# project may live anywhere. Iris gives POV-Ray a private HOME under build/ holding a user
# povray.conf that permits reading everywhere (user scenes may live anywhere on disk,
# tables live in build/tables) and writing below the folder it is started in; the user's
# own ~/.povray is neither read nor changed.
# With IRIS_TRACE=FILE set, POV-Ray runs under strace, which writes to FILE every file it
# opened or tried to open (scripts/passdeps.sh reads it); only those system calls stop
# the process (seccomp filter), so rendering runs at full speed.
# Usage: scripts/povray.sh [povray options]     (run from the folder that gets the output)
#        scripts/povray.sh --can-trace           exit 0 when strace can trace here (ptrace
#                                                 permitted, seccomp filters supported)
#        scripts/povray.sh --conf                makes the private povray.conf, before any
#                                                 pass (one made while a pass runs is newer
#                                                 than that pass, which then renders again)
set -e
# Only opens stop POV-Ray (a seccomp filter); paths in hex (-xx), so any name is read back.
trace_opts="-f --seccomp-bpf -qq -xx -e trace=open,openat,creat -e signal=none"
if [ "${1:-}" = --can-trace ]; then
    # shellcheck disable=SC2086
    exec strace $trace_opts -o /dev/null true 2>/dev/null
fi
root=$(cd "$(dirname "$0")/.." && pwd)
home="$root/build/povhome"
conf="$home/.povray/3.7/povray.conf"
if [ ! -f "$conf" ]; then
    mkdir -p "$home/.povray/3.7"
    tmp="$conf.$$"
    printf '[File I/O Security]\nrestricted\n[Shellout Security]\nforbidden\n[Permitted Paths]\nread* = /\nread+write* = .\n' >"$tmp"
    mv "$tmp" "$conf"
fi
[ "${1:-}" != --conf ] || exit 0
if [ -n "${IRIS_TRACE:-}" ]; then
    # shellcheck disable=SC2086
    HOME="$home" exec strace $trace_opts -o "$IRIS_TRACE" povray "$@"
fi
HOME="$home" exec povray "$@"
