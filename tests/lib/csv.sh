# csv.sh — sourced: the one way Iris' shell reads tablegen's CSVs, by column name (the
# header line), as the C does, never by position.
#   csv_rows FILE               the number of data rows (bands in bands.csv)
#   csv_select FILE COLUMN...   the named columns of every data row, comma-separated, in
#                               the order asked; exit 2 naming a column the file lacks
#   csv_value FILE ROW COLUMN   one value; ROW counts data rows from 0
csv_rows() { awk 'END { print NR - 1 }' "$1"; }
csv_select() {
    local file=$1
    shift
    awk -F, -v want="$*" 'NR == 1 {
            n = split(want, w, " ")
            for (i = 1; i <= n; i++) {
                for (j = 1; j <= NF; j++) if ($j == w[i]) c[i] = j
                if (!c[i]) { printf "csv: %s has no column %s\n", FILENAME, w[i] > "/dev/stderr"; exit 2 }
            }
            next }
        { for (i = 1; i <= n; i++) printf "%s%s", $c[i], i < n ? "," : "\n" }' "$file"
}
csv_value() { csv_select "$1" "$3" | sed -n "$(($2 + 1))p"; }
