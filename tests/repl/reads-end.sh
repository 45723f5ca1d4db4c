#!/bin/sh
# Every reader of a file the user names reads a regular file to its end
# and refuses what may never end, with the reason, at once: /dev/zero (no
# end, no newline: memory grew past 1 GB) and a FIFO with no writer (the
# open blocked for ever).  `exercise results' into a FIFO nobody reads is
# an error at `exercise end', not a hang.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-reads.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }
mkfifo ff || exit 1
# a memory limit, so that /dev/zero read into memory fails the test and
# not the machine; a sanitizer build reserves terabytes of shadow
# address space and cannot start under one, and runs without it
lim=2000000
( (ulimit -v $lim; "$airstart" -q -c 'echo x') ) >/dev/null 2>&1 || lim=unlimited

for f in /dev/zero ./ff; do
	case $f in ./ff) why='a FIFO, not a regular file' ;;
	*) why='a device, not a regular file' ;; esac
	for c in "source $f" "replay $f" "sweep --merge $f" "snapshot load $f" \
		"watch --replay $f" "exercise $f"; do
		(ulimit -v $lim; timeout 15 "$airstart" -q -c "$c") >out 2>err
		rc=$?
		[ $rc -eq 2 ] || no "'$c': exit $rc, expected 2 (a refusal)"
		grep -q "$f: $why" err || no "'$c': no reason: $(head -c 160 err)"
	done
	(ulimit -v $lim; timeout 15 "$airstart" -q -f "$f") >out 2>err
	rc=$?
	[ $rc -eq 2 ] || no "-f $f: exit $rc, expected 2"
	grep -q "$f: $why" err || no "-f $f: no reason: $(head -c 160 err)"
done
# a file larger than a reader reads at most is refused by its size
truncate -s 300M big.air
timeout 15 "$airstart" -q -c 'source big.air' >out 2>err
grep -q 'big.air: .*larger than' err || no "a 300 MB script: $(head -c 160 err)"

# the results of an exercise into a FIFO nobody reads
printf 'exercise title T\nexercise results ff\nexercise begin\n' >ex.air
timeout 20 "$airstart" -q -c 'exercise ex.air; start; run 1 s; exercise end' \
	>out 2>err
rc=$?
[ $rc -eq 124 ] && no "exercise end with results into a FIFO hangs"
grep -q "ff.*a FIFO that no process reads" err ||
	no "exercise results into a FIFO: $(head -c 160 err)"
exit $fail
