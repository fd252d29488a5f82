# progress.sh — sourced: a render's progress folder (IRIS_PROGRESS), as its tasks leave it:
# start (epoch s) and todo (the plan's passes to render), done_LABEL per pass rendered
# (its wall time, s), more_LABEL per water pass its frame's scene pass asked for,
# frame_F per frame composited, retried_* per farm task requeued, failed_* per failure.
#   progress_count DIR   sets done_passes, todo (the plan's and the water's passes),
#                        done_frames and retried
#   progress_eta DIR     prints "elapsed E s  ETA T s" for those counts (the ETA from the
#                        mean time per pass so far)
progress_count() {
    done_passes=$(find "$1" -name 'done_*' | wc -l)
    todo=$(($(cat "$1/todo") + $(find "$1" -name 'more_*' | wc -l)))
    done_frames=$(find "$1" -name 'frame_*' | wc -l)
    retried=$(find "$1" -name 'retried_*' | wc -l)
}
progress_eta() {
    awk -v a="$(cat "$1/start")" -v b="$(date +%s.%N)" -v d="$done_passes" -v t="$todo" 'BEGIN {
        e = b - a; printf "elapsed %.1f s  ETA %.1f s", e, (d > 0 ? e / d * (t - d) : 0) }'
}
