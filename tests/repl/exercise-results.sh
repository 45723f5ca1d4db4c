#!/bin/sh
# An exercise end by end, without a terminal: the time a limit is broken
# against the same time measured independently on a 1 ms trace of the
# bottle (the two starts of the cold-start exercise's wrong run), and the
# results file: a header line once, one line per trainee, a name with a
# comma quoted, and a file that cannot be written is an error that says so.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-exres.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
top=$(cd "$(dirname "$0")/../.." && pwd)
ex=$top/scenarios/exercises/cold-start.air

cd "$tmp" || exit 1
"$airstart" -q -c "exercise results $tmp/r.csv
trainee Smith, J.
exercise $ex
trace $tmp/t.csv 1 ms
start; run 3 s; stop; run; start; run
exercise end" </dev/null >"$tmp/out" 2>"$tmp/err" ||
	{ echo "wrong run:"; cat "$tmp/err"; exit 1; }

# The trace: time below 12 bar, row by row, each start from its own t = 0
# (columns 1 start, 2 t_s, 5 p_tank_bar), each crossing interpolated.
below=$(awk -F, 'NR > 1 {
	if ($1 == s && (p0 < 12 || $5 < 12)) {
		dt = $2 - t0
		if (p0 < 12 && $5 < 12) out += dt
		else if (p0 < 12) out += dt * (12 - p0) / ($5 - p0)
		else out += dt * (12 - $5) / (p0 - $5)
	}
	s = $1; t0 = $2; p0 = $5
} END { printf "%.4f", out }' "$tmp/t.csv")
said=$(sed -n 's/^  bottle >= 12 bar: \([0-9.]*\) s outside.*/\1/p' "$tmp/out")
awk -v a="$below" -v b="$said" 'BEGIN { d = a - b; exit !(d < 0.02 && d > -0.02) }' ||
	{ echo "time below 12 bar: trace $below s, score says $said s"; exit 1; }
echo "below 12 bar: trace $below s, score $said s" >&2
[ "$(awk -v a="$below" 'BEGIN { print (a > 5) }')" = 1 ] ||
	{ echo "the wrong run spent only $below s below 12 bar"; exit 1; }

# A second trainee's correct run appends to the same file.
"$airstart" -q -c "exercise results $tmp/r.csv; trainee Jones
exercise $ex; start; run; exercise end" </dev/null >"$tmp/out2" 2>&1 ||
	{ echo "correct run:"; cat "$tmp/out2"; exit 1; }
[ "$(wc -l <"$tmp/r.csv")" = 3 ] || { echo "results:"; cat "$tmp/r.csv"; exit 1; }
head -1 "$tmp/r.csv" | grep -q '^trainee,exercise,title,finished_utc,simulated_s,starts,penalty_points,score_points,result,abort$' ||
	{ echo "header:"; head -1 "$tmp/r.csv"; exit 1; }
sed -n 2p "$tmp/r.csv" | grep -q '^"Smith, J.",.*,Cold start with high friction,20[0-9-]*T[0-9:]*Z,[0-9.]*,2,[0-9.]*,[0-9.]*,not passed,$' ||
	{ echo "line 2:"; sed -n 2p "$tmp/r.csv"; exit 1; }
sed -n 3p "$tmp/r.csv" | grep -q '^Jones,.*,1,0.0,100.0,passed,$' ||
	{ echo "line 3:"; sed -n 3p "$tmp/r.csv"; exit 1; }

# A results file in a folder that does not exist: the score is printed,
# the error names the file, and the command fails.
if "$airstart" -q -c "exercise results $tmp/no/such/r.csv
exercise $ex; start; run; exercise end" </dev/null >"$tmp/out3" 2>"$tmp/err3"; then
	echo "an unwritable results file did not fail"; exit 1
fi
grep -q '^score: 100.0 points' "$tmp/out3" || { cat "$tmp/out3"; exit 1; }
grep -q "cannot open '$tmp/no/such/r.csv': No such file or directory; the score above is not recorded" "$tmp/err3" ||
	{ cat "$tmp/err3"; exit 1; }
exit 0
