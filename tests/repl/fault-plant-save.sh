#!/bin/sh
# fault-plant-save.sh - `save FILE' with a plant loaded writes the plant
# file, the plant's faults (an engine's, a receiver's, a compressor's, with
# their triggers and durations) in its [faults] section, and `plant FILE'
# of it gives back the same faults under the same ids; the next injected
# takes the next id; `reset' keeps them without a second copy; a bad
# [faults] line is refused with FILE:LINE.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-pfsave.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

faults="inject misfire 3 engine G2 at 1 s for 2 s; inject receiver R1 isolated on fuel-on + 0.5 s; inject receiver R2 leak 10 g/s after 3 s; inject compressor C1 failed; inject compressor C2 failed when bottle < 25 bar and time > 2 s every for 1.5 s"
"$airstart" -q -c "plant $G; $faults; faults" </dev/null >"$tmp/before" 2>&1 || bad "inject: $(cat "$tmp/before")"
"$airstart" -c "plant $G; $faults; save $tmp/p.ini" </dev/null >"$tmp/save" 2>&1 || bad "save: $(cat "$tmp/save")"
grep -q "^saved plant gensets-4 to $tmp/p.ini (5 faults in \[faults\])" "$tmp/save" || bad "save says: $(cat "$tmp/save")"
grep -q '^\[faults\]$' "$tmp/p.ini" || bad "no [faults] in: $(cat "$tmp/p.ini")"
grep -q '^\[engine G4\]$' "$tmp/p.ini" || bad "not a plant file: $(head "$tmp/p.ini")"
"$airstart" -q -c "plant $tmp/p.ini; faults" </dev/null >"$tmp/after" 2>&1 || bad "load: $(cat "$tmp/after")"
cmp -s "$tmp/before" "$tmp/after" || bad "faults after the round trip differ: $(diff "$tmp/before" "$tmp/after")"
[ "$(wc -l <"$tmp/after")" = 5 ] || bad "five faults wanted: $(cat "$tmp/after")"

# the next id, reset, and a second save reading the same
"$airstart" -c "plant $tmp/p.ini; inject misfire 2 engine G1; reset; faults; save $tmp/q.ini" </dev/null >"$tmp/next" 2>&1 || bad "next: $(cat "$tmp/next")"
grep -q '^G1: fault #6 prepared: misfire 2' "$tmp/next" || bad "next id: $(cat "$tmp/next")"
[ "$(grep -c '^[GRC][0-9]  *#' "$tmp/next")" = 6 ] || bad "reset doubled or lost faults: $(cat "$tmp/next")"
grep -q '^6 = engine G1 misfire 2$' "$tmp/q.ini" || bad "second save: $(sed -n '/faults/,$p' "$tmp/q.ini")"

# the faults act after the round trip as before it
"$airstart" -q -c "plant $G; $faults; start all; run; faults" </dev/null >"$tmp/run1" 2>&1
"$airstart" -q -c "plant $tmp/p.ini; start all; run; faults" </dev/null >"$tmp/run2" 2>&1
cmp -s "$tmp/run1" "$tmp/run2" || bad "the start differs after the round trip: $(diff "$tmp/run1" "$tmp/run2")"

# bad lines
sed 's/^3 = receiver R2/3 = receiver R9/' "$tmp/p.ini" >"$tmp/b1.ini"
"$airstart" -c "plant $tmp/b1.ini" </dev/null >"$tmp/e1" 2>&1 && bad "R9 loaded"
grep -q "b1.ini:[0-9]*: fault 3: no receiver 'R9' in plant gensets-4; did you mean 'R1'?" "$tmp/e1" || bad "R9: $(cat "$tmp/e1")"
sed 's/^3 = receiver R2.*/1 = receiver R2 isolated/' "$tmp/p.ini" >"$tmp/b2.ini"
"$airstart" -c "plant $tmp/b2.ini" </dev/null >"$tmp/e2" 2>&1 && bad "falling ids loaded"
grep -q "b2.ini:[0-9]*: fault 1 after fault 2; the ids rise" "$tmp/e2" || bad "ids: $(cat "$tmp/e2")"
exit $fail
