#!/bin/sh
# Nothing lost (airstart/files.h): every file airstart writes goes to a
# temporary beside its target and takes its name only when complete.  A
# full disk is an error at the script line that asked for the file, with
# the path, and the old file stays as it was; /dev/full, a FIFO and a
# symbolic link are written through (the link to its target), never
# replaced; a folder that cannot be written is named; a session killed
# with -9 in the middle of a trace leaves the old file intact, and the
# next writer of that file clears the dead session's temporary.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-nolost.XXXXXX") || exit 1
mnt=
cleanup() {
	[ -n "$mnt" ] && umount "$mnt" 2>/dev/null
	chmod -R u+w "$tmp" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }
# litter NAME: the temporaries beside NAME
litter() { ls -a | grep -F "$1.tmp." ; }

# 1. /dev/full: every writer reports ENOSPC at its own line, and the
# device stays a device (nothing renamed over it)
if [ -c /dev/full ]; then
	printf '%s\n' 'echo first' 'sweep tank.pressure=15..30/2 --csv /dev/full' \
		'save /dev/full' 'snapshot now' 'snapshot save now /dev/full' >full.air
	timeout 60 "$airstart" -q -k -f full.air >out 2>err
	rc=$?
	[ $rc -eq 2 ] || no "/dev/full: exit $rc, expected 2"
	[ -c /dev/full ] || no "/dev/full is no longer a device"
	grep -q '^full.air:2: sweep: /dev/full: cannot write: No space left on device$' err ||
		no "sweep --csv /dev/full: $(cat err)"
	grep -q '^full.air:3: /dev/full: cannot write: No space left on device$' err ||
		no "save /dev/full: $(cat err)"
	grep -q '^full.air:5: snapshot save: /dev/full: cannot write: No space left on device$' err ||
		no "snapshot save /dev/full: $(cat err)"
fi

# 1b. standard output on /dev/full: the command that wrote there is in
# error at its own line (campaign --csv - and compare --csv - print their CSV
# there), each once, and nothing is left to be reported at exit
if [ -c /dev/full ]; then
	printf '%s\n' 'set tank.volume 0.3' 'campaign --csv - --max 3' \
		'compare pid onoff --csv - --revs 5' 'show tank.volume' >fullout.air
	timeout 60 "$airstart" -q -k -f fullout.air >/dev/full 2>err
	rc=$?
	[ $rc -eq 2 ] || no "stdout on /dev/full: exit $rc, expected 2"
	grep -q '^fullout.air:1: ' err && no "set printed nothing, yet: $(cat err)"
	for l in '2: campaign' '3: compare' '4: show'; do
		[ "$(grep -c "^fullout.air:$l: standard output: cannot write: No space left on device\$" err)" -eq 1 ] ||
			no "stdout on /dev/full, line $l: $(cat err)"
	done
	grep -q 'error writing output' err && no "reported at exit too: $(cat err)"
fi

# 2. a full file system: a regular file over the size limit (ulimit -f,
# the write fails with EFBIG as it would with ENOSPC).  Each write fails
# at its line, the old file is unchanged, no temporary is left.
printf 'the old trace\n' >t.csv
printf 'the old sweep\n' >s.csv
printf '[tank]\nvolume = 7\n' >sc.ini
cp t.csv t.old && cp s.csv s.old && cp sc.ini sc.old
printf '%s\n' 'trace t.csv 1 ms' 'start' 'run' \
	'sweep tank.pressure=15..30/40 --csv s.csv' 'save sc.ini' >big.air
(
	trap '' XFSZ
	ulimit -f 4 # blocks of 512 or 1024 bytes: a few KB
	timeout 60 "$airstart" -q -k -f big.air >out 2>err
	echo $? >rc
)
[ "$(cat rc)" -eq 2 ] || no "full file system: exit $(cat rc), expected 2"
grep -Eq '^big.air:3: trace t.csv: write failed \(File too large\): the run stopped at t = [0-9.]+ s; tracing is off and the file is as it was before the trace$' err ||
	no "trace on a full disk: $(cat err)"
grep -q '^big.air:4: sweep: s.csv: cannot write: File too large$' err ||
	no "sweep on a full disk: $(cat err)"
