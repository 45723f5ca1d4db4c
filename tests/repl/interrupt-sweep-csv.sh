#!/bin/sh
# Ctrl-C (SIGINT) during `sweep --csv FILE': the old FILE stays as it was,
# the rows of the runs that completed go to FILE.partial (a name that
# says so), and the session exits with the interrupt's status (130), not
# 0 as if FILE were the sweep asked for.  Commands come from a FIFO, as
# in interrupt-campaign.sh.
. "$(dirname "$0")/lib-fifo.sh"

echo 'the old rows' >"$tmp/old.csv"
printf 'echo sweeping\nsweep tank.pressure=15..30/100 engine.crank_angle=0..710/200 --threads 2 --csv %s\n' \
	"$tmp/old.csv" >&9
wait_line '^sweeping$'
sleep 0.5
kill -INT "$pid"
printf 'echo after\n' >&9
wait_end

fail=0
no() { echo "$*"; fail=1; }
[ "$(cat "$tmp/old.csv")" = 'the old rows' ] ||
	no "the interrupted sweep replaced the old file: $(head -c 120 "$tmp/old.csv")"
head -n 1 "$tmp/old.csv.partial" 2>/dev/null | grep -q '^tank\.pressure_bar,' ||
	no "no partial rows beside it"
runs=$(sed -n 's/^sweep: interrupted after \([0-9]*\) of 20000 runs$/\1/p' "$tmp/out")
[ -n "$runs" ] || no "no interruption message: $(cat "$tmp/out" "$tmp/err")"
rows=$(($(wc -l <"$tmp/old.csv.partial" 2>/dev/null || echo 1) - 1))
[ "$rows" = "$runs" ] || no "$rows partial rows for $runs runs"
grep -q "rows of the runs that completed are in $tmp/old.csv.partial" "$tmp/out" ||
	no "the partial file is not named: $(tail -n 3 "$tmp/out")"
[ "$rc" -eq 130 ] || no "exit status $rc, expected 130 (interrupted)"
grep -q '^after$' "$tmp/out" && no "the session went on as if the CSV were whole"
exit $fail
