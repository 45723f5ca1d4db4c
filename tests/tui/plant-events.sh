#!/bin/sh
# plant-events.sh - the plant view lists a blackout's events live (issue
# 19, Views): at 80x24, b begins `blackout --live' and, while the clock
# unfolds it, the pane under the alarms lists the PMS's and the engines'
# events with their engines' names, each line one the REPL's `blackout'
# prints for the same plant (read from the plant's sequence, not a copy),
# before the outcome comes; at 10x the same, within the wall's seconds.
# Usage: sh tests/tui/plant-events.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
G=$top/scenarios/plants/gensets-4.ini
plant() {
	tui_open "$1" 80 24 "$airstart -q" || return 1
	tui_wait "$1" 's> *$' || return 1
	tmx send-keys -t "$1" "plant $G" Enter watch Enter
	tui_wait "$1" 'AIRSTART PLANT'
}
# the pane's event lines (those whole on a row) into $2
events() {
	tui_cap "$1" | sed -n '/^EVENTS of the blackout under way/,$p' |
		grep -E '^ +[0-9]+\.[0-9]{3} s  (PMS|G[1-4]) ' >"$2"
}
# every line of $1 is one of the REPL's
theirs() {
	while IFS= read -r l; do
		grep -qxF -- "$l" "$tui_home/repl.txt" ||
			{ say "not the REPL's line: '$l'"; return 1; }
	done <"$1"
}

# the REPL's blackout on the same plant: its event lines, cut at 80
# columns as the pane's rows are (the longer ones wrap there)
(cd "$tui_home" && env HOME="$tui_home" "$airstart" -c "plant $G; blackout") |
	grep -E '^ +[0-9]+\.[0-9]{3} s  ' | cut -c1-80 >"$tui_home/repl.txt"
[ -s "$tui_home/repl.txt" ] || say "the REPL's blackout printed no event"

# 1. at 1x: the events come on the clock, PMS and engines by name,
# before the outcome
r=ok
plant ev || r=fail
tmx send-keys -t ev b
tui_wait ev '^EVENTS of the blackout under way' 10 || r=fail
tui_wait ev "^ +0\.[0-9]{3} s  G[1-4] +breakaway +break-away: " 10 || r=fail
events ev "$tui_home/early.txt"
grep -q 'standby engines running' "$tui_home/early.txt" && r=fail
tui_cap ev | grep -q 'standby engines running' &&
	{ r=fail; say "the outcome with the first events"; }
[ -s "$tui_home/early.txt" ] || { r=fail; say "no event lines"; }
theirs "$tui_home/early.txt" || r=fail
# later events replace the first ones (the newest last), the PMS's own
# among them at first
tui_wait ev '^ +[0-9.]+ s  G[1-4] +fuel-on +fuel-on at ' 20 || r=fail
events ev "$tui_home/late.txt"
theirs "$tui_home/late.txt" || r=fail
cmp -s "$tui_home/early.txt" "$tui_home/late.txt" &&
	{ r=fail; say "the events did not move on"; }
tui_wait ev '4 of 4 standby engines running' 20 || r=fail
[ "$(tui_cap ev | wc -l)" -le 24 ] || r=fail
[ "$(tui_cap ev | LC_ALL=C.UTF-8 wc -L)" -le 80 ] || r=fail
tui_check $r "b: the blackout's events listed live in the plant view at 80x24, the REPL's lines with the engines' names, before the outcome"
tmx kill-session -t ev 2>/dev/null

# 1b. the PMS's own lines at the blackout's start (at 0.1x, so that they
# stand a while before the engines' push them up)
r=ok
plant ep || r=fail
tmx send-keys -t ep - - -
tui_wait ep '^ t [0-9.]+ s \| 0\.1x' || r=fail
tmx send-keys -t ep b
tui_wait ep "^ +0\.000 s  PMS +presses G[1-4]'s start button \(attempt 1 of 3\)" 10 ||
	{ r=fail; say "no PMS line"; }
events ep "$tui_home/pms.txt"
theirs "$tui_home/pms.txt" || r=fail
tui_check $r "the PMS's presses listed with the engines' names, as the REPL prints them"
tmx kill-session -t ep 2>/dev/null

# 2. at 10x: the same list, the outcome within seconds
r=ok
plant et || r=fail
tmx send-keys -t et + + +
tui_wait et '^ t [0-9.]+ s \| 10x' || r=fail
tmx send-keys -t et b
tui_wait et '^EVENTS of the blackout under way' 5 || r=fail
events et "$tui_home/fast.txt"
theirs "$tui_home/fast.txt" || r=fail
tui_wait et '4 of 4 standby engines running' 5 || r=fail
[ "$(tui_cap et | wc -l)" -le 24 ] || r=fail
tui_check $r "at 10x the blackout's events listed as they come, then the outcome"
tmx kill-session -t et 2>/dev/null

# 3. at 10x with G2 failing to fire: while the PMS waits for G2 at rest
# and blows it through, the clock keeps its speed (it stood for seconds
# when the starts left were counted again each frame of the sequence)
clock() {
	tui_cap "$1" | grep -oE '^ *t [0-9]+\.[0-9]+ s' | tail -n 1 |
		grep -oE '[0-9]+\.[0-9]+'
}
r=ok
plant eg || r=fail
tmx send-keys -t eg : 'inject misfire 1,2,3,4,5,6,7,8,9 engine G2' Enter
tui_wait eg 'inject misfire' || r=fail
tmx send-keys -t eg + + +
tui_wait eg '^ t [0-9.]+ s \| 10x' || r=fail
tmx send-keys -t eg b
tui_wait eg '^  2 G2 +genset +FAILED ' 10 || r=fail
for _ in 1 2 3; do
	t0=$(clock eg)
	sleep 2
	t1=$(clock eg)
	awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b >= a + 6) }' ||
		{ r=fail; say "at 10x the clock went from $t0 s to $t1 s in 2 s"; }
done
tui_wait eg '3 of 4 standby engines running \(4 needed: not recovered\)' 20 || r=fail
tui_check $r "at 10x the clock keeps its pace while the PMS retries a failed set"
tmx kill-session -t eg 2>/dev/null

exit $tui_fail
