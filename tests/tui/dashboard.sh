#!/bin/sh
# dashboard.sh - drive the real dashboard in tmux: the gauges show what the
# engine reports, a fault key injects a fault, resizing lays out without
# overlap, and q gives back a prompt with the simulation where it was.
# Usage: sh tests/tui/dashboard.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

# num TEXT ERE: the first number of the first match of ERE in TEXT
num() {
	printf '%s\n' "$1" | grep -Eo -- "$2" | head -1 | grep -Eo '[0-9]+(\.[0-9]+)?' | head -1
}
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
		exit !(a != "" && b != "" && d <= t) }'
}

S=dash
tui_open $S 100 30 "$airstart --dashboard"
r=ok
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S s
tui_wait $S 'PURGING' || r=fail
started=$(tui_cap $S)
tmx send-keys -t $S p
tui_wait $S 'PAUSED' || r=fail
pane=$(tui_cap $S)
tmx send-keys -t $S ':status' Enter
tui_wait $S '^t [0-9.]+ s  speed' || r=fail
st=$(tui_cap $S | grep -E '^t [0-9.]+ s  speed')
g_rpm=$(num "$pane" '[0-9.]+ rpm *SPEED rpm|[0-9.]+ rpm *\|')
g_bar=$(num "$(printf '%s\n' "$pane" | grep '^BOTTLE')" '[0-9]+\.[0-9][0-9] bar')
g_purge=$(num "$(printf '%s\n' "$pane" | grep '^PURGE')" '[0-9]+ % ')
s_rpm=$(num "$st" 'speed [0-9.]+')
s_bar=$(num "$st" 'tank [0-9.]+')
s_purge=$(num "$st" 'purge [0-9]+')
near "$g_rpm" "$s_rpm" 0.051 || { r=fail; echo "    speed $g_rpm vs $s_rpm" >&2; }
near "$g_bar" "$s_bar" 0.0051 || { r=fail; echo "    bottle $g_bar vs $s_bar" >&2; }
near "$g_purge" "$s_purge" 0.5 || { r=fail; echo "    purge $g_purge vs $s_purge" >&2; }
tui_check $r "gauges read what the engine reports ($g_rpm rpm, $g_bar bar, $g_purge %)"

# a key's message is what its command said beyond the start's events,
# which the pane lists once (the start's own "0.000 s start" stood under
# the list as the message, as if it came last); a longer output is in the
# pane, the message says so
r=ok
n=$(printf '%s\n' "$started" | grep -c '0\.000 s  start ')
[ "$n" = 1 ] || { r=fail; echo "    the start's event shown $n times" >&2; }
printf '%s\n' "$started" | tail -2 | head -1 | grep -q '^start: ok *$' ||
	{ r=fail; echo "    no 'start: ok' over the keys:" >&2; printf '%s\n' "$started" >&2; }
tmx send-keys -t $S ':events' Enter
tui_wait $S '^events: [0-9]+ lines of output above *$' || r=fail
tui_wait $S '^OUTPUT \(any key closes\)' || r=fail
tmx send-keys -t $S Escape
tui_wait $S '^EVENTS AND ALARMS' || r=fail
tui_check $r "a key's message leaves the start's events to the pane; more output is above"

# a fault from the menu: misfire on cylinder 3
r=ok
tmx send-keys -t $S f 3 m
tui_wait $S '^fault #1 prepared: misfire 3, from the start button' || r=fail
tui_wait $S 'misfire' || r=fail
if "$airstart" -q -c 'help faults' >/dev/null 2>&1; then
	tmx send-keys -t $S ':faults' Enter
	tui_wait $S 'misfire.*3|3.*misfire' || r=fail
fi
tui_check $r "the fault menu injects a misfire (event list and faults)"

# freeze and run, as an instructor says them on the ':' line: run lets
# the paused clock go on, freeze stops it (PAUSED, the time stands)
r=ok
clock() { tui_cap $S | tail -1 | grep -Eo '^ *t [0-9.]+ s' | grep -Eo '[0-9.]+'; }
tmx send-keys -t $S ':run' Enter
tui_wait $S 'running' || r=fail
tui_cap $S | tail -1 | grep -q PAUSED && { r=fail; echo "    still PAUSED after :run" >&2; }
tmx send-keys -t $S ':freeze' Enter
tui_wait $S 'PAUSED' || r=fail
a=$(clock); sleep 0.5; b=$(clock)
[ -n "$a" ] && [ "$a" = "$b" ] || { r=fail; echo "    clock $a then $b while frozen" >&2; }
tui_check $r "':run' lets the clock go on, ':freeze' stops it"
# where the frozen clock stands, for the q check below
tmx send-keys -t $S ':status' Enter
tui_wait $S '^t [0-9.]+ s  speed' || r=fail
st=$(tui_cap $S | grep -E '^t [0-9.]+ s  speed')
s_rpm=$(num "$st" 'speed [0-9.]+')

