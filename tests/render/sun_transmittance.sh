#!/bin/bash
# sun_transmittance.sh — iris.inc's sunlight through the rain (Iris__Sun_T), evaluated by
# POV-Ray itself at points inside three rains, against the transmittance worked out
# independently: in closed form for a box and a spherical shell of uniform rain (the
# chord along the sun, from the geometry, in awk), and by a 4000-step sum in SDL for
# raingen's df3 curtain. The rain passes no longer trace shadow rays through the rain, so
# this is what dims the sunlight reaching every drop.
. "$(dirname "$0")/../lib/lib.sh"
scratch
TABLES=${TABLES:-$ROOT/build/tables}
"$BIN/raingen" --out "$TMP" >/dev/null || not_ok "raingen writes rain_curtain.df3"

# sample N: POV-Ray writes "case x y z T" lines (T from Iris__Sun_T with N points), and
# for the curtain "ref" lines (a fine sum along the same ray).
sample() {
    cat >"$TMP/t.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1 }
#declare Iris_Sun_Samples = $1;
#include "iris.inc"
#declare L = vnormalize(<0.3, 0.45, -1>);
#declare K = 0.004;  // extinction per metre at density 1
#fopen Out "t.txt" write
// Uniform rain in a box: T = exp(-K * the distance to the box's face along L).
#declare Box_T = Iris__Sun_T(<-2200, 0, 400>, <2200, 950, 800>, L, K, function { 1 })
// Uniform rain in a spherical shell (radii 200 and 600 about the origin), as the test
// scenes' Iris_Rain draws it: the density is the inside of the shape.
#declare Shell = difference { sphere { 0, 600 } sphere { 0, 200 } }
#declare In = function { pattern { object { Shell } } }
#declare Shell_T = Iris__Sun_T(<-600, -600, -600>, <600, 600, 600>, L, K, function { In(x, y, z) })
// raingen's curtain over the default scene's box.
#declare Lo = <-2200, 0, 400>; #declare Size = <4400, 950, 400>;
#declare Map = function { pattern { density_file df3 "rain_curtain.df3" interpolate 1 scale Size translate Lo } }
#declare Map_T = Iris__Sun_T(Lo, Lo + Size, L, K, Map)
#declare R = seed(7);
#for (I, 1, 12)
  #declare P = <-2000 + 4000 * rand(R), 950 * rand(R), 400 + 400 * rand(R)>;
  #write (Out, "box ", vstr(3, P, " ", 0, 6), " ", str(Box_T(P.x, P.y, P.z), 0, 12), "\n")
  #declare Q = vrotate(<0, 0, 210 + 380 * rand(R)>, <180 * rand(R) - 90, 360 * rand(R), 0>);
  #write (Out, "shell ", vstr(3, Q, " ", 0, 6), " ", str(Shell_T(Q.x, Q.y, Q.z), 0, 12), "\n")
  #write (Out, "map ", vstr(3, P, " ", 0, 6), " ", str(Map_T(P.x, P.y, P.z), 0, 12), "\n")
  // The same ray summed in 4000 steps up to where it leaves the box.
  #declare D = 1e30;
  #if (L.x > 0) #declare D = min(D, (Lo.x + Size.x - P.x) / L.x); #else #declare D = min(D, (Lo.x - P.x) / L.x); #end
  #if (L.y > 0) #declare D = min(D, (Lo.y + Size.y - P.y) / L.y); #end
  #if (L.z < 0) #declare D = min(D, (Lo.z - P.z) / L.z); #end
  #declare Tau = 0;
  #for (J, 0, 3999)
    #declare S = P + (J + 0.5) / 4000 * D * L;
    #declare Tau = Tau + K * D / 4000 * Map(S.x, S.y, S.z);
  #end
  #write (Out, "ref ", vstr(3, P, " ", 0, 6), " ", str(exp(-Tau), 0, 12), "\n")
#end
#fclose Out
POV
    (cd "$TMP" && rm -f t.txt && "$BIN/iris" --povray +L"$ROOT/povinc" +L"$TABLES" +L"$TMP" +It.pov +W1 +H1 -D -F -GA \
        2>"$TMP/pov.log") && [ -s "$TMP/t.txt" ]
}

