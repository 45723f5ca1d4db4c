#!/bin/sh
# The event log at the prompt shows each event of a start once: a fault
# prepared while the engine waits at rest (after a start, after `reset')
# is logged by the start that applies it, at its start button, not also
# by the start-to-be that `reset' left (which the button replaces); one
# injected into a start under way is logged as it applies.  Through a
# pipe: the log is the same as at a terminal.

# once WHAT ERE COMMAND...: the session's output has one line matching ERE
once() {
	what=$1 ere=$2
	shift 2
	out=$(printf '%s\n' "$@" | env HOME=/nonexistent "$airstart" 2>&1)
	n=$(printf '%s\n' "$out" | grep -c -- "$ere")
	[ "$n" = 1 ] && return 0
	echo "$what logged $n times, want once:"
	printf '%s\n' "$out" | sed 's/^/    | /'
	exit 1
}

once "a fault prepared after reset" '^ *0\.000 s  fault  *#1 misfire 3$' \
	start run reset 'inject misfire 3' start 'run 0.3 s'
once "a fault injected at 1 s" '^ *1\.000 s  fault  *#1 misfire 2$' \
	start 'run 1 s' 'inject misfire 2' 'run 0.1 s'
exit 0
