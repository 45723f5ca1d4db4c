#!/bin/sh
# fault-plant-log.sh - a fault of the plant's own air (a receiver's, a
# compressor's) is logged as an engine's fault is, with the part's name:
# `events' with a plant lists every engine's events and the plant's on its
# clock, a line each with its name; the blackout's events carry them; a
# fault that runs its time or is cleared logs that; the trainee's view
# does not show the causes.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-pflog.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

"$airstart" -c "plant $G; inject misfire 3 engine G2; inject receiver R1 isolated at 2 s for 1 s; inject compressor C1 failed when time > 2.5 s; start all; run; clear 3; events" </dev/null >"$tmp/ev" 2>&1 || bad "events: $(cat "$tmp/ev")"
grep -q '^   0\.000 s  G2    fault           #1 misfire 3$' "$tmp/ev" || bad "G2's fault: $(cat "$tmp/ev")"
grep -q '^   2\.000 s  R1    fault           #2 isolated$' "$tmp/ev" || bad "R1's fault: $(cat "$tmp/ev")"
grep -q '^   3\.000 s  R1    fault-cleared   #2 isolated expired$' "$tmp/ev" || bad "R1's end: $(cat "$tmp/ev")"
grep -q '^   2\.500 s  C1    fault           #3 failed$' "$tmp/ev" || bad "C1's fault: $(cat "$tmp/ev")"
grep -q '^ *[0-9.]* s  C1    fault-cleared   #3 failed cleared$' "$tmp/ev" || bad "C1 cleared: $(cat "$tmp/ev")"
grep -q '^   0\.000 s  G4    start ' "$tmp/ev" || bad "G4's start: $(cat "$tmp/ev")"
grep -q '^R1: fault #2 isolated expired at 3.000 s$' "$tmp/ev" || bad "start all's news: $(cat "$tmp/ev")"
# `events' lists them in time order (`run' printed them as they came
# before: the listing is what follows `clear 3')
sed -n '/^1 fault cleared$/,$ s/^ *\([0-9][0-9.]*\) s  [GRC][0-9] .*/\1/p' "$tmp/ev" >"$tmp/t"
[ "$(wc -l <"$tmp/t")" -gt 20 ] || bad "events listed: $(cat "$tmp/ev")"
sort -n "$tmp/t" | cmp -s - "$tmp/t" || bad "events out of order: $(cat "$tmp/ev")"

# the blackout's events
"$airstart" -c "plant $G; inject receiver R1 isolated after 1 s; blackout" </dev/null >"$tmp/bo" 2>&1 || bad "blackout: $(cat "$tmp/bo")"
grep -q '^   1\.000 s  R1    fault           #1 isolated$' "$tmp/bo" || bad "blackout's log: $(cat "$tmp/bo")"

# the trainee's view: symptoms, not causes
"$airstart" -q -c "plant $G; inject receiver R1 isolated at 1 s; view trainee; start all; run; events" </dev/null >"$tmp/tr" 2>&1 || bad "trainee: $(cat "$tmp/tr")"
grep -q 'R1 .*fault' "$tmp/tr" && bad "the trainee's view shows the cause: $(cat "$tmp/tr")"
grep -q 'G1    success' "$tmp/tr" || bad "trainee's events: $(cat "$tmp/tr")"
exit $fail
