#!/bin/sh
# alarms.sh - the alarm panel of the dashboard at 80x24 with NO_COLOR: a
# start on which every cylinder misfires ends by the failed-ignition rule
# and the unburned charges raise the gas alarms; they await
# acknowledgement (UNACK and a reverse-video blink each half second, no
# colour needed), k acknowledges them all, and then nothing is left to
# acknowledge.
# Usage: sh tests/tui/alarms.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

S=alm
r=ok
tui_open $S 80 24 "env NO_COLOR=1 $airstart --dashboard" || r=fail
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S ':inject misfire all' Enter
tmx send-keys -t $S + + + + + s
tui_wait $S 'FAILED  \[.*UNACK [0-9]+\]: failed ignition' 60 || r=fail
tui_check $r "a failed ignition ends the start; its gas alarms await acknowledgement"

# the title blinks: its attributes differ between two half-second phases
r=ok
n=0
a=$(tmx capture-pane -e -p -t $S | head -1)
while [ $n -lt 30 ]; do
	sleep 0.1
	b=$(tmx capture-pane -e -p -t $S | head -1)
	[ "$a" != "$b" ] && break
	n=$((n + 1))
done
[ "$a" != "$b" ] || { r=fail; echo "    the title did not blink" >&2; }
printf '%s\n' "$a$b" | grep -q '\[3[0-7]m\|\[38;' &&
	{ r=fail; echo "    colour under NO_COLOR" >&2; }
tui_check $r "an unacknowledged alarm blinks, without colour"

r=ok
tmx send-keys -t $S k
tui_wait $S '[0-9]+ alarms? acknowledged' || r=fail
tui_cap $S | head -1 | grep -q 'UNACK' &&
	{ r=fail; echo "    UNACK stayed after k" >&2; }
a=$(tmx capture-pane -e -p -t $S | head -1)
sleep 0.6
b=$(tmx capture-pane -e -p -t $S | head -1)
[ "$a" = "$b" ] || { r=fail; echo "    still blinking after k" >&2; }
tmx send-keys -t $S ':ack all' Enter
tui_wait $S 'no alarm to acknowledge' || r=fail
tui_check $r "k acknowledges every alarm; then :ack all finds none"

# the key help still fits 80 columns with k in it
r=ok
tmx send-keys -t $S Escape '?'
tui_wait $S 'k ack n 1 rev \+- speed f faults r reset : command q REPL$' ||
	r=fail
tui_check $r "the key help names k and fits 80 columns"

tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S 'quit' Enter
exit $tui_fail
