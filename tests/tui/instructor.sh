#!/bin/sh
# instructor.sh - the instructor's panel at 80x24 in ASCII: with an
# exercise loaded the event pane opens with the running score and each
# prepared fault with its state and trigger (armed, then fired when its
# trigger came); i hides and shows it; after `:view trainee' none of it
# shows (the fault's name, its trigger, the score) and i says why.
# Usage: sh tests/tui/instructor.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

ex=$(cd "$(dirname "$0")/../.." && pwd)/scenarios/exercises/misfire-runup.air
S=ins
r=ok
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart" || r=fail
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S "exercise $ex" Enter
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S watch Enter
tui_wait $S 's start  \? keys' 20 || r=fail
tui_wait $S '^INSTRUCTOR  score 100\.0/100 \(running, penalty 0\.0\)' || r=fail
tui_wait $S '^  MIS +armed +misfire 1,4,7 on ignition' || r=fail
tui_check $r "the panel shows the exercise's fault armed, its trigger and the score"

r=ok
tmx send-keys -t $S + + + + s
tui_wait $S '^  MIS +fired +misfire 1,4,7 on ignition' 60 || r=fail
tui_wait $S '^INSTRUCTOR  score [0-9.]+/100 \(running, penalty [0-9.]+\)' || r=fail
tmx send-keys -t $S i
tui_wait $S 'instructor panel off' || r=fail
tui_cap $S | grep -q '^INSTRUCTOR' && { r=fail; echo "    i did not hide it" >&2; }
tmx send-keys -t $S i
tui_wait $S '^INSTRUCTOR  score' || r=fail
tui_check $r "the fault fired at its trigger; i hides and shows the panel"

r=ok
tmx send-keys -t $S ':view trainee' Enter
tui_wait $S '^view: trainee' || r=fail
pane=$(tui_cap $S)
printf '%s\n' "$pane" | grep -Eq 'INSTRUCTOR|MIS|on ignition|score' &&
	{ r=fail; echo "    the trainee sees:" >&2; printf '%s\n' "$pane" >&2; }
tmx send-keys -t $S i
tui_wait $S "the trainee's view has no instructor panel" || r=fail
tui_check $r "the trainee's view shows no panel, fault or score"
tmx send-keys -t $S q
tmx kill-server 2>/dev/null
exit $tui_fail
