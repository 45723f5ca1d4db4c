#!/bin/sh
# Files through the real binary: save never replaces a FIFO, a device or a
# link (it writes through or follows); load says what a path is when it is
# not a file and never waits on a FIFO; a trace that cannot be written
# stops the run at the script line, and the trace interval has a floor.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-files.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

# save into a FIFO with a reader: the reader gets the scenario, the FIFO
# stays a FIFO
mkfifo ff || exit 1
(timeout 5 cat ff >got.ini &)
timeout 10 "$airstart" -q -c "save ff" 2>err || no "save ff failed: $(cat err)"
[ -p ff ] || no "ff is no longer a FIFO"
n=0
while ! grep -q '^\[tank\]' got.ini 2>/dev/null && [ $n -lt 100 ]; do
	sleep 0.05
	n=$((n + 1))
done
grep -q '^\[tank\]' got.ini || no "the FIFO's reader got no scenario"
# no reader: an error within seconds, not a hang, and still a FIFO
timeout 10 "$airstart" -q -c "save ff" 2>err
rc=$?
[ $rc -eq 2 ] || no "save to a FIFO without reader: exit $rc, expected 2"
grep -q 'ff: a FIFO that no process reads' err || no "no FIFO message: $(cat err)"
[ -p ff ] || no "ff is no longer a FIFO after a failed save"

# a link is followed: the target is replaced, the link stays a link
ln -s real.ini lnk
timeout 10 "$airstart" -q -c "set tank.volume 2 m3; save lnk" 2>err ||
	no "save lnk failed: $(cat err)"
[ -L lnk ] || no "lnk is no longer a symbolic link"
grep -q '^volume = 2$' real.ini || no "the link's target was not written"

# a directory is refused, on save and on load
mkdir dir.ini
timeout 10 "$airstart" -q -c "save dir.ini" 2>err
grep -q 'dir.ini: is a directory' err || no "save dir: $(cat err)"
timeout 10 "$airstart" -q -c "load dir.ini" 2>err
grep -q "cannot read 'dir.ini': it is a directory" err || no "load dir: $(cat err)"
# load from a FIFO nobody writes: refused at once
timeout 10 "$airstart" -q -c "load ff" 2>err
rc=$?
[ $rc -eq 2 ] || no "load ff: exit $rc (124 is a hang), expected 2"
grep -q "it is a FIFO" err || no "load ff: $(cat err)"
# an unreadable file (root reads everything: skipped there)
if [ "$(id -u)" -ne 0 ]; then
	cp real.ini secret.ini && chmod 000 secret.ini
	timeout 10 "$airstart" -q -c "load secret.ini" 2>err
	grep -q "cannot read 'secret.ini': Permission denied" err ||
		no "load unreadable: $(cat err)"
fi

# the full device: written through (ENOSPC reported), never replaced.
# Only where it is the character device it should be.
if [ -c /dev/full ]; then
	timeout 10 "$airstart" -q -c "save /dev/full" 2>err
	[ -c /dev/full ] || no "/dev/full is no longer a device"
	grep -q '/dev/full: cannot write: No space left on device' err ||
		no "save /dev/full: $(cat err)"

	# a trace to /dev/full: the run stops on its own line, at once (the
	# first full buffer of rows, well before the start ends at ~4 s)
	printf 'trace /dev/full\nstart\nrun\necho after\nrun 1 s\n' >t.air
	timeout 20 "$airstart" -q -k -f t.air >out 2>err
	rc=$?
	[ -c /dev/full ] || no "/dev/full is no longer a device"
	grep -Eq '^t.air:3: trace /dev/full: write failed \(No space left on device\): the run stopped at t = 0\.[0-9]+ s; tracing is off$' err ||
		no "trace /dev/full: $(cat err)"
	[ "$(wc -l <err)" -eq 1 ] || no "more than the one error: $(cat err)"
	grep -q '^after$' out || no "-k did not go on after the trace failure"
	[ $rc -eq 2 ] || no "trace /dev/full: exit $rc, expected 2"
fi

# the interval's floor: 0.1 ms
timeout 10 "$airstart" -q -c "trace t.csv 1e-9 s" 2>err
grep -q 'interval 1e-9 s is below the floor of 0.1 ms' err ||
	no "trace 1e-9 s: $(cat err)"
[ -e t.csv ] && no "a refused trace created its file"
timeout 10 "$airstart" -q -c "trace t.csv 0.1 ms; start; run 10 ms; trace off" 2>err ||
	no "trace 0.1 ms refused: $(cat err)"
rows=$(($(wc -l <t.csv) - 1))
# rows at 0, 0.1, ..., 10 ms: 101
[ "$rows" -eq 101 ] || no "trace 0.1 ms over 10 ms: $rows rows, expected 101"
exit $fail
