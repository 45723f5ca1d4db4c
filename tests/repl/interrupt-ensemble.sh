#!/bin/sh
# Ctrl-C (SIGINT) during a long campaign ensemble and a long sweep
# ensemble: each stops between members, prints the spread of the members
# that completed (their count in the header and in every fraction), and
# the session answers the next command.  Commands go through a FIFO, as in
# interrupt-campaign.sh.
. "$(dirname "$0")/lib-fifo.sh"

# 10000 members of four starts each: a minute or more on two cores
printf 'set tank.volume 1.5 m3\necho starting\ncampaign --ensemble 10000\n' >&9
wait_line '^starting$'
sleep 0.5
kill -INT "$pid"
printf 'echo campaigned\n' >&9
wait_line '^campaigned$'

# 2000 members of a 100-run sweep
printf 'echo sweeping\nsweep tank.pressure=20,25 --starts 50 --ensemble 2000\n' >&9
wait_line '^sweeping$'
sleep 0.5
kill -INT "$pid"
printf 'echo done\n' >&9
wait_end

k=$(sed -n 's/^campaign --ensemble: interrupted after \([0-9]*\) of 10000 members$/\1/p' "$tmp/out")
[ -n "$k" ] || { echo "no campaign interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
[ "$k" -lt 10000 ] || { echo "the ensemble was not cut short"; exit 1; }
grep -q "^ensemble: $k of 10000 members" "$tmp/out" ||
	{ echo "no header of the $k members"; cat "$tmp/out"; exit 1; }
if [ "$k" -gt 0 ]; then
	grep '^starts per receiver:' "$tmp/out" | grep -q "/$k)" ||
		{ echo "the distribution is not of the $k members"; cat "$tmp/out"; exit 1; }
fi
grep -q '^campaigned$' "$tmp/out" || { echo "no answer after the campaign"; exit 1; }

m=$(sed -n 's/^sweep --ensemble: interrupted after \([0-9]*\) of 2000 members$/\1/p' "$tmp/out")
[ -n "$m" ] || { echo "no sweep interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
[ "$m" -lt 2000 ] || { echo "the sweep ensemble was not cut short"; exit 1; }
grep -q "^sweep: $m members\? of 100 runs each" "$tmp/out" ||
	{ echo "no table of the $m members"; cat "$tmp/out"; exit 1; }
grep -q '^done$' "$tmp/out" || { echo "later commands did not run"; exit 1; }
[ "$rc" -eq 0 ] || { echo "exit status $rc"; cat "$tmp/err"; exit 1; }
