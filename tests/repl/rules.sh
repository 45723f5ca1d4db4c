#!/bin/sh
# rules.sh - the class rules checked on a shipped plant at the REPL:
# `rules' prints a line per requirement with pass/fail and the margin and
# "N passed, M failed", exits 0, and keeps its figures for expect;
# `rules --csv -' is one rectangular CSV, units in its column names
# (python3's csv module reads it);
# `size --plant' prints the least receiver volume and the line that
# decides it, kept as size.plant.volume_m3; errors say what to do.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-rules.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini
F=$top/scenarios/plants/ferry.ini

"$airstart" -q -c "plant $G; rules; expect rules.failed == 0; expect rules.plant_needed == 12; expect rules.G1.starts >= 3" </dev/null >"$tmp/r" 2>&1 ||
	bad "rules on gensets-4: exit $?: $(cat "$tmp/r")"
grep -q '^G1 (generator set)  *>= 3 starts  *[0-9][0-9]* starts  *+[0-9][0-9]* starts pass' "$tmp/r" || bad "no G1 line: $(cat "$tmp/r")"
grep -q '^plant (worst order)  *>= 12 starts .* pass' "$tmp/r" || bad "no plant line: $(cat "$tmp/r")"
grep -q '^charge from atmospheric  *<= 60.0 min  *54.8 min  *+5.2 min pass' "$tmp/r" || bad "no charge line: $(cat "$tmp/r")"
tail -n 1 "$tmp/r" | grep -q '^9 passed, 0 failed$' || bad "last line: $(tail -n 1 "$tmp/r")"

"$airstart" -q -c "plant $G; rules; expect rules.failed == 1" </dev/null >"$tmp/e" 2>&1 && bad "expect rules.failed == 1 passed"
grep -q 'expect failed: rules.failed == 1 (actual 0)' "$tmp/e" || bad "expect's failure: $(cat "$tmp/e")"
"$airstart" -q -c "plant $G; expect rules.failed == 0" </dev/null >"$tmp/e" 2>&1 && bad "expect before rules passed"
grep -q "run 'rules' first" "$tmp/e" || bad "expect before rules: $(cat "$tmp/e")"
"$airstart" -q -c "rules" </dev/null >"$tmp/e" 2>&1 && bad "rules without a plant passed"
grep -q 'rules: no plant loaded; use plant FILE first' "$tmp/e" || bad "rules without a plant: $(cat "$tmp/e")"
"$airstart" -q -c "plant $G; rules --cvs x" </dev/null >"$tmp/e" 2>&1 && bad "rules --cvs passed"
grep -q "did you mean '--csv'\|use --csv" "$tmp/e" || bad "rules --cvs: $(cat "$tmp/e")"

"$airstart" -q -c "plant $G; rules --csv -" </dev/null >"$tmp/csv" 2>&1 || bad "rules --csv -: $(cat "$tmp/csv")"
python3 - "$tmp/csv" <<'PY' || bad "rules --csv - is not the table: $(cat "$tmp/csv")"
# one rectangular table, one header line, a row per requirement; the unit
# in every number's column name (issue 20), none in a column of its own
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], rows[1:]
assert head[:3] == ["line", "requirement", "engine"], head
assert "unit" not in head, head
assert len(body) == 9, len(body)
assert all(len(r) == len(head) for r in body)
units = ("starts", "count", "pct", "min")
nums = [n for n in head if n.split("_")[0] in ("required", "simulated", "margin")]
assert nums and all(n.rsplit("_", 1)[1] in units for n in nums), nums
col = {n: i for i, n in enumerate(head)}
for r in body:   # each line's three numbers in its unit's columns, floats
    filled = [n for n in nums if r[col[n]] != ""]
    assert len(filled) == 3 and len({n.rsplit("_", 1)[1] for n in filled}) == 1, (r, filled)
    [float(r[col[n]]) for n in filled]
