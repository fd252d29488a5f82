#!/bin/sh
# manifest.sh — the tests tests/manifest lists, longest first (see its header).
# usage: tests/manifest.sh TAG [unit|scripts]   the paths under tests/ of the tests tagged
#                                               TAG (test, check, san, alone), one a line;
#                                               unit: only the C tests, by name (test_NAME);
#                                               scripts: only the scripts
# Exit status 2, with a line on stderr, for a manifest line that is not PATH SECONDS TAG...
# or whose file is missing.
dir=$(dirname "$0")
tag=${1:?usage: tests/manifest.sh TAG [unit|scripts]}
only=${2:-}
list=$(awk -v tag="$tag" -v only="$only" -v dir="$dir" '
    /^#/ || NF == 0 { next }
    NF < 3 || $2 !~ /^[0-9]+$/ { printf "tests/manifest line %d: not PATH SECONDS TAG...: %s\n", NR, $0 > "/dev/stderr"; bad = 1; next }
    (getline junk < (dir "/" $1)) < 0 { printf "tests/manifest line %d: no such test %s\n", NR, $1 > "/dev/stderr"; bad = 1; next }
    { close(dir "/" $1); hit = 0; for (i = 3; i <= NF; i++) if ($i == tag) hit = 1 }
    !hit { next }
    $1 ~ /^unit\// { if (only == "scripts") next; name = $1; sub(/^unit\//, "", name); sub(/\.c$/, "", name)
                     printf "%d %s\n", $2, (only == "unit" ? name : $1); next }
    only == "unit" { next }
    { printf "%d %s\n", $2, $1 }
    END { exit bad ? 2 : 0 }
' "$dir/manifest") || exit 2
[ -z "$list" ] || printf '%s\n' "$list" | sort -k1,1nr -s | cut -d' ' -f2
