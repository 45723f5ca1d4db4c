#!/bin/sh
# journal.sh - a journal recorded while the dashboard drives the session
# (its running clock, the start, a revolution step, a fault from the menu,
# the acknowledgement key, a speed change, an abort) replays with every
# event at the same time to the bit: the clock's advances are journaled as
# `run until T' and the keys as the commands they are.
# Usage: sh tests/tui/journal.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

J=$tui_home/dash.journal
S=jrn
r=ok
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart" || r=fail
tui_wait $S 'READY [0-9.]+s> *$' || r=fail
tmx send-keys -t $S "record $J" Enter
tui_wait $S 'recording to' || r=fail
tmx send-keys -t $S 'watch' Enter
tui_wait $S 's start  \? keys' 20 || r=fail
# 10x: a start, paused for a revolution, a misfire on cylinder 2 from
# the menu, on again to its end; an acknowledgement; the clock at rest
tmx send-keys -t $S + + + s
tui_wait $S 'PURGING|FUEL ON' 20 || r=fail
tmx send-keys -t $S n
tui_wait $S 'one revolution; paused' || r=fail
tmx send-keys -t $S f 2 m
tui_wait $S '^fault #1 prepared: misfire 2, from the start button' || r=fail
tmx send-keys -t $S p
tui_wait $S 'RUNNING|FAILED' 60 || r=fail
tmx send-keys -t $S a
tui_wait $S 'STOPPED|FAILED' 20 || r=fail
tmx send-keys -t $S k
tui_wait $S 'acknowledge' || r=fail
tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S 'record off' Enter
tui_wait $S 'closed' || r=fail
tmx send-keys -t $S quit Enter
n=100
while tmx has-session -t $S 2>/dev/null && [ $n -gt 0 ]; do
	sleep 0.05
	n=$((n - 1))
done
runs=$(grep -c "	run until " "$J")
[ "$runs" -ge 10 ] || { r=fail; echo "    only $runs clock advances journaled" >&2; }
grep -q '	step$' "$J" && grep -q '	inject misfire 2$' "$J" &&
	grep -q '	ack all$' "$J" ||
	{ r=fail; echo "    a key's command is missing:" >&2; grep '^cmd' "$J" | grep -v 'run until' >&2; }
tui_check $r "the dashboard's clock and keys are journaled as commands"

r=ok
out=$("$airstart" -c "replay $J" 2>&1)
printf '%s\n' "$out" | grep -Eq "^replay .*: [0-9]+ commands, [1-9][0-9]* events, every one as recorded" ||
	{ r=fail; printf '    %s\n' "$out" | tail -5 >&2; }
tui_check $r "the dashboard session replays with no difference"

# and the check can fail: one clock advance 1 ms shorter moves the
# events after it
r=ok
awk -F'\t' 'BEGIN { OFS = "\t" } !done && $1 == "cmd" && $6 ~ /^run until / &&
	++n == 5 { $6 = sprintf("run until %.17g", substr($6, 11) - 0.001); done = 1 } { print }' "$J" >"$J.bad"
out=$("$airstart" -c "replay $J.bad" 2>&1)
printf '%s\n' "$out" | grep -Eq "replay: .*journal.bad:[0-9]+: (event differs|the replay logged|the journal has)" ||
	{ r=fail; printf '    %s\n' "$out" | tail -5 >&2; }
tui_check $r "a journal changed in one advance is reported with its line"
exit $tui_fail
