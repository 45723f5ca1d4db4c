#!/bin/sh
# Ctrl-C (SIGINT) interrupts a long run between two steps; the session
# goes on with the simulation where it stopped.  airstart reads commands
# from a FIFO, as it would from any front end that is not a terminal.
. "$(dirname "$0")/lib-fifo.sh"
# a start that ends, then an hour of running: seconds of work
printf 'start\nrun until success\necho success\nrun 3600 s\n' >&9
wait_line success
sleep 0.2
kill -INT "$pid"
printf 'status\necho done\n' >&9
wait_end
grep -q '^interrupted at t = [0-9.]* s (RUNNING)' "$tmp/out" ||
	{ echo "no interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
# the run stopped well short of its hour, and the session carried on
t=$(sed -n 's/^interrupted at t = \([0-9]*\).*/\1/p' "$tmp/out")
[ "$t" -lt 3600 ] || { echo "run was not cut short (t = $t)"; exit 1; }
grep -q "^t $t\.[0-9]* s .*RUNNING" "$tmp/out" ||
	{ echo "status does not show the interrupted time"; cat "$tmp/out"; exit 1; }
grep -q '^done$' "$tmp/out" || { echo "later commands did not run"; exit 1; }
[ "$rc" -eq 0 ] || { echo "exit status $rc"; cat "$tmp/err"; exit 1; }
[ -s "$tmp/err" ] && { echo "unexpected stderr:"; cat "$tmp/err"; exit 1; }
exit 0
