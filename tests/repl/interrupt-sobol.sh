#!/bin/sh
# Ctrl-C (SIGINT) during a long `sensitivity --sobol': no new start
# begins, the one-at-a-time table is printed with a word that the indices
# were cut short (none half-estimated), and the session answers the next
# command.  Commands go through a FIFO, as in interrupt-ensemble.sh.
. "$(dirname "$0")/lib-fifo.sh"

# 20000 rows of 10 starts: minutes on two cores
printf 'echo starting\nsensitivity air_used_kg --sobol 20000\n' >&9
wait_line '^starting$'
sleep 0.5
kill -INT "$pid"
printf 'echo done\nexpect sensitivity.starter.flow_scale.rank == 1\n' >&9
wait_end

grep -q '^sensitivity --sobol: interrupted after [0-9]* of 200000 starts: no indices$' "$tmp/out" ||
	{ echo "no interruption message"; cat "$tmp/out" "$tmp/err"; exit 1; }
grep -q '^sensitivity of air_used_kg to each parameter alone' "$tmp/out" ||
	{ echo "the table is lost"; cat "$tmp/out"; exit 1; }
grep -q '^Sobol indices' "$tmp/out" && { echo "indices from a cut sample"; exit 1; }
grep -q '^done$' "$tmp/out" || { echo "no answer after the interruption"; cat "$tmp/out" "$tmp/err"; exit 1; }
[ "$rc" -eq 0 ] || { echo "the session ended $rc: $(cat "$tmp/err")"; exit 1; }
exit 0
