#!/bin/sh
# instructor-faults.sh - a fault given from the dashboard's f menu
# shows in the instructor's panel at once, beside the exercise's own (the
# panel said "no prepared faults" while the menu's leak acted), and the
# same fault from the menu twice is refused (it would be a second leak of
# the same rate), while another fault is taken; with no exercise the
# panel lists the session's faults too, one given before any start among
# them.  The trainee's view of the same session shows none of them.
# Usage: sh tests/tui/instructor-faults.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

ex=$(cd "$(dirname "$0")/../.." && pwd)/scenarios/exercises/misfire-runup.air
r=ok
tui_open fm 130 40 "$airstart" || r=fail
tui_wait fm 's> *$' || r=fail
tmx send-keys -t fm "exercise $ex" Enter
tui_wait fm 'exercise begins' || r=fail
tmx send-keys -t fm watch Enter
tui_wait fm '^  MIS +armed +misfire 1,4,7 on ignition' 20 || r=fail
tmx send-keys -t fm s
tui_wait fm 'CRANKING|PURGING' || r=fail
tmx send-keys -t fm f l
tui_wait fm 'fault #2 prepared: leak 0\.05' || r=fail
tui_wait fm '^  #2 +fired +leak 0\.05 kg/s' || r=fail
tui_cap fm | grep -q 'no prepared faults' &&
	{ r=fail; echo "    the panel says no prepared faults" >&2; }
tui_check $r "the f menu's leak shows in the instructor's panel at once"

r=ok
tmx send-keys -t fm f l
tui_wait fm 'leak 0\.05( kg/s)?: given already \(#2\)' || r=fail
tmx send-keys -t fm f w
tui_wait fm '^  #3 +(fired|next start) +starter-wear 0\.7' || r=fail
tmx send-keys -t fm ':faults' Enter
tui_wait fm 'faults: [0-9]+ lines of output above' || r=fail
n=$(tui_cap fm | grep -cE '#[0-9]+ +(active|prepared|scheduled) +leak')
[ "$n" = 1 ] || { r=fail; echo "    $n leaks in the session" >&2; }
tui_check $r "the same fault from the menu twice is refused; another is taken"

r=ok
tmx send-keys -t fm a
tmx send-keys -t fm ':view trainee' Enter
tui_wait fm '^view: trainee|view: trainee' || r=fail
tmx send-keys -t fm x
sleep 0.3
tui_cap fm | grep -Eq '#2 +fired|#3 +fired|INSTRUCTOR' &&
	{ r=fail; echo "    the trainee's view shows the given faults" >&2; }
tui_check $r "the trainee's view shows none of the instructor's faults"
tmx send-keys -t fm q
tmx kill-server 2>/dev/null

# no exercise: the panel lists the faults the session was given
r=ok
tui_open fn 100 30 "$airstart" || r=fail
tui_wait fn 's> *$' || r=fail
tmx send-keys -t fn watch Enter
tui_wait fn 's start' 20 || r=fail
tui_cap fn | grep -q '^INSTRUCTOR' && { r=fail; echo "    a panel with nothing to show" >&2; }
tmx send-keys -t fn f l
tui_wait fn 'fault #1 prepared: leak 0\.05' || r=fail
tui_wait fn '^INSTRUCTOR  the faults given' || r=fail
tui_wait fn '^  #1 +armed +leak 0\.05 kg/s' || r=fail
tmx send-keys -t fn s
tui_wait fn 'CRANKING|PURGING' || r=fail
tui_wait fn '^  #1 +fired +leak 0\.05 kg/s' || r=fail
tmx send-keys -t fn f 3 m
tui_wait fn '^  #2 +(fired|armed) +misfire 3' || r=fail
tui_check $r "with no exercise the panel lists the faults given, before a start too"
tmx send-keys -t fn q
exit $tui_fail