grep -q '^big.air:5: sc.ini: cannot write: File too large$' err ||
	no "save on a full disk: $(cat err)"
cmp -s t.csv t.old || no "the old trace was changed by a failed trace"
cmp -s s.csv s.old || no "the old sweep was changed by a failed sweep"
cmp -s sc.ini sc.old || no "the old scenario was changed by a failed save"
[ -z "$(litter t.csv; litter s.csv; litter sc.ini)" ] ||
	no "temporaries left: $(ls -a)"

# a trace still open at the end of a script whose last rows cannot be
# written: the error names the script's `trace' line
printf 'echo go\ntrace t.csv 1 s\nstart\nrun\n' >end.air
(
	trap '' XFSZ
	ulimit -f 1 # 512 or 1024 bytes: more than the header, less than a start
	timeout 60 "$airstart" -q -f end.air >out 2>err
	echo $? >rc
)
[ "$(cat rc)" -eq 2 ] || no "a trace lost at the end: exit $(cat rc), expected 2"
grep -q '^end.air:2: trace t.csv: cannot write: File too large; the file is as it was before the trace$' err ||
	no "a trace lost at the end: $(cat err)"
cmp -s t.csv t.old || no "the old trace was changed by a trace lost at the end"
[ -z "$(litter t.csv)" ] || no "temporaries left: $(ls -a)"

# the same on a real full file system, where one can be mounted (root)
if [ "$(id -u)" -eq 0 ] && mkdir small &&
	mount -t tmpfs -o size=512k airstart-nolost small 2>/dev/null; then
	mnt=$tmp/small
	printf 'the old trace\n' >small/t.csv
	timeout 60 "$airstart" -q -c 'trace small/t.csv 0.1 ms; start; run' 2>err
	grep -Eq '^-c:1: trace small/t.csv: write failed \(No space left on device\): .*the file is as it was before the trace$' err ||
		no "trace on a full tmpfs: $(cat err)"
	cmp -s small/t.csv t.old || no "the old trace on the full tmpfs changed"
	[ -z "$(cd small && litter t.csv)" ] || no "temporary left on the tmpfs"

	# a journal is appended in place (a class's record as it happens):
	# when the disk fills under it, the first lost line is an error at
	# once at that command's line, and the journal ends there.  The
	# session reads a FIFO so that the disk fills between two commands.
	rm -f small/t.csv
	mkfifo jcmds || exit 1
	trap "" PIPE   # a session that ended early: a failure below, not a kill
	"$airstart" -q <jcmds >jout 2>jerr &
	jpid=$!
	exec 4>jcmds
	printf 'record small/j.jnl\n' >&4
	n=0
	while ! grep -q 'session' small/j.jnl 2>/dev/null && [ $n -lt 400 ]; do
		sleep 0.05
		n=$((n + 1))
	done
	dd if=/dev/zero of=small/fill bs=4k 2>/dev/null
	# the journal's last page fills first: lines enough to need another
	long=$(printf '%0200d' 0)
	i=0
	while [ $i -lt 60 ]; do
		printf 'echo %s\n' "$long" >&4
		i=$((i + 1))
	done
	printf 'record\nquit\n' >&4
	exec 4>&-
	wait $jpid
	rc=$?
	# the record was the session's point: status 2, and the session
	# (a script on its standard input) stops at that line
	[ $rc -eq 2 ] || no "journal on a full disk: exit $rc, expected 2"
	[ "$(grep -c 'a journal line could not be written' jerr)" -eq 1 ] ||
		no "journal on a full disk: $(cat jerr)"
	grep -Eq '^stdin:[0-9]+: record small/j.jnl: a journal line could not be written \(No space left on device\); the journal ends before this command$' jerr ||
		no "journal on a full disk: $(cat jerr)"
	grep -q 'recording to small/j.jnl' jout &&
		no "the session went on after the journal lost a line"
	[ "$(tail -c 1 small/j.jnl | od -An -c | tr -d ' ')" = '\n' ] ||
		no "the journal on the full disk ends mid-line"
	head -1 small/j.jnl | grep -q '^# airstart journal 2$' ||
		no "the journal lost its beginning"
	umount small && mnt=
fi

