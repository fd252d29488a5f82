#!/bin/bash
# farm_fake.sh — FARM=slurm's submission and tasks without a cluster: fake sbatch, squeue,
# scancel and scontrol on PATH log their arguments and print job ids (101, 102, ...). A
# 3-frame animation (tests/scenes/anim_sun.pov) at 32x24 is submitted as three job arrays
# (passes, water passes after them, frames after both) with the options Slurm needs; the
# fake squeue says the jobs are gone at once, so the render ends saying no frame was
# done; an sbatch that refuses the jobs fails the render (exit 2) with its message and
# cancels what was submitted; a task (iris --task) finds its step by its line, and one
# that fails leaves its message (one that names no step too) and is requeued once.
. "$(dirname "$0")/../lib/lib.sh"
scratch
SCENE="$ROOT/tests/scenes/anim_sun.pov"
fake=$TMP/fake
mkdir -p "$fake"
log=$TMP/calls.log
# sbatch: logs "sbatch ARGS..." (one call a line) and prints the next job id; the call
# numbered $FAKE_SBATCH_FAIL refuses, as Slurm does, on stderr with exit 1.
cat >"$fake/sbatch" <<'EOF'
#!/bin/bash
n=$(($(cat "$FAKE_DIR/n" 2>/dev/null || echo 0) + 1))
echo "$n" >"$FAKE_DIR/n"
echo "sbatch $*" >>"$FAKE_LOG"
if [ "${FAKE_SBATCH_FAIL:-0}" = "$n" ]; then
    echo "sbatch: error: Batch job submission failed: Invalid partition name specified" >&2
    exit 1
fi
echo "$((100 + n))"
EOF
# squeue: every job has ended (no line, exit 0), or with FAKE_RUNNING=1 job 101 runs on;
# scancel, scontrol: logged.
printf '#!/bin/bash\necho "squeue $*" >>"$FAKE_LOG"\n[ -z "$FAKE_RUNNING" ] || echo 101\n' >"$fake/squeue"
printf '#!/bin/bash\necho "scancel $*" >>"$FAKE_LOG"\n' >"$fake/scancel"
printf '#!/bin/bash\necho "scontrol $*" >>"$FAKE_LOG"\n' >"$fake/scontrol"
chmod +x "$fake"/*
export PATH="$fake:$PATH" FAKE_DIR=$fake FAKE_LOG=$log
render() { # LOG [VAR=value...]: the farm render of 3 frames at 32x24
    local out=$1
    shift
    rm -f "$fake/n" "$log"
    env AA=0 FRAMES=1-3 FARM=slurm BANDS="$TMP/bands" OUT="$TMP/out" FARM_OPTS="--partition=render  --cpus-per-task=1" \
        "$@" "$ROOT/tests/lib/render.sh" "$SCENE" 32 24 >"$TMP/$out" 2>&1
}
call() { grep "^sbatch .*--job-name=$1 " "$log"; } # the sbatch call of the NAME arrays

# 1. Submission: three arrays, in order, each with the options the farm needs.
render farm.log
rc=$?
cp "$log" "$TMP/farm.calls"
work=$(ls -d "$TMP"/bands/anim_sun-*/*/ 2>/dev/null | head -1)
work=${work%/}
check "the render ends (exit $rc) saying no frame was done: $(tail -1 "$TMP/farm.log")" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/farm.log' | grep -q '^render: the farm.s jobs ended with 0 of 3 frames done and no task.s message (see $work/farm/logs)$'"
check "three sbatch calls, in order: iris-pass, iris-water, iris-frame ($(grep -c '^sbatch ' "$log") calls)" \
    bash -c "[ \"\$(grep '^sbatch ' '$log' | grep -o -- '--job-name=[a-z-]*' | tr '\n' ' ')\" = '--job-name=iris-pass --job-name=iris-water --job-name=iris-frame ' ]"
check "it says so: $(grep -o 'submitted to Slurm: .*' "$TMP/farm.log")" \
    grep -q "^render: submitted to Slurm: jobs 101,102,103 (18 + 9 passes, 3 frames); logs in $work/farm/logs$" "$TMP/farm.log"
check "the arrays' ranges: 18 passes, 9 that wait for their scene pass (water, the fine variants), 3 frames" \
    bash -c "call() { grep \"^sbatch .*--job-name=\$1 \" '$log'; }; call iris-pass | grep -q -- ' --array=0-17 ' && call iris-water | grep -q -- ' --array=0-8 ' && call iris-frame | grep -q -- ' --array=0-2 '"
