#!/bin/sh
# blackout.sh - `blackout' from the REPL: the shipped four generator sets
# recover (the events carry the engines' names, the outcome names the
# engines that run and the receivers), `expect' reads the blackout.*
# answers, `--csv -' is one table python3's csv module reads, --table
# counts the recoveries with and without the compressors, `reset' makes
# the plant again, and a bad [pms] section fails with FILE:LINE.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-blackout.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini
F=$top/scenarios/plants/ferry.ini

"$airstart" -c "plant $G; blackout; status" </dev/null >"$tmp/b" 2>&1 || bad "blackout: exit $?: $(cat "$tmp/b")"
for e in G1 G2 G3 G4; do
	grep -q "^ *0.000 s  $e  *start  " "$tmp/b" || bad "no start event of $e at 0 s: $(head -20 "$tmp/b")"
	grep -q "^ *[0-9.]* s  $e  *success  " "$tmp/b" || bad "no success event of $e"
	grep -q "^$e  *genset  *RUNNING" "$tmp/b" || bad "status after the blackout: $e not running"
done
grep -q "^4 of 4 standby engines running (4 needed: recovered); the first ran at [0-9.]* s, the last at [0-9.]* s; receivers R1 [0-9.]* bar, R2 [0-9.]* bar; air used [0-9.]* kg$" "$tmp/b" || bad "outcome line: $(tail -n 5 "$tmp/b")"
# the events in time order
awk '/^ *[0-9.]+ s  / {if ($1 + 0 < last) {print "out of order: " $0; exit 1}; last = $1 + 0}' "$tmp/b" || bad "events out of order"

"$airstart" -q -c "plant $G; blackout; expect blackout.running == 4; expect blackout.failed == 0; expect blackout.first_run_s < 10 s; expect blackout.receiver_min_bar > 15 bar" </dev/null >"$tmp/e" 2>&1 || bad "expect after blackout: $(tail -n 2 "$tmp/e")"
"$airstart" -q -c "plant $G; blackout; expect blackout.running == 3" </dev/null >"$tmp/e2" 2>&1 && bad "expect blackout.running == 3 passed"
"$airstart" -q -c "plant $G; expect blackout.running == 4" </dev/null >"$tmp/e3" 2>&1 && bad "expect before any blackout passed"

# --csv -: a row per engine, read by python's csv module
"$airstart" -q -c "plant $F; blackout --csv -" </dev/null >"$tmp/c.csv" 2>"$tmp/c.err" || bad "blackout --csv -: $(cat "$tmp/c.err")"
python3 - "$tmp/c.csv" <<'EOT' || bad "blackout --csv: $(cat "$tmp/c.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["engine"] for r in rows] == ["P1", "P2", "G1", "G2", "G3"], rows
assert all(len(r) == 10 for r in rows)
ran = [r["engine"] for r in rows if r["ran"] == "1"]
assert ran == ["G1", "G2"], ran          # needed 2 of G1 G2 G3, staggered
assert rows[0]["asked"] == "0" and rows[0]["t_run_s"] == ""
g1, g2 = float(rows[2]["t_run_s"]), float(rows[3]["t_run_s"])
assert 4.5 < g2 - g1 < 5.5, (g1, g2)     # delay = 5 s
assert float(rows[2]["air_used_kg"]) > 1
EOT
"$airstart" -q -c "plant $G; blackout --csv $tmp/f.csv" </dev/null >"$tmp/f.out" 2>&1 || bad "blackout --csv FILE: $(cat "$tmp/f.out")"
[ "$(head -n 1 "$tmp/f.csv")" = "engine,role,standby,asked,attempts,blow_throughs,ran,t_run_s,air_used_kg,why" ] || bad "csv header: $(head -n 1 "$tmp/f.csv")"
grep -q "^4 of 4 standby" "$tmp/f.out" || bad "blackout --csv FILE prints no outcome: $(cat "$tmp/f.out")"

# --table: the count in each column, stored for expect, its CSV
"$airstart" -q -c "plant $G; blackout --table; answers blackout; expect blackout.recoveries >= 2; expect blackout.recoveries_charging >= 2" </dev/null >"$tmp/t" 2>&1 || bad "blackout --table: $(tail -n 3 "$tmp/t")"
grep -q "^recoveries: [0-9]* with the compressors off, [0-9]* with them running$" "$tmp/t" || bad "table count line: $(cat "$tmp/t")"
n=$(awk '$1 == "blackout.recoveries" {print $2}' "$tmp/t")
"$airstart" -q -c "plant $G; blackout --table --csv -" </dev/null >"$tmp/t.csv" 2>&1 || bad "blackout --table --csv -"
python3 - "$tmp/t.csv" "$n" <<'EOT' || bad "blackout --table --csv: $(cat "$tmp/t.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
off = [r for r in rows if r["compressors"] == "off"]
assert sum(int(r["recovered"]) for r in off) == int(sys.argv[2]), off
assert [int(r["recovery"]) for r in off] == list(range(1, len(off) + 1))
assert "receiver_R1_bar" in rows[0] and "t_first_s" in rows[0]
assert {r["compressors"] for r in rows} == {"off", "running"}
EOT

