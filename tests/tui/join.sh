#!/bin/sh
# join.sh - two views of one session at 80x24: the instructor loads an
# exercise whose prepared fault (MIS, three cylinders misfiring from the
# first combustion) is hidden from the trainee, and shares the session; a
# second terminal joins it with `airstart --join'.  The trainee's start
# runs in the instructor's session and shows on the trainee's panel with
# nothing of the fault, before or after it acts; the trainee's `inject' is refused
# on its screen; the trainee leaving leaves the instructor's prompt
# working, and the instructor leaving makes a trainee's terminal leave
# cleanly.  Then `watch --trainee': the local panel in the trainee's view.
# Usage: sh tests/tui/join.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
ex=$top/scenarios/exercises/misfire-runup.air
sock=$tui_home/share/s.sock
trainee() {     # trainee WINDOW: a joined terminal in window WINDOW
	tmx new-window -d -t "ins:$1" "env HOME=$tui_home LANG=C.UTF-8 LC_ALL= \
TERM=screen-256color $airstart --join $sock; echo JOIN-EXIT \$?; sleep 30"
}

r=ok
tui_open ins 80 24 "$airstart" || r=fail
tui_wait ins 's> *$' || r=fail
tmx send-keys -t ins:0 "exercise $ex" Enter
tui_wait ins:0 'exercise begins' || r=fail
tmx send-keys -t ins:0 "share $sock" Enter
tui_wait ins:0 "a trainee joins with: airstart --join" || r=fail
mode=$(stat -c %a "$tui_home/share" 2>/dev/null)
[ "$mode" = 700 ] || { r=fail; echo "    the socket's directory has mode $mode" >&2; }
trainee 1
tui_wait ins:1 'TRAINEE \|.*q leave' || r=fail
tui_wait ins:0 'share: trainee 1 joined' || r=fail
tui_check $r "a second terminal joins the shared session; the instructor is told"

# the trainee presses start by command; the instructor runs 3 s of it
r=ok
tmx send-keys -t ins:1 ':start' Enter
tui_wait ins:0 "share: trainee 1 ran 'start': ok" || r=fail
# its message is the answer less the events its pane lists
tui_wait ins:1 '^start: ok *$' || r=fail
tui_wait ins:0 'onoff CRANKING 0\.0s> *$' || r=fail     # the prompt drawn anew
tmx send-keys -t ins:0 'run 3 s' Enter
tui_wait ins:0 '0\.000 s +start +start: bottle' || r=fail # its events here too
tui_wait ins:1 't 3\.00 s \| TRAINEE' || r=fail
tui_wait ins:1 'fuel-on-speed +fuel-on speed' || r=fail
tui_cap ins:1 | grep -Eiq 'fault|misfir|MIS|#1' &&
	{ r=fail; echo "    the trainee's panel names the hidden fault:" >&2;
	  tui_cap ins:1 | sed 's/^/    | /' >&2; }
tui_check $r "the trainee's start runs; its panel shows nothing of the hidden fault"

# the instructor takes the prepared fault out and puts it back: the
# engine logs the removal, which the trainee must not see either (the
# next 0.5 s make a new frame that would carry it)
r=ok
tmx send-keys -t ins:0 'disarm MIS' Enter 'arm MIS' Enter 'events' Enter
tui_wait ins:0 'fault-cleared +#1 misfire' || r=fail
tmx send-keys -t ins:0 'run 0.5 s' Enter
tui_wait ins:1 't 3\.50 s \| TRAINEE' || r=fail
tui_cap ins:1 | grep -Eiq 'fault|misfir|cancelled|#1' &&
	{ r=fail; echo "    the trainee's panel shows the removal:" >&2;
	  tui_cap ins:1 | sed 's/^/    | /' >&2; }
tui_check $r "the removal of a hidden fault stays hidden from the trainee"

r=ok
tmx send-keys -t ins:1 ':inject misfire 3' Enter
tui_wait ins:1 "inject: not allowed from the trainee's view" || r=fail
tui_wait ins:0 "trainee 1: 'inject misfire 3' refused" || r=fail
tmx send-keys -t ins:1 p
tui_wait ins:1 "p: not a key of the trainee's view" || r=fail
tui_check $r "inject is refused on the trainee's screen; no pause key there"

# to the end: the fault acts at the first combustion; the instructor's
# prompt names it, the trainee's panel shows its symptoms only (the
# sequence's events, the gas), never the fault
r=ok
tmx send-keys -t ins:0 'run' Enter
tui_wait ins:0 'fault +#2 +misfire 1,4,7' || r=fail
tui_wait ins:1 'ignition +first combustion' || r=fail
tui_wait ins:1 'success +running on its own' || r=fail
tui_cap ins:1 | grep -Eiq 'fault +#?[0-9]|misfire +([0-9]|all)' &&
	{ r=fail; echo "    the trainee's panel names the fault that acts:" >&2;
	  tui_cap ins:1 | sed 's/^/    | /' >&2; }
tui_check $r "a fault that acts shows its symptoms on the trainee's panel, never its name"

r=ok
tmx send-keys -t ins:1 q
tui_wait ins:1 'JOIN-EXIT 0' || r=fail
tui_wait ins:0 'share: trainee 1 left' || r=fail
tmx send-keys -t ins:0 'status' Enter
tui_wait ins:0 'RUNNING' || r=fail
tui_wait ins:0 'gas [0-9.]+ %LEL +RUNNING' || r=fail
tui_check $r "the trainee leaving leaves the instructor's prompt working"

r=ok
trainee 2
tui_wait ins:2 'TRAINEE \|' || r=fail
tui_wait ins:0 'share: trainee 2 joined' || r=fail
tmx send-keys -t ins:0 'quit' Enter
tui_wait ins:2 'session closed by the instructor' || r=fail
tui_wait ins:2 'JOIN-EXIT 0' || r=fail
[ -e "$sock" ] && { r=fail; echo "    the socket outlived the session" >&2; }
tui_check $r "the instructor leaving closes the trainee's terminal cleanly"

# watch --trainee: the same session's panel in the trainee's view
r=ok
tui_open tw 80 24 "$airstart" || r=fail
tui_wait tw 's> *$' || r=fail
tmx send-keys -t tw "exercise $ex" Enter
tui_wait tw 'exercise begins' || r=fail
tmx send-keys -t tw 'watch --trainee' Enter
tui_wait tw 'TRAINEE \|.*q REPL' || r=fail
tmx send-keys -t tw f
tui_wait tw "f: not a key of the trainee's view" || r=fail
tmx send-keys -t tw ':inject misfire 3' Enter
tui_wait tw "inject: not allowed from the trainee's view" || r=fail
tmx send-keys -t tw s
tui_wait tw 'fuel-on-speed +fuel-on speed' 20 || r=fail
tmx send-keys -t tw a
tui_wait tw 'STOPPED' 20 || r=fail
tui_cap tw | grep -Eiq 'fault|misfir|#1' &&
	{ r=fail; echo "    watch --trainee names the hidden fault" >&2; }
tmx send-keys -t tw q
tui_wait tw 's> *$' || r=fail
tmx send-keys -t tw 'view' Enter
tui_wait tw 'view: instructor' || r=fail
tmx send-keys -t tw 'quit' Enter
tui_check $r "watch --trainee: no fault menu, inject refused, the hidden fault hidden"
exit $tui_fail
