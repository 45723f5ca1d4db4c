#!/bin/sh
# plant-help.sh - the plant view's `?' page names every key the view
# takes (the table its keys are dispatched from), within 80x24, from the
# plant's rows and from an engine's panel; ? again closes it; a key that
# is not on the page is refused, so none can act unlisted.
# Usage: sh tests/tui/plant-help.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
G=$top/scenarios/plants/gensets-4.ini
# page FILE: every key of the plant view on the page captured in FILE
page() {
	ok=0
	# each key as the page names it at the start of a column, with its
	# action's first words ('.' for a space)
	while read -r k w; do
		grep -qE "(^| )$k +$w" "$1" ||
			{ ok=1; say "no key '$k' ($w) on the page"; }
	done <<EOF
1-9 that.engine
Up.Down choose
Enter the.chosen
v the.plant
Esc.Bksp back
s start
a stop
n.\\. its.one
k acknowledge
f its.faults
f.c clear.its
f.C clear.every
o lay
b blackout
p.Space pause
\\+.=.> time.faster
-.< time.slower
r reset
i the.instructor
: a.REPL
\\?.h this.page
q back.to.the.REPL
EOF
	[ "$(wc -l <"$1")" -le 24 ] || { ok=1; say "more than 24 rows"; }
	[ "$(LC_ALL=C.UTF-8 wc -L <"$1")" -le 80 ] || { ok=1; say "wider than 80"; }
	return $ok
}

r=ok
tui_open ph 80 24 "$airstart -q" || r=fail
tui_wait ph 's> *$' || r=fail
tmx send-keys -t ph "plant $G" Enter watch Enter
tui_wait ph 'AIRSTART PLANT' || r=fail
tmx send-keys -t ph '?'
tui_wait ph 'the keys of the plant view' || r=fail
tui_cap ph >"$tui_home/p1.txt"
page "$tui_home/p1.txt" || r=fail
# ? again: the plant's rows
tmx send-keys -t ph '?'
tui_wait ph '^> 1 G1 +genset' || r=fail
tui_check $r "the plant view's ? lists every key of the view at 80x24; ? again closes it"

r=ok
tmx send-keys -t ph 3
tui_wait ph '^ AIRSTART G3 genset' || r=fail
tmx send-keys -t ph h
tui_wait ph 'the keys of the plant view' || r=fail
tui_cap ph >"$tui_home/p2.txt"
page "$tui_home/p2.txt" || r=fail
# any other key closes it and acts: v back to the plant
tmx send-keys -t ph v
tui_wait ph '^> 3 G3 +genset' || r=fail
# a key not on the page does nothing but say so
tmx send-keys -t ph x
tui_wait ph 'x: not a key of the plant view \(\? lists them\)' || r=fail
tmx send-keys -t ph j
tui_wait ph 'j: not a key of the plant view' || r=fail
tui_check $r "from an engine's panel the same page; a key not on it is refused"
tmx kill-session -t ph 2>/dev/null
exit $tui_fail
