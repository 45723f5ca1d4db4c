#!/bin/sh
# Ctrl-C (SIGINT) during `sweep --ensemble N --csv FILE': as the plain
# sweep's CSV (interrupt-sweep-csv.sh), the old FILE stays as it was, the
# rows of the members that completed go to FILE.partial, and the session
# exits with the interrupt's status (130), not 0 as if FILE were the
# ensemble asked for (main: no FILE.partial, exit 0).  Commands come from
# a FIFO, as in interrupt-campaign.sh.
. "$(dirname "$0")/lib-fifo.sh"

echo 'the old rows' >"$tmp/old.csv"
printf 'echo sweeping\nsweep tank.pressure=20,25 --starts 50 --ensemble 2000 --csv %s\n' \
	"$tmp/old.csv" >&9
wait_line '^sweeping$'
sleep 0.5
kill -INT "$pid"
printf 'echo after\n' >&9
wait_end

fail=0
no() { echo "$*"; fail=1; }
[ "$(cat "$tmp/old.csv")" = 'the old rows' ] ||
	no "the interrupted ensemble replaced the old file: $(head -c 120 "$tmp/old.csv")"
m=$(sed -n 's/^sweep --ensemble: interrupted after \([0-9]*\) of 2000 members$/\1/p' "$tmp/out")
[ -n "$m" ] || no "no interruption message: $(cat "$tmp/out" "$tmp/err")"
[ -n "$m" ] && [ "$m" -lt 2000 ] || no "the ensemble was not cut short"
[ -f "$tmp/old.csv.partial" ] || no "no partial rows beside the old file"
if [ -n "$m" ] && [ "$m" -gt 0 ]; then
	# the member's drawn factors (NAME_factor) before the parameters
	head -n 1 "$tmp/old.csv.partial" | grep -q '^member,starter\.torque_scale_factor,.*_factor,tank\.pressure_bar,' ||
		no "the partial file has no header: $(head -n 1 "$tmp/old.csv.partial")"
	# 100 runs a member, every completed member's and no other
	rows=$(($(wc -l <"$tmp/old.csv.partial") - 1))
	[ "$rows" = $((m * 100)) ] || no "$rows partial rows for $m members of 100 runs"
	last=$(tail -n 1 "$tmp/old.csv.partial" | cut -d, -f1)
	[ "$last" = "$m" ] || no "the last row is of member $last, not $m"
fi
grep -q "rows of the runs that completed are in $tmp/old.csv.partial; $tmp/old.csv is as it was" "$tmp/out" ||
	no "the partial file is not named: $(tail -n 3 "$tmp/out")"
grep -q "^sweep: $m members\? of 100 runs each" "$tmp/out" ||
	no "no table of the $m members: $(tail -n 5 "$tmp/out")"
[ "$rc" -eq 130 ] || no "exit status $rc, expected 130 (interrupted)"
grep -q '^after$' "$tmp/out" && no "the session went on as if the CSV were whole"
ls "$tmp" | grep -q '\.tmp\.' && no "a temporary was left: $(ls "$tmp")"
exit $fail
