# lib.sh — shared helpers for the shell tests: TAP lines that tests/run.sh counts.
# Source it; call ok/not_ok/check; the calling script exits with tap_status.


ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
. "$ROOT/tests/lib/csv.sh"
export -f csv_rows csv_select csv_value # for checks run in bash -c
BIN=${BIN:-$ROOT/build/bin}
# The tests render with the default table set unless they say otherwise (TABLES, iris's
# --tables; make render finds a scene's own set when TABLES is empty).
export TABLES=${TABLES:-$ROOT/build/tables}
# The tests' renders are small: POV-Ray's start and stop (about 0.7 s of waiting each run)
# outweigh its work, so four passes at a time (render.sh's JOBS) overlap that waiting.
export JOBS=${JOBS:-4}
# The tests read the rain's light per band back (render.sh's rain.exr and bands.txt).
export RAIN_OUT=1
TAP_N=0
TAP_FAILED=0

ok() { TAP_N=$((TAP_N + 1)); echo "ok $TAP_N - $*"; }
not_ok() { TAP_N=$((TAP_N + 1)); TAP_FAILED=$((TAP_FAILED + 1)); echo "not ok $TAP_N - $*"; }
# todo "WHAT # TODO WHY": a check known to fail (TAP's TODO), not counted as failed
todo() { TAP_N=$((TAP_N + 1)); echo "not ok $TAP_N - $*"; }
# skip DESCRIPTION REASON: a check that cannot run on this machine, with why (TAP's
# "# SKIP"; tests/run.sh counts it apart, neither passed nor failed).
skip() { TAP_N=$((TAP_N + 1)); echo "ok $TAP_N - $1 # SKIP $2"; }
# runtime_refuses LOG: the program never reached its own code because this machine cannot
# run it under the tool (valgrind's SIGILL on an instruction it cannot emulate, in a
# library's start-up; a sanitizer runtime that cannot set itself up). Prints the reason.
runtime_refuses() {
    if grep -q 'Illegal opcode\|unhandled instruction' "$1" && grep -q '_dl_init\|call_init\|dl_open' "$1"; then
        echo "valgrind stops it with SIGILL in $(grep -o 'in /usr/lib[^)]*' "$1" | head -1 | sed 's|.*/||') start-up: an instruction this valgrind cannot emulate on this CPU, not a memory error"
    elif grep -q 'Shadow memory range interleaves\|does not work under ptrace\|failed to allocate .* at address\|ASan runtime does not come first' "$1"; then
        echo "the sanitizer runtime cannot start here: $(grep -m1 -i 'sanitizer\|shadow' "$1" | cut -c1-160)"
    else
        return 1
    fi
}
# check DESCRIPTION COMMAND...: passes when the command exits 0.
check() { d=$1; shift; if "$@"; then ok "$d"; else not_ok "$d"; fi; }
# check_log LOG DESC CMD...: check, and on failure the log's lines as TAP comments (why).
check_log() { l=$1; shift; if check "$@"; then :; else sed 's/^/# /' "$l"; fi; }
# tap_status: the plan line "1..N" (TAP's, at the end: tests/run.sh fails a test that
# stops before it), and the status: 0 when no check failed.
tap_status() { echo "1..$TAP_N"; [ "$TAP_FAILED" -eq 0 ]; }
# adopt PREFIX FILE: a sub-test's TAP lines (saved in FILE) become this script's own
# checks, their descriptions prefixed; other lines pass through. It reads a file, not a
# pipe, so the counters stay in this shell.
adopt() {
    while IFS= read -r line; do
        case "$line" in
        "ok "*) ok "$1${line#ok * - }" ;;
        "not ok "*" # TODO "*) todo "$1${line#not ok * - }" ;; # known to fail: its reason kept
        "not ok "*) not_ok "$1${line#not ok * - }" ;;
        1..[0-9]*) ;; # the sub-test's plan: its checks are counted here
        *) echo "$line" ;;
        esac
    done <"$2"
}

# band_dir SCENE W H: the band folder a render of SCENE at W x H with the environment's
# settings (as tests/lib/render.sh takes them) keeps its passes in, as iris --explain says.
band_dir() { "$ROOT/tests/lib/render.sh" --explain "$@" 2>/dev/null | sed -n 's/^band folder //p'; }
# render_dir LOG SCENE W H: renders SCENE at W x H with the environment's settings (as
# tests/lib/render.sh takes them), its output in LOG; prints its band folder (band_dir)
render_dir() { "$ROOT/tests/lib/render.sh" "$2" "$3" "$4" >"$1" 2>&1 && band_dir "$2" "$3" "$4"; }

# block FILE BEGIN END: FILE's lines between the line starting BEGIN and the one starting END.
block() { sed -n "/^$2/,/^$3/p" "$1" | sed '1d;$d'; }
# check_block DESC FILE BEGIN END WANT: FILE's block is WANT's text (a generated list: the
# option tables' Makefile block, README and docs tables), saying how many lines differ.
check_block() {
    block "$2" "$3" "$4" >"$TMP/block.have"
    check "$1 ($(diff "$5" "$TMP/block.have" | grep -c '^[<>]') lines differ; fix: paste its output)" cmp -s "$5" "$TMP/block.have"
}

