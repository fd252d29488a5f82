#!/bin/bash
# tablegen_options.sh — tablegen's options in one table (tablegen/options.c): docs/tablegen.md's
# table is tablegen --doc-table, every option it lists is one --help shows and the parser
# takes, the defaults they show are those a table set is made with, and a changed default in
# the document is told apart.
. "$(dirname "$0")/../lib/lib.sh"
scratch
TG=$BIN/tablegen
"$TG" --doc-table >"$TMP/want.md"
check_block "docs/tablegen.md's option table is tablegen --doc-table" \
    "$ROOT/docs/tablegen.md" '<!-- BEGIN tablegen options' '<!-- END tablegen options' "$TMP/want.md"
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
for pair in "step:Iris__Band_Step_nm" "seed:Iris__Seed" "orders:Iris__Max_Internal_Reflections"; do
    o=${pair%%:*} v=${pair#*:}
    got=$(sed -n "s/^#declare $v = \([^;]*\);/\1/p" "$inc")
    check "--$o's default shown ($(def "$o")) is the set's $v ($got)" test "$(def "$o")" = "$got"
done
lo=$(sed -n 's/^#declare Iris__Band_Lambda = array\[[0-9]*\] {\([0-9.]*\),.*/\1/p' "$inc")
check "--lambda-min's default shown ($(def lambda-min)) is the set's first band ($lo nm)" \
    awk -v a="$(def lambda-min)" -v b="$lo" 'BEGIN { exit !(a + 0 == b + 0) }'
check "--rays's default shown ($(def rays)) is what the default set was made with" \
    grep -q "^#declare Iris__Rays_Per_Band = $(def rays);" "$TABLES/iris_bands.inc"

# Options no other test exercises, each against what it must do.
# --angstrom: the aerosol's optical depth beta (lambda/1 um)^-alpha along the air mass
# (Kasten & Young, computed here): the direct sun at 500 nm, 30 deg high, by exp(-dtau m).
"$TG" --sunlight-spectra 30 --out "$TMP/a1" --quiet && "$TG" --sunlight-spectra 30 --angstrom 2 --out "$TMP/a2" --quiet
"$TG" --sunlight-spectra 30 --water-vapour 5 --out "$TMP/w5" --quiet
at() { awk -F, -v l="$2" '$1 == l { print $3 }' "$1/sunlight_spectra.csv"; }
beta=$(awk 'BEGIN { printf "%.17g", 0.084 * 0.5 ^ 1.14 }') # --turbidity's default: 0.084 at 500 nm
check "--angstrom 2: the direct sun at 500 nm, 30 deg high, is exp(-beta m (0.5^-2 - 0.5^-1.14)) of the default's ($(at "$TMP/a2" 500) against $(at "$TMP/a1" 500); Kasten & Young's m)" \
    awk -v a="$(at "$TMP/a1" 500)" -v b="$(at "$TMP/a2" 500)" -v beta="$beta" 'BEGIN { pi = atan2(0, -1); h = 30
        m = 1 / (sin(h * pi / 180) + 0.50572 * (h + 6.07995) ^ -1.6364)
        want = exp(-beta * m * (0.5 ^ -2 - 0.5 ^ -1.14)); r = b / a; exit !(r / want - 1 < 2e-5 && want / r - 1 < 2e-5) }'
check "--water-vapour 5: the direct sun in the 940 nm water band is dimmer ($(at "$TMP/w5" 940) against $(at "$TMP/a1" 940)), at 500 nm as it was" \
    awk -v a="$(at "$TMP/a1" 940)" -v b="$(at "$TMP/w5" 940)" -v c="$(at "$TMP/a1" 500)" -v d="$(at "$TMP/w5" 500)" \
        'BEGIN { exit !(b < 0.8 * a && c == d) }'
# --mie-max-radius: drops of a distribution above it are Airy's, not Mie's (tablegen --stats counts them).
stats() { "$TG" --model mie --sizes gamma --radius 40 --step 60 --rays 2000 --stats --out "$TMP/mm" "$@" 2>/dev/null | tail -1; }
s1=$(stats) s2=$(stats --mie-max-radius 50)
n() { sed -n "s/.*\b$1=\([0-9]*\).*/\1/p" <<<"$2"; }
check "--mie-max-radius 50: the drops above 50 um by Airy's theory ($(n airy_drops "$s2") of $(($(n mie_drops "$s2") + $(n airy_drops "$s2")))), none by default ($(n airy_drops "$s1") of $(($(n mie_drops "$s1") + $(n airy_drops "$s1"))))" \
    bash -c "[ '$(n airy_drops "$s1")' = 0 ] && [ '$(n airy_drops "$s2")' -gt 0 ] && [ '$(n mie_drops "$s2")' -gt 0 ]"
tap_status
