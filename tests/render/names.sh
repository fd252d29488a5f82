#!/bin/bash
# names.sh — iris.inc is immune to a scene's names (issue 36). POV-Ray refuses a function's
# parameter whose name the scene has declared, and a #local whose name the scene has
# declared as a macro; a loop variable at the top of an include file leaks into the scene.
# So every macro parameter, #local, loop variable and function parameter of iris.inc (and
# of the includes tablegen writes) is private (Iris__*, function parameters Iris__Arg_*:
# tests/tools/sdlnames.c checks it and keeps iris.inc's list of them), and a scene that declares
# one is told which name to rename. Here a scene declares every identifier of one and two
# letters that POV-Ray lets it declare, every name iris.inc's macros have (as they were
# called before they were private) and every other identifier of iris.inc that is not
# Iris_* and not POV-Ray's own, before and after #include "iris.inc": as floats, vectors,
# functions and macros in turn. Each scene parses and renders with plain POV-Ray in every
# kind of pass, with every public macro called, and through iris, whose bows report
# locates the primary.
# IRIS_INC=FILE: test another iris.inc (put beside the scenes, where POV-Ray and iris look
# first), e.g. an older one, which this test is to fail on.
. "$(dirname "$0")/../lib/lib.sh"
scratch
export BIN BANDS="$TMP/bands" OUT="$TMP/out"
TABLES=${TABLES:-$ROOT/build/tables}
INC=${IRIS_INC:-$ROOT/povinc/iris.inc}
# iris.inc's part, iris_internal.inc (none for another, older iris.inc)
PARTS=() PART_FILES=()
[ -n "${IRIS_INC:-}" ] || { PARTS=(--part "$ROOT/povinc/iris_internal.inc"); PART_FILES=("$ROOT/povinc/iris_internal.inc"); }
mkdir -p "$TMP/scene"
[ -z "${IRIS_INC:-}" ] || cp "$IRIS_INC" "$TMP/scene/iris.inc"
pov() { # SCENE W H [OPTIONS...]: plain POV-Ray, iris.inc and the tables found as iris finds them
    local s=$1 w=$2 h=$3
    shift 3
    (cd "$TMP/scene" && povray "+I$s" "+L$TMP/scene" "+L$ROOT/povinc" "+L$TABLES" "+W$w" "+H$h" -A -D +FN \
        "+O$TMP/pov.png" "$@")
}

