#!/bin/bash
# tablegen_options.sh — tablegen's options in one table (tablegen/options.c): docs/tablegen.md's
# table is tablegen --doc-table, every option it lists is one --help shows and the parser
# takes, the defaults they show are those a table set is made with, and a changed default in
# the document is told apart.
. "$(dirname "$0")/lib.sh"
scratch
TG=$BIN/tablegen
block() { sed -n "/^$2/,/^$3/p" "$1" | sed '1d;$d'; }
"$TG" --doc-table >"$TMP/want.md"
block "$ROOT/docs/tablegen.md" '<!-- BEGIN tablegen options' '<!-- END tablegen options' >"$TMP/have.md"
check "docs/tablegen.md's option table is tablegen --doc-table ($(diff "$TMP/want.md" "$TMP/have.md" | grep -c '^[<>]') lines differ; fix: paste its output)" \
    cmp -s "$TMP/want.md" "$TMP/have.md"
sed 's/^| `--rays N` | 400000 |/| `--rays N` | 500000 |/' "$ROOT/docs/tablegen.md" >"$TMP/changed.md"
block "$TMP/changed.md" '<!-- BEGIN tablegen options' '<!-- END tablegen options' >"$TMP/changed_block.md"
check "... and a document with another default (--rays 500000) is told apart" bash -c "! cmp -s '$TMP/want.md' '$TMP/changed_block.md'"
names=$(sed -n 's/^| `--\([a-z-]*\).*/\1/p' "$TMP/want.md")
n=$(echo $names | wc -w)
"$TG" --help >"$TMP/help.txt"
missing="" unknown=""
for o in $names; do
    grep -q -- "^  --$o\b" "$TMP/help.txt" || missing+=" $o"
    # parsed, then refused for the bands (nothing is written): "unknown option" only if unknown
    "$TG" --lambda-min 500 --lambda-max 400 --"$o" 1 >"$TMP/o.log" 2>&1
    grep -q "unknown option" "$TMP/o.log" && unknown+=" $o"
done
check "tablegen --help shows each of the table's $n options${missing:+ (missing:$missing)}" test -z "$missing" -a "$n" -ge 40
check "... and the parser takes each${unknown:+ (unknown:$unknown)}" test -z "$unknown"
helped=$(grep -o '^  --[a-z-]*' "$TMP/help.txt" | sed 's/^  --//' | LC_ALL=C sort)
check "--help shows no option the table lacks" test "$helped" = "$(echo "$names" | LC_ALL=C sort)"
"$TG" --lambda-min 500 --lambda-max 400 --colour 1 >"$TMP/bad.log" 2>&1
check "... and an option not in it is unknown to the parser" grep -q "unknown option '--colour'" "$TMP/bad.log"
# The defaults shown are those tablegen makes a set with (a quick set: every default but --rays).
"$TG" --rays 2000 --quiet --out "$TMP/set" >"$TMP/set.log" 2>&1
inc=$TMP/set/iris_bands.inc
def() { sed -n "s/^| \`--$1[^|]*| \([^|]*\) |.*/\1/p" "$TMP/want.md"; }
for pair in "step:Iris_Band_Step_nm" "seed:Iris_Seed" "orders:Iris_Max_Internal_Reflections"; do
    o=${pair%%:*} v=${pair#*:}
    got=$(sed -n "s/^#declare $v = \([^;]*\);/\1/p" "$inc")
    check "--$o's default shown ($(def "$o")) is the set's $v ($got)" test "$(def "$o")" = "$got"
done
lo=$(sed -n 's/^#declare Iris_Band_Lambda = array\[[0-9]*\] {\([0-9.]*\),.*/\1/p' "$inc")
check "--lambda-min's default shown ($(def lambda-min)) is the set's first band ($lo nm)" \
    awk -v a="$(def lambda-min)" -v b="$lo" 'BEGIN { exit !(a + 0 == b + 0) }'
check "--rays's default shown ($(def rays)) is what the default set was made with" \
    grep -q "^#declare Iris_Rays_Per_Band = $(def rays);" "$TABLES/iris_bands.inc"
tap_status
