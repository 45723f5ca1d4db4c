#!/bin/sh
# clock.sh - the dashboard's clock runs the plant in every phase (issue
# 17): the engine running on after a success, the plant at rest with the
# compressor on, a blow-through given at the `:' line; a start made at the
# dashboard is recorded with the figures of the same start in batch; and
# an exercise watched live, the trainee doing nothing, ends at its time
# limit with the score of the same actions in batch.
# Usage: sh tests/tui/clock.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
ex=$top/scenarios/exercises/misfire-runup.air
work=$tui_home/work
mkdir -p "$work"

# repl NAME: the REPL at 100x30 in the scratch folder, its prompt up
repl() {
	tui_open "$1" 100 30 "sh -c 'cd $work && exec $airstart -q'"
	tui_wait "$1" 's> *$'
}
# clock NAME: the panel's clock, s (the footer's "t N s")
clock() {
	tui_cap "$1" | grep -oE '^ *t [0-9]+\.[0-9]+ s' | tail -n 1 |
		grep -oE '[0-9]+\.[0-9]+'
}
# later A B D: B stands more than D after A
later() {
	[ -n "$1" ] && [ -n "$2" ] &&
		awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { exit !(b > a + d) }'
}
maxspeed() {
	for _ in 1 2 3 4 5 6 7 8; do tmx send-keys -t "$1" +; done
}
# num NAME ERE: the first number on the first pane line matching ERE
num() {
	tui_cap "$1" | grep -E -- "$2" | head -1 |
		grep -oE '[0-9]+\.[0-9]+ bar' | head -1 | grep -oE '[0-9.]+'
}
quit_session() {
	tmx send-keys -t "$1" quit Enter
	n=100
	while tmx has-session -t "$1" 2>/dev/null && [ $n -gt 0 ]; do
		sleep 0.05
		n=$((n - 1))
	done
}

# 1. after the success the clock runs on (10x), the engine RUNNING; the
# start's record is the batch start's
S=run
r=ok
repl $S || r=fail
tmx send-keys -t $S 'watch' Enter
tui_wait $S 's start  \? keys' || r=fail
tmx send-keys -t $S + + + s
tui_wait $S 'RUNNING' 20 || r=fail
sleep 1
c1=$(clock $S)
sleep 2
c2=$(clock $S)
later "$c1" "$c2" 10 || { r=fail; echo "    t $c1 s, 2 s later $c2 s" >&2; }
tui_cap $S | grep -q 'RUNNING' || r=fail
tui_check $r "after the success the clock runs on at 10x (t $c1 s, then $c2 s)"

r=ok
tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S "debrief --csv d.csv" Enter
sleep 0.5
quit_session $S
(cd "$work" && "$airstart" -q -c 'start; run; debrief --csv b.csv') \
	>/dev/null 2>&1 || r=fail
python3 - "$work/d.csv" "$work/b.csv" <<'PY' || r=fail
import csv, sys
d, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
for k in ("air_used_kg", "bottle_end_bar"):
    x, y = float(d[0][k]), float(b[0][k])
    if abs(x - y) > 1e-4 * abs(y):
        print("    %s: dashboard record %g, batch %g" % (k, x, y))
        sys.exit(1)
PY
tui_check $r "a dashboard start's record is the batch start's"

# 2. at rest with the compressor on, the clock recharges the receiver;
# 3. a blow-through from the `:' line runs on it, and ends in its words
S=rest
r=ok
repl $S || r=fail
# the plant `reset' leaves is the next start's: a setting made since shows
tmx send-keys -t $S 'reset' Enter 'set tank.pressure 30 bar' Enter 'watch' Enter
tui_wait $S '^BOTTLE .* 30\.00 bar' || r=fail
tui_check $r "after reset the panel reads the next start's bottle (30.00 bar)"
r=ok
tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S 'set tank.pressure 10 bar' Enter 'reset' Enter \
	'compressor on' Enter 'watch' Enter
tui_wait $S 's start  \? keys' || r=fail
maxspeed $S
sleep 1
c1=$(clock $S); p1=$(num $S '^BOTTLE')
sleep 2
c2=$(clock $S); p2=$(num $S '^BOTTLE')
later "$c1" "$c2" 1 && later "$p1" "$p2" 0.05 ||
	{ r=fail; tui_cap $S | sed 's/^/    | /' >&2; }
tui_check $r "at rest the compressor charges on the clock (t $c1 s $p1 bar, then $c2 s $p2 bar)"

r=ok
# the blow-through from a receiver the compressor has charged past 16 bar:
# below about 13.5 bar the starter cannot turn the engine past
# compression, a stall the model gives on purpose (the charge's heat goes
# to the wall, so the receiver stands lower than its mass alone says)
n=0
until later 16 "$(num $S '^BOTTLE')" 0 || [ $n -ge 100 ]; do
	sleep 0.2
	n=$((n + 1))
done
tmx send-keys -t $S -- '-' '-' '-' '-'
tmx send-keys -t $S ':'
tmx send-keys -t $S 'purge' Enter
tui_wait $S 'CRANKING' || r=fail
sleep 0.5
c3=$(clock $S)
sleep 1
c4=$(clock $S)
later "$c3" "$c4" 0.2 || { r=fail; echo "    t $c3 s, then $c4 s" >&2; }
maxspeed $S
tui_wait $S 'STOPPED.*: blow-through done' 20 || r=fail
tui_cap $S | grep -q 'operator stop' && r=fail
tui_check $r "a blow-through runs on the clock (t $c3 s, then $c4 s) and says its end"
tmx send-keys -t $S q
tui_wait $S 's> *$'
quit_session $S

# 4. an exercise watched live, the trainee pressing start and nothing more,
# scores as `start; run 900 s' does in batch: its time limit comes
S=exercise
r=ok
repl $S || r=fail
tmx send-keys -t $S "exercise $ex" Enter
tui_wait $S 'time limit' || r=fail
tmx send-keys -t $S 'watch' Enter
tui_wait $S 's start  \? keys' || r=fail
maxspeed $S
tmx send-keys -t $S s
tui_wait $S 'score [0-9.]+/100 \(final' 60 || r=fail
tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S 'score' Enter
tui_wait $S '^score:' || r=fail
live=$(tui_cap $S | grep '^score:' | tail -n 1)
quit_session $S
batch=$( (cd "$work" && "$airstart" -q -c "exercise $ex; start; run 900 s; score") 2>&1 |
	grep '^score:' | tail -n 1)
# the points and the penalties (the score alone is 0 at 100 points off)
pts() { printf '%s\n' "$1" | grep -oE '[0-9]+\.[0-9]+ points' | tr '\n' ' '; }
lp=$(pts "$live"); bp=$(pts "$batch")
[ -n "$lp" ] && [ -n "$bp" ] &&
	awk -v a="$lp" -v b="$bp" 'BEGIN { split(a, x, " "); split(b, y, " ")
		for (i = 1; i <= 4; i += 2) { d = x[i] - y[i]
			if (!(d < 0.5 && d > -0.5)) exit 1 } }' ||
	{ r=fail; echo "    live '$live'; batch '$batch'" >&2; }
tui_check $r "a live exercise scores as in batch ($lp; batch $bp)"

exit $tui_fail
