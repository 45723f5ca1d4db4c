#!/bin/sh
# exercise-plant-score.sh - an exercise on a plant scores the alarm
# acknowledgement and the gas abort per engine, as on one engine, with
# the engine's name in the breakdown: G2 failing to fire with its gas
# trip off raises its gas warning and gas alarm with the gas admitted;
# left unacknowledged they cost 5 points each, named "G2 gas-warning,
# G2 gas-alarm", and the gas alarm with the gas admitted aborts, the
# reason naming G2; acknowledged in time (engine G2; ack all) they cost
# nothing.  start all, then run, as a trainee's session does.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-exps.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
bad() { echo "$*"; fail=1; }
sed 's|= \.\./|= '"$top"'/scenarios/|' "$top/scenarios/plants/gensets-4.ini" |
	awk '{ print } /^\[engine G2\]$/ { print "set = sequence.ignition_timeout 10 s"; print "set = exhaust.gas_trip off" }' >"$tmp/p.ini"
cat >"$tmp/ab.air" <<EOF2
exercise results off
exercise title plant abort
exercise plant $tmp/p.ini
inject misfire all engine G2
exercise begin
EOF2

"$airstart" -c "exercise $tmp/ab.air; start all; run 60 s; exercise end" </dev/null >"$tmp/o" 2>&1 || bad "session: $(cat "$tmp/o")"
grep -q '^  alarms not acknowledged within 30 s: 2 x 5 points = 10.0 points (G2 gas-warning, G2 gas-alarm)$' "$tmp/o" ||
	bad "late alarms not named by engine: $(cat "$tmp/o")"
grep -q '^  abort: G2: gas admitted with 4[0-9].[0-9] %LEL in the exhaust manifold (abort at 40 %LEL), start [0-9] at [0-9.]* s: the exercise is failed$' "$tmp/o" ||
	bad "no gas abort of G2: $(cat "$tmp/o")"
grep -q '^score: 0.0 points of 100 .*not passed' "$tmp/o" || bad "score: $(cat "$tmp/o")"

# acknowledged at once on G2: no late alarm (the abort stands)
"$airstart" -c "exercise $tmp/ab.air; start all; run 8 s; engine G2; ack all; run 60 s; exercise end" </dev/null >"$tmp/k" 2>&1 || bad "ack session: $(cat "$tmp/k")"
grep -q '^  alarms not acknowledged within 30 s: 0 x 5 points = 0.0 points$' "$tmp/k" ||
	bad "acknowledged alarms scored late: $(grep 'alarms not' "$tmp/k")"

# the other engines' alarms are theirs: G2 with its gas trip on (the
# shipped plant) trips on its gas alarm after the failure: no abort
"$airstart" -c "exercise plant $top/scenarios/plants/gensets-4.ini; exercise results off; inject misfire all engine G2; exercise begin; start all; run 60 s; exercise end" </dev/null >"$tmp/t" 2>&1 || bad "trip session: $(cat "$tmp/t")"
grep -q '^  abort: none' "$tmp/t" || bad "an abort without the gas admitted: $(cat "$tmp/t")"
grep -q '(G2 gas-warning, G2 gas-alarm)' "$tmp/t" || bad "G2's alarms: $(cat "$tmp/t")"
exit $fail
