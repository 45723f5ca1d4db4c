#!/bin/sh
# plant-faults.sh - faults with a plant loaded, from the REPL: `inject
# FAULT engine NAME' lands in that engine only (its outcome moves, the
# others' do not), without the words in the engine `engine' chose, and
# says which; the receiver and compressor faults act on the plant's air
# and `air' and `status' show them; `faults' lists each by its part's
# name, `clear' removes them; bad words are refused with what is allowed;
# a snapshot carries them.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-pfault.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

# the outcomes without a fault, then with G2 misfiring
"$airstart" -c "plant $G; start all; run" </dev/null >"$tmp/ok" 2>&1 || bad "start all: $(cat "$tmp/ok")"
"$airstart" -c "plant $G; inject misfire 3 engine G2; faults; start all; run; faults" </dev/null >"$tmp/g2" 2>&1 || bad "inject engine G2: $(cat "$tmp/g2")"
grep -q '^G2: fault #1 prepared: misfire 3, from the start button, in every start of G2$' "$tmp/g2" || bad "confirmation: $(cat "$tmp/g2")"
grep -q '^G2   #1   prepared   misfire 3 ' "$tmp/g2" || bad "faults before the start: $(cat "$tmp/g2")"
grep -q '^G2   #1   active     misfire 3  *since 0.000 s' "$tmp/g2" || bad "faults after the start: $(cat "$tmp/g2")"
for e in G1 G3 G4; do
	[ "$(grep "^$e  *success" "$tmp/ok")" = "$(grep "^$e  *success" "$tmp/g2")" ] || bad "$e moved with G2's fault: $(grep "^$e " "$tmp/ok" "$tmp/g2")"
done
[ "$(grep '^G2  *success' "$tmp/ok")" != "$(grep '^G2  *success' "$tmp/g2")" ] || bad "G2's outcome did not move: $(grep '^G2 ' "$tmp/g2")"

# without the words: the engine chosen; the words before a trigger too
"$airstart" -c "plant $G; engine G3; inject friction 1.5; inject misfire 2 engine G4 at 1 s; inject engine g1 starter-wear 0.8; faults" </dev/null >"$tmp/sel" 2>&1 || bad "inject on the chosen engine: $(cat "$tmp/sel")"
grep -q '^G1: fault #3 prepared: starter-wear x0.8' "$tmp/sel" || bad "engine before the fault: $(cat "$tmp/sel")"
grep -q '^G3: fault #1 prepared: friction all x1.5' "$tmp/sel" || bad "chosen engine: $(cat "$tmp/sel")"
grep -q '^G4: fault #2 prepared: misfire 2, at 1.000 s' "$tmp/sel" || bad "engine before... : $(cat "$tmp/sel")"

# the plant's own: an isolated receiver keeps its air, a failed compressor
# does not run while the other does
"$airstart" -c "plant $G; air; inject receiver R1 isolated; inject compressor C1 failed; start all; run; air; status; faults; clear all; faults" </dev/null >"$tmp/air" 2>&1 || bad "plant faults: $(cat "$tmp/air")"
grep -q '^R1: fault #1: isolated, now (plant t = 0.000 s), until cleared$' "$tmp/air" || bad "isolated confirmation: $(cat "$tmp/air")"
r1a=$(grep '^receiver R1 ' "$tmp/air" | head -1 | awk '{print $9}')
r1b=$(grep '^receiver R1 ' "$tmp/air" | tail -1 | awk '{print $9}')
[ "$r1a" = "$r1b" ] || bad "isolated R1 went from $r1a to $r1b kg"
grep -q '^receiver R1 .* kg  isolated$' "$tmp/air" || bad "air does not say isolated: $(cat "$tmp/air")"
grep -q '^compressor C1 .* failed  charges R1 R2$' "$tmp/air" || bad "air does not say failed: $(cat "$tmp/air")"
grep -q '^compressor C2 .* running  charges R1 R2$' "$tmp/air" || bad "C2 not running: $(cat "$tmp/air")"
grep -q '^faults acting: R1 isolated, C1 failed$' "$tmp/air" || bad "status: $(cat "$tmp/air")"
grep -q '^R1   #1   active     isolated' "$tmp/air" || bad "faults: $(cat "$tmp/air")"
grep -q '^2 faults cleared$' "$tmp/air" || bad "clear all: $(cat "$tmp/air")"
[ "$(tail -n 1 "$tmp/air")" = "no faults" ] || bad "faults after clear all: $(tail -n 1 "$tmp/air")"

