#!/bin/bash
# process_chain.sh — the processes between make render and POV-Ray: runs
# `make render VAR=value...` (BANDS=DIR among them: a band folder of its own) and, while
# its first POV-Ray pass runs, prints the names of that POV-Ray's ancestors up to make,
# one line, nearest first ("strace iris make"). Used by tests/cli/iris_cli.sh and make bench.
# usage: tests/lib/process_chain.sh BANDS_DIR [make render's VAR=value...]
root=$(cd "$(dirname "$0")/../.." && pwd)
bands=$1
shift
setsid make -s -C "$root" render BANDS="$bands" "$@" >/dev/null 2>&1 &
mk=$!
chain=""
for _ in $(seq 600); do
    for p in $(pgrep -x povray); do
        [[ $(readlink "/proc/$p/cwd") == "$bands"* ]] || continue
        # one snapshot of every process, walked up from POV-Ray (a ps per ancestor raced
        # iris's exit once POV-Ray was done: the chain stopped short of make)
        chain=$(ps -e -o pid=,ppid=,comm= | awk -v p="$p" '{ pp[$1] = $2; c[$1] = $3 }
            END { q = pp[p]; while (q > 1 && (q in c)) { printf "%s ", c[q]; if (c[q] == "make") break; q = pp[q] } }')
        break 2
    done
    sleep 0.05
done
wait "$mk"
echo "${chain% }"