# worst CASE: the largest |ln T - ln T_exact| over the case's points (optical depth).
worst() {
    awk -v c="$1" '
    function exit_box(p, l, lo, hi,   d, a, t) { d = 1e30
        for (a = 1; a <= 3; a++) if (l[a] != 0) { t = ((l[a] > 0 ? hi[a] : lo[a]) - p[a]) / l[a]; if (t < d) d = t }
        return d }
    # The length of the ray p + s l (s > 0) inside a sphere of radius r about the origin.
    function in_sphere(p, l, r,   b, c0, disc, s0, s1) {
        b = p[1] * l[1] + p[2] * l[2] + p[3] * l[3]; c0 = p[1] ^ 2 + p[2] ^ 2 + p[3] ^ 2 - r * r
        disc = b * b - c0; if (disc <= 0) return 0
        s0 = -b - sqrt(disc); s1 = -b + sqrt(disc); if (s0 < 0) s0 = 0
        return s1 > s0 ? s1 - s0 : 0 }
    BEGIN { k = 0.004; ln = sqrt(0.3 ^ 2 + 0.45 ^ 2 + 1); l[1] = 0.3 / ln; l[2] = 0.45 / ln; l[3] = -1 / ln
        lo[1] = -2200; lo[2] = 0; lo[3] = 400; hi[1] = 2200; hi[2] = 950; hi[3] = 800; w = 0 }
    $1 == "map" { m[$2 " " $3 " " $4] = $5 }
    $1 == "ref" && c == "map" { e = log(m[$2 " " $3 " " $4]) - log($5); if (e < 0) e = -e; if (e > w) w = e }
    $1 == c && c != "map" {
        p[1] = $2; p[2] = $3; p[3] = $4
        if (c == "box") tau = k * exit_box(p, l, lo, hi)
        else tau = k * (in_sphere(p, l, 600) - in_sphere(p, l, 200))
        e = log($5) + tau; if (e < 0) e = -e; if (e > w) w = e }
    END { printf "%.6f\n", w }' "$TMP/t.txt"
}
# below DESCRIPTION VALUE LIMIT: passes when VALUE < LIMIT.
below() { check "$1" awk -v e="$2" -v l="$3" 'BEGIN { exit !(e < l) }'; }

if sample 8; then
    b=$(worst box) s=$(worst shell) m=$(worst map)
    below "uniform rain in a box, 8 points: optical depth to the sun within 1e-6 of the closed form (worst $b)" "$b" 1e-6
    # The midpoint rule on the shell's edges: at most half a step's depth per edge the ray
    # crosses (up to three), 0.004 x chord / 8 / 2 each.
    below "uniform rain in a spherical shell, 8 points: optical depth within the midpoint rule's bound, 3 x 0.004 x 1200 / 16 = 0.9 (worst $s)" "$s" 0.9
    below "raingen's curtain, 8 points: optical depth within 0.02 of a 4000-step sum, iris.inc's stated 2 % (worst $m)" "$m" 0.02
else
    not_ok "POV-Ray evaluates Iris__Sun_T ($(tail -3 "$TMP/pov.log"))"
fi
if sample 512; then
    s=$(worst shell) m=$(worst map)
    below "spherical shell, 512 points: optical depth within 0.01 of the closed form (worst $s)" "$s" 0.01
    below "raingen's curtain, 512 points: optical depth within 1e-3 of a 4000-step sum (worst $m)" "$m" 1e-3
else
    not_ok "POV-Ray evaluates Iris__Sun_T with 512 points ($(tail -3 "$TMP/pov.log"))"
fi
# Bad settings are refused with a message naming them (POV-Ray wraps its messages, at a
# column that depends on the path before them: the lines are joined first).
for bad in "Iris_Sun_Samples 2.5 Iris_Sun_Samples=2\\.50* is not a whole number" \
    "Iris_Rain_Samples 0 Iris_Rain_Samples=0\\.0* is not a whole number 1\\.\\.256" \
    "Iris_Rain_Samples 400 Iris_Rain_Samples=400\\.0* is not a whole number 1\\.\\.256"; do
    read -r name value message <<<"$bad"
    printf '#version 3.7;\n#declare %s = %s;\n#include "iris.inc"\n' "$name" "$value" >"$TMP/bad.pov"
    if (cd "$TMP" && ! "$BIN/iris" --povray +L"$ROOT/povinc" +L"$TABLES" +Ibad.pov +W1 +H1 -D -F -GS -GR 2>bad.log) &&
        tr '\n' ' ' <"$TMP/bad.log" | tr -s ' ' | grep -q "$message"; then
        ok "$name=$value is refused with a message naming it"
    else
        not_ok "$name=$value is refused with a message naming it ($(grep -i error "$TMP/bad.log" | head -1))"
    fi
done
tap_status
