#!/bin/bash
# options.sh — one option table: iris --help, the Makefile's block of variables (and the
# arguments make render passes to iris) and the README's table all come from iris's own
# table (driver/opt.c), and this test fails when any of them differs from it; make render
# hands every variable to iris (iris --plan-json shows what it got).
. "$(dirname "$0")/lib.sh"
scratch
IRIS=$BIN/iris
block() { sed -n "/^$2/,/^$3/p" "$1" | sed '1d;$d'; } # FILE BEGIN END: the lines between
{ "$IRIS" --make-vars && "$IRIS" --make-args; } >"$TMP/make.want"
block "$ROOT/Makefile" '# BEGIN iris options' '# END iris options' >"$TMP/make.have"
check "the Makefile's variables and make render's arguments are iris --make-vars and --make-args ($(diff "$TMP/make.want" "$TMP/make.have" | grep -c '^[<>]') lines differ; fix: paste their output)" \
    cmp -s "$TMP/make.want" "$TMP/make.have"
"$IRIS" --readme-table >"$TMP/readme.want"
block "$ROOT/README.md" '<!-- BEGIN iris options' '<!-- END iris options' >"$TMP/readme.have"
check "the README's option table is iris --readme-table ($(diff "$TMP/readme.want" "$TMP/readme.have" | grep -c '^[<>]') lines differ)" \
    cmp -s "$TMP/readme.want" "$TMP/readme.have"
# The comparison can fail: a Makefile whose default differs is caught.
sed 's/^STEP ?= 15$/STEP ?= 10/' "$ROOT/Makefile" >"$TMP/Makefile.changed"
block "$TMP/Makefile.changed" '# BEGIN iris options' '# END iris options' >"$TMP/make.changed"
check "... and a Makefile with another default (STEP ?= 10) is told apart" bash -c "! cmp -s '$TMP/make.want' '$TMP/make.changed'"
# Every setting's row in iris --help, with its make variable.
vars=$("$IRIS" --make-vars | sed 's/ ?=.*//')
missing=""
for v in $vars; do "$IRIS" --help | grep -q "\[$v\]" || missing+=" $v"; done
check "iris --help has a row for each of the $(echo $vars | wc -w) settings, with its make variable${missing:+ (missing:$missing)}" test -z "$missing"
# make render gives iris every variable: a value set on make's command line reaches the plan.
make -s -C "$ROOT" -n render W=77 H=55 MODE=bands STEP=15 PACK=2 AA=0 SS=2 >"$TMP/n.txt" 2>&1
line=$(grep -- '--width=77' "$TMP/n.txt" | head -1)
check "make render's command passes W, H, MODE, PACK, AA and SS to iris" \
    bash -c "grep -q -- '--width=77' <<<'$line' && grep -q -- '--height=55' <<<'$line' && grep -q -- '--mode=bands' <<<'$line' && grep -q -- '--pack=2' <<<'$line' && grep -q -- '--antialias=0' <<<'$line' && grep -q -- '--ss=2' <<<'$line'"
tap_status
