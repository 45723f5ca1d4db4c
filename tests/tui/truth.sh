#!/bin/sh
# truth.sh - the dashboard tells the truth (issue 8, item 8): s starts
# whatever the panel might think of the faults; the purge stops at 100 %;
# "starts left" follows the bottle; an aborted start coasts to rest on the
# panel; the message line clears; the trend holds every sample of the
# start at 10x, at max and while stepping; at 80x24 the event text, the
# key line and the bottle estimate fit; the low-air alarm stands at the
# least starting pressure, the bottle gauge's M mark.
# Usage: sh tests/tui/truth.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

stats=$tui_home/stats

# open NAME W H [ARGS]: a dashboard, the estimates done
open_dash() {
	tui_open "$1" "$2" "$3" "env AIRSTART_DASH_STATS=$stats $airstart $4 --dashboard"
	tui_wait "$1" 's start  \? keys'
}
# leave NAME: q, and the prompt back
leave() {
	tmx send-keys -t "$1" q
	tui_wait "$1" 's> *$' || return 1
	tmx send-keys -t "$1" quit Enter
	n=100
	while tmx has-session -t "$1" 2>/dev/null && [ $n -gt 0 ]; do
		sleep 0.05
		n=$((n - 1))
	done
}
line() {          # line NAME ERE: the first pane line that matches
	tui_cap "$1" | grep -E -- "$2" | head -1
}
# the trend holds every sample since 0 s: samples = last / 10 ms + 1
trend_whole() {
	awk '/^trend/ { n = $3; f = $5; l = $7; found = 1 }
		END { exit !(found && f == 0 && n == int(l / 0.01 + 0.5) + 1 &&
		             n > 1) }' "$stats"
}

# trend_from_zero NAME X: the speed chart's first cell at its bottom row
# (0 rpm at 0 s; the chart starts at column X) has dots, not the bare axis
# (whose first cells may carry event letters: "0S---" once the clock has
# run on past the start, the whole start in the first cells)
trend_from_zero() {
	pane=$(tui_cap "$1")
	axis=$(printf '%s\n' "$pane" | grep -n -- '0[A-Z]*---' | head -1 |
		cut -d: -f1)
	[ -n "$axis" ] || return 1
	c=$(printf '%s\n' "$pane" | sed -n "$((axis - 1))p" |
		LC_ALL=C.UTF-8 sed "s/^.\{$2\}\(.\).*/\1/")
	[ -n "$c" ] && [ "$c" != '|' ] && [ "$c" != ' ' ]
}

# 1. a fault does not block s: the engine accepts, so it starts
S=fault
r=ok
open_dash $S 100 30 || r=fail
tmx send-keys -t $S ':inject friction all 1.5' Enter
tui_wait $S 'fault' || r=fail
tmx send-keys -t $S s
tui_wait $S 'CRANKING|PURGING' || r=fail
tui_cap $S | grep -q 'BLOCKED' && r=fail
leave $S || r=fail
tui_check $r "s starts with a fault active (no START BLOCKED)"

# 2-3. the purge stops at 100 % at fuel-on (crank logic: the required
# volume is pumped, then the gas goes on); the starts left follow the
# bottle (the nominal bottle holds 2, the bottle the first leaves 1)
S=purge
r=ok
open_dash $S 100 30 || r=fail
tmx send-keys -t $S ':set fuel.logic crank' Enter
tui_wait $S 'fuel.logic' || r=fail
before=$(line $S '^BOTTLE' | grep -Eo '[0-9]+(/[0-9]+)? st' | grep -Eo '^[0-9]+')
tmx send-keys -t $S + + + s
tui_wait $S 'RUNNING' 20 || r=fail
sleep 1.5
p=$(line $S '^PURGE' | grep -Eo '[0-9]+ %' | grep -Eo '[0-9]+')
[ "$p" = 100 ] || { r=fail; echo "    purge $p %" >&2; }
tui_check $r "the purge stops at 100 % ($p %)"
r=ok
tui_wait $S '^BOTTLE .* [0-9]+(/[0-9]+)? st' || r=fail
after=$(line $S '^BOTTLE' | grep -Eo '[0-9]+(/[0-9]+)? st' | grep -Eo '^[0-9]+')
[ -n "$before" ] && [ -n "$after" ] && [ "$after" -lt "$before" ] ||
	{ r=fail; echo "    starts left $before, then $after" >&2; }
leave $S || r=fail
tui_check $r "starts left follows the bottle ($before, then $after)"

# 4. abort: the shaft coasts to rest on the panel (not frozen 2 s after)
S=abort
r=ok
open_dash $S 100 30 || r=fail
tmx send-keys -t $S s
tui_wait $S 'PURGING' || r=fail
tmx send-keys -t $S a
tui_wait $S 'STOPPED' || r=fail
tui_wait $S '^SPEED .* 0\.0 rpm' 20 || r=fail
tui_check $r "after an abort the engine coasts to rest"

# 5. the message line clears: at the next key, and by itself
r=ok
tmx send-keys -t $S '?'
tui_wait $S 'n 1 rev' || r=fail
tmx send-keys -t $S +
sleep 0.3
tui_cap $S | grep -q 'n 1 rev +- speed f faults r reset : command q REPL$' &&
	{ r=fail; echo "    the help stayed after the next key" >&2; }
tmx send-keys -t $S p
tui_wait $S '^paused' || r=fail
n=0
while tui_cap $S | grep -q '^paused' && [ $n -lt 160 ]; do
	sleep 0.05
	n=$((n + 1))
done
tui_cap $S | grep -q '^paused' && { r=fail; echo "    'paused' stayed" >&2; }
leave $S || r=fail
tui_check $r "the message line clears"

