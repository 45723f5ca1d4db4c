#!/bin/sh
# The event log at the prompt shows each event of a start once: a fault
# prepared while the engine waits at rest (after a start, after `reset')
# is logged by the start that applies it, at its start button, not also
# by the start-to-be that `reset' left (which the button replaces).
# Through a pipe: the log is the same as at a terminal.
out=$(printf '%s\n' start run reset 'inject misfire 3' start 'run 0.3 s' |
      env HOME=/nonexistent "$airstart" 2>&1)
n=$(printf '%s\n' "$out" | grep -c '^ *0\.000 s  fault  *#1 misfire 3$')
if [ "$n" != 1 ]; then
	echo "the fault's event logged $n times, want once:"
	printf '%s\n' "$out" | sed 's/^/    | /'
	exit 1
fi
# ... and a fault injected into a start under way is logged as it applies
out=$(printf '%s\n' start 'run 1 s' 'inject misfire 2' 'run 0.1 s' |
      env HOME=/nonexistent "$airstart" 2>&1)
n=$(printf '%s\n' "$out" | grep -c '^ *1\.000 s  fault  *#1 misfire 2$')
if [ "$n" != 1 ]; then
	echo "a fault injected at 1 s logged $n times, want once:"
	printf '%s\n' "$out" | sed 's/^/    | /'
	exit 1
fi
exit 0
