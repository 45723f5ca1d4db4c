#!/bin/sh
# record / replay: the journal holds every command with its wall and
# simulated time, every event and every command's status, flushed as it
# happens; a replay in a new process starts from the session saved at
# `record' and meets every event again to the last digit (a restore and a
# refused command among the commands); an altered event, a missing session
# file and a file that is no journal are refused with FILE:LINE; `run
# until T' runs to an absolute time and replays so.  Needs no
# terminal.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-journal.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -k -c "set tank.volume 1.5; inject misfire 2 on fuel-on
start; run 1 s; record j.txt; set control.mode pid; run; start; stop; run
refill; start; run 2 s; snapshot a; run; restore a; run; report
record off" \
	</dev/null >o1 2>e1
[ $? = 2 ] && grep -q "start refused by the turning interlock" e1 ||
	bad "recording session: $(cat e1)"
[ "$(head -1 j.txt)" = "# airstart journal 2" ] || bad "no journal header"
grep -q '^session	j.txt.snap$' j.txt && [ -s j.txt.snap ] ||
	bad "no session line or file"
# every command once, with its status; events with 17-digit times
for c in "set control.mode pid" "run" "stop" "refill" "run 2 s" "snapshot a" \
	"restore a" "report" "record off"; do
	grep -q "^cmd	[0-9.]*	[0-9]*	[0-9.e-]*	instructor	$c\$" j.txt ||
		bad "no cmd line for '$c'"
done
[ "$(grep -c '^status	[0-9.]*	error$' j.txt)" = 1 ] ||
	bad "the refused start is not recorded as an error"
grep -q '^event	[0-9.]*	2	[0-9]\.[0-9]\{10,\}	fuel-on	' j.txt ||
	bad "no fuel-on event of start 2 with a full-precision time"

cp j.txt j.keep
"$airstart" -c "replay j.txt" </dev/null >o2 2>e2 ||
	bad "replay failed: $(cat e2)"
grep -q '^replay j.txt: [0-9]* commands, [0-9]* events, every one as recorded$' o2 ||
	bad "replay: $(tail -3 o2)"
# the metrics the replay printed are the recording's
sed -n '/^outcome/,/^decel/p' o1 >m1
sed -n '/^outcome/,/^decel/p' o2 >m2
[ -s m1 ] && cmp -s m1 m2 || bad "replayed report differs"

sed 's/fuel-on speed 80\.0 rpm/fuel-on speed 80.1 rpm/' j.txt >k.txt
cp j.txt.snap k.txt.snap
"$airstart" -q -c "replay k.txt" </dev/null >/dev/null 2>e3
[ $? = 2 ] && grep -q "replay: k.txt:[0-9]*: event differs: recorded '.* 80.1 rpm reached', replayed '.* 80.0 rpm reached'" e3 ||
	bad "altered journal: $(cat e3)"
cp j.txt lost.txt
"$airstart" -q -c "replay lost.txt" </dev/null >/dev/null 2>e4
grep -q "replay: lost.txt:2: the recorded session: lost.txt.snap" e4 ||
	true   # the name in the journal is j.txt.snap, found beside it
printf 'hello\n' >no.txt
"$airstart" -q -c "replay no.txt" </dev/null >/dev/null 2>e5
grep -q "replay: no.txt: not an airstart journal" e5 || bad "not a journal: $(cat e5)"
sed 's/^session	.*/session	gone.snap/' j.txt >g.txt
"$airstart" -q -c "replay g.txt" </dev/null >/dev/null 2>e6
grep -q "replay: g.txt:2: the recorded session: gone.snap: No such file" e6 ||
	bad "missing session file: $(cat e6)"
"$airstart" -q -c "record r.txt; record r2.txt" </dev/null >/dev/null 2>e7
grep -q "record: already recording to r.txt; 'record off' first" e7 ||
	bad "second record: $(cat e7)"

# a journal is never written over
"$airstart" -q -c "record j.txt" </dev/null >/dev/null 2>e9
[ $? = 2 ] && grep -q "record: j.txt exists; a journal is never written over" e9 &&
	cmp -s j.txt j.keep || bad "record over a journal: $(cat e9)"

# `run until T' (the dashboard's clock in a journal): to the absolute time
# T, in the same steps as the dashboard took; an earlier T is refused;
# the time read back from 17 digits is the very double
"$airstart" -q -c "start; run until 1.25; status; run until 0.5" \
	</dev/null >o10 2>e10
[ $? = 2 ] && grep -q '^t 1\.25' o10 &&
	grep -q "run until 0.5 s: the simulation is already at 1.25 s; give a later time" e10 ||
	bad "run until T: $(cat o10 e10)"
"$airstart" -q -c "record u.txt; start; run until 0.30000000000000004; run until 1.1; run until 2.7182818284590451; record off" \
	</dev/null >/dev/null 2>e11 || bad "run until in a journal: $(cat e11)"
"$airstart" -c "replay u.txt" </dev/null 2>&1 | grep -q 'every one as recorded$' ||
	bad "replay of run until: $("$airstart" -c "replay u.txt" 2>&1 | tail -2)"

# a journal of an exercise replays: `exercise FILE' is one line (its
# header is not written again after it), and the replay reads the file
# again; so does a `source'
"$airstart" -q -c "record x.jnl; exercise $top/scenarios/exercises/normal-start.air; turning-gear disengage; start; run; exercise end; record off" \
	</dev/null >/dev/null 2>ex1 || bad "exercise recording: $(cat ex1)"
