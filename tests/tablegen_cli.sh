#!/bin/bash
# tablegen_cli.sh — command-line behaviour: bad input is refused cleanly, output is
# deterministic, the noise target holds.
. "$(dirname "$0")/lib.sh"
scratch
TG="$BIN/tablegen"
fast="--rays 20000"

"$TG" $fast --out "$TMP/good" --quiet
good=$(tree_digest "$TMP/good")
touch "$TMP/afile"

# refuse NAME ARGS...: exit 2, one line on stderr naming tablegen, nothing created or replaced.
refuse() {
    name=$1; shift
    rm -rf "$TMP/new"
    "$TG" "$@" >"$TMP/stdout" 2>"$TMP/stderr"
    rc=$?
    lines=$(wc -l <"$TMP/stderr")
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q '^tablegen: ' "$TMP/stderr" &&
        [ ! -e "$TMP/new" ] && [ "$(tree_digest "$TMP/good")" = "$good" ] &&
        [ ! -s "$TMP/stdout" ]; then
        ok "refuses $name: $(cat "$TMP/stderr")"
    else
        not_ok "refuses $name (exit $rc, $lines stderr lines: $(head -c 300 "$TMP/stderr"))"
    fi
}
for out in "$TMP/new" "$TMP/good"; do
    where=$(basename "$out")
    refuse "zero rays ($where)" --rays 0 --out "$out"
    refuse "negative rays ($where)" --rays -5 --out "$out"
    refuse "zero step ($where)" --step 0 --out "$out"
    refuse "negative step ($where)" --step -15 --out "$out"
    refuse "lambda below the CIE data ($where)" --lambda-min 300 --out "$out"
    refuse "lambda above the CIE data ($where)" --lambda-max 900 --out "$out"
    refuse "min > max ($where)" --lambda-min 600 --lambda-max 500 --out "$out"
    refuse "unknown option ($where)" --frobnicate --out "$out"
    refuse "non-numeric rays ($where)" --rays lots --out "$out"
done
refuse "unwritable --out (a file in the way)" $fast --out "$TMP/afile/sub"
refuse "unwritable --out (/proc)" $fast --out /proc/iris-tables
refuse "missing CIE table" $fast --cie "$TMP/nope.csv" --out "$TMP/new"
refuse "stray argument" $fast extra --out "$TMP/new"
refuse "bucket width not dividing 180 deg" $fast --bucket-deg 0.07 --out "$TMP/new"

check "--help exits 0 and lists --rays" bash -c "'$TG' --help | grep -q -- --rays"
check "--version names the table format" bash -c "'$TG' --version | grep -q 'table format'"

"$TG" $fast --out "$TMP/again" --quiet
check "same options and seed give byte-identical files" diff -r "$TMP/good" "$TMP/again"
"$TG" $fast --out "$TMP/threads1" --threads 1 --quiet
check "thread count does not change the bytes" diff -r "$TMP/good" "$TMP/threads1"
"$TG" $fast --seed 2 --out "$TMP/seed2" --quiet
check "another seed gives other jitter" bash -c "! cmp -s '$TMP/good/droplet.csv' '$TMP/seed2/droplet.csv'"
"$TG" $fast --band 550 --out "$TMP/one" --quiet
check "--band 550 gives the 550 nm band of the full set" \
    bash -c "diff <(grep '^550,' '$TMP/good/droplet.csv') <(tail -n +2 '$TMP/one/droplet.csv')"
check "no staging folders are left behind" bash -c "! ls -a '$TMP/good' '$TMP/one' | grep -q tablegen-"

# Wave-optics tables: deterministic too, recorded as such, and the geometric columns nan.
wave="--model mie --sizes gamma --radius 15 --width 0.05 --radii 8 --step 60 --lambda-samples 2"
"$TG" $wave --out "$TMP/mie1" --threads 1 --quiet
"$TG" $wave --out "$TMP/mie2" --quiet
check "Mie tables: the same options give byte-identical files on 1 and on all threads" diff -r "$TMP/mie1" "$TMP/mie2"
check "Mie tables record model and sizes in iris_bands.inc, the band includes and both CSVs" bash -c "
    grep -q '^#declare Iris_Model = \"mie\";' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris_Drop_Sizes = \"gamma\";' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris_Drop_Radius_um = 15;' '$TMP/mie1/iris_bands.inc' &&
    grep -q '^#declare Iris_Model = \"mie\";' '$TMP/mie1/droplet_000.inc' &&
    ! csv_select '$TMP/mie1/droplet.csv' radius_um model sizes | grep -vqx '15,mie,gamma' &&
    csv_select '$TMP/mie1/bands.csv' model qsca csca_um2 | awk -F, '!(\$1 == \"mie\" && \$2 > 1.9 && \$2 < 2.2 && \$3 > 0) { bad = 1 } END { exit bad }'"
check "Mie tables have no order columns: k1 is nan" \
    awk -F, 'NR == 1 { for (c = 1; c <= NF; c++) if ($c == "k1") k = c; next } $k != "nan" { bad = 1 } END { exit bad || !k }' "$TMP/mie1/droplet.csv"
"$TG" $fast --band 550 --sun-deg 0.53 --out "$TMP/sun" --quiet
b_point=$(csv_value "$TMP/one/bands.csv" 0 bow1_deg) b_disc=$(csv_value "$TMP/sun/bands.csv" 0 bow1_deg)
check "--sun-deg 0.53 is recorded and moves the primary inwards (point sun $b_point, disc $b_disc deg)" bash -c "
    grep -q '^#declare Iris_Sun_Diameter_Deg = 0.53;' '$TMP/sun/iris_bands.inc' &&
    awk -v a='$b_point' -v b='$b_disc' 'BEGIN { exit !(b < a && b > a - 0.27) }'"
check "geometric tables record model geometric, efficiencies 1" bash -c "
    grep -q '^#declare Iris_Model = \"geometric\";' '$TMP/good/iris_bands.inc' &&
    ! csv_select '$TMP/good/bands.csv' qsca qext model | grep -vqx '1,1,geometric'"

noise=$("$TG" --noise 8 | sed -n 's/.*relative std \([0-9.]*\) %.*/\1/p')
check "default tables are quiet: primary-peak noise ${noise} % < 0.5 %" \
    awk -v n="$noise" 'BEGIN { exit !(n != "" && n < 0.5) }'
tap_status
