#!/bin/sh
# fault-menu.sh - the dashboard's fault menu is the library's table of
# fault words: its line lists the faults with the values it gives them,
# fits 80 columns, and d gives the thesis's misfire (a fuel delay of 6 s)
# on the chosen cylinders, as `inject' would; a fault on cylinders with
# none chosen keeps the menu open for them.
# Usage: sh tests/tui/fault-menu.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

S=fmenu
tui_open $S 140 30 "$airstart --dashboard"
r=ok
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S s p
tui_wait $S 'PAUSED' || r=fail
tmx send-keys -t $S f 1 3
tui_wait $S 'FAULTS cyl \[13\] 1-9 choose  m misfire  d fuel-delay 6 s  f friction all 1.5  w starter-wear 0.7  l leak 0.05 kg/s  c clear' || r=fail
tui_check $r "the fault menu's line, wide, from the library's fault words"

r=ok
tmx send-keys -t $S d
tui_wait $S 'fault #1 prepared: fuel-delay 1,3 by 6 s, from the start button, in every start' || r=fail
tui_wait $S '0\.000 s  fault +#1 fuel-delay 1,3 by 6 s' || r=fail
tui_check $r "d injects a fuel delay of 6 s on the chosen cylinders"

r=ok
tmx send-keys -t $S f
tmx send-keys -t $S d
sleep 0.3
tui_wait $S '^FAULTS cyl \[\] 1-9 choose' || r=fail
tmx send-keys -t $S 2 m
tui_wait $S 'fault #2 prepared: misfire 2' || r=fail
tui_check $r "a cylinder fault with none chosen keeps the menu open"
tui_close $S

r=ok
tui_open $S 80 24 "$airstart --dashboard"
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S f 5
tui_wait $S '^cyl\[5\] m misfire d fuel-delay f friction w starter-wear l leak c clear *$' || r=fail
tui_check $r "at 80 columns the menu's line names the faults alone"
tui_close $S
exit $tui_fail
