#!/bin/bash
# cache.sh — the cache under its cap (driver/cache.c): renders of several scenes under a
# small cap keep the newest and evict the oldest; an entry a render holds is never evicted
# (a lock held by another process, and a real render in progress while another evicts);
# --cache-clean removes everything but what is locked; --cache shows it all.
. "$(dirname "$0")/../lib/lib.sh"
scratch
IRIS=$BIN/iris
C=$TMP/cache
mkdir -p "$TMP/s"
# four scenes alike but for their name: band folders of the same size
for s in a b c d e f; do cp "$ROOT/scenes/meadow.pov" "$TMP/s/$s.pov"; done
run() { # SCENE [iris options...]: a small rainless render into its own output folder
    local s=$1; shift
    "$IRIS" +I"$TMP/s/$s.pov" +W64 +H48 +O"$TMP/out/" --tables="$TABLES" --cache-dir="$C" --report="$TMP/$s.json" "$@" >"$TMP/$s.log" 2>&1
}
# the entries' scenes: a band folder as its scene's name, a table set as tables:NAME
entries() { "$IRIS" --cache-dir="$C" --cache | awk '$1 == "entry" { print $5 }' |
    sed 's|^bands/\([a-z]*\)-.*|\1|; s|^tables-\([a-z]*\)-.*|tables:\1|' | LC_ALL=C sort | tr '\n' ' '; }
mkdir -p "$TMP/out"
for s in a b c; do run "$s" --cache-max=0; sleep 1.1; done # their last uses a second apart
check "three renders with no cap keep three band folders ($(entries))" test "$(entries)" = "a b c "
bytes=$("$IRIS" --cache-dir="$C" --cache | awk '$1 == "entry" { print $2; exit }')
cap=$(awk -v b="$bytes" 'BEGIN { printf "%.6f", 2.5 * b / 1048576 }') # room for two and a half
run d --cache-max="$cap"
check_log "$TMP/d.log" "a fourth under a cap of 2.5 band folders ($cap MiB) renders (exit, composited, frames: $(outcome "$TMP/d.json"))" test "$(outcome "$TMP/d.json")" = "0 1 1"
check "... and evicts the two used least recently, keeping the newest two ($(entries))" test "$(entries)" = "c d "
check "... saying which it evicted" bash -c "grep -q 'cache: evicted bands/a-' '$TMP/d.log' && grep -q 'cache: evicted bands/b-' '$TMP/d.log'"
run c --cache-max="$cap" # c used again: now d is the older
run e --cache-max="$cap"
check "a render of c again makes it the newer: the next render evicts d, not c ($(entries))" test "$(entries)" = "c e "

# A band folder locked by another process (a render holding it) is not evicted.
lockc=$(ls -d "$C"/bands/c-*/*/ | head -1).lock
flock -o "$lockc" sleep 30 & # -o: flock alone holds it (its kill frees it)
holder=$!
sleep 0.5
run f --cache-max=0.000001
check "under a cap of one byte a render evicts all but its own and the one another holds ($(entries))" test "$(entries)" = "c f "
check "... and --cache says that one is held" bash -c "'$IRIS' --cache-dir='$C' --cache | grep -q '^entry [0-9]* [0-9]* held bands/c-'"
"$IRIS" --cache-dir="$C" --cache-clean >"$TMP/clean.log" 2>&1
check "--cache-clean removes all but the held one ($(entries))" test "$(entries)" = "c "
kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
"$IRIS" --cache-dir="$C" --cache-clean >"$TMP/clean2.log" 2>&1
check "... and once it is free, removes it too ($(entries))" test -z "$(entries)"
check "--cache then counts nothing" bash -c "'$IRIS' --cache-dir='$C' --cache | grep -q '^total 0 bytes in 0 entries'"

# A real render in progress while another renders under a cap of one byte: its band folder
# and its table set (its sidecar's: a quick one) stay, and it finishes with its image.
cp "$(scene_path rainbow)" "$TMP/s/slow.pov"
echo "--rays 20000 --seed 7" >"$TMP/s/slow.tables"
"$IRIS" +I"$TMP/s/slow.pov" +W320 +H240 +O"$TMP/out/" --cache-dir="$C" --cache-max=0 >"$TMP/slow.log" 2>&1 &
slow=$!
for i in $(seq 1 300); do # until it holds its band folder and runs its passes
    l=$(ls -d "$C"/bands/slow-*/*/.lock 2>/dev/null | head -1)
    [ -n "$l" ] && ! flock -n "$l" true && ls "$(dirname "$l")"/pass_*.log >/dev/null 2>&1 && break
    sleep 0.1
done
run a --cache-max=0.000001
running=0
kill -0 "$slow" 2>/dev/null && running=1
check "a render under a cap of one byte while another renders (still running: $running) keeps the running one's folder and table set ($(entries))" test "$(entries)" = "a slow tables:slow "
wait "$slow"
rc=$?
check_log "$TMP/slow.log" "... which finishes with its image (exit $rc)" bash -c "[ $rc -eq 0 ] && test -s '$TMP/out/slow.png'"
run b --cache-max=0.000001
check "once it has finished, the next render under that cap evicts its table set and band folder ($(entries))" test "$(entries)" = "b "
check "... and the table set's lock file with it" test -z "$(ls "$C/locks" | grep tables-)"
check "the cache's folder is where CACHE_DIR says" bash -c "'$IRIS' --cache-dir='$C' --cache | grep -qx 'folder $C'"
tap_status