# 1. The names: checked by the tool that keeps them, and independently: every explicit
# function parameter list of iris.inc and the generated includes (x, y, z aside) holds
# Iris__Arg_* names only, each refused in Iris__Check_Names.
sdl_check() { "$BIN/sdlnames" check "$@" 2>"$TMP/sdl.log"; }
check_log "$TMP/sdl.log" "sdlnames: every macro parameter, #local, loop variable and function parameter of iris.inc, its part and the tables' includes private, iris.inc's names block complete" \
    sdl_check "$INC" "${PARTS[@]}" "$TABLES"/*.inc
if [ ${#PART_FILES[@]} -gt 0 ]; then
    # the check fails on a part with a public macro, and on one with a #local not private
    # or not in the front's names block
    mkdir -p "$TMP/planted"
    { cat "${PART_FILES[0]}"; printf '#macro Iris_Planted() 1 #end\n'; } >"$TMP/planted/public.inc"
    { cat "${PART_FILES[0]}"; printf '#macro Iris__Planted() #local Planted_Local = 1; 1 #end\n'; } >"$TMP/planted/local.inc"
    { cat "${PART_FILES[0]}"; printf '#macro Iris__Planted() #local Iris__Planted_Local = 1; 1 #end\n'; } >"$TMP/planted/block.inc"
    for k in public local block; do
        "$BIN/sdlnames" check "$INC" --part "$TMP/planted/$k.inc" "$TABLES"/*.inc 2>"$TMP/planted/$k.log"
        echo "$k $?" >>"$TMP/planted/rc"
    done
    check "sdlnames check fails on a part with a public macro, a #local not private, and a private #local missing from iris.inc's names block ($(tr '\n' ' ' <"$TMP/planted/rc"))" \
        test "$(tr '\n' ' ' <"$TMP/planted/rc")" = "public 1 local 1 block 1 "
fi
params=$(grep -ho 'function *([^)]*)' "$INC" "${PART_FILES[@]}" "$TABLES"/*.inc | sed 's/function *(//; s/)//' | tr ',' '\n' | tr -d ' ' |
    grep -v '^[xyz]$' | sort -u)
guarded=$(sed -n '/^#macro Iris__Check_Names()/,/^#end/p' "$INC" | sed -n 's/^ *#ifdef (\([A-Za-z_0-9]*\)) Iris__Name_Clash("\1") #end$/\1/p' | sort -u)
bad=$(echo "$params" | grep -v '^Iris__Arg_' | tr '\n' ' ')
missing=$(comm -23 <(echo "$params") <(echo "$guarded") | tr '\n' ' ')
check "the $(echo "$params" | grep -c .) function parameters named Iris__Arg_* (not: ${bad:-none}) and refused by Iris__Check_Names (missing: ${missing:-none})" \
    test -z "$bad$missing" -a -n "$params"

# 2. The names a scene declares: one and two letters, iris.inc's own names as they were
# called before they were private, and iris.inc's other identifiers that are not Iris_*.
letters=$(echo {A..Z} {a..z} | tr ' ' '\n')
{
    echo "$letters"
    for a in $letters; do for b in $letters; do echo "$a$b"; done; done
    "$BIN/sdlnames" plain "$INC" "${PARTS[@]}"
    # (POV-Ray's keywords are lower case: sdlnames check finds a name of iris.inc's own
    # that is not private whatever its case)
    "$BIN/sdlnames" idents "$INC" "${PART_FILES[@]}" "$TABLES"/*.inc | grep '[A-Z]'
} | LC_ALL=C sort -u >"$TMP/candidates"
# POV-Ray's reserved words cannot be declared, nor its own identifiers (image_width) as
# anything but floats: each name is tried as a macro, which needs a name nothing has. A
# parse stops at the first that cannot be, which is left out (the names before it parsed),
# until all that is left parses. POV-Ray's start and stop are mostly waiting, so the names
# are tried in 16 parts at once.
mkdir -p "$TMP/try"
awk -v k=16 '{ print > (dir "/part" (NR % k)) }' dir="$TMP/try" "$TMP/candidates"
: >"$TMP/names"
: >"$TMP/reserved"
for _ in $(seq 100); do
    parts=$(cd "$TMP/try" && ls | grep -v '\.')
    [ -n "$parts" ] || break
    for p in $parts; do
        awk '{ printf "#macro %s() 1 #end\n", $1 }' "$TMP/try/$p" >"$TMP/scene/try_$p.pov"
        (pov "try_$p.pov" 1 1 "+O$TMP/try/$p.png" >"$TMP/try/$p.log" 2>&1; echo $? >"$TMP/try/$p.rc") &
    done
    wait
    for p in $parts; do
        if [ "$(cat "$TMP/try/$p.rc")" = 0 ]; then
            cat "$TMP/try/$p" >>"$TMP/names"
            rm "$TMP/try/$p"
            continue
        fi
        line=$(sed -n "s/^File '.*try_$p.pov' line \([0-9]*\):.*/\1/p" "$TMP/try/$p.log" | head -1)
        if [ -z "$line" ]; then # not a name POV-Ray refused: say why, and stop trying these
            sed 's/^/# /' "$TMP/try/$p.log" | tail -5
            cat "$TMP/try/$p" >>"$TMP/untried"
            rm "$TMP/try/$p"
            continue
        fi
        head -n $((line - 1)) "$TMP/try/$p" >>"$TMP/names"
        sed -n "${line}p" "$TMP/try/$p" >>"$TMP/reserved"
        tail -n +$((line + 1)) "$TMP/try/$p" >"$TMP/try/$p.rest"
        mv "$TMP/try/$p.rest" "$TMP/try/$p"
        [ -s "$TMP/try/$p" ] || rm "$TMP/try/$p"
    done
    rm -f "$TMP/try/"*.*
done
LC_ALL=C sort -o "$TMP/names" "$TMP/names"
awk '{ printf "#macro %s() 1 #end\n", $1 }' "$TMP/names" >"$TMP/scene/decl.pov"
n=$(grep -c . "$TMP/names")
[ ! -s "$TMP/untried" ] || not_ok "$(grep -c . "$TMP/untried") names could not be tried: POV-Ray failed without naming a line"
echo "# POV-Ray's reserved words among them (left out): $(tr '\n' ' ' <"$TMP/reserved")"
check_log "$TMP/decl.log" "$n names to declare (of $(grep -c . "$TMP/candidates"); $(grep -c . "$TMP/reserved") of POV-Ray's own left out) all parse as a scene's" \
    bash -c "$(declare -f pov); TMP='$TMP' ROOT='$ROOT' TABLES='$TABLES' pov decl.pov 1 1 >'$TMP/decl.log' 2>&1"