g1 = body[0]
assert g1[col["engine"]] == "G1"
assert float(g1[col["required_starts"]]) == 3 and g1[col["verdict"]] == "pass"
ch = [r for r in body if r[col["rule"]] == "charge.time"][0]
assert abs(float(ch[col["simulated_min"]]) - 54.77) < 0.01 and ch[col["simulated_starts"]] == ""
rc = [r for r in body if r[col["rule"]] == "receivers.min"][0]
assert float(rc[col["required_count"]]) == 2
assert "," in g1[col["source"]]   # quoted: the source holds a comma
PY
"$airstart" -q -c "plant $G; rules --csv $tmp/t.csv" </dev/null >"$tmp/f" 2>&1 || bad "rules --csv FILE: $(cat "$tmp/f")"
grep -q "rules: wrote $tmp/t.csv" "$tmp/f" && [ "$(wc -l <"$tmp/t.csv")" -eq 10 ] || bad "rules --csv FILE: $(cat "$tmp/f")"
grep -q '^9 passed, 0 failed$' "$tmp/f" || bad "rules --csv FILE prints no table"

"$airstart" -q -c "plant $F; rules; expect rules.failed == 0; expect rules.plant_needed == 21" </dev/null >"$tmp/fr" 2>&1 || bad "rules on ferry: $(cat "$tmp/fr")"
grep -q '^P1 (clutched prop.)  *>= 6 starts' "$tmp/fr" || bad "ferry: no P1 line: $(cat "$tmp/fr")"
grep -q '^worst order of 6 tried: ' "$tmp/fr" || bad "ferry: orders: $(cat "$tmp/fr")"

"$airstart" -q -c "plant $G; size --plant; expect size.plant.found == 1; expect size.plant.volume_m3 < 2.19" </dev/null >"$tmp/s" 2>&1 || bad "size --plant: $(cat "$tmp/s")"
grep -q '^volume: [0-9]\.[0-9][0-9] m3 per receiver' "$tmp/s" || bad "size --plant gives no volume: $(cat "$tmp/s")"
grep -q '^decided by: plant (worst order)$' "$tmp/s" || bad "size --plant: no deciding line: $(cat "$tmp/s")"
tail -n 1 "$tmp/s" | grep -q '^9 passed, 0 failed$' || bad "size --plant: the table at the volume: $(cat "$tmp/s")"
"$airstart" -q -c "plant $G; size --plant --csv -" </dev/null >"$tmp/sc" 2>&1 || bad "size --plant --csv -: $(cat "$tmp/sc")"
python3 - "$tmp/sc" <<'PY' || bad "size --plant --csv -: $(cat "$tmp/sc")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 1 and rows[0]["found"] == "1"
assert 1.0 < float(rows[0]["volume_m3"]) < 2.19, rows
assert float(rows[0]["below_m3"]) < float(rows[0]["volume_m3"])
PY
"$airstart" -q -c "plant $G; size --plant --ensemble 2; expect size.plant.members == 2; expect size.plant.found == 2" </dev/null >"$tmp/en" 2>&1 || bad "size --plant --ensemble 2: $(cat "$tmp/en")"
grep -q '^      2      2   [0-9.]*   [0-9.]*   [0-9.]*   [0-9.]*   [0-9.]*$' "$tmp/en" || bad "size --plant --ensemble 2: no spread: $(cat "$tmp/en")"
"$airstart" -q -c "size --plant" </dev/null >"$tmp/e" 2>&1 && bad "size --plant without a plant passed"
grep -q 'no plant loaded' "$tmp/e" || bad "size --plant without a plant: $(cat "$tmp/e")"
# size N's own table beside a plant: the engine's sizing, a mode a row
"$airstart" -q -c "plant $G; size 3 --csv $tmp/s3" </dev/null >"$tmp/e" 2>&1 || bad "size 3 --csv: $(cat "$tmp/e")"
grep -q '^mode,starts,from_bar,found,volume_m3,' "$tmp/s3" || bad "size 3 --csv: $(cat "$tmp/s3")"
"$airstart" -q -c "plant $G; size --plant 3" </dev/null >"$tmp/e" 2>&1 && bad "size --plant 3 passed"
grep -q 'takes no count' "$tmp/e" || bad "size --plant 3: $(cat "$tmp/e")"
exit $fail