# within A B TOL: A and B are numbers and |A - B| <= TOL; within_rel: |A - B| <= TOL |B|
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; exit !(a != "" && b != "" && d <= t && d >= -t) }'; }
within_rel() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (b < 0) b = -b; exit !(a != "" && b != "" && d <= t * b && d >= -t * b) }'; }
export -f within within_rel # for checks run in bash -c
# images_within A B [IDIFF OPTIONS]: idiff finds images A and B alike within the options'
# tolerances (a warning is within them; only a failure is not)
images_within() { local a=$1 b=$2; shift 2; idiff -q "$@" "$a" "$b" >/dev/null 2>&1; [ $? -le 1 ]; }
# to_render REPORT: how many POV-Ray passes a render had to render, from the plan it
# wrote (REPORT=FILE: iris --report); nothing when it wrote none.
to_render() { jq -er '.to_render' "$1" 2>/dev/null; }
# outcome REPORT: "EXIT COMPOSITED FRAMES" of a render that finished: its exit status, the
# frames it composited (the rest were up to date) and all its frames; nothing otherwise.
outcome() { jq -er '"\(.result.exit) \(.result.composited) \(.frames | length)"' "$1" 2>/dev/null; }
# stale_passes REPORT: the labels of the passes it had to render, sorted, space-separated.
stale_passes() { jq -er '[.frames[].passes[] | select(.stale and (.if_scene | not)) | .label] | sort | join(" ")' "$1" 2>/dev/null; }

# scene_path NAME: a scene of the tests (tests/scenes/, e.g. rainbow, the classic default
# scene the image checks were written for) or else of the project (scenes/).
scene_path() { if [ -f "$ROOT/tests/scenes/$1.pov" ]; then echo "$ROOT/tests/scenes/$1.pov"; else echo "$ROOT/scenes/$1.pov"; fi; }

# A fresh scratch folder, removed when the test exits.
scratch() {
    TMP=$(mktemp -d "${TMPDIR:-/tmp}/iris-test.XXXXXX")
    trap "[ -n \"\$KEEP\" ] || rm -rf \"\$TMP\"" EXIT
}

# Digest of every file below a folder (names and contents), to prove nothing changed.
tree_digest() { (cd "$1" && find . -type f | LC_ALL=C sort | xargs -r sha256sum) | sha256sum; }

# Reading the bow off a profile: "alpha value" lines on stdin, alpha in deg.
# edge: the primary's outer half-height crossing, going outwards from its peak (36-46 deg).
edge() {
    awk '{ a[NR] = $1; v[NR] = $2 }
        END {
            for (i = 1; i <= NR; i++) if (a[i] > 36 && a[i] < 46 && (p == 0 || v[i] > v[p])) p = i
            half = 0.5 * v[p]
            for (i = p; i < NR && v[i + 1] > half; i++) ;
            printf "%.3f", a[i] + (a[i + 1] - a[i]) * (v[i] - half) / (v[i] - v[i + 1])
        }'
}
# bow_peak: "alpha value" of the primary's highest bin (36-46 deg).
bow_peak() { awk '$1 > 36 && $1 < 46 && (n++ == 0 || $2 > v) { a = $1; v = $2 } END { printf "%.3f %.6g", a, v }'; }
# table_profile BAND: the table's phase in 0.25 deg bins of alpha (TABLES' droplet.csv).
table_profile() {
    csv_select "$TABLES/droplet.csv" lambda_nm theta_lo_deg theta_hi_deg phase |
        awk -F, -v lam="$(csv_value "$TABLES/bands.csv" "$1" lambda_nm)" '
        $1 == lam { a = 180 - 0.5 * ($2 + $3); b = int(a / 0.25); s[b] += $4; n[b]++ }
        END { for (b in s) printf "%.3f %.8g\n", (b + 0.5) * 0.25, s[b] / n[b] }' | sort -n
}

# rain_rgb VIEW IMAGE: the mean of each channel of IMAGE over the rain 15-30 deg from the
# antisolar point (VIEW: iris_view.txt), as "R G B"
rain_rgb() {
    for c in 0 1 2; do
        "$BIN/bowcheck" --profile "$1" "$2:$c" -60 60 |
            awk -F, 'NR > 1 && $1 > 15 && $1 < 30 { s += $2 * $3; n += $3 } END { printf "%.6g ", s / n }'
    done
}
# same_y NAME R G B: $TMP/NAME.exr, a 1x1 image of that colour at luminance 0.5
same_y() {
    awk -v r="$2" -v g="$3" -v b="$4" 'BEGIN { y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b
        printf "%g,%g,%g", 0.5 * r / y, 0.5 * g / y, 0.5 * b / y }' >"$TMP/$1.rgb"
    oiiotool --pattern constant:color="$(cat "$TMP/$1.rgb")" 1x1 3 -d float -o "$TMP/$1.exr"
}
