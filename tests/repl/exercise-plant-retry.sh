#!/bin/sh
# exercise-plant-retry.sh - a scored blackout's retry is scored as a
# start of its own: on the shipped exercise's plant G2 fails to fire, is
# blown through and pressed again within the one `blackout' command; the
# exercise (penalty failed 15) counts both of G2's failed attempts, 30
# points, not the last one only.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-expr.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
cat >"$tmp/r.air" <<EOF2
exercise results off
exercise title a scored retry
exercise plant $top/scenarios/exercises/blackout-failed-set.ini
exercise penalty failed 15
inject misfire all engine G2
exercise begin
EOF2
"$airstart" -c "exercise $tmp/r.air; blackout; exercise end" </dev/null >"$tmp/o" 2>&1 ||
	bad "session: $(cat "$tmp/o")"
grep -q '^G2 .*(2 attempts, 1 blow-through)' "$tmp/o" || bad "no retry of G2: $(cat "$tmp/o")"
grep -q '^  starts that failed: 2 x 15 points = 30.0 points$' "$tmp/o" ||
	bad "G2's attempts not both scored: $(cat "$tmp/o")"
grep -q '^score: 70.0 points of 100 ' "$tmp/o" || bad "score: $(grep '^score' "$tmp/o")"
exit $fail