# reset makes the plant again: engines at rest, receivers as filled
"$airstart" -q -c "plant $G; blackout; reset; status; air" </dev/null >"$tmp/r" 2>&1 || bad "reset after blackout: $(cat "$tmp/r")"
[ "$(grep -c '^G[1-4]  *genset  *READY' "$tmp/r")" -eq 4 ] || bad "reset left engines running: $(cat "$tmp/r")"
grep -q '^receiver R1 .* 30.00 bar' "$tmp/r" || bad "reset left the receivers drawn: $(cat "$tmp/r")"

# blackout --live begins the same sequence and returns; run carries it to
# the same events and outcome, a staggered one too (ferry.ini); run 1 s at
# a time brings the presses as the clock passes them; the answers come
# with the run that ends it
for P in "$G" "$top/scenarios/plants/ferry.ini"; do
	"$airstart" -c "plant $P; inject misfire all engine G2; blackout" </dev/null >"$tmp/l0" 2>&1 || bad "blackout: $(cat "$tmp/l0")"
	"$airstart" -c "plant $P; inject misfire all engine G2; blackout --live; run" </dev/null >"$tmp/l1" 2>&1 || bad "blackout --live; run: $(cat "$tmp/l1")"
	grep -q '^blackout at t = 0.000 s: the power management system.s sequence begins (run carries it)$' "$tmp/l1" || bad "--live: $(head -3 "$tmp/l1")"
	grep -v '^blackout at t = ' "$tmp/l1" | cmp -s "$tmp/l0" - || bad "$P: --live; run differs from blackout: $(grep -v '^blackout at' "$tmp/l1" | diff "$tmp/l0" - | head -4)"
done
"$airstart" -c "plant $top/scenarios/plants/ferry.ini; blackout --live; run 1 s; status; answers; run 6 s; status" </dev/null >"$tmp/l2" 2>&1 || bad "--live, stepped: $(cat "$tmp/l2")"
sed -n '1,/^t = 1.000 s$/p' "$tmp/l2" >"$tmp/l2a"
grep -qE '^ +0\.000 s  PMS ' "$tmp/l2a" || bad "no PMS press by 1 s: $(cat "$tmp/l2a")"
grep -q 'standby engines running' "$tmp/l2a" && bad "the outcome at 1 s: $(cat "$tmp/l2a")"
grep -q 'no answers yet' "$tmp/l2" || bad "answers before the end: $(cat "$tmp/l2")"
[ "$(grep -c '^G[1-3]  *genset  *READY' "$tmp/l2a")" -ge 1 ] || bad "every set pressed at once though staggered: $(cat "$tmp/l2a")"
"$airstart" -q -k -c "plant $G; blackout --live; blackout; blackout --live --table" </dev/null >"$tmp/l3" 2>&1 && bad "a second blackout passed"
grep -q 'blackout: a blackout is under way (since t = 0.000 s); run carries it' "$tmp/l3" || bad "a second blackout: $(cat "$tmp/l3")"
grep -q 'blackout: --live begins one blackout and returns' "$tmp/l3" || bad "--live --table: $(cat "$tmp/l3")"

# errors
"$airstart" -q -c "blackout" </dev/null >"$tmp/x1" 2>&1 && bad "blackout without a plant passed"
grep -q "no plant loaded" "$tmp/x1" || bad "blackout without a plant: $(cat "$tmp/x1")"
"$airstart" -q -c "plant $G; blackout --tabel" </dev/null >"$tmp/x2" 2>&1 && bad "blackout --tabel passed"
grep -q "did you mean '--table'" "$tmp/x2" || bad "blackout --tabel: $(cat "$tmp/x2")"
sed 's/^mode = simultaneous .*/mode = simultanous/' "$G" | sed "s|\.\./c26|$top/scenarios/c26|" >"$tmp/bad.ini"
line=$(grep -n '^mode = simultanous' "$tmp/bad.ini" | cut -d: -f1)
"$airstart" -q -c "plant $tmp/bad.ini" </dev/null >"$tmp/x3" 2>&1 && bad "a bad [pms] loaded"
grep -q "bad.ini:$line: pms.mode = simultanous is not one of simultaneous, staggered; did you mean 'simultaneous'?" "$tmp/x3" || bad "bad [pms]: $(cat "$tmp/x3")"
exit $fail
