#!/bin/sh
# debrief-retry.sh - a blackout's retry is an attempt of its own in
# `debrief' and `debrief --csv': the shipped exercise's plant, where G2
# fails to fire, is blown through and pressed again within the one
# `blackout' command; the debrief lists G2's first and second attempts,
# each with its own outcome, events and air, in the order of their
# buttons (G1 and G2 pressed at once: by name), numbered 1 and 2; the
# second from the receivers the first (and the blow-through) left, and
# their air with the blow-through's what the blackout's outcome says G2
# used.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-dbr.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "plant $top/scenarios/exercises/blackout-failed-set.ini; inject misfire all engine G2; blackout; debrief $tmp/d.txt; debrief --csv $tmp/d.csv" </dev/null >"$tmp/o" 2>&1 ||
	bad "session: $(cat "$tmp/o")"
grep '^start' "$tmp/d.txt" >"$tmp/starts"
printf '%s\n' "start 1  G1  attempt 1  onoff  success" \
	"start 2  G2  attempt 1  onoff  failure" \
	"start 3  G2  attempt 2  onoff  failure" >"$tmp/want"
sed 's/:.*//' "$tmp/starts" | cmp -s - "$tmp/want" ||
	bad "debrief's starts: $(cat "$tmp/starts")"
grep -q '^airstart debrief: scenario .*, 3 starts, ' "$tmp/d.txt" ||
	bad "heading: $(head -1 "$tmp/d.txt")"
# each attempt its own events: a start event and its failed ignition
for k in 2 3; do
	sed -n "/^start $k /,/^\$/p" "$tmp/d.txt" >"$tmp/s$k"
	grep -q '^ *[0-9.]* s  start ' "$tmp/s$k" || bad "start $k's events: $(cat "$tmp/s$k")"
	grep -q '^ *[0-9.]* s  failure  *failed ignition' "$tmp/s$k" ||
		bad "start $k's failure event: $(cat "$tmp/s$k")"
done
g2=$(sed -n 's/^G2 .*air used \([0-9.]*\) kg$/\1/p' "$tmp/o")
[ -n "$g2" ] || bad "blackout's G2 line: $(cat "$tmp/o")"
python3 - "$tmp/d.csv" "$g2" <<'PY' || bad "debrief --csv: $(cat "$tmp/d.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
got = [(r["start"], r["engine"], r["attempt"], r["outcome"]) for r in rows]
assert got == [("1", "G1", "1", "success"), ("2", "G2", "1", "failure"),
               ("3", "G2", "2", "failure")], got
g2 = [r for r in rows if r["engine"] == "G2"]
air = [float(r["air_used_kg"]) for r in g2]
assert min(air) > 1.0 and sum(air) < float(sys.argv[2]), (air, sys.argv[2])
start = [float(r["bottle_start_bar"]) for r in g2]
end = [float(r["bottle_end_bar"]) for r in g2]
assert start[0] > end[0] > start[1] > end[1], (start, end)
PY
exit $fail