# 6. the trend keeps every sample: at 10x, at max, and while stepping
for speeds in '+ + +' '+ + + +'; do
	S=trend
	r=ok
	open_dash $S 100 30 || r=fail
	tmx send-keys -t $S $speeds s
	tui_wait $S 'RUNNING' 20 || r=fail
	sleep 2.5
	trend_from_zero $S 41 ||
		{ r=fail; echo "    the chart does not begin at 0 s" >&2; tui_cap $S | sed 's/^/    | /' >&2; }
	leave $S || r=fail
	trend_whole || { r=fail; sed 's/^/    /' "$stats" >&2; }
	name=10x
	[ "$speeds" = '+ + +' ] || name=max
	tui_check $r "the trend holds the whole start at $name ($(awk '/^trend/ { print $3 " samples from " $5 " s to " $7 " s" }' "$stats"))"
done
S=step
r=ok
open_dash $S 100 30 || r=fail
tmx send-keys -t $S s p n n n
tui_wait $S 'one revolution' || r=fail
sleep 0.5
leave $S || r=fail
trend_whole || { r=fail; sed 's/^/    /' "$stats" >&2; }
tui_check $r "the trend holds every sample while stepping"

# 7. at 80x24, at 10x and at max: the event text (wrapped), the key line
# and the bottle estimate fit
for speeds in '+ + +' '+ + + +'; do
	S=small
	r=ok
	open_dash $S 80 24 || r=fail
	tmx send-keys -t $S $speeds s
	tui_wait $S 'RUNNING' 20 || r=fail
	sleep 0.5
	pane=$(tui_cap $S)
	[ "$(printf '%s\n' "$pane" | LC_ALL=C.UTF-8 wc -L)" -le 80 ] || r=fail
	printf '%s\n' "$pane" | grep -q 'running on its own at 180 rpm' ||
		{ r=fail; echo "    no whole success event" >&2; }
	printf '%s\n' "$pane" | grep -Eq '^ +[0-9.]+ s  valve-closed +release valve closed$' ||
		{ r=fail; echo "    no whole valve-closed event" >&2; }
	printf '%s\n' "$pane" | tail -1 | grep -q 's start a abort p pause f faults ? keys q REPL' ||
		{ r=fail; echo "    the key line is cut" >&2; }
	printf '%s\n' "$pane" | grep -Eq '^BOTTLE +M [0-9.]+ [0-9]+(/[0-9]+)? st [0-9.]+ left +[0-9.]+ bar ' ||
		{ r=fail; echo "    no bottle estimate" >&2; }
	tmx send-keys -t $S f
	tui_wait $S 'c clear' || r=fail
	tmx send-keys -t $S Escape
	[ $r = ok ] || printf '%s\n' "$pane" | sed 's/^/    | /' >&2
	leave $S || r=fail
	name=10x
	[ "$speeds" = '+ + +' ] || name=max
	tui_check $r "80x24 at $name: events, keys and the bottle estimate fit"
done

# 8. the low-air alarm at the least starting pressure, the M mark: a
# bottle 1 bar under the mark is in low air before the start, and the
# REPL's event names the same level
S=lowair
r=ok
open_dash $S 100 30 || r=fail
m=$(line $S '^BOTTLE' | grep -Eo '(M|min) [0-9.]+' | grep -Eo '[0-9.]+$')
low=$(awk -v m="$m" 'BEGIN { printf "%.1f", m - 1 }')
tmx send-keys -t $S ":set tank.pressure $low bar" Enter
tui_wait $S 'READY  \[LOW AIR\]' || r=fail
# the dashboard's start shows the library's refusal: the low-air
# interlock (the mark plus its margin); off, the start goes on in alarm
tmx send-keys -t $S s
tui_wait $S "refused by the low-air interlock: bottle ${low}0 bar" || r=fail
tmx send-keys -t $S ":set interlock.low_air off" Enter
tmx send-keys -t $S s
tui_wait $S "low air: bottle ${low}0 bar, below the" || r=fail
lvl=$(line $S 'low air: bottle' | grep -Eo 'below the [0-9.]+' | grep -Eo '[0-9.]+$')
near=$(awk -v a="$lvl" -v b="$m" 'BEGIN { d = a - b; if (d < 0) d = -d; print (a != "" && d <= 0.051) ? "yes" : "no" }')
[ "$near" = yes ] || { r=fail; echo "    alarm at $lvl bar, mark at $m bar" >&2; }
leave $S || r=fail
tui_check $r "low air stands at the least starting pressure (M $m bar, alarm at $lvl bar)"

# 9. watch compare runs the prepared faults in every column, and
# --no-faults leaves them out: with every cylinder misfiring both columns
# fail; without the faults both succeed
for nf in "" " --no-faults"; do
	S=cmp$(echo "$nf" | tr -dc a-z)
	r=ok
	tui_open $S 120 40 "$airstart" || r=fail
	tui_wait $S 's> *$' || r=fail
	tmx send-keys -t $S "inject misfire all" Enter "watch compare onoff pid$nf" Enter
	tui_wait $S 's start  \? keys' || r=fail
	tmx send-keys -t $S + + + + + s
	if [ -z "$nf" ]; then
		# the column headers: the failure event itself (the gas alarm's
		# trip or the failed-ignition rule, both early) may have
		# scrolled out of the event pane
		tui_wait $S 'onoff  FAILED' 60 && tui_wait $S 'pid  FAILED' 60 ||
			r=fail
		what="with the prepared misfire both columns fail"
	else
		tui_wait $S 'onoff: success' 30 && tui_wait $S 'pid: success' 30 ||
			r=fail
		what="--no-faults: both columns start without the misfire"
	fi
	leave $S || r=fail
	tui_check $r "watch compare: $what"
done

exit $tui_fail
