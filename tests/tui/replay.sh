#!/bin/sh
# replay.sh - a journal played back on the dashboard (watch --replay) at
# 80x24 in ASCII: at the chosen speed (--speed 0.5, then + to 1x), space
# pauses it (the clock stands), j runs ahead to the journal's next event
# and pauses there, and the end shows the check: identical, as the batch
# replay says at the prompt after q; a journal altered in one clock
# advance ends with the difference and its journal line instead.
# Usage: sh tests/tui/replay.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

# clock NAME: the simulated time in the footer
clock() {
	tui_cap "$1" | grep -Eo '^ t [0-9.]+ s' | grep -Eo '[0-9.]+'
}
# closed NAME: until the session has gone
closed() {
	n=100
	while tmx has-session -t "$1" 2>/dev/null && [ $n -gt 0 ]; do
		sleep 0.05
		n=$((n - 1))
	done
}

J=$tui_home/j
S=rec
r=ok
# the recording: commands at the prompt, then the dashboard's clock and
# keys (a start at 10x to its end, an abort)
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart" || r=fail
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S "record $J" Enter "start" Enter "run 2 s" Enter watch Enter
tui_wait $S 's start  \? keys' 20 || r=fail
tmx send-keys -t $S + + +
tui_wait $S 'RUNNING' 60 || r=fail
tmx send-keys -t $S a
tui_wait $S 'STOPPED' || r=fail
tmx send-keys -t $S q
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S "record off" Enter quit Enter
closed $S
tui_check $r "a session recorded at the prompt and the dashboard"

S=play
r=ok
tui_open $S 80 24 "env LANG=C LC_ALL=C $airstart" || r=fail
tui_wait $S 's> *$' || r=fail
tmx send-keys -t $S "watch --replay $J --speed 0.5" Enter
tui_wait $S '^ t [0-9.]+ s \| 0\.5x \| REPLAY line [0-9]+/[0-9]+ ' 20 || r=fail
tmx send-keys -t $S +
tui_wait $S '^ t [0-9.]+ s \| 1x \| REPLAY' || r=fail
tmx send-keys -t $S ' '
tui_wait $S '^ t [0-9.]+ s \| 1x PAUSED \| REPLAY' || r=fail
t1=$(clock $S)
sleep 0.5
t2=$(clock $S)
[ -n "$t1" ] && [ "$t1" = "$t2" ] || { r=fail; echo "    paused clock moved: $t1 -> $t2" >&2; }
tui_check $r "the replay plays at the chosen speed, + changes it, space pauses it"

r=ok
tmx send-keys -t $S j
tui_wait $S '^at [0-9.]+ s [a-z-]+ \(journal line [0-9]+\); paused' || r=fail
l1=$(tui_cap $S | grep -Eo 'journal line [0-9]+' | grep -Eo '[0-9]+')
tmx send-keys -t $S j
tui_wait $S '^at [0-9.]+ s [a-z-]+ \(journal line [0-9]+\); paused' || r=fail
l2=$(tui_cap $S | grep -Eo 'journal line [0-9]+' | grep -Eo '[0-9]+')
[ -n "$l1" ] && [ -n "$l2" ] && [ "$l2" -gt "$l1" ] ||
	{ r=fail; echo "    j did not go on: line $l1 then $l2" >&2; }
# the journal's line l2 is an event, the one the message names
sed -n "${l2}p" "$J" | grep -q '^event	' ||
	{ r=fail; echo "    line $l2 is no event: $(sed -n "${l2}p" "$J")" >&2; }
tui_check $r "j runs ahead to the journal's next event and pauses there"

r=ok
tmx send-keys -t $S + + + + + + ' '
tui_wait $S '^replay j: identical, [1-9][0-9]* events every one as recorded' 60 || r=fail
tui_wait $S '^ t [0-9.]+ s \| max ENDED \| REPLAY line ([0-9]+)/\1 ' || r=fail
tmx send-keys -t $S q
tui_wait $S "^replay .*/j: [0-9]+ commands, [0-9]+ events, every one as recorded" || r=fail
tui_check $r "the end shows the check: identical, and so at the prompt"

r=ok
# one clock advance 1 ms shorter: the events after it move
awk -F'\t' 'BEGIN { OFS = "\t" } !done && $1 == "cmd" && $6 ~ /^run until / &&
	++n == 3 { $6 = sprintf("run until %.17g", substr($6, 11) - 0.001); done = 1 } { print }' "$J" >"$J.bad"
bad=$(awk -F'\t' '$1 == "cmd" && $6 ~ /^run until / && ++n == 3 { print NR }' "$J")
tmx send-keys -t $S "watch --replay $J.bad --speed max" Enter
tui_wait $S '^REPLAY DIFFERS at j\.bad:[0-9]+ \(event pane; q leaves\)' 60 || r=fail
tui_wait $S '^ t [0-9.]+ s \| max ENDED' || r=fail
line=$(tui_cap $S | grep -Eo 'j\.bad:[0-9]+' | head -1 | grep -Eo '[0-9]+$')
[ -n "$line" ] && [ -n "$bad" ] && [ "$line" -gt "$bad" ] ||
	{ r=fail; echo "    difference at line $line, altered line $bad" >&2; }
tmx send-keys -t $S q
tui_wait $S 'error: replay: .*j\.bad:[0-9]+: ' || r=fail
tui_check $r "an altered journal ends with its first difference and line"
tmx send-keys -t $S quit Enter
closed $S
exit $tui_fail
