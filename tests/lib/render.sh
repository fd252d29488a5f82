#!/bin/bash
# render.sh — the tests' way to call iris, as they called the driver before it: make
# render's variables taken from the environment (MODE=bands AA=0 DECLARES=... as the tests
# set them), each mapped to iris's long option by iris's own option table (the lines of
# `iris --make-args`: --name="$$IRIS_ARG_VAR"), then the scene and its size as POV-Ray options.
# usage: tests/lib/render.sh SCENE [W [H]]       environment: BIN (build/bin), make's variables
set -euo pipefail
BIN=${BIN:-$(cd "$(dirname "$0")/../.." && pwd)/build/bin}
plain=()
case "${1:-}" in --plain=* | --explain | --plan-json) plain=("$1"); shift ;; esac # tests/lib/render_plain.sh, band_dir
[ $# -ge 1 ] || { echo "usage: tests/lib/render.sh [--plain=OUT.exr] SCENE [W [H]]" >&2; exit 2; }
# make render's output folder is out/ (iris's own default is the current folder, as POV-Ray's)
: "${OUT:=$(cd "$(dirname "$0")/../.." && pwd)/out}"
export OUT
# and its anti-aliasing make's AA (0.3, method 2: iris's own default is POV-Ray's, off)
[ -n "${AA+set}" ] || AA=$("$BIN/iris" --make-vars | sed -n 's/^AA ?= *//p')
args=("+I$1")
[ $# -lt 2 ] || args+=("+W$2")
[ $# -lt 3 ] || args+=("+H$3")
while IFS= read -r line; do
    [[ $line =~ --([a-z-]+)=\"\$\$IRIS_ARG_([A-Z_]+)\" ]] || continue
    name=${BASH_REMATCH[1]} var=${BASH_REMATCH[2]}
    case "$var" in SCENE | W | H) continue ;; esac
    [ -n "${!var+set}" ] && args+=("--$name=${!var}")
done < <("$BIN/iris" --make-args)
exec "$BIN/iris" ${plain[@]+"${plain[@]}"} "${args[@]}"
