#!/bin/sh
# join-reset.sh - after `reset' the joined trainee's panel reads the
# bottle the next start will use, as `status' and the instructor's panel
# do: a start drawn the receiver down, `reset' and `set tank.pressure 30
# bar' made, the trainee's tank gauge says 30.0 bar, not what the last
# start left.
# Usage: sh tests/tui/join-reset.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

sock=$tui_home/share/s.sock
r=ok
tui_open ins 100 30 "$airstart" || r=fail
tui_wait ins 's> *$' || r=fail
tmx send-keys -t ins:0 "start" Enter "run" Enter
tui_wait ins:0 'valve-closed' || r=fail
tmx send-keys -t ins:0 "reset" Enter "set tank.pressure 30 bar" Enter "status" Enter
tui_wait ins:0 'tank 30\.00 bar' || r=fail
tmx send-keys -t ins:0 "share $sock" Enter
tui_wait ins:0 "a trainee joins with: airstart --join" || r=fail
tmx new-window -d -t "ins:1" "env HOME=$tui_home LANG=C.UTF-8 LC_ALL= \
TERM=screen-256color $airstart --join $sock; echo JOIN-EXIT \$?; sleep 30"
tui_wait ins:1 'TRAINEE \|.*q leave' || r=fail
tui_wait ins:1 'BOTTLE .* 30\.00 bar' || { r=fail; tui_cap ins:1 >&2; }
tui_check $r "after reset the trainee's panel shows the bottle the next start uses"
tmx send-keys -t ins:1 q
tmx send-keys -t ins:0 quit Enter
exit $tui_fail
