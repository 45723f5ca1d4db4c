#!/bin/sh
# trainee-panel.sh - a joined trainee's panel shows what a control room's
# panel shows, as live as the instructor's session: the starts left are
# the engine's count (`air') from the plant now, while the engine runs
# after a start too; an instructor's prepared fault (the cold start's
# friction) does not move the trainee's figures; lamps for the
# interlocks that block, not READY with the turning gear engaged and a
# shutdown latched; the exercise's briefing on joining and its final
# score at its end reach the trainee's terminal.
# Usage: sh tests/tui/trainee-panel.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
sock=$tui_home/share/s.sock
trainee() {     # trainee WINDOW: a joined terminal in window WINDOW
	tmx new-window -d -t "ins:$1" "env HOME=$tui_home LANG=C.UTF-8 LC_ALL= \
TERM=screen-256color $airstart --join $sock; echo JOIN-EXIT \$?; sleep 30"
}
# starts WINDOW: the "N/6 st" of a panel's bottle gauge
starts() {
	tui_cap "$1" | grep -oE 'BOTTLE .* [0-9]+/[0-9]+ st' | grep -oE '[0-9]+/' |
		tr -d /
}

r=ok
tui_open ins 100 30 "$airstart" || r=fail
tui_wait ins 's> *$' || r=fail
tmx send-keys -t ins:0 "share $sock" Enter
tui_wait ins:0 "a trainee joins with: airstart --join" || r=fail
trainee 1
tui_wait ins:1 'TRAINEE \|' || r=fail
# lamps: the turning gear engaged and a shutdown latched block the start
tmx send-keys -t ins:0 'turning-gear engage' Enter 'shutdown' Enter
tui_wait ins:1 'START BLOCKED +\{TURNING GEAR +SHUTDOWN\}' || r=fail
tui_cap ins:1 | head -n 1 | grep -q 'READY' &&
	{ r=fail; echo "    the panel says READY with the start blocked" >&2; }
tmx send-keys -t ins:1 ':shutdown reset' Enter
tui_wait ins:1 'shutdown by the emergency stop reset' || r=fail
tui_wait ins:1 'START BLOCKED +\{TURNING GEAR\}' || r=fail
tmx send-keys -t ins:1 ':turning-gear disengage' Enter
tui_wait ins:1 'AIRSTART c26-33l9 +onoff +READY *$' || r=fail
tui_cap ins:1 | head -n 1 | grep -q '{' &&
	{ r=fail; echo "    a lamp stays lit with nothing blocking" >&2; }
tui_check $r "lamps for the turning gear and a latched shutdown; the trainee resets it at rest"

r=ok
tmx send-keys -t ins:1 ':start' Enter
tui_wait ins:0 "share: trainee 1 ran 'start': ok" || r=fail
tmx send-keys -t ins:0 'run' Enter
tui_wait ins:0 'RUNNING [0-9.]+s> *$' 20 || r=fail
tmx send-keys -t ins:0 'air' Enter
tui_wait ins:0 '^starts remaining [0-9]+ of' || r=fail
want=$(tui_cap ins:0 | grep -oE '^starts remaining [0-9]+' | tail -n 1 |
	grep -oE '[0-9]+$')
tui_wait ins:1 "BOTTLE .* $want/6 st" 5 ||
	{ r=fail; echo "    air says $want, the trainee's panel $(starts ins:1)" >&2; }
tui_check $r "the trainee's starts left follow the plant while the engine runs: air's $want"

tmx send-keys -t ins:1 q
tui_wait ins:1 'JOIN-EXIT 0' || r=fail
tmx send-keys -t ins:0 'share off' Enter 'quit' Enter
tmx kill-session -t ins 2>/dev/null

# the cold start: the trainee's figures are the plant's without the
# instructor's friction; the briefing on joining, the score at the end
r=ok
tui_open ins 100 40 "$airstart" || r=fail
tui_wait ins 's> *$' || r=fail
tmx send-keys -t ins:0 "exercise $top/scenarios/exercises/cold-start.air" Enter
tui_wait ins:0 'exercise begins' || r=fail
tmx send-keys -t ins:0 'air' Enter
tui_wait ins:0 '^starts remaining [0-9]+ of' || r=fail
cold=$(tui_cap ins:0 | grep -oE '^starts remaining [0-9]+' | grep -oE '[0-9]+$')
warm=$("$airstart" -q -c 'set tank.pressure 24.9 bar; air' |
	grep -oE '^starts remaining [0-9]+' | grep -oE '[0-9]+$')
[ -n "$cold" ] && [ -n "$warm" ] && [ "$cold" != "$warm" ] ||
	{ r=fail; echo "    the fault does not change air's count ($cold, $warm)" >&2; }
tmx send-keys -t ins:0 "share $sock" Enter
tui_wait ins:0 "a trainee joins with" || r=fail
trainee 1
tui_wait ins:1 'from the instructor: [0-9]+ lines above' || r=fail
tui_wait ins:1 'BRIEFING: Cold start with high friction' || r=fail
tui_wait ins:1 'objective: start the cold engine' || r=fail
tui_cap ins:1 | grep -Eq 'fault|friction all|COLD' &&
	{ r=fail; echo "    the briefing names the prepared fault" >&2; }
tui_wait ins:1 "BOTTLE .* $warm/6 st" 5 ||
	{ r=fail; echo "    the trainee's panel counts $(starts ins:1), the plant without the fault $warm (with it $cold)" >&2; }
tui_check $r "the briefing on joining; the trainee's starts left know nothing of the instructor's fault"

r=ok
tmx send-keys -t ins:0 'exercise end' Enter
tui_wait ins:1 'score: [0-9.]+ points of 100' || r=fail
tui_check $r "the exercise's final score reaches the trainee's terminal"
tmx send-keys -t ins:0 'quit' Enter
tui_wait ins:1 'JOIN-EXIT 0' || r=fail
exit $tui_fail
