#!/bin/sh
# plot.sh - `plot' at the prompt in a UTF-8 terminal draws braille with box
# axes and its legend, and in the C locale ASCII; `--svg' writes a file
# whose elements nest and close, with one polyline per series holding
# every point.
# Usage: sh tests/tui/plot.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"
# a braille character's UTF-8 bytes (U+2800..U+28FF), matched bytewise
export LC_ALL=C
br=$(printf '\342[\240-\243][\200-\277]')

S=plt
r=ok
tui_open $S 80 40 "$airstart" || r=fail
tui_wait $S 'READY' 20 || r=fail
tmx send-keys -t $S 'start' Enter 'run' Enter
tui_wait $S 'success' 30 || r=fail
tmx send-keys -t $S 'plot speed,bottle' Enter
tui_wait $S 'bottle \(bar\)$' 20 || r=fail
pane=$(tui_cap $S)
# braille cells (U+2801..U+28FF), the box axes, the tick labels
n=$(printf '%s\n' "$pane" | grep -o "$br" | wc -l)
[ "$n" -gt 100 ] || { r=fail; echo "    $n braille cells" >&2; }
printf '%s\n' "$pane" | grep -q '^  0┤' || { r=fail; echo "    no 0 rpm tick" >&2; }
printf '%s\n' "$pane" | grep -q '└┬' || { r=fail; echo "    no x axis" >&2; }
printf '%s\n' "$pane" | grep -q 'time (s)' || { r=fail; echo "    no x name" >&2; }
printf '%s\n' "$pane" | grep -Eq "^($br){4} speed \\(rpm\\)  ($br){4} bottle \\(bar\\)\$" ||
	{ r=fail; echo "    no legend:" >&2; printf '%s\n' "$pane" >&2; }
tui_check $r "plot speed,bottle in braille with box axes, ticks and a legend"

r=ok
svg=$tui_home/speed.svg
tmx send-keys -t $S "plot speed,bottle --svg $svg" Enter
n=0
while [ $n -lt 100 ] && [ ! -s "$svg" ]; do sleep 0.05; n=$((n + 1)); done
[ -s "$svg" ] || { r=fail; echo "    no $svg" >&2; }
# one polyline per series, as many points as the text picture's data
[ "$(grep -c '<polyline' "$svg")" = 2 ] || { r=fail; echo "    polylines:" >&2; grep -c '<polyline' "$svg" >&2; }
pts=$(sed -n 's/.*data-points="\([0-9]*\)".*/\1/p' "$svg" | sort -u)
[ "$(echo "$pts" | wc -l)" = 1 ] && [ "$pts" -gt 100 ] ||
	{ r=fail; echo "    points: $pts" >&2; }
got=$(grep '<polyline' "$svg" | head -1 | sed 's/.*points="//; s/".*//' | tr ' ' '\n' | grep -c ,)
[ "$got" = "$pts" ] || { r=fail; echo "    polyline holds $got of $pts" >&2; }
# well formed XML (xmllint: libxml2-utils, which `make deps' installs)
xmllint --noout "$svg" || r=fail
grep -q '<text[^>]*>time (s)</text>' "$svg" || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot --svg: a well-formed file, a polyline per series with every point"

# the other kinds: each its title, braille lines and its legend last
r=ok
tmx send-keys -t $S 'compare onoff pid' Enter
tui_wait $S 'reason' 60 || r=fail
tmx send-keys -t $S 'plot compare' Enter
tui_wait $S "^($br){4} onoff  ($br){4} pid\$" 20 || r=fail
tui_cap $S | grep -q 'compare: speed by mode' || { r=fail; echo "    no title" >&2; }
tui_cap $S | grep -q 'revolutions (rev)' || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot compare: a braille line per mode with its legend"

r=ok
# to the first failure: the low-air interlock would refuse the start
# before it
tmx send-keys -t $S 'set interlock.low_air off' Enter 'campaign' Enter
tui_wait $S 'starts_ok' 60 || r=fail
tmx send-keys -t $S 'plot campaign' Enter
tui_wait $S 'o   start succeeded   X   start failed$' 20 || r=fail
# the failed start's X stands on the canvas, braille beside it
tui_cap $S | grep -Eq "($br)X" || { r=fail; echo "    no X on the canvas" >&2; }
tui_cap $S | grep -q '^ *1 .* 2 ' || { r=fail; echo "    no start numbers" >&2; }
tui_check $r "plot campaign: the bottle line, o for good starts, X for the failed one"

r=ok
tmx send-keys -t $S 'sweep tank.pressure=12..30/7 control.mode=onoff,pid' Enter
tui_wait $S 'grid point' 60 || r=fail
tmx send-keys -t $S 'plot sweep air_used_kg' Enter
# the two refused 12 bar starts apart, as the failure's X
tui_wait $S "^($br){4} control.mode=onoff  ($br){4} control.mode=pid   X   start failed \\(2 of 14\\)\$" 20 || r=fail
tui_cap $S | grep -q 'tank.pressure (bar)' || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot sweep: a braille line per mode against the swept pressure"

r=ok
tmx send-keys -t $S 'quit' Enter
tui_open asc 80 30 "env LANG=C LC_ALL=C $airstart -c 'start; run; plot speed --height 20'; sleep 30" || r=fail
tui_wait asc '^\*\*\*\* speed \(rpm\)$' 30 || r=fail
tui_cap asc | grep -q '^  0+' || { r=fail; echo "    no ASCII axis" >&2; }
tui_cap asc | grep -q "$br" && { r=fail; echo "    braille in the C locale" >&2; }
tui_check $r "plot in the C locale is ASCII"
tmx kill-server 2>/dev/null
exit $tui_fail
