#!/bin/bash
# options.sh — one option table: iris --help, the Makefile's block of variables (and the
# arguments make render passes to iris) and the README's table all come from iris's own
# table (driver/opt.c), and this test fails when any of them differs from it; make render
# hands every variable to iris (iris --plan-json shows what it got).
. "$(dirname "$0")/../lib/lib.sh"
scratch
IRIS=$BIN/iris
{ "$IRIS" --make-vars && "$IRIS" --make-args; } >"$TMP/make.want"
check_block "the Makefile's variables and make render's arguments are iris --make-vars and --make-args" \
    "$ROOT/Makefile" '# BEGIN iris options' '# END iris options' "$TMP/make.want"
"$IRIS" --readme-table >"$TMP/readme.want"
check_block "the README's option table is iris --readme-table" \
    "$ROOT/README.md" '<!-- BEGIN iris options' '<!-- END iris options' "$TMP/readme.want"
# The comparison can fail: a Makefile whose default differs is caught.
sed 's/^STEP ?= 15$/STEP ?= 10/' "$ROOT/Makefile" >"$TMP/Makefile.changed"
block "$TMP/Makefile.changed" '# BEGIN iris options' '# END iris options' >"$TMP/make.changed"
check "... and a Makefile with another default (STEP ?= 10) is told apart" bash -c "! cmp -s '$TMP/make.want' '$TMP/make.changed'"
# Every setting's row in iris --help, with its make variable.
vars=$("$IRIS" --make-vars | sed 's/ ?=.*//')
missing=""
for v in $vars; do "$IRIS" --help | grep -q "\[$v\]" || missing+=" $v"; done
check "iris --help has a row for each of the $(echo $vars | wc -w) settings, with its make variable${missing:+ (missing:$missing)}" test -z "$missing"
# make render gives iris every variable: a value set on make's command line reaches the
# plan (iris --plan-json, given through DECLARES: nothing renders).
make -s -C "$ROOT" render W=77 H=55 MODE=bands STEP=15 PACK=2 AA=0 SS=2 OUT="$TMP/o u t" DECLARES=--plan-json >"$TMP/n.json" 2>&1
check "make render passes W, H, MODE, PACK, AA, SS and OUT (with spaces) to iris (its plan: $(tr -d '\n\t' <"$TMP/n.json" | cut -c1-200))" \
    python3 -c "import json, sys; d = json.load(open(sys.argv[1])); f = d['frames'][0]
assert d['width'] == 77 and d['height'] == 55 and d['mode'] == 'bands'
assert '-pack2-aa0-ss2-' in d['work'] and f['out'] == sys.argv[2] + '/o u t/' + 'rainbow'" "$TMP/n.json" "$TMP"
# No setting runs a command: backticks, the shell's $(...) (written $$ for make) and make's
# own $(shell ...) in each variable iris takes as text, through make render. Each is taken
# as it is written or refused, and nothing it names is created.
mkdir -p "$TMP/pwn"
n=0
for v in SCENE NAME OUT ILLUMINANT TABLES BANDS CACHE_DIR FRAMES CLOCK SUBSET FARM_OPTS DECLARES; do
    for how in bq dollar shell; do
        n=$((n + 1))
        case $how in
        bq) val="x\`touch $TMP/pwn/$v-$how\`" ;;
        dollar) val="x\$\$(touch $TMP/pwn/$v-$how)" ;;
        shell) val="x\$(shell touch $TMP/pwn/$v-$how)" ;;
        esac
        extra=DECLARES=--plan-json
        [ "$v" = DECLARES ] && val="--plan-json $val" extra=
        [ "$v" = CACHE_DIR ] && val="$TMP/$val" # a folder it makes: in the scratch folder
        make -s -C "$ROOT" render "$v=$val" $extra >"$TMP/pwn.log" 2>&1
    done
done
check "make render with a command in each of 12 variables, 3 ways ($n renders): nothing ran ($(ls "$TMP/pwn" | tr '\n' ' '))" \
    test -z "$(ls -A "$TMP/pwn")"
tap_status
