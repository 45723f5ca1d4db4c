#!/bin/sh
# plant-reset.sh - `reset' with a plant loaded: every engine at rest, the
# receivers as filled and the plant's clock at 0 (the plant as `plant
# FILE' made it, its engines copied from the ones made then), and the
# start after it the same as the first, to the printed digit; the engine
# chosen stays chosen.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-plant-reset.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

"$airstart" -c "plant $G; engine G3; start all; run 20 s; reset; air; status; start all; run" \
	</dev/null >"$tmp/out" 2>&1 || bad "reset with a plant: $(cat "$tmp/out")"
grep -q "^reset: " "$tmp/out" || bad "no reset line: $(cat "$tmp/out")"
after=$(sed -n '/^reset:/,$p' "$tmp/out")
[ "$(echo "$after" | grep -c '^receiver R[12]  *2.00 m3   30.00 bar   318.0 K    67.95 kg$')" -eq 2 ] ||
	bad "receivers after reset: $after"
[ "$(echo "$after" | grep -c '^compressor C[12] .* stopped ')" -eq 2 ] || bad "compressors after reset: $after"
[ "$(echo "$after" | grep -c '^G[1-4]  *genset  *READY  *0.0 rpm')" -eq 4 ] || bad "engines after reset: $after"
echo "$after" | grep -q '^G3 .*READY.*\*$' || bad "the engine chosen lost at reset: $after"
echo "$after" | grep -q '^t = 0.000 s$' || bad "the plant's clock after reset: $after"
first=$(grep 'success at' "$tmp/out" | head -4)
again=$(echo "$after" | grep 'success at')
[ -n "$first" ] && [ "$first" = "$again" ] || bad "the start after reset differs: $first / $again"

# the faults injected stay prepared across a reset, as a single engine's
# do, with their ids, and act again in the next start: G2's misfire makes
# its start end later than the others' in both
"$airstart" -q -c "plant $G; inject misfire 3 engine G2; inject receiver R1 isolated; start all; run; reset; faults; start all; run; air" \
	</dev/null >"$tmp/f" 2>&1 || bad "reset with faults: $(cat "$tmp/f")"
grep -q '^G2   #1   prepared   misfire 3 ' "$tmp/f" || bad "G2's misfire lost at reset: $(cat "$tmp/f")"
grep -q '^R1   #2   active     isolated ' "$tmp/f" || bad "R1's isolation lost at reset: $(cat "$tmp/f")"
grep -q '^receiver R1 .* 30.00 bar .*isolated$' "$tmp/f" || bad "R1 not isolated in the start after reset: $(cat "$tmp/f")"

# without a plant, reset is the engine's as before
"$airstart" -c "reset" </dev/null >"$tmp/one" 2>&1 || bad "reset without a plant: $(cat "$tmp/one")"
grep -q '^reset: engine at rest, bottle full' "$tmp/one" || bad "reset without a plant: $(cat "$tmp/one")"
exit $fail
