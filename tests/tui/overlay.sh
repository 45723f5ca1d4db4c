#!/bin/sh
# overlay.sh - a finished start laid over the running one on the trends,
# at 80x24 in ASCII (series drawn '*' for the running start, 'o' for the
# one laid under it): o shows start 1 under start 2, the chart titles say
# so, both series are drawn, and o again (only one kept) turns it off.
# Usage: sh tests/tui/overlay.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

S=ovl
r=ok
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart --dashboard" || r=fail
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S o
tui_wait $S 'no finished start to lay over' || r=fail
# as fast as it goes: the first start, stopped, at rest, the second
tmx send-keys -t $S + + + + + + s
tui_wait $S 'RUNNING' 60 || r=fail
tmx send-keys -t $S a
tui_wait $S 'STOPPED' || r=fail
tui_wait $S ' 0\.0 rpm SPEED' 60 || r=fail
tmx send-keys -t $S s
tui_wait $S 'PURGING|FUEL ON|RUNNING' || r=fail
tmx send-keys -t $S o
tui_wait $S 'overlay: start 1' || r=fail
tui_wait $S 'SPEED rpm \+start 1' || r=fail
pane=$(tui_cap $S)
# the trend column (from x 41) holds both series
printf '%s\n' "$pane" | cut -c42- | grep -q 'o' &&
	printf '%s\n' "$pane" | cut -c42- | grep -q '\*' ||
	{ r=fail; echo "    one series only:" >&2; printf '%s\n' "$pane" >&2; }
tmx send-keys -t $S o
tui_wait $S 'overlay off' || r=fail
tui_cap $S | grep -q '+start 1' && { r=fail; echo "    still laid over" >&2; }
tui_check $r "o lays the finished start 1 over start 2, and o again takes it off"
tmx send-keys -t $S q
tmx kill-server 2>/dev/null
exit $tui_fail
