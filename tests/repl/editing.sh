#!/bin/sh
# The interactive REPL as a person sees it at a terminal: the prompt with
# scenario, mode, state and time, emacs-style editing, Tab completion of
# commands, parameters and sub-commands, Ctrl-C abandoning a line, Ctrl-D.
. "$(dirname "$0")/lib.sh"

start_repl
wait_for '^c26-33l9 onoff READY 0\.0s> *$'

# Tab completes a command and a parameter; Enter runs what is shown
keys 'sho' Tab 'tank.pres' Tab Enter
wait_for '^tank\.pressure +24\.9 bar'
screen | grep -q '> show tank\.pressure *$' || fail "completion not on the line"

# two candidates: a second Tab lists them
keys 'run until fuel-o' Tab Tab
wait_for '^fuel-on-speed +fuel-on'
keys C-u

# editing: a typo fixed with Backspace, Ctrl-A to the start of the line
keys 'tatux' BSpace 's' C-a 's' Enter
wait_for '^t 0\.000 s +speed 0\.0 rpm'

# the prompt follows the sequence
keys 'start' Enter 'run 2 s' Enter
wait_for '^c26-33l9 onoff PURGING 2\.0s> *$'
keys 'mode fixed' Enter
wait_for '^c26-33l9 fixed PURGING 2\.0s> *$'

# Ctrl-C drops the half-typed line and gives a fresh prompt
keys 'echo never' C-c
sleep 0.2
keys 'echo after' Enter
wait_for '^after$'
screen | grep -q '^never$' && fail "the abandoned line ran"

# Ctrl-D on an empty line leaves
keys C-d
wait_for '^c26-33l9 fixed PURGING 2\.0s> *$'
n=0
while tmux -S "$sock" list-panes -t "t$session" -F '#{pane_current_command}' 2>/dev/null |
	grep -q airstart; do
	n=$((n + 1))
	[ $n -gt 100 ] && fail "airstart still running after Ctrl-D"
	sleep 0.05
done
exit 0
