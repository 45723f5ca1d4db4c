#!/bin/sh
# debrief-plant.sh - `debrief FILE' (and --csv) records a plant's starts,
# one each engine started, by the engine's name: its mode, outcome and
# reason, its settings (the plant file's set lines), its faults (the
# plant's for that engine), its alarms, events and metrics, as for one
# engine; `start all' then `run', as a session does.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-dbp.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
sed 's|= \.\./|= '"$top"'/scenarios/|' "$top/scenarios/plants/gensets-4.ini" |
	awk '{ print } /^\[engine G3\]$/ { print "set = control.mode pid" }' >"$tmp/p.ini"

"$airstart" -q -c "plant $tmp/p.ini; inject misfire all engine G2; start all; run 30 s; debrief $tmp/d.txt; debrief --csv $tmp/d.csv" </dev/null >"$tmp/o" 2>&1 ||
	bad "session: $(cat "$tmp/o")"
grep -q '^airstart debrief: scenario .*, 4 starts, ' "$tmp/d.txt" || bad "heading: $(head -1 "$tmp/d.txt")"
for e in G1 G3 G4; do
	grep -q "^start [1-4]  $e  attempt 1  [a-z]*  success: running on its own" "$tmp/d.txt" || bad "no start of $e: $(grep '^start' "$tmp/d.txt")"
done
grep -q '^start [1-4]  G2  attempt 1  onoff  failure: ' "$tmp/d.txt" || bad "no failed start of G2: $(grep '^start' "$tmp/d.txt")"
grep -q '^start [1-4]  G3  attempt 1  pid  success' "$tmp/d.txt" || bad "G3's mode: $(grep '^start' "$tmp/d.txt")"
sed -n '/^start [1-4]  G3 /,/^$/p' "$tmp/d.txt" >"$tmp/g3"
grep -q '^  settings  control.mode pid$' "$tmp/g3" || bad "G3's settings: $(cat "$tmp/g3")"
sed -n '/^start [1-4]  G2 /,/^$/p' "$tmp/d.txt" >"$tmp/g2"
grep -q '^  faults    #1 misfire 1,2,3,4,5,6,7,8,9$' "$tmp/g2" || bad "G2's faults: $(head -4 "$tmp/g2")"
grep -q '^    air_used_kg  *[0-9.]* kg$' "$tmp/g2" || bad "G2's metrics: $(cat "$tmp/g2")"
grep -q '^     1  gas-warning  raised ' "$tmp/g2" || bad "G2's alarms: $(cat "$tmp/g2")"
grep -q '^       0.000 s  fault  *#1 misfire' "$tmp/g2" || bad "G2's events: $(cat "$tmp/g2")"
grep -q 'misfire' "$tmp/g3" && bad "G3 has G2's fault: $(cat "$tmp/g3")"
python3 - "$tmp/d.csv" <<'PY' || bad "debrief --csv: $(cat "$tmp/d.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 4, rows
by = {r["engine"]: r for r in rows}
assert sorted(by) == ["G1", "G2", "G3", "G4"], sorted(by)
assert all(r["attempt"] == "1" for r in rows), rows
assert by["G3"]["mode"] == "pid" and by["G3"]["settings"] == "control.mode pid"
assert by["G2"]["outcome"] == "failure" and "misfire" in by["G2"]["faults"]
assert int(by["G2"]["alarms"]) >= 2 and int(by["G2"]["events"]) > 5
assert float(by["G1"]["air_used_kg"]) > 1
PY
exit $fail
