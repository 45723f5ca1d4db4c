#!/bin/sh
# snapshot / restore / backtrack / snapshot save|load, as an instructor
# uses them: the continuation after a restore, in the same process and in
# a new one from the saved file, writes the same trace byte for byte as
# the first continuation (a start with sensor noise and a fault still to
# fire, so the random generator and the fault table must come back too);
# backtrack points come every 10 s of simulated time and roll back; bad
# names, missing snapshots and damaged files are refused with a reason.
# Needs no terminal.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-snap.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "set tank.volume 1.5; set control.mode pid
set control.sensor_noise 2 rpm; inject misfire 3 at 5 s; start; run 2 s
snapshot a; snapshot save a a.snap; trace t1.csv 1 ms; run; trace off
restore a; trace t2.csv 1 ms; run; trace off; runs" </dev/null >o1 2>e1 ||
	{ bad "first session failed: $(cat e1)"; }
"$airstart" -q -c "snapshot load a.snap b; restore b; trace t3.csv 1 ms
run; trace off; runs" </dev/null >o2 2>e2 ||
	{ bad "second session failed: $(cat e2)"; }
[ -s t1.csv ] && [ "$(wc -l <t1.csv)" -gt 5000 ] ||
	bad "the first continuation wrote no trace"
cmp -s t1.csv t2.csv || bad "restore a: the continuation differs from the first"
cmp -s t1.csv t3.csv || bad "restore from a.snap: the continuation differs"
# the runs list is part of the session: one start, recorded once
[ "$(grep -c '^ *1 .*success' o1)" = 1 ] && ! grep -q '^ *2 ' o1 ||
	bad "runs after restore: $(cat o1)"
grep -q '^ *1 .*success' o2 || bad "runs in the new process: $(cat o2)"

# backtrack: points at the first step past 10 s and 20 s; rolling back to
# the first puts the clock there, and what follows is the same again
"$airstart" -c "start; run; run 25 s; backtrack; backtrack 1; status
backtrack every 5 s; backtrack off; backtrack" </dev/null >bt 2>bte ||
	bad "backtrack session failed: $(cat bte)"
grep -q '^  1  t 10\.0[0-9]* s, RUNNING, 1 start recorded' bt &&
	grep -q '^  2  t 20\.0[0-9]* s, RUNNING' bt ||
	bad "backtrack points: $(cat bt)"
grep -q '^restored backtrack point 1: t 10\.0' bt &&
	grep -q '^t 10\.0[0-9]* s ' bt || bad "backtrack 1: $(cat bt)"
grep -q 'backtrack every 5 s' bt && grep -q 'points are off' bt ||
	bad "backtrack every/off: $(cat bt)"

# the exercise and its score are part of the session: a penalty taken
# after the snapshot is gone after the restore
"$airstart" -q -k -c "exercise $top/scenarios/exercises/failed-ignition.air
snapshot s; start; score; restore s; score" </dev/null >ex 2>exe
[ "$(grep -c '^score: ' ex)" = 2 ] &&
	[ "$(grep '^score: ' ex | head -1 | cut -d' ' -f2)" = 80.0 ] &&
	[ "$(grep '^score: ' ex | tail -1 | cut -d' ' -f2)" = 100.0 ] ||
	bad "score across a restore: $(grep '^score' ex)"

# refusals, each with its reason and exit status 2
check_err() {   # want-regex commands...
	want=$1; shift
	"$airstart" -q -c "$*" </dev/null >eo 2>ee; rc=$?
	[ $rc = 2 ] && grep -qE "$want" ee ||
		bad "'$*': exit $rc, '$(cat ee)', want /$want/"
}
check_err "restore: no snapshot 'x': none taken yet" "restore x"
check_err "restore: no snapshot 'x'; 'snapshots' lists them" "snapshot a; restore x"
check_err "a name is letters, digits" "snapshot a/b"
check_err "usage: snapshot save NAME FILE" "snapshot save"
check_err "'load' is a subcommand" "snapshot a; snapshot save a f.snap; snapshot load f.snap load"
check_err "usage: snapshot save NAME FILE" "snapshot save a"
check_err "no snapshot 'q'" "snapshot save q f.snap"
check_err "backtrack: no point 3; none taken yet" "backtrack 3"
check_err "a time from 0.1 s to 3600 s" "backtrack every 0 s"
printf 'hello\n' >junk.snap
check_err "junk.snap: not an airstart snapshot" "snapshot load junk.snap"
head -c 2000 a.snap >cut.snap
check_err "cut.snap: .*(runs past the end|truncated)" "snapshot load cut.snap"
# one byte flipped inside the simulation image
python3 - <<'PY'
d = bytearray(open("a.snap", "rb").read())
d[len(d) // 2] ^= 0x40
open("bent.snap", "wb").write(d)
PY
check_err "bent.snap: record [A-Z.]+: .*damaged" "snapshot load bent.snap"
check_err "nothere.snap: No such file" "snapshot load nothere.snap"
# a failed save leaves the old file as it was
cp a.snap keep.snap
chmod 0555 "$tmp"
"$airstart" -q -c "snapshot z; snapshot save z keep.snap" </dev/null >/dev/null 2>se
rc=$?
chmod 0755 "$tmp"
if [ "$(id -u)" != 0 ]; then
	[ $rc = 2 ] && cmp -s a.snap keep.snap ||
		bad "save into a read-only folder: exit $rc, $(cat se)"
fi
exit $fail
