#!/bin/sh
# plot-studies.sh - `plot sensitivity' and `plot size' at the prompt of an
# 80 x 24 terminal: the tornado in block halves with a row per parameter,
# its centre line and legend, and in the C locale in ASCII; the size
# search in braille, its chosen volumes marked V; each one's `--svg' a
# well-formed file (xmllint) with a <rect> per bar or a <polyline> per
# line.
# Usage: sh tests/tui/plot-studies.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"
export LC_ALL=C
# UTF-8 bytes, matched bytewise: braille (U+2800..U+28FF) and the upper
# and lower half blocks (U+2580, U+2584)
br=$(printf '\342[\240-\243][\200-\277]')
up=$(printf '\342\226\200')
dn=$(printf '\342\226\204')
sens='sensitivity air_used_kg starter.flow_scale pipe.diameter tank.temperature'

# wait_file FILE: until it is there and not empty (5 s at most)
wait_file() {
	n=0
	while [ $n -lt 100 ] && [ ! -s "$1" ]; do sleep 0.05; n=$((n + 1)); done
	[ -s "$1" ]
}

S=studies
r=ok
tui_open $S 80 24 "$airstart" || r=fail
tui_wait $S 'READY' 20 || r=fail
tmx send-keys -t $S "$sens" Enter
tui_wait $S '^change: left lower' 60 || r=fail
tmx send-keys -t $S 'plot sensitivity' Enter
tui_wait $S "at -10 %  ($dn){4} at \\+10 %  │ as set [0-9.]+ kg\$" 20 || r=fail
pane=$(tui_cap $S)
# the largest swing on top, a row per parameter on the axis's ticks
printf '%s\n' "$pane" | grep -q 'sensitivity of air_used_kg: each parameter' ||
	{ r=fail; echo "    no title" >&2; }
for p in starter.flow_scale pipe.diameter tank.temperature; do
	printf '%s\n' "$pane" | grep -Eq "^$p +┤.*($up|$dn)" ||
		{ r=fail; echo "    no bars of $p" >&2; }
done
first=$(printf '%s\n' "$pane" | grep '┤' | head -1 | sed 's/ .*//')
[ "$first" = starter.flow_scale ] || { r=fail; echo "    top row: $first" >&2; }
n=$(printf '%s\n' "$pane" | grep -o "$up\\|$dn" | wc -l)
[ "$n" -gt 40 ] || { r=fail; echo "    $n bar cells" >&2; }
printf '%s\n' "$pane" | grep -Eq '└.*[┴┼]' || { r=fail; echo "    no centre on the axis" >&2; }
printf '%s\n' "$pane" | grep -q 'air_used_kg (kg)' || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot sensitivity: a tornado in half blocks, largest swing on top"

r=ok
svg=$tui_home/sens.svg
tmx send-keys -t $S "plot sensitivity --svg $svg" Enter
wait_file "$svg" || { r=fail; echo "    no $svg" >&2; }
xmllint --noout "$svg" || r=fail
# the background, the frame, six bars, two legend swatches
[ "$(grep -c '<rect' "$svg")" = 10 ] || { r=fail; echo "    rects:" >&2; grep -c '<rect' "$svg" >&2; }
[ "$(grep -c '<polyline' "$svg")" = 0 ] || r=fail
grep -q '<text[^>]*>air_used_kg (kg)</text>' "$svg" || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot sensitivity --svg: well formed, a rect per bar"

r=ok
tmx send-keys -t $S 'size 2 onoff pid --tol 10 l' Enter
tui_wait $S '^pid  ' 60 || r=fail
tmx send-keys -t $S 'plot size' Enter
tui_wait $S ' V   volume chosen$' 20 || r=fail
pane=$(tui_cap $S)
printf '%s\n' "$pane" | grep -q 'size: least tank.volume for 2 consecutive starts' ||
	{ r=fail; echo "    no title" >&2; }
printf '%s\n' "$pane" | grep -q 'onoff: [0-9.]* m3' || { r=fail; echo "    no onoff entry" >&2; }
printf '%s\n' "$pane" | grep -q '2 starts asked' || { r=fail; echo "    no level entry" >&2; }
n=$(printf '%s\n' "$pane" | grep -o "$br" | wc -l)
[ "$n" -gt 50 ] || { r=fail; echo "    $n braille cells" >&2; }
# the chosen volumes on the canvas, on the level of 2 starts
printf '%s\n' "$pane" | grep -Eq '^2┤.*V.*V' || { r=fail; echo "    no V on the level" >&2; }
printf '%s\n' "$pane" | grep -q 'tank.volume (m3)' || { r=fail; echo "    no x name" >&2; }
tui_check $r "plot size: the search in braille, a line per mode, V where it chose"

r=ok
svg=$tui_home/size.svg
tmx send-keys -t $S "plot size --svg $svg" Enter
wait_file "$svg" || { r=fail; echo "    no $svg" >&2; }
xmllint --noout "$svg" || r=fail
# two modes and the level; a mark per chosen volume (onoff's a circle,
# pid's a square) and the legend's circle for them
[ "$(grep -c '<polyline' "$svg")" = 3 ] || { r=fail; echo "    polylines:" >&2; grep -c '<polyline' "$svg" >&2; }
[ "$(grep -c '<circle' "$svg")" = 2 ] || r=fail
[ "$(grep -c 'h7v7h-7z' "$svg")" = 1 ] || r=fail
tui_check $r "plot size --svg: well formed, a polyline per mode and the level"
tmx send-keys -t $S 'quit' Enter

# the C locale: ASCII, each kind by itself in the 80 x 24 pane
r=ok
tui_open asc 80 24 "env LANG=C LC_ALL=C $airstart -q -c '$sens; plot sensitivity'; sleep 30" || r=fail
tui_wait asc '^---- at -10 %  \+\+\+\+ at \+10 %  \| as set' 60 || r=fail
tui_cap asc | grep -Eq '^starter.flow_scale +\| *-+\|\++$' ||
	{ r=fail; echo "    no ASCII bars" >&2; tui_cap asc >&2; }
tui_cap asc | grep -q "$br\\|$up\\|$dn" && { r=fail; echo "    UTF-8 in the C locale" >&2; }
tui_check $r "plot sensitivity in the C locale is ASCII"

r=ok
tui_open asc2 80 24 "env LANG=C LC_ALL=C $airstart -q -c 'size 2 --tol 10 l; plot size'; sleep 30" || r=fail
tui_wait asc2 ' V   volume chosen$' 60 || r=fail
tui_cap asc2 | grep -Eq '^2\+.*V' || { r=fail; echo "    no V on the ASCII level" >&2; }
tui_cap asc2 | grep -q "$br" && { r=fail; echo "    braille in the C locale" >&2; }
tui_check $r "plot size in the C locale is ASCII"
tmx kill-server 2>/dev/null
exit $tui_fail
