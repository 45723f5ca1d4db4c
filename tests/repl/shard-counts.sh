#!/bin/sh
# `sweep --merge' checks a campaign row's counts before it uses them: its
# starts at most the header's `campaign max' (a count read as it stood
# sized the row's tables, up to a million starts a row), its good starts
# (starts_ok) a number, at most its starts and the count of the successes
# its list gives.  Each damaged shard is refused with FILE:LINE; the shard
# as written still merges.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-shcount.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
no() { echo "$*"; fail=1; }

"$airstart" -q -c 'sweep tank.pressure=15,30 --starts 2 --campaign --max 3 --shard 1/1 --csv c.csv' >/dev/null ||
	{ echo "the shard was not written"; exit 1; }
"$airstart" -q -c 'sweep --merge c.csv' >out 2>err || no "the shard as written: $(cat err)"

# row 2 (line 12): 30 bar, two good starts of two ("2,2,...,1;1,...")
row=$(sed -n 12p c.csv.shard)
case $row in 2,30,2,2,*) ;; *) echo "unexpected row: $row"; exit 1 ;; esac
# SED WHAT: line 11 of the shard edited, then merged: refused with WHAT
check() {
	sed "12s/^2,30,2,2,/$1/" c.csv.shard >bad.csv
	"$airstart" -q -c 'sweep --merge bad.csv' >out 2>err
	rc=$?
	[ $rc -eq 2 ] || no "'$1': exit $rc, expected 2 (refused)"
	grep -q "bad.csv:12: $2" err || no "'$1': $(head -c 200 err)"
}
check '2,30,2,1000000,' 'starts is not a count of at most'
check '2,30,2,4,' 'starts is not a count of at most'
check '2,30,5,2,' 'starts_ok is not a count of at most its starts'
check '2,30,-1,2,' 'starts_ok is not a count'
check '2,30,x,2,' 'starts_ok is not a count'
check '2,30,1,2,' "starts_ok is not the count of its starts' successes"
exit $fail