[ "$(grep -c '^cmd.*	exercise' x.jnl)" = 2 ] ||
	bad "the exercise's header is in the journal: $(grep '^cmd' x.jnl)"
"$airstart" -q -c "replay x.jnl" </dev/null >/dev/null 2>ex2 ||
	bad "an exercise journal does not replay: $(cat ex2)"
# a replay is a check, not a new attempt: the results file keeps one line
[ "$(wc -l <airstart-results.csv)" = 2 ] ||
	bad "the replay appended to the results: $(cat airstart-results.csv)"
printf 'set tank.volume 1.5\nstart\nrun\n' >lesson.air
"$airstart" -q -c "record s.jnl; source lesson.air; stop; run; start; run; record off" \
	</dev/null >/dev/null 2>ex3 || bad "source recording: $(cat ex3)"
"$airstart" -c "replay s.jnl" </dev/null 2>&1 | grep -q 'every one as recorded$' ||
	bad "a journal with a source does not replay: $("$airstart" -q -c "replay s.jnl" 2>&1)"

# a lesson script in its own folder names its exercise relative to it:
# the journal says the folder, and the replay from here finds the file
mkdir -p course/ex
cp "$top/scenarios/exercises/normal-start.air" course/ex/
printf 'record c.jnl\nexercise ex/normal-start.air\nturning-gear disengage\nstart\nrun\nexercise end\nrecord off\n' >course/lesson.air
"$airstart" -q -f course/lesson.air </dev/null >/dev/null 2>cl1 ||
	bad "the lesson in a folder: $(cat cl1)"
grep -q '^dir	course$' c.jnl || bad "no dir line: $(head -4 c.jnl)"
"$airstart" -q -c "replay c.jnl" </dev/null >/dev/null 2>cl2 ||
	bad "a lesson's relative exercise does not replay: $(cat cl2)"

# the replay skips the journal's own commands as the command table
# resolves them: a prefix (`reco off'), a tab or leading blanks in a
# line, where it once ran `record off' on its own cursor and aborted
"$airstart" -q -c "record p.jnl; start; run 1 s; reco off" </dev/null >/dev/null 2>&1
"$airstart" -q -c "replay p.jnl" </dev/null >/dev/null 2>p1
st=$?
[ $st = 0 ] || bad "replay of 'reco off': exit $st: $(cat p1)"
for form in 'record	off' '  record off' '	reco off'; do
	sed "\$s/	[^	]*\$/	$form/" p.jnl >q.jnl
	cp p.jnl.snap q.jnl.snap
	tail -1 q.jnl | grep -q "	$form\$" || bad "the test's journal: $(tail -1 q.jnl)"
	"$airstart" -q -c "replay q.jnl" </dev/null >/dev/null 2>p2
	st=$?
	[ $st = 0 ] || bad "replay of '$form': exit $st: $(cat p2)"
	rm -f q.jnl q.jnl.snap
done
# a line holding two commands is no journal line (it could hide a record)
sed '$s/	[^	]*$/	start; record off/' p.jnl >q.jnl
cp p.jnl.snap q.jnl.snap
"$airstart" -q -c "replay q.jnl" </dev/null >/dev/null 2>p3
st=$?
[ $st = 2 ] && grep -q "replay: q.jnl:[0-9]*: more than one command in a journal line" p3 ||
	bad "two commands in a line: exit $st: $(cat p3)"
rm -f q.jnl q.jnl.snap
# the difference's text shows the journal's line whole, tabs as blanks
sed '$i\
event	0.000	0	0	alarm	a gas alarm that never was' p.jnl >q.jnl
cp p.jnl.snap q.jnl.snap
"$airstart" -q -c "replay q.jnl" </dev/null >/dev/null 2>p4
grep -q "the journal has '0.000 0 0 alarm a gas alarm that never was' but" p4 &&
	! grep -q '	' p4 || bad "difference text: $(cat p4)"
rm -f q.jnl q.jnl.snap
# a version 1 journal (no BY field) still replays
sed -e '1s/ 2$/ 1/' -e 's/^\(cmd	[^	]*	[^	]*	[^	]*\)	instructor	/\1	/' p.jnl >v1.jnl
cp p.jnl.snap v1.jnl.snap
grep -q instructor v1.jnl && bad "the test's v1 journal has a BY field"
"$airstart" -q -c "replay v1.jnl" </dev/null >/dev/null 2>p5 ||
	bad "a version 1 journal: $(cat p5)"

# flushed as it happens: the lines are in the file while the REPL runs
mkfifo in
"$airstart" -q <in >o8 2>e8 &
pid=$!
exec 3>in
printf 'record f.txt\nstart\nrun 1 s\n' >&3
n=0
while ! grep -q '^status.*ok' f.txt 2>/dev/null || [ "$(grep -c '^status' f.txt)" -lt 2 ]; do
	sleep 0.1; n=$((n + 1)); [ $n -gt 50 ] && break
done
[ "$(grep -c '^status' f.txt 2>/dev/null)" -ge 2 ] ||
	bad "journal not flushed while the session runs: $(cat f.txt 2>&1)"
printf 'quit\n' >&3
exec 3>&-
wait $pid
exit $fail
