# lib-fifo.sh - what the REPL tests that drive airstart through a FIFO
# share (as a front end that is not a terminal would): the session started
# on the FIFO, waiting for a line of its output by polling (never a fixed
# sleep as the test), and waiting for it to end.  Sourced with $airstart
# set; the session's output is in $tmp/out and $tmp/err, its pid in $pid,
# and commands go to descriptor 9.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-fifo.XXXXXX") || exit 1
trap 'exec 9>&-; kill "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM
mkfifo "$tmp/in" || exit 1

"$airstart" -q <"$tmp/in" >"$tmp/out" 2>"$tmp/err" &
pid=$!
exec 9>"$tmp/in"

# wait_line REGEX: poll the output until a line matches (30 s at most)
wait_line() {
	n=0
	until grep -q "$1" "$tmp/out" 2>/dev/null; do
		n=$((n + 1))
		[ $n -gt 600 ] && { echo "timed out waiting for: $1"; cat "$tmp/out" "$tmp/err"; exit 1; }
		sleep 0.05
	done
}

# wait_end: close the session's input and wait for it to end (30 s at
# most); its exit status in $rc
wait_end() {
	exec 9>&-
	n=0
	while kill -0 "$pid" 2>/dev/null; do
		n=$((n + 1))
		[ $n -gt 600 ] && { echo "airstart did not finish"; cat "$tmp/out"; exit 1; }
		sleep 0.05
	done
	wait "$pid"
	rc=$?
}
