#!/bin/sh
# plant-keys.sh - the single engine's keys on a plant's engine, at 80x24:
# on G2's panel (key 2) f opens the fault menu and its misfire lands in
# G2's faults, n steps G2 one revolution and pauses, a stops G2, k
# acknowledges G2's alarms, o lays a finished start over; each through
# the command table, so a journal holds the commands (inject ... , step,
# stop, ack all).
# Usage: sh tests/tui/plant-keys.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
G=$top/scenarios/plants/gensets-4.ini
J=$tui_home/plant.journal

r=ok
tui_open pk 80 24 "$airstart" || r=fail
tui_wait pk 's> *$' || r=fail
tmx send-keys -t pk "record $J" Enter "plant $G" Enter watch Enter
tui_wait pk 'AIRSTART PLANT' || r=fail
# the chosen engine's starts left from the receivers, on the air's head
tui_wait pk '^AIR  receivers .*  G1: [0-9]+ starts left' || r=fail
n1=$(tui_cap pk | sed -n 's/^AIR .*  G1: \([0-9]*\) starts left.*/\1/p')
tmx send-keys -t pk Down
tui_wait pk '^AIR  receivers .*  G2: [0-9]+ starts left' || r=fail
tmx send-keys -t pk 2
tui_wait pk '^ AIRSTART G2 genset \(c26-33l9\) +onoff +READY' || r=fail
tui_wait pk '^BOTTLE .*[0-9]+ (starts? left|st)' || r=fail
# f: the menu; 3 m: a misfire on cylinder 3 for the engine chosen
tmx send-keys -t pk f
tui_wait pk 'FAULTS cyl|cyl\[' || r=fail
tmx send-keys -t pk 3 m
tui_wait pk 'G2: fault #1 prepared: misfire 3' || r=fail
# s, then n: one revolution of G2, paused
tmx send-keys -t pk s
tui_wait pk '^ AIRSTART G2 genset \(c26-33l9\) +onoff +(CRANKING|PURGING)' 10 || r=fail
tmx send-keys -t pk n
tui_wait pk 'G2: one revolution; paused' || r=fail
tui_cap pk | grep -q 'not yet the' && { r=fail; say "a key said not yet"; }
# on to running, then a: G2 stopped
tmx send-keys -t pk p
tui_wait pk '^ AIRSTART G2 genset \(c26-33l9\) +onoff +RUNNING' 30 || r=fail
tmx send-keys -t pk a
tui_wait pk 'G2: stopped' || r=fail
tui_wait pk '^ AIRSTART G2 genset \(c26-33l9\) +onoff +STOPPED' 10 || r=fail
# the start's end (the engine at rest) opens the output pane with the
# outcome; it takes the next key to close, so close it before k
tui_wait pk 'engine pressed running at t = ' 30 || r=fail
tmx send-keys -t pk Space
k=0
while tui_cap pk | grep -q 'OUTPUT (any key closes)'; do
	k=$((k + 1))
	[ $k -gt 100 ] && { r=fail; say "the output pane stayed open"; break; }
	sleep 0.1
done
# k: G2's alarms acknowledged (none standing says so)
tmx send-keys -t pk k
tui_wait pk 'G2: (no alarm to acknowledge|[0-9]+ alarms? acknowledged)' || r=fail
# back on the plant: G2's count one start less (at rest: counted again)
tmx send-keys -t pk v
tui_wait pk '^AIR  receivers .*  G2: [0-9]+ starts left' || r=fail
n2=$(tui_cap pk | sed -n 's/^AIR .*  G2: \([0-9]*\) starts left.*/\1/p')
[ -n "$n1" ] && [ -n "$n2" ] && [ "$n2" -eq $((n1 - 1)) ] ||
	{ r=fail; say "starts left: G1 $n1 before, G2 $n2 after one start of G2"; }
tmx send-keys -t pk 2
# o: no finished start of G2 yet before its second; after it, one
tmx send-keys -t pk o
tui_wait pk 'no finished start to lay over|overlay: start' || r=fail
[ "$(tui_cap pk | wc -l)" -le 24 ] || r=fail
tmx send-keys -t pk q
tui_wait pk 's> *$' || r=fail
tmx send-keys -t pk 'record off' Enter
tui_wait pk 'closed' || r=fail
for c in 'inject misfire 3' 'step' 'stop' 'ack all'; do
	grep -q "	$c\$" "$J" || { r=fail; say "journal has no '$c':"; grep -v 'run ' "$J" | sed 's/^/      /' >&2; }
done
tui_check $r "on a plant's engine panel f, n, a, k and o do what they do on one engine, journaled; the chosen engine's starts left from the receivers, one less after its start"
tmx kill-session -t pk 2>/dev/null
exit $tui_fail
