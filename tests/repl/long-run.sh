#!/bin/sh
# An hour of simulated time costs bounded memory.  One airstart reads its
# commands from a FIFO: a start, then ten minutes on, then the rest of the
# hour; the process's peak resident size (VmHWM in /proc/PID/status) is
# read after each.  What grows with time is bounded: the plot's samples of
# the start (PLOT_REC_MAX, every other one dropped when full, so ten
# minutes already fill them), the backtrack ring (SNAP_BACKTRACK copies),
# while the event log grows only by events (none while the engine runs on
# its own).  The second peak may exceed the first by at most 512 kB.
[ -r /proc/self/status ] || { echo "no /proc/self/status"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-long.XXXXXX") || exit 1
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM

mkfifo "$tmp/in" || exit 1
# under AddressSanitizer freed blocks wait in a quarantine (256 MB) before
# they are reused, so the peak would grow with every allocation made and
# freed; without one the peak is the program's own (no effect otherwise)
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0" \
	LC_ALL=C "$airstart" -q <"$tmp/in" >"$tmp/out" 2>&1 &
pid=$!
exec 3>"$tmp/in"

# until LINE appears in the output (the process answering, not a clock:
# the loop ends early when airstart has died)
wait_line() {
	while ! grep -qx "$1" "$tmp/out"; do
		kill -0 "$pid" 2>/dev/null ||
			{ echo "airstart ended before '$1':"; cat "$tmp/out"; exit 1; }
		sleep 0.1
	done
}
hwm() { awk '/^VmHWM:/ { print $2 }' "/proc/$pid/status"; }

printf 'start\nrun\nrun 600 s\necho ten-minutes\n' >&3
wait_line ten-minutes
a=$(hwm)
printf 'run 3000 s\nstatus\nevents\necho one-hour\n' >&3
wait_line one-hour
b=$(hwm)
printf 'quit\n' >&3
exec 3>&-
wait "$pid"
rc=$?
pid=

grep -q 'RUNNING' "$tmp/out" ||
	{ echo "not running on its own after the hour:"; cat "$tmp/out"; exit 1; }
grep -q '^t 36[0-9][0-9]\.' "$tmp/out" ||
	{ echo "the status is not an hour on:"; cat "$tmp/out"; exit 1; }
if grep -Eiq '(^|[^a-z])-?(nan|inf)([^a-z]|$)|invariant' "$tmp/out"; then
	echo "nan, inf or a broken invariant:"
	cat "$tmp/out"
	exit 1
fi
[ "$rc" -eq 0 ] || { echo "exit status $rc"; cat "$tmp/out"; exit 1; }
[ -n "$a" ] && [ -n "$b" ] || { echo "no VmHWM read ($a, $b)"; exit 1; }
echo "peak resident: $a kB after 10 min, $b kB after 60 min"
[ $((b - a)) -le 512 ] ||
	{ echo "memory grew by $((b - a)) kB from 10 to 60 min of simulation"; exit 1; }
exit 0