# 3. The scenes: every name declared before and after the include, then every public macro.
declare_as() { # KIND WHEN: the declarations, one a line (after the include, a function is
    # #undef'd first: POV-Ray declares no function twice)
    case "$1" in
    float) awk '{ printf "#declare %s = 1;\n", $1 }' "$TMP/names" ;;
    vector) awk '{ printf "#declare %s = <1, 2, 3>;\n", $1 }' "$TMP/names" ;;
    function) awk -v w="$2" '{ printf "%s#declare %s = function { 1 }\n", (w == "after" ? "#undef " $1 " " : ""), $1 }' "$TMP/names" ;;
    macro) awk '{ printf "#macro %s() 1 #end\n", $1 }' "$TMP/names" ;;
    esac
}
scene() { # KIND ALL: the scene (ALL: every public macro, water and all; else the bow alone)
    cat <<POV
#version 3.7;
global_settings { assumed_gamma 1 }
#include "names_$1_before.inc"
#include "iris.inc"
#include "names_$1_after.inc"
Iris_Sun(<0, 0.3, -1>, 3 * Iris_Sunlight(<0, 0.3, -1>))
Iris_Camera(<0, 2, 0>, <0, 330, 1000>, 100)
POV
    if [ "$2" = all ]; then
        cat <<'POV'
Iris_Water(0.5, box { <-3000, -1, 200>, <3000, 1, 3000> })
Iris_Rain_Map(box { <-2200, 0, 400>, <2200, 900, 800> }, Iris_Eye, 0.0025, "rain_curtain.df3")
Iris_Rain_Fn(box { <-2200, 0, 900>, <2200, 900, 1000> }, Iris_Eye, 0.001, function { 0.5 + 0.5 * sin(x / 100) })
Iris_Rain(Iris_Bow_Shell(<0, 2, 0>, 1100, 1300), Iris_Eye, 0.001)
POV
    else
        echo 'Iris_Rain(box { <-2200, 0, 400>, <2200, 900, 800> }, Iris_Eye, 0.0025)'
    fi
    cat <<'POV'
plane { y, 0 pigment { Iris_Colour(rgb <0.13, 0.22, 0.06>) } finish { Iris_Matte } }
sky_sphere { pigment { gradient y color_map { [0 Iris_Colour(rgb <0.22, 0.24, 0.28>)] [1 rgb <0.07, 0.07, 0.09>] } } }
POV
}
# The passes iris renders, each as plain POV-Ray (the preview first).
passes=("" "Declare=Iris__Pass_Kind=0" "Declare=Iris__Pass_Kind=1" "Declare=Iris__Pass_Kind=1 Declare=Iris__Pass_Phi=1"
    "Declare=Iris__Pass_Kind=1 Declare=Iris__Pass_Fine=1"
    "Declare=Iris__Pass_Kind=2 Declare=Iris__Pass=0" "Declare=Iris__Pass_Kind=3" "Declare=Iris__Pass_Kind=4"
    "Declare=Iris__Pass_Kind=2 Declare=Iris__Pass=0 Declare=Iris__Light=1")
variant() { # KIND: its checks, as TAP lines
    kind=$1
    declare_as "$kind" before >"$TMP/scene/names_${kind}_before.inc"
    declare_as "$kind" after >"$TMP/scene/names_${kind}_after.inc"
    scene "$kind" all >"$TMP/scene/all_$kind.pov"
    fails=""
    for i in "${!passes[@]}"; do
        read -r -a d <<<"${passes[$i]}"
        (pov "all_$kind.pov" 16 12 "+O$TMP/all_$kind$i.png" ${d[@]+"${d[@]}"} >"$TMP/all_$kind$i.log" 2>&1
            echo $? >"$TMP/all_$kind$i.rc") &
        [ $((i % 4)) != 3 ] || wait # four at a time
    done
    wait
    for i in "${!passes[@]}"; do
        [ "$(cat "$TMP/all_$kind$i.rc")" = 0 ] ||
            fails="$fails [${passes[$i]:-preview}: $(grep -m1 -A1 'Parse Error' "$TMP/all_$kind$i.log" | tr '\n' ' ' | tr -s ' ' | cut -c1-200)]"
    done
    check "$n names declared as ${kind}s before and after the include: every public macro parses and renders with plain POV-Ray in all ${#passes[@]} kinds of pass${fails:+ (failed:$fails)}" \
        test -z "$fails"
    # Through iris: the bow in view, located.
    scene "$kind" bow >"$TMP/scene/bow_$kind.pov"
    if AA=0 JOBS=2 "$ROOT/tests/lib/render.sh" "$TMP/scene/bow_$kind.pov" 80 60 >"$TMP/iris_$kind.log" 2>&1; then
        b="$(AA=0 JOBS=2 band_dir "$TMP/scene/bow_$kind.pov" 80 60)/bows.txt"
        fit=$(sed -n 's/^fitted=//p' "$b" 2>/dev/null) share=$(sed -n 's/^primary_in_view=//p' "$b" 2>/dev/null)
        check "$n names declared as ${kind}s: iris renders the bow, its report locates the primary (bows.txt: fitted=$fit, primary_in_view=$share)" \
            awk -v f="$fit" -v s="$share" 'BEGIN { exit !(f == 1 && s > 0) }'
    else
        not_ok "$n names declared as ${kind}s: iris renders the bow ($(grep -m1 'Parse Error\|error' "$TMP/iris_$kind.log" | cut -c1-200))"
    fi
}

