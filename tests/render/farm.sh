#!/bin/bash
# farm.sh — FARM=slurm for real: a one-node Slurm cluster started on this machine
# (tests/lib/slurm_cluster.sh: Debian's slurm-wlm and munge, a generated slurm.conf without
# cgroups) renders a 3-frame animation (tests/scenes/anim_sun.pov) through job arrays; its
# frames equal a local render's; a second render submits only what is missing; tasks that
# fail once are requeued and succeed; a task that fails twice fails the render with
# POV-Ray's message; every daemon it started is stopped.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN OUT="$TMP/out"
SCENE="$ROOT/tests/scenes/anim_sun.pov"
RD="$ROOT/tests/lib/render.sh"
cluster="$TMP/cluster"
if [ "$(id -u)" != 0 ]; then
    skip "a one-node Slurm cluster renders an animation" "starting slurmctld, slurmd and munged needs root"
    tap_status
    exit
fi
trap '"$ROOT/tests/lib/slurm_cluster.sh" stop "$cluster" >/dev/null 2>&1; [ -n "$KEEP" ] || rm -rf "$TMP"' EXIT
if ! env=$("$ROOT/tests/lib/slurm_cluster.sh" start "$cluster" 2 2>"$TMP/cluster.err"); then
    not_ok "a one-node Slurm cluster starts ($(tail -1 "$TMP/cluster.err"))"
    tap_status
    exit
fi
eval "$env"
ok "a one-node Slurm cluster starts (munged, slurmctld, slurmd; $(sinfo -h -o '%D node, %c CPUs, %T'))"
farm() { # LOG [VAR=value...]: a FARM=slurm render of the 3 frames at 160x120
    log=$1
    shift
    env AA=0 FRAMES=1-3 FARM=slurm BANDS="$TMP/farm" OUT="$TMP/farm-out" REPORT="$TMP/${log%.log}.json" "$@" "$RD" "$SCENE" 160 120 >"$TMP/$log" 2>&1
}

# 1. The animation through the farm, against the same frames rendered here.
AA=0 FRAMES=1-3 BANDS="$TMP/local" OUT="$TMP/local-out" "$RD" "$SCENE" 160 120 >"$TMP/local.log" 2>&1 ||
    not_ok "the local render of the frames ($(tail -1 "$TMP/local.log"))"
if farm farm.log; then
    same=0
    for f in 1 2 3; do
        idiff -q -fail 0 "$TMP/farm-out/anim_sun$f.exr" "$TMP/local-out/anim_sun$f.exr" && same=$((same + 1))
    done
    check "FARM=slurm renders the 3 frames; each equals the local render's (idiff, no difference): $same of 3" test $same -eq 3
    check "the passes ran as one job array and the frames as jobs after it: $(grep -o 'submitted to Slurm: jobs [^;]*' "$TMP/farm.log")" \
        grep -q 'submitted to Slurm: jobs [0-9]*,[0-9]*,[0-9]* (18 + 9 passes, 3 frames)' "$TMP/farm.log"
    check "make render waits with progress: $(grep '^farm: ' "$TMP/farm.log" | tail -1)" \
        grep -q '^farm: passes 18 of 18, frames 3 of 3 ' "$TMP/farm.log"
else
    not_ok "FARM=slurm renders the animation ($(tail -1 "$TMP/farm.log"))"
fi

# 2. A second render submits only what is missing.
rm -f "$TMP/farm"/anim_sun-*/*/frame_0002/pass_grey.exr
farm again.log
check "one pass deleted: a second render submits that pass alone ($(to_render "$TMP/again.json") to render; $(grep -o '([0-9]* + [0-9]* passes, [0-9]* frames)' "$TMP/again.log"); $(grep '^pass ' "$TMP/again.log" | tr '\n' ';')) and finishes" \
    bash -c "[ '$(stale_passes "$TMP/again.json")' = f0002-grey ] && [ '$(jq -r '[.frames[] | select(any(.passes[]; .stale)) | .number] | join(" ")' "$TMP/again.json")' = 2 ] && [ '$(outcome "$TMP/again.json" | cut -d' ' -f1,3)' = '0 3' ]"
check "and only frame 2 is composited again: the others are up to date" \
    bash -c "[ \$(grep -h 'is up to date' '$TMP'/farm/anim_sun-*/*/farm/logs/iris-frame_* | wc -l) = 2 ]"

# 3. Every frame's scene pass fails once (the scene leaves a mark and fails when it finds
# none), and frame 2 fails every time: Slurm runs each failed task again, frames 1 and 3's
# scene passes succeed the second time, and the render fails with frame 2's message.
farm fail.log DECLARES="Declare=Fail_Once=1 Declare=Fail_Frame=2"
rc=$?
# its band folder: the one whose frames hold the scene's marks
w=$(dirname "$(dirname "$(ls "$TMP"/farm/anim_sun-*/*/frame_0001/fail_once.txt 2>/dev/null | head -1)")")
requeued=$(cat "$w"/progress/retried_* 2>/dev/null | grep -c ' pass_scene$')
retried_ok=0
for f in 1 3; do [ -s "$w/frame_000$f/pass_scene.exr" ] && [ -f "$w/frame_000$f/fail_once.txt" ] && retried_ok=$((retried_ok + 1)); done
check "scene passes that fail once are requeued by Slurm ($requeued of 3) and succeed the second time (frames 1 and 3: $retried_ok of 2)" \
    test "$requeued" -eq 3 -a "$retried_ok" -eq 2
check "a pass that fails twice fails the render (exit $rc) with POV-Ray's message: $(tail -1 "$TMP/fail.log")" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/fail.log' | grep -q '^render: POV-Ray failed on anim_sun.pov (pass f0002-[a-z]*): .*line [0-9]*: .*frame set to fail'"
check "no job of the failed render is left in the queue" test -z "$(squeue -h)"

# 5. The cluster stops, with every daemon it started.
# Each daemon by its pid and the name it runs under: once it is gone, its pid may be any
# other process's (the other tests start thousands), which is no daemon left.
pids=$(for f in slurmctld slurmd munge/munged; do
    p=$(cat "$cluster/$f.pid" 2>/dev/null) && echo "$p:$(cat "/proc/$p/comm" 2>/dev/null)"; done)
"$ROOT/tests/lib/slurm_cluster.sh" stop "$cluster"
left=0
# (a stopped daemon may show as a zombie until the container's init reaps it)
for pc in $pids; do
    p=${pc%%:*}
    kill -0 "$p" 2>/dev/null && [[ $(ps -o stat= -p "$p") != Z* ]] && [ "$(cat "/proc/$p/comm" 2>/dev/null)" = "${pc#*:}" ] &&
        left=$((left + 1))
done
check "the cluster stops: none of its $(echo $pids | wc -w) daemons is left ($left)" test "$left" -eq 0 -a -n "$pids"
tap_status
