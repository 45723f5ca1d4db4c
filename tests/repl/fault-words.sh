#!/bin/sh
# fault-words.sh - one wording of when a fault applies: the same fault
# reads the same in `inject''s confirmation and in `faults' for one engine
# and for one engine of a plant (its name before it), prepared and in a
# start (due, since, until), in the single engine's words.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-fwords.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

for f in "misfire 2 at 1 s" "misfire 2 at 1.5 s for 2 s" "friction 1.5 on fuel-on + 0.5 s" \
	"misfire 3 when speed > 100 rpm and time > 1 s" "starter-wear 0.8 for 3 s" \
	"misfire 4 on ignition"; do
	"$airstart" -q -c "inject $f; faults" </dev/null >"$tmp/one" 2>&1
	"$airstart" -q -c "plant $G; inject $f engine G1; faults" </dev/null 2>&1 |
		sed -n 's/^G1   //p' >"$tmp/pl"
	cmp -s "$tmp/one" "$tmp/pl" || bad "'$f' prepared reads differently: $(cat "$tmp/one") | $(cat "$tmp/pl")"
	"$airstart" -c "inject $f" </dev/null 2>&1 | sed -n 's/^fault #1 prepared: \(.*\), in every start$/\1/p' >"$tmp/c1"
	"$airstart" -c "plant $G; inject $f engine G1" </dev/null 2>&1 | sed -n 's/^G1: fault #1 prepared: \(.*\), in every start of G1$/\1/p' >"$tmp/c2"
	[ -s "$tmp/c1" ] && cmp -s "$tmp/c1" "$tmp/c2" || bad "'$f' confirmed differently: $(cat "$tmp/c1") | $(cat "$tmp/c2")"
done
# in a start: the same state words (the plant's start runs to its outcome)
"$airstart" -q -c "inject misfire 2 at 1 s for 2 s; start; run; faults" </dev/null 2>&1 >"$tmp/s1"
"$airstart" -q -c "plant $G; inject misfire 2 at 1 s for 2 s engine G1; start G1; run; faults" </dev/null 2>&1 | sed -n 's/^G1   //p' >"$tmp/s2"
grep -q '^#1   expired ' "$tmp/s1" && grep -q '^#1   expired ' "$tmp/s2" || bad "expired: $(cat "$tmp/s1") | $(cat "$tmp/s2")"
"$airstart" -q -c "inject misfire 2 on ignition; start; run; faults" </dev/null 2>&1 >"$tmp/s3"
"$airstart" -q -c "plant $G; inject misfire 2 on ignition engine G1; start G1; run; faults" </dev/null 2>&1 | sed -n 's/^G1   //p' >"$tmp/s4"
# (the plant's bottle is not the single engine's: the times differ)
sed -i 's/[0-9][0-9]*\.[0-9]*/N/g' "$tmp/s3" "$tmp/s4"
cmp -s "$tmp/s3" "$tmp/s4" || bad "on ignition in a start: $(cat "$tmp/s3") | $(cat "$tmp/s4")"
exit $fail