# The four kinds at once (POV-Ray's start and stop are mostly waiting), their checks in order.
for kind in float vector function macro; do variant "$kind" >"$TMP/variant_$kind.tap" 2>&1 & done
wait
for kind in float vector function macro; do adopt "" "$TMP/variant_$kind.tap"; done

# 4. A scene that declares one of iris.inc's private names is told which, before the
# include (a function's parameter, a macro's #local) and after it (a function's parameter,
# caught by the first public macro called).
guard() { # DESCRIPTION NAME BEFORE AFTER: the scene's parse fails saying NAME
    cat >"$TMP/scene/guard.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1 }
$3
#include "iris.inc"
$4
Iris_Sun(<0, 0.3, -1>, 1)
POV
    if pov guard.pov 1 1 >"$TMP/guard.log" 2>&1; then
        not_ok "$1: the scene is refused (it parsed)"
    else
        # (POV-Ray folds its messages at 80 columns)
        msg=$(tr '\n' ' ' <"$TMP/guard.log" | tr -s ' ' | grep -o "iris.inc: the scene declares [^ ]*, which iris.inc uses internally: rename it" | head -1)
        check "$1: refused with \"${msg:-$(grep -m1 -A1 'Error' "$TMP/guard.log" | tr '\n' ' ' | cut -c1-160)}\"" \
            test "$msg" = "iris.inc: the scene declares $2, which iris.inc uses internally: rename it"
    fi
}
arg=$(echo "$guarded" | head -1)
arg=${arg:-Iris__Arg_D} # (an iris.inc without the list: the name it would have)
guard "a function parameter's name ($arg) declared before the include" "$arg" "#declare $arg = 1;" ""
guard "a function parameter's name ($arg) declared after the include" "$arg" "" "#declare $arg = <1, 2, 3>;"
guard "a macro's #local (Iris__Lo) declared as a macro before the include" Iris__Lo "#macro Iris__Lo() 1 #end" ""

# 3. A scene's #default never reaches iris.inc's own surfaces (POV-Ray's
# textures/normals/normmap.pov gives a normal's bump_size alone, which is an error on a
# surface with no normal of its own; a default reflection or highlight would show the rain's
# container): with the rain nearly clear, the image is the one without rain.
cat >"$TMP/scene/defaults.pov" <<'EOF2'
#version 3.7;
global_settings { assumed_gamma 1 }
#default { normal { bump_size 1.5 } finish { phong 0.8 phong_size 20 reflection 0.3 specular 0.5 } }
#include "iris.inc"
camera { location <0, 1, -5> look_at <0, 1, 0> angle 60 }
light_source { <5, 10, -10> rgb 1 }
Iris_Sun(<0.3, 0.6, -1>, 1)
Iris_Water(0.01, box { <-1, -1, -1>, <1, 1, 1> })
plane { y, 0 pigment { checker rgb 0.2 rgb 0.8 } normal { bumps 0.3 scale 0.2 } }
sky_sphere { pigment { rgb <0.3, 0.5, 0.9> } }
#ifndef (No_Rain) Iris_Rain(sphere { <0, 1, 0>, 2 }, <0, 1, -5>, 1e-9) #end
EOF2
if pov defaults.pov 80 60 +FE "+O$TMP/defaults_rain.exr" >"$TMP/defaults.log" 2>&1 &&
    pov defaults.pov 80 60 +FE "+O$TMP/defaults_dry.exr" Declare=No_Rain=1 >>"$TMP/defaults.log" 2>&1; then
    read -r _ mean _ max _ < <("$BIN/deltae" "$TMP/defaults_rain.exr" "$TMP/defaults_dry.exr")
    check "a scene's #default (a normal's bump_size, reflection, highlights): the nearly clear rain's image is the dry one's (CIEDE2000 mean $mean, max $max < 0.01)" \
        awk -v m="$max" 'BEGIN { exit !(m + 0 == m && m < 0.01) }'
else
    not_ok "a scene's #default (a normal's bump_size, reflection, highlights) parses with iris.inc ($(grep -m1 -A1 'Parse Error' "$TMP/defaults.log" | tr '\n' ' ' | cut -c1-160))"
fi
tap_status