check "the water passes wait for the passes, the frames for both: $(call iris-frame | grep -o -- '--dependency=[^ ]*')" \
    bash -c "grep -- '--job-name=iris-water ' '$log' | grep -q -- ' --dependency=afterok:101 --kill-on-invalid-dep=yes ' &&
             grep -- '--job-name=iris-frame ' '$log' | grep -q -- ' --dependency=afterok:101:102 --kill-on-invalid-dep=yes ' &&
             ! grep -- '--job-name=iris-pass ' '$log' | grep -q -- '--dependency'"
n=0
for name in iris-pass:passes iris-water:water iris-frame:frames; do
    call "${name%:*}" | grep -- ' --parsable ' | grep -- ' --requeue ' | grep -- ' --export=ALL ' |
        grep -- " --output=$work/farm/logs/${name%:*}_%A_%a.out " | grep -- " --chdir=$work " |
        grep -- ' --partition=render --cpus-per-task=1 ' | grep -q -- " $work/farm/task.sh ${name#*:}.txt 0\$" && n=$((n + 1))
done
check "each array: --parsable --requeue --export=ALL, its log and folder, FARM_OPTS's words, then task.sh LIST 0 ($n of 3)" test $n = 3
check "the task lists name steps by frame folder and pass: $(head -1 "$work/farm/passes.txt"); $(head -1 "$work/farm/water.txt"); $(head -1 "$work/farm/frames.txt")" \
    bash -c "[ \$(wc -l <'$work/farm/passes.txt') = 18 ] && [ \$(grep -c '^pass frame_000[123] pass_[a-z_0-9]*\$' '$work/farm/passes.txt') = 18 ] &&
             [ \"\$(cat '$work/farm/water.txt')\" = \"\$(printf 'water frame_%04d pass_grey_water\nwater frame_%04d pass_grey_fine_water\nwater frame_%04d pass_grey_fine\n' 1 1 1 2 2 2 3 3 3)\" ] &&
             [ \"\$(cat '$work/farm/frames.txt')\" = \"\$(printf 'frame frame_%04d\n' 1 2 3)\" ]"
check "task.sh runs iris --task on the farm's folder: $(tail -1 "$work/farm/task.sh")" \
    grep -qx "exec '$(readlink -f "$BIN/iris")' --task '$work/farm' \"\$@\"" "$work/farm/task.sh"
check "the farm keeps iris's command line (NUL-separated) and folder for the tasks" \
    bash -c "tr '\0' '\n' <'$work/farm/argv' | grep -qx -- '--farm=slurm' && tr '\0' '\n' <'$work/farm/argv' | grep -qx -- '+W32' && [ \"\$(cat '$work/farm/cwd')\" = '$PWD' ]"
check "it waited with squeue for its own jobs, by their states" \
    grep -q '^squeue -h -j 101,102,103 -t PD,R,CG,CF,S,RQ,RF,RH,RS,SO -o %i$' "$log"

# 2. Tasks, as Slurm runs task.sh, on render 1's farm folder.
rm -f "$log"
task() { env SLURM_ARRAY_JOB_ID=101 "$@" "$BIN/iris" --task "$work/farm" "${list:-water.txt}" "${first:-0}"; }
out=$(SLURM_ARRAY_TASK_ID=3 task 2>&1)
rc=$?
check "a water task whose scene pass has not said there is water renders nothing (exit $rc): $out" \
    bash -c "[ $rc = 0 ] && ! ls '$work'/frame_0002/pass_grey_water.exr 2>/dev/null && ! ls '$work'/progress/more_* 2>/dev/null"
out=$(SLURM_ARRAY_TASK_ID=5 task 2>&1)
rc=$?
check "nor a fine grey task whose scene pass has not said its working space (exit $rc): $out" \
    bash -c "[ $rc = 0 ] && ! ls '$work'/frame_0002/pass_grey_fine.exr 2>/dev/null && ! ls '$work'/progress/more_* 2>/dev/null"
out=$(list=frames.txt first=1 SLURM_ARRAY_TASK_ID=5 task 2>&1)
rc=$?
check "a task that is not in its list: exit $rc, $out" bash -c "[ $rc = 2 ] && grep -q 'farm_task: no task 6 in $work/farm/frames.txt' <<<'$out'"
# frame 2's compositing, without its passes: it fails, is requeued once, then fails for good
list=frames.txt SLURM_ARRAY_TASK_ID=1 task >"$TMP/task1.log" 2>&1
rc1=$?
failed=$(cat "$work"/progress/failed_* 2>/dev/null | head -1)
cp "$work/progress/failed_composite_frame_0002" "$TMP/first_failure" 2>/dev/null
check "a failed task's first attempt: requeued (exit $rc1), its line kept, its message in progress/failed_*: $failed" \
    bash -c "[ $rc1 = 0 ] && grep -qx 'scontrol requeue 101_1' '$log' && [ \"\$(cat '$work/progress/retried_101_1')\" = 'frame frame_0002' ] &&
             [ -s '$work/progress/failed_composite_frame_0002' ] && grep -q 'requeued for a second attempt' '$TMP/task1.log'"
rm -f "$log"
list=frames.txt SLURM_ARRAY_TASK_ID=1 SLURM_RESTART_COUNT=1 task >"$TMP/task2.log" 2>&1
rc2=$?
check "its second attempt fails for good (exit $rc2), not requeued, its message kept" \
    bash -c "[ $rc2 != 0 ] && ! grep -q scontrol '$log' 2>/dev/null && cmp -s '$work/progress/failed_composite_frame_0002' '$TMP/first_failure'"
# a line that names no step of the plan: the task fails before it knows its label, and its
# message (on its status pipe) is left in progress/failed_task_JOB_TASK
printf 'pass frame_0009 pass_grey\n' >"$work/farm/bogus.txt"
printf "farm task 'pass frame_0009': no such step in the plan\n" >"$TMP/bogus.want"
list=bogus.txt SLURM_ARRAY_TASK_ID=0 SLURM_RESTART_COUNT=1 task >"$TMP/bogus.log" 2>&1
rc=$?
check "a task whose line names no step fails (exit $rc), its message in progress/failed_task_101_0: $(cat "$work/progress/failed_task_101_0" 2>/dev/null)" \
    bash -c "[ $rc = 2 ] && cmp -s '$work/progress/failed_task_101_0' '$TMP/bogus.want' && grep -qxF \"render: \$(cat '$TMP/bogus.want')\" '$TMP/bogus.log'"
rm -f "$work/progress/failed_task_101_0" "$work/farm/bogus.txt"

# 3. sbatch refuses: the render fails at once with sbatch's message.
render refused.log FAKE_SBATCH_FAIL=1
rc=$?
check "an sbatch that refuses the passes fails the render (exit $rc): $(tail -1 "$TMP/refused.log")" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/refused.log' | grep -q '^render: sbatch refused the iris-pass jobs: sbatch: error: Batch job submission failed: Invalid partition name specified$' && [ \$(grep -c '^sbatch ' '$log') = 1 ] && ! grep -q '^scancel' '$log'"
render refused2.log FAKE_SBATCH_FAIL=2
rc=$?
check "refused water passes: exit $rc, and the passes submitted are cancelled ($(grep '^scancel' "$log"))" \
    bash -c "[ $rc = 2 ] && tail -1 '$TMP/refused2.log' | grep -q '^render: sbatch refused the iris-water jobs: ' && grep -qx 'scancel 101' '$log' && ! grep -q 'job-name=iris-frame' '$log'"

# 4. An interrupt while the farm renders cancels its jobs.
rm -f "$fake/n" "$log"
env AA=0 FRAMES=1-3 FARM=slurm BANDS="$TMP/bands" OUT="$TMP/out" FAKE_RUNNING=1 \
    "$ROOT/tests/lib/render.sh" "$SCENE" 32 24 >"$TMP/int.log" 2>&1 &
pid=$!
for _ in $(seq 100); do grep -q '^farm: ' "$TMP/int.log" && break; sleep 0.1; done
kill -TERM "$pid"
wait "$pid"
rc=$?
check "SIGTERM while it waits: exit $rc, every job cancelled ($(grep '^scancel' "$log")): $(tail -1 "$TMP/int.log")" \
    bash -c "[ $rc = 130 ] && grep -qx 'scancel 101 102 103' '$log' &&
             tail -1 '$TMP/int.log' | grep -qx \"render: interrupted; the farm's jobs are cancelled, finished passes are kept, run again to resume\""
tap_status
