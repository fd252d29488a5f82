#!/bin/bash
# compositor_options.sh — the compositor's options no other test exercises, each against
# what it must do: --cmf (another CIE table: its x and z swapped swap every band's X and Z
# weight, Y unchanged) and --d65 given as the default it names (the same weights).
. "$(dirname "$0")/../lib/lib.sh"
scratch
CO=$BIN/compositor
D=$ROOT/data
weights() { "$CO" --bands "$TABLES/bands.csv" --compose "$TABLES/compose.csv" --weights "$1" "${@:2}" >"$1.log" 2>&1; }
weights "$TMP/w.csv"
check_log "$TMP/w.csv.log" "the compositor writes its band weights (--weights)" test -s "$TMP/w.csv"
awk -F, 'NR == 1 { print; next } { print $1 "," $4 "," $3 "," $2 }' "$D/cie1931_2deg_1nm.csv" >"$TMP/swapped.csv"
weights "$TMP/ws.csv" --cmf "$TMP/swapped.csv"
check_log "$TMP/ws.csv.log" "... and with --cmf naming another CIE table" test -s "$TMP/ws.csv"
check "--cmf with x and z swapped: every band's X weight is the default's Z, its Z the default's X, its Y the same" \
    bash -c "[ \"\$(csv_select '$TMP/ws.csv' X)\" = \"\$(csv_select '$TMP/w.csv' Z)\" ] &&
             [ \"\$(csv_select '$TMP/ws.csv' Z)\" = \"\$(csv_select '$TMP/w.csv' X)\" ] &&
             [ \"\$(csv_select '$TMP/ws.csv' Y)\" = \"\$(csv_select '$TMP/w.csv' Y)\" ] && [ -n \"\$(csv_select '$TMP/w.csv' X)\" ]"
weights "$TMP/wd.csv" --cmf "$D/cie1931_2deg_1nm.csv" --d65 "$D/cie_d65_1nm.csv"
check "--cmf and --d65 naming the data folder's own tables give the default's weights" cmp -s "$TMP/w.csv" "$TMP/wd.csv"
weights "$TMP/wm.csv" --cmf "$TMP/missing.csv"
rc=$?
check_log "$TMP/wm.csv.log" "--cmf naming no file: exit 2 ($rc), the file named, no weights written" \
    bash -c "[ $rc -eq 2 ] && grep -q 'missing.csv' '$TMP/wm.csv.log' && ! test -e '$TMP/wm.csv'"
tap_status
