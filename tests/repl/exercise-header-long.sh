#!/bin/sh
# An exercise header's directive whose words are too long to read whole is
# refused as too long: `exercise fault' printed bytes of an uninitialised
# buffer as its reason, and `exercise time-limit' and `exercise abort gas'
# read their value cut at the last word that fitted (a time limit of
# "5 min" from "5 min" and a long word after it).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-exlong.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }
long=$(awk 'BEGIN { while (n++ < 600) printf "x" }')

"$airstart" -q -c "exercise fault F1 misfire $long" >out 2>err
rc=$?
[ $rc -eq 2 ] || no "fault: exit $rc, expected 2"
grep -qx -- "-c:1: exercise fault F1: longer than 511 characters" err ||
	no "fault: $(od -c err | head -n 3)"

for d in "time-limit 5 min" "abort gas 40 %LEL"; do
	"$airstart" -q -c "exercise $d $long; exercise" >out 2>err
	rc=$?
	[ $rc -eq 2 ] || no "$d: exit $rc, expected 2"
	grep -q "exercise ${d%% *}: longer than 255 characters" err ||
		no "$d: $(head -c 200 err)"
done
# the limit itself: a long value the words fit is read whole
"$airstart" -q -c "exercise time-limit 5 min; exercise" >out 2>err ||
	no "time-limit 5 min refused: $(cat err)"
grep -q 'time limit: 300 s' out || no "time-limit 5 min: $(cat out)"
exit $fail