# lay out at 80x24 and 200x60: every line fits, each gauge once, panels
# in their places; below 80x24 it says how big the terminal must be
layout_ok() {
	pane=$(tui_cap $S)
	w=$1
	h=$2
	[ "$(printf '%s\n' "$pane" | wc -l)" -eq "$h" ] || return 1
	[ "$(printf '%s\n' "$pane" | LC_ALL=C.UTF-8 wc -L)" -le "$w" ] || return 1
	for g in SPEED BOTTLE PURGE GAS STARTER VALVE RACK; do
		[ "$(printf '%s\n' "$pane" | grep -c "^$g ")" -eq 1 ] || return 1
	done
	printf '%s\n' "$pane" | head -1 | grep -q 'AIRSTART' || return 1
	printf '%s\n' "$pane" | tail -1 | grep -q 'q REPL' || return 1
	printf '%s\n' "$pane" | grep -q 'EVENTS AND ALARMS' || return 1
	printf '%s\n' "$pane" | grep -q 'SPEED rpm' || return 1
}
r=ok
tmx send-keys -t $S Escape
tmx resize-window -t $S -x 80 -y 24
tui_wait $S 'ALARMS' || r=fail
sleep 0.2
layout_ok 80 24 || { r=fail; tui_cap $S | sed 's/^/    | /' >&2; }
tui_check $r "80x24 lays out without overlap"
r=ok
tmx resize-window -t $S -x 200 -y 60
tui_wait $S 'ALARMS' || r=fail
sleep 0.2
layout_ok 200 60 || { r=fail; tui_cap $S | sed 's/^/    | /' >&2; }
tui_check $r "200x60 lays out without overlap"
r=ok
tmx resize-window -t $S -x 60 -y 20
tui_wait $S 'needs at least 80x24' || r=fail
tmx resize-window -t $S -x 100 -y 30
tui_wait $S 'ALARMS' || r=fail
tui_check $r "below 80x24 it asks for a bigger terminal"

# q: back to the prompt with the simulation exactly where it was
r=ok
t_dash=$(num "$st" '^t [0-9.]+')
tmx send-keys -t $S q
tui_wait $S 'c26-33l9 onoff [A-Z ]+[0-9.]+s> *$' || r=fail
tmx send-keys -t $S 'status' Enter
tui_wait $S "^t $t_dash s  speed $s_rpm rpm" || r=fail
tmx send-keys -t $S 'quit' Enter
tui_check $r "q gives back a usable prompt at t $t_dash s"

# the `:' line and the prompt share one history: Up at `:' recalls what
# was typed at the prompt, and the prompt recalls what was typed at `:'
n=100
while tmx has-session -t $S 2>/dev/null && [ $n -gt 0 ]; do
	sleep 0.05       # the server leaves with its last session
	n=$((n - 1))
done
sleep 0.2
S=hist
r=ok
tui_open $S 100 30 "$airstart"
tui_wait $S 'READY [0-9.]+s> *$' || r=fail
tmx send-keys -t $S 'echo typed-at-the-prompt' Enter
tui_wait $S '^typed-at-the-prompt' || r=fail
tmx send-keys -t $S 'watch' Enter
tui_wait $S 's start  \? keys' || r=fail
tmx send-keys -t $S ':' Up Up
tui_wait $S '^:echo typed-at-the-prompt_' || r=fail
tmx send-keys -t $S Escape ':echo typed-at-the-colon' Enter
tui_wait $S '^typed-at-the-colon' || r=fail
tmx send-keys -t $S q
tui_wait $S 'READY [0-9.]+s> *$' || r=fail
tmx send-keys -t $S Up
tui_wait $S 's> echo typed-at-the-colon *$' || r=fail
tmx send-keys -t $S C-u 'quit' Enter
tui_check $r "the : line shares the prompt's history, both ways"

exit $tui_fail
