#!/bin/sh
# History: written to $XDG_STATE_HOME/airstart/history (the directories
# created), read back by the next session (Up arrow, Ctrl-R search); an
# unusable history location is a warning, never fatal.
. "$(dirname "$0")/lib.sh"

start_repl
wait_for 'READY 0\.0s> *$'
keys 'echo first-session' Enter
wait_for '^first-session$'
keys 'version' Enter
wait_for '^airstart [0-9]'
keys 'quit' Enter
n=0
until [ -f "$tmp/state/airstart/history" ] &&
	grep -q 'first-session' "$tmp/state/airstart/history" &&
	grep -q '^quit' "$tmp/state/airstart/history"; do
	n=$((n + 1))
	[ $n -gt 100 ] && fail "history file not written"
	sleep 0.05
done

# a new session: Up brings back the last line, Ctrl-R finds an older one
start_repl
wait_for 'READY 0\.0s> *$'
keys Up
wait_for '> quit$'
keys C-u C-r 'first'
wait_for 'echo first-session'
keys Enter
wait_for '^first-session$'
keys C-d

# the state directory cannot be made: a warning, and the REPL still works
: >"$tmp/not-a-dir"
XDG_STATE=$tmp/not-a-dir start_repl
wait_for 'warning: no history'
wait_for 'READY 0\.0s> *$'
keys 'echo still-here' Enter
wait_for '^still-here$'
exit 0