# the trainee's view: the gauges, not the causes
"$airstart" -q -c "plant $G; inject receiver R1 isolated; inject compressor C1 failed; view trainee; start all; run; air; status; faults" </dev/null >"$tmp/tr" 2>&1 || bad "trainee: $(cat "$tmp/tr")"
grep -q 'isolated\|failed\|faults acting' "$tmp/tr" && bad "the trainee's view shows the causes: $(cat "$tmp/tr")"
grep -q '^compressor C1 .* stopped  charges' "$tmp/tr" || bad "trainee's C1: $(cat "$tmp/tr")"
grep -q '^2 faults of the plant hidden' "$tmp/tr" || bad "trainee's faults: $(cat "$tmp/tr")"

# a leak at its rate: 0.05 kg/s for 60 s at rest is 3 kg (R2 from 67.95)
"$airstart" -q -c "plant $G; inject receiver R2 leak 50 g/s; run 60 s; air; faults" </dev/null >"$tmp/leak" 2>&1 || bad "leak: $(cat "$tmp/leak")"
grep -q '^receiver R2 .*  64.95 kg  leak 0.05 kg/s$' "$tmp/leak" || bad "leak: $(cat "$tmp/leak")"
grep -q '^R2   #1   active     leak 0.05 kg/s .*since 0.000 s; 3.000 kg let out$' "$tmp/leak" || bad "leak in faults: $(cat "$tmp/leak")"

# a trigger on the plant's clock: start all and run say when each acted
"$airstart" -c "plant $G; inject receiver R1 isolated on fuel-on; inject receiver R2 leak 0.01 kg/s at 10 s; start all; run 20 s" </dev/null >"$tmp/news" 2>&1 || bad "triggers: $(cat "$tmp/news")"
grep -q '^R1: fault #1 isolated from 4\.[23][0-9]* s$' "$tmp/news" || bad "isolated on fuel-on: $(cat "$tmp/news")"
grep -q '^R2: fault #2 leak 0.01 kg/s from 10.000 s$' "$tmp/news" || bad "leak at 10 s: $(cat "$tmp/news")"
grep -q "^R2: fault #2: leak 0.01 kg/s, at 10.000 s on the plant's clock, until cleared$" "$tmp/news" || bad "confirmation of at: $(cat "$tmp/news")"

# bad words
check() {
	"$airstart" -q -c "plant $G; $1" </dev/null >"$tmp/e" 2>&1 && bad "'$1' passed"
	grep -qF -- "$2" "$tmp/e" || bad "'$1': $(cat "$tmp/e") (wanted: $2)"
}
check "inject misfire 3 engine G22" "inject: no engine 'G22' in plant gensets-4; did you mean 'G2'? (its engines: G1, G2, G3, G4)"
check "inject misfire 3 engine" "inject: engine which?"
check "inject engine G2" "usage: inject KIND ARGS [WHEN] [for T] engine G2"
check "inject receiver R9 isolated" "no receiver 'R9' in plant gensets-4; did you mean 'R1'? (its receivers: R1, R2)"
check "inject receiver R1 leak 1 kg/s" "receiver leak rate 1 kg/s is out of range; allowed 0.0001 .. 0.5 kg/s"
check "inject compressor C1 stuck" "a compressor's fault is: failed"
check "inject receiver R1 isolated when revs > 2" "revs belongs to an engine"
check "inject misfire 10 engine G1" "no cylinder 10; this engine has cylinders 1..9"
check "clear 7" "no fault #7 in the plant"

# a snapshot carries the plant's faults
"$airstart" -q -c "plant $G; inject receiver R1 isolated at 2 s; inject misfire 3 engine G2; snapshot a; snapshot save a $tmp/f.snap" </dev/null >"$tmp/s0" 2>&1 || bad "snapshot save: $(cat "$tmp/s0")"
"$airstart" -q -c "snapshot load $tmp/f.snap z; restore z; faults" </dev/null >"$tmp/s1" 2>&1 || bad "snapshot load: $(cat "$tmp/s1")"
grep -q '^R1   #1   scheduled  isolated  *at 2.000 s' "$tmp/s1" || bad "snapshot: $(cat "$tmp/s1")"
grep -q '^G2   #2   prepared   misfire 3' "$tmp/s1" || bad "snapshot: $(cat "$tmp/s1")"
exit $fail
