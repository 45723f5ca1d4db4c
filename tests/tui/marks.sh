#!/bin/sh
# marks.sh - the start's events lettered on the trends' time axis at
# 80x24 in ASCII: F fuel-on, then the gas, ignition or disengagement, S
# success on every chart's axis, in time order; X where the operator
# stopped the engine; the letters explained in the events pane's title
# and on the third page of `?'.
# Usage: sh tests/tui/marks.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

# axes NAME: the letters on the trend column's time-axis rows (they
# begin "0-"), in order: the time labels are digits and a small s
axes() {
	tui_cap "$1" | cut -c42- | grep '^0-' | tr -cd 'FGIDSAX\n'
}

S=mrk
r=ok
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart --dashboard" || r=fail
tui_wait $S 's start  \? keys' 20 || r=fail
axes $S | grep -q . && { r=fail; echo "    letters before a start" >&2; }
# 5x, not max: the clock runs on after the success, and at max speed the
# 20 s axis would be 100 s before the stop, its letters sharing cells
tmx send-keys -t $S + + s
# RUNNING shows from the disengage on; the letters are checked once the
# success itself is in the event list
tui_wait $S 'success +running on its own' 60 || r=fail
tui_wait $S '^EVENTS AND ALARMS  F fuel-on G gas I ignition D diseng\. S success A alarm X fail$' || r=fail
n=$(axes $S | grep -c '^F[GID][GID]*S$')
[ "$n" = 3 ] || { r=fail; echo "    $n axes with F..S:" >&2; tui_cap $S >&2; }
tui_check $r "fuel-on, gas/ignition/disengage and success lettered in order on the three axes"

r=ok
# the stop at least a second of the clock after the success (6.7 s), so X
# and S never share a cell of the 20 s axis (0.5 s a cell; the graver X
# would hide the S), and before the clock passes 20 s (the axis would
# widen): back to 1x for it, whatever the machine's load
tmx send-keys -t $S - -
tui_wait $S ' t ([89]|1[0-9])\.[0-9]+ s \| 1x' 60 || r=fail
tmx send-keys -t $S a
tui_wait $S 'STOPPED' || r=fail
n=0
while [ $n -lt 100 ] && [ "$(axes $S | grep -c '^F[GID][GID]*SX$')" != 3 ]; do
	sleep 0.05; n=$((n + 1))
done
[ "$(axes $S | grep -c '^F[GID][GID]*SX$')" = 3 ] || { r=fail; echo "    no X after S:" >&2; tui_cap $S >&2; }
tmx send-keys -t $S '?' '?' '?'
tui_wait $S '^axis: F fuel-on G gas I ignition D disengage S success A alarm X fail/stop' || r=fail
tui_check $r "the operator's stop is an X after S; ? explains the letters"
tmx send-keys -t $S q
tmx kill-server 2>/dev/null
exit $tui_fail