# 3. a FIFO: written through, the reader gets the rows, still a FIFO
mkfifo ff || exit 1
(timeout 20 cat ff >got.csv &)
timeout 30 "$airstart" -q -c 'trace ff 100 ms; start; run 1 s; trace off' 2>err ||
	no "trace to a FIFO: $(cat err)"
[ -p ff ] || no "ff is no longer a FIFO"
n=0
while [ "$(wc -l <got.csv)" -lt 12 ] && [ $n -lt 200 ]; do
	sleep 0.05
	n=$((n + 1))
done
# the header and a row every 100 ms from 0 to 1 s
[ "$(wc -l <got.csv)" -eq 12 ] || no "the FIFO's reader got $(wc -l <got.csv) lines"

# 4. a symbolic link: the target takes the trace, the link stays a link
printf 'old target\n' >target.csv
ln -s target.csv link.csv
timeout 30 "$airstart" -q -c 'trace link.csv 100 ms; start; run 1 s' 2>err ||
	no "trace to a link: $(cat err)"
[ -L link.csv ] || no "link.csv is no longer a link"
[ "$(wc -l <target.csv)" -eq 12 ] || no "the link's target holds $(wc -l <target.csv) lines"
[ -z "$(litter target.csv)" ] || no "temporary left beside the link's target"

# 5. a folder that cannot be written: the error names the path (root
# writes everywhere: run as nobody there, where setpriv can; setpriv
# starts airstart itself, which it may do where nobody could not reach
# the binary, so the probe is the very command)
mkdir ro && printf 'keep\n' >ro/t.csv && chmod 555 ro
as=
if [ "$(id -u)" -ne 0 ]; then
	as=env
elif command -v setpriv >/dev/null 2>&1 && chmod 755 "$tmp" &&
	[ "$(setpriv --reuid=65534 --regid=65534 --clear-groups \
		"$airstart" -q -c 'echo ok' 2>/dev/null)" = ok ]; then
	as="setpriv --reuid=65534 --regid=65534 --clear-groups"
fi
if [ -n "$as" ]; then
	$as "$airstart" -q -c 'trace ro/t.csv' 2>err
	grep -q '^-c:1: trace: cannot open ro/t.csv: Permission denied$' err ||
		no "trace into a read-only folder: $(cat err)"
	$as "$airstart" -q -c 'save ro/t.csv' 2>err
	grep -q '^-c:1: ro/t.csv: cannot create a temporary file beside it: Permission denied$' err ||
		no "save into a read-only folder: $(cat err)"
	[ "$(cat ro/t.csv)" = keep ] || no "the file in the read-only folder changed"
fi

# 6. killed in the middle of a trace: until the trace closes the old file
# is what a reader sees; after kill -9 it still is, with the dead
# session's temporary beside it, which the next trace of the file clears.
# The session reads its commands from a FIFO held open, so it is killed
# with the trace open, a start's rows written, waiting for more.
printf 'the old trace\n' >k.csv
cp k.csv k.old
mkfifo cmds || exit 1
"$airstart" -q <cmds >/dev/null 2>&1 &
pid=$!
exec 3>cmds
printf 'trace k.csv 1 ms\nstart\nrun\necho done\n' >&3
n=0
while [ -z "$(find . -name 'k.csv.tmp.*' -size +64k 2>/dev/null)" ] && [ $n -lt 400 ]; do
	sleep 0.05
	n=$((n + 1))
done
[ -n "$(litter k.csv)" ] || no "no temporary beside k.csv while tracing"
cmp -s k.csv k.old || no "k.csv changed while the trace was open"
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
exec 3>&-
cmp -s k.csv k.old || no "kill -9 in the middle of a trace changed k.csv"
[ -n "$(litter k.csv)" ] || no "the killed session's temporary is gone already"
timeout 30 "$airstart" -q -c 'trace k.csv 100 ms; start; run 1 s' 2>err ||
	no "trace after the kill: $(cat err)"
[ -z "$(litter k.csv)" ] || no "the dead session's temporary was not cleared: $(litter k.csv)"
[ "$(wc -l <k.csv)" -eq 12 ] || no "the next trace wrote $(wc -l <k.csv) lines"
exit $fail
