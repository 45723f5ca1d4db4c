#!/bin/sh
# fault-plant-when.sh - a condition of the plant's own fault comes true
# where it does, not at the end of the plant's synchronisation interval
# (50 ms) it falls in: a time lands exactly, a receiver's pressure within
# a millisecond of where a plant synchronised every millisecond sees it
# cross (before: up to 41 ms late at these levels).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-pfwhen.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini
sed 's/^sync = 50 ms.*/sync = 1 ms/; s|= \.\./|= '"$top"'/scenarios/|' "$G" >"$tmp/fine.ini"
grep -q '^sync = 1 ms' "$tmp/fine.ini" || bad "no fine plant: $(head -12 "$tmp/fine.ini")"

since() {  # PLANT FAULT: the plant time (s) the fault applied from
	"$airstart" -q -c "plant $1; inject $2; start all; run; faults" </dev/null 2>&1 |
		sed -n 's/.* since \([0-9.]*\) s.*/\1/p'
}
"$airstart" -q -c "plant $G; inject compressor C1 failed when time > 2.53 s; start all; run; faults" </dev/null >"$tmp/t" 2>&1
grep -q '^C1   #1   active     failed  *since 2\.530 s$' "$tmp/t" || bad "time > 2.53 s: $(cat "$tmp/t")"
for lvl in 29.1 25.2 23.3; do
	f="receiver R1 leak 1 g/s when bottle < $lvl bar"
	a=$(since "$G" "$f") r=$(since "$tmp/fine.ini" "$f")
	[ -n "$a" ] && [ -n "$r" ] || { bad "$lvl bar: no time ($a, $r)"; continue; }
	awk -v a="$a" -v r="$r" 'BEGIN { d = a - r; exit !(d <= 0.0015 && d >= -0.0015) }' ||
		bad "bottle < $lvl bar applied at $a s; it crosses at $r s"
done
f="compressor C2 failed when bottle < 25 bar"
a=$(since "$G" "$f") r=$(since "$tmp/fine.ini" "$f")
awk -v a="$a" -v r="$r" 'BEGIN { d = a - r; exit !(d <= 0.0015 && d >= -0.0015) }' ||
	bad "a compressor's bottle < 25 bar applied at $a s; it crosses at $r s"
exit $fail
