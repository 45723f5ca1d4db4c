#!/bin/sh
# trainee-air.sh - every trainee view counts the starts left one way
# (share_trainee_starts): the plant as it is, the faults the trainee
# cannot know of left out.  The cold-start exercise's hidden friction
# changes the instructor's `air'; `air' in `view trainee' and the local
# `watch --trainee' panel give the count of the plant without it (a
# plain session at the same pressure), as the joined panel does
# (trainee-panel.sh).
# Usage: sh tests/tui/trainee-air.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
ex=$top/scenarios/exercises/cold-start.air
count() { grep -oE '^starts remaining [0-9]+' | grep -oE '[0-9]+$'; }

r=ok
warm=$("$airstart" -q -c 'set tank.pressure 24.9 bar; air' | count)
cold=$("$airstart" -q -c "exercise $ex; air" 2>&1 | count)
seen=$("$airstart" -q -c "exercise $ex; view trainee; air" 2>&1 | count)
[ -n "$warm" ] && [ -n "$cold" ] && [ "$warm" != "$cold" ] ||
	{ r=fail; echo "    the hidden fault does not move the instructor's count ($cold, $warm)" >&2; }
[ "$seen" = "$warm" ] ||
	{ r=fail; echo "    air in view trainee counts $seen, the plant without the fault $warm (with it $cold)" >&2; }
tui_check $r "air in the trainee's view counts without the hidden fault"

r=ok
tui_open tw 100 40 "$airstart" || r=fail
tui_wait tw 's> *$' || r=fail
tmx send-keys -t tw "exercise $ex" Enter
tui_wait tw 'exercise begins' || r=fail
tmx send-keys -t tw 'view trainee' Enter 'watch --trainee' Enter
tui_wait tw 'TRAINEE \|' || r=fail
tui_wait tw "BOTTLE .* $warm/6 st" 5 ||
	{ r=fail; echo "    watch --trainee counts otherwise; the plant without the fault $warm (with it $cold)" >&2; tui_cap tw >&2; }
tui_check $r "watch --trainee counts the starts left without the hidden fault"
tmx send-keys -t tw q
tui_wait tw 's> *$' || r=fail
tmx send-keys -t tw quit Enter
exit $tui_fail
