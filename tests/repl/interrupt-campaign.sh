#!/bin/sh
# Ctrl-C (SIGINT) during a long sweep and a long campaign: each stops,
# prints what completed, and the session answers the next commands.
# airstart reads commands from a FIFO, as in interrupt.sh.
. "$(dirname "$0")/lib-fifo.sh"

# a sweep of 20000 starts: a minute or more of work on two cores
printf 'echo sweeping\nsweep tank.pressure=15..30/100 engine.crank_angle=0..710/200 --threads 2\n' >&9
wait_line '^sweeping$'
sleep 0.5
kill -INT "$pid"
printf 'status\necho swept\n' >&9
wait_line '^swept$'

# a campaign from a 100 m3 bottle at 30 bar, some 300 starts, each at
# 1 deg steps and a 1e-8 tolerance: seconds of work, however fast the
# engine gets (at the default solver its starts took 0.3 s in all and
# could end before the signal came)
printf 'set tank.volume 100 m3\nset tank.pressure 30 bar\nset solver.max_step 1 deg\nset solver.rtol 1e-8\necho starting\ncampaign --max 10000\n' >&9
wait_line '^starting$'
sleep 0.2
kill -INT "$pid"
printf 'echo done\n' >&9
wait_end

runs=$(sed -n 's/^sweep: interrupted after \([0-9]*\) of 20000 runs$/\1/p' "$tmp/out")
[ -n "$runs" ] || { echo "no sweep interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
[ "$runs" -lt 20000 ] || { echo "sweep was not cut short"; exit 1; }
# the summary is of the runs that completed
grep -q "^sweep: $runs runs, $runs starts, seed 1$" "$tmp/out" ||
	{ echo "no summary of the $runs runs"; cat "$tmp/out"; exit 1; }
grep -q '^swept$' "$tmp/out" || { echo "no answer after the sweep"; exit 1; }

starts=$(sed -n 's/^campaign: interrupted after \([0-9]*\) of at most 10000 starts$/\1/p' "$tmp/out")
[ -n "$starts" ] || { echo "no campaign interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
grep -q "^starts_ok $starts of $starts (interrupted); air used" "$tmp/out" ||
	{ echo "no table of the $starts starts"; cat "$tmp/out"; exit 1; }
grep -q '^done$' "$tmp/out" || { echo "later commands did not run"; exit 1; }
[ "$rc" -eq 0 ] || { echo "exit status $rc"; cat "$tmp/err"; exit 1; }
[ -s "$tmp/err" ] && { echo "unexpected stderr:"; cat "$tmp/err"; exit 1; }
exit 0
