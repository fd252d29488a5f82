# pov_log.awk — POV-Ray's messages in a pass log, one a line: "warning<TAB>TEXT" or
# "error<TAB>TEXT". TEXT is the message with its wrapped lines joined (POV-Ray wraps at 80
# columns), after the file and line it names ("scene.pov line 81: "). Paths through the
# pass folder's links (scripts/pov_scene.sh) are named as the user knows them: in/scene.pov
# as ENVIRON["IRIS_SCENE"], in/dir/ as the scene's folder, in/povinc/ as IRIS_ROOT's.
# Used by render_pass.sh (a failed pass's first error) and render.sh (the warnings).
function repl(s, from, to,   i, r) {
    for (r = ""; (i = index(s, from)) > 0; s = substr(s, i + length(from))) r = r substr(s, 1, i - 1) to
    return r s
}
function named(s,   dir) {
    dir = ENVIRON["IRIS_SCENE"]
    sub(/[^\/]*$/, "", dir)
    s = repl(repl(s, "in/scene.pov", ENVIRON["IRIS_SCENE"]), "in/dir/", dir)
    return ENVIRON["IRIS_ROOT"] == "" ? s : repl(s, "in/povinc/", ENVIRON["IRIS_ROOT"] "/povinc/")
}
function flush() {
    if (msg != "") { gsub(/  +/, " ", msg); print kind "\t" named(msg) }
    msg = ""
}
# "File: isocacti.pov  Line: 81" before a render-time message: where it comes from.
/^File: .*  *Line: [0-9]+$/ {
    flush()
    where = $0
    sub(/^File: /, "", where)
    sub(/  *Line: /, " line ", where)
    where = where ": "
    next
}
# A message: "Parse Warning: ...", "File 'x.pov' line 6: Parse Error: ...", "Fatal error in
# parser: ...", "Possible Parse Error: ..." (a warning).
/^(File '[^']*' line [0-9]+: )?[A-Za-z ]*(Warning|Error|error)( in [a-z]+)?:/ {
    flush()
    line = $0
    if (sub(/^File '/, "", line)) sub(/' line /, " line ", line)
    kind = (line ~ /^[^:]*(: [^:]*)?(Warning|Possible)/) ? "warning" : "error"
    msg = where line
    where = ""
    next
}
/^ / && msg != "" { msg = msg $0; next }
{ flush(); where = "" }
END { flush() }
