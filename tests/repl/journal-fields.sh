#!/bin/sh
# `replay' reads each field of a journal line whole or refuses the line:
# a command longer than 4095 bytes (a typed line may be 65536) was run cut
# short, another command, and the replay said "every one as recorded"; a
# status line without its status compared an uninitialised buffer; a dir
# line's folder too long for its field was cut to another folder.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-jfields.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }
x=$(awk 'BEGIN { while (n++ < 5000) printf "x" }')

"$airstart" -q -c "record j.txt; echo $x; record off" >/dev/null 2>&1 ||
	{ echo "record failed"; exit 1; }
"$airstart" -q -c 'replay j.txt' >out 2>err || no "replay: $(head -c 200 err)"
grep -qx "$x" out || no "the long command was not replayed whole: $(awk '{ print length($0) }' out)"

# the same session, a journal of our own: line 4 a status without its field
head -n 2 j.txt >a.txt
printf 'cmd\t0.000\t0\t0\tinstructor\tstatus\nstatus\t0.001\n' >>a.txt
"$airstart" -q -c 'replay a.txt' >out 2>err
rc=$?
[ $rc -eq 2 ] || no "status without its field: exit $rc, expected 2"
grep -q "a.txt:4: not a journal line: 'status 0.001'" err ||
	no "status without its field: $(head -c 200 err)"

head -n 2 j.txt >b.txt
printf 'dir\t/%s\ncmd\t0.000\t0\t0\tinstructor\tstatus\nstatus\t0.001\tok\n' "$x" >>b.txt
"$airstart" -q -c 'replay b.txt' >out 2>err
rc=$?
[ $rc -eq 2 ] || no "a long dir: exit $rc, expected 2"
grep -q "b.txt:3: a dir line's folder longer than 1023 bytes" err ||
	no "a long dir: $(head -c 200 err)"
exit $fail
