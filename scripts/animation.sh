# animation.sh — sourced by render.sh: the animation a render asks for, in POV-Ray's terms.
#
# From the environment (make render FRAMES=1-100 ...):
#   FRAMES   A-B, or N for 1-N: the animation's initial and final frame (POV-Ray's +KFI, +KFF)
#   CLOCK    C0-C1: the clock at the initial and final frame (+KI, +KF; 0-1 by default)
#   SUBSET   A-B: render only these frames of the animation (+SF, +EF); the clock of each
#            is the one it has in the whole animation
#   CYCLIC   1: a cyclic animation (+KC: the final frame's clock is one step short of C1)
# or from POV-Ray's own options in DECLARES, as a POV-Ray user writes them: +KFIn +KFFn
# +KIx +KFx +SFn +EFn +KC, or Initial_Frame=n Final_Frame=n Initial_Clock=x Final_Clock=x
# Subset_Start_Frame=n Subset_End_Frame=n Cyclic_Animation=on; they are taken out of
# DECLARES (each frame's passes get their own). Every pass of frame F then runs with
# +KFIa +KFFb +KIc0 +KFc1 +SFF +EFF, so POV-Ray itself sets clock, clock_delta,
# frame_number, initial_frame and final_frame as it would in its own animation loop.
#
# anim_parse   sets anim (0: a still; 1), anim_first, anim_last, anim_from, anim_to (the
#              frames to render), anim_opts (the clock options every pass gets), and
#              removes the animation options from DECLARES; dies (render.sh's die) on bad input
# anim_frame_opts F   the POV-Ray options of frame F

anim_number='-?([0-9]+([.][0-9]*)?|[.][0-9]+)([eE][-+]?[0-9]+)?'
anim_parse() {
    local frames=${FRAMES:-} clock=${CLOCK:-} subset=${SUBSET:-} cyclic=${CYCLIC:-0}
    local kfi="" kff="" ki="" kf="" sf="" ef="" rest=() words=() w v
    read -r -a words <<<"$DECLARES"
    for w in "${words[@]}"; do
        v=""
        shopt -s nocasematch
        case "$w" in
        [+-]KFI*) kfi=${w:4} ;; [+-]KFF*) kff=${w:4} ;; [+-]KC) [ "${w:0:1}" = + ] && cyclic=1 || cyclic=0 ;;
        [+-]KI*) ki=${w:3} ;; [+-]KF*) kf=${w:3} ;; [+-]SF*) sf=${w:3} ;; [+-]EF*) ef=${w:3} ;;
        Initial_Frame=*) kfi=${w#*=} ;; Final_Frame=*) kff=${w#*=} ;;
        Initial_Clock=*) ki=${w#*=} ;; Final_Clock=*) kf=${w#*=} ;;
        Subset_Start_Frame=*) sf=${w#*=} ;; Subset_End_Frame=*) ef=${w#*=} ;;
        Cyclic_Animation=*) v=${w#*=}; case "$v" in on | true | yes | 1) cyclic=1 ;; *) cyclic=0 ;; esac ;;
        *) rest+=("$w") ;;
        esac
        shopt -u nocasematch
    done
    DECLARES=${rest[*]:-}
    if [ -n "$kfi$kff" ]; then
        [ -z "$frames" ] || die "FRAMES=$frames and POV-Ray's frame options in DECLARES both set the frames: give one"
        frames=${kfi:-1}-${kff:-1}
    fi
    if [ -n "$ki$kf" ]; then
        [ -z "$clock" ] || die "CLOCK=$clock and POV-Ray's clock options in DECLARES both set the clock: give one"
        clock=${ki:-0}-${kf:-1}
    fi
    if [ -n "$sf$ef" ]; then
        [ -z "$subset" ] || die "SUBSET=$subset and POV-Ray's +SF/+EF in DECLARES both set the subset: give one"
        subset=${sf:-first}-${ef:-last}
    fi
    anim=0
    if [ -z "$frames" ]; then
        [ -z "$clock$subset" ] || die "CLOCK and SUBSET need an animation: give FRAMES=A-B too"
        [ "$cyclic" = 0 ] || die "CYCLIC=1 needs an animation: give FRAMES=A-B too"
        return
    fi
    anim=1
    [[ $frames =~ ^[0-9]+$ ]] && frames=1-$frames
    [[ $frames =~ ^([0-9]+)-([0-9]+)$ ]] ||
        die "FRAMES must be A-B (the first and last frame, whole numbers) or N (frames 1-N), not '$frames'"
    anim_first=$((10#${BASH_REMATCH[1]})) anim_last=$((10#${BASH_REMATCH[2]}))
    [ "$anim_last" -gt "$anim_first" ] ||
        die "FRAMES=$frames: an animation needs two frames or more (the last after the first); a still at one clock value is DECLARES=+K<clock>"
    [ $((anim_last - anim_first)) -lt 100000 ] || die "FRAMES=$frames: more than 100000 frames"
    clock=${clock:-0-1}
    [[ $clock =~ ^($anim_number)-($anim_number)$ ]] ||
        die "CLOCK must be C0-C1 (the clock at the first and last frame, numbers), not '$clock'"
    local c0=${BASH_REMATCH[1]} c1=${BASH_REMATCH[5]}
    case "$cyclic" in 0 | 1) ;; *) die "CYCLIC must be 0 or 1, not '$cyclic'" ;; esac
    anim_from=$anim_first anim_to=$anim_last
    if [ -n "$subset" ]; then
        subset=${subset/#first-/$anim_first-}
        subset=${subset/%-last/-$anim_last}
        [[ $subset =~ ^([0-9]+)-([0-9]+)$ ]] || die "SUBSET must be A-B (frames to render, whole numbers), not '$subset'"
        anim_from=$((10#${BASH_REMATCH[1]})) anim_to=$((10#${BASH_REMATCH[2]}))
        [ "$anim_from" -ge "$anim_first" ] && [ "$anim_to" -le "$anim_last" ] && [ "$anim_from" -le "$anim_to" ] ||
            die "SUBSET=$subset must lie within FRAMES=$anim_first-$anim_last, its first frame not after its last"
    fi
    anim_opts="+KFI$anim_first +KFF$anim_last +KI$c0 +KF$c1"
    [ "$cyclic" = 0 ] || anim_opts+=" +KC"
}
anim_frame_opts() { echo "$anim_opts +SF$1 +EF$1"; }
