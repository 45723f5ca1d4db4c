#!/bin/sh
# dashboard.sh - drive the real dashboard in tmux: the gauges show what the
# engine reports, a fault key injects a fault, resizing lays out without
# overlap, and q gives back a prompt with the simulation where it was.
# Usage: sh tests/tui/dashboard.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

# num TEXT ERE: the first number of the first match of ERE in TEXT
num() {
	printf '%s\n' "$1" | grep -Eo -- "$2" | head -1 | grep -Eo '[0-9]+(\.[0-9]+)?' | head -1
}
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
		exit !(a != "" && b != "" && d <= t) }'
}

stats=$tui_home/stats
S=dash
tui_open $S 100 30 "env AIRSTART_DASH_STATS=$stats $airstart --dashboard"
r=ok
tui_wait $S 'READY' || r=fail
tmx send-keys -t $S s
tui_wait $S 'PURGING' || r=fail
started=$(tui_cap $S)
tmx send-keys -t $S p
tui_wait $S 'PAUSED' || r=fail
pane=$(tui_cap $S)
tmx send-keys -t $S ':status' Enter
tui_wait $S '^t [0-9.]+ s  speed' || r=fail
st=$(tui_cap $S | grep -E '^t [0-9.]+ s  speed')
g_rpm=$(num "$pane" '[0-9.]+ rpm *SPEED rpm|[0-9.]+ rpm *\|')
g_bar=$(num "$(printf '%s\n' "$pane" | grep '^BOTTLE')" '[0-9]+\.[0-9][0-9] bar')
g_purge=$(num "$(printf '%s\n' "$pane" | grep '^PURGE')" '[0-9]+ % ')
s_rpm=$(num "$st" 'speed [0-9.]+')
s_bar=$(num "$st" 'tank [0-9.]+')
s_purge=$(num "$st" 'purge [0-9]+')
near "$g_rpm" "$s_rpm" 0.051 || { r=fail; echo "    speed $g_rpm vs $s_rpm" >&2; }
near "$g_bar" "$s_bar" 0.0051 || { r=fail; echo "    bottle $g_bar vs $s_bar" >&2; }
near "$g_purge" "$s_purge" 0.5 || { r=fail; echo "    purge $g_purge vs $s_purge" >&2; }
tui_check $r "gauges read what the engine reports ($g_rpm rpm, $g_bar bar, $g_purge %)"

# a key's message is what its command said beyond the start's events,
# which the pane lists once (the start's own "0.000 s start" stood under
# the list as the message, as if it came last); a longer output is in the
# pane, the message says so
r=ok
n=$(printf '%s\n' "$started" | grep -c '0\.000 s  start ')
[ "$n" = 1 ] || { r=fail; echo "    the start's event shown $n times" >&2; }
printf '%s\n' "$started" | tail -2 | head -1 | grep -q '^start: ok *$' ||
	{ r=fail; echo "    no 'start: ok' over the keys:" >&2; printf '%s\n' "$started" >&2; }
tmx send-keys -t $S ':events' Enter
tui_wait $S '^events: [0-9]+ lines of output above *$' || r=fail
tui_wait $S '^OUTPUT \(any key closes\)' || r=fail
tmx send-keys -t $S Escape
tui_wait $S '^EVENTS AND ALARMS' || r=fail
tui_check $r "a key's message leaves the start's events to the pane; more output is above"

# a fault from the menu: misfire on cylinder 3
r=ok
tmx send-keys -t $S f 3 m
tui_wait $S '^fault #1 prepared: misfire 3, from the start button' || r=fail
tui_wait $S 'misfire' || r=fail
if "$airstart" -q -c 'help faults' >/dev/null 2>&1; then
	tmx send-keys -t $S ':faults' Enter
	tui_wait $S 'misfire.*3|3.*misfire' || r=fail
fi
tui_check $r "the fault menu injects a misfire (event list and faults)"

# freeze and run, as an instructor says them on the ':' line: run lets
# the paused clock go on, freeze stops it (PAUSED, the time stands)
r=ok
clock() { tui_cap $S | tail -1 | grep -Eo '^ *t [0-9.]+ s' | grep -Eo '[0-9.]+'; }
tmx send-keys -t $S ':run' Enter
tui_wait $S 'running' || r=fail
tui_cap $S | tail -1 | grep -q PAUSED && { r=fail; echo "    still PAUSED after :run" >&2; }
tmx send-keys -t $S ':freeze' Enter
tui_wait $S 'PAUSED' || r=fail
a=$(clock); sleep 0.5; b=$(clock)
[ -n "$a" ] && [ "$a" = "$b" ] || { r=fail; echo "    clock $a then $b while frozen" >&2; }
tui_check $r "':run' lets the clock go on, ':freeze' stops it"
# where the frozen clock stands, for the q check below
tmx send-keys -t $S ':status' Enter
tui_wait $S '^t [0-9.]+ s  speed' || r=fail
st=$(tui_cap $S | grep -E '^t [0-9.]+ s  speed')
s_rpm=$(num "$st" 'speed [0-9.]+')

# lay out at 80x24 and 200x60 as the dashboard's own layout says (the
# rectangles and each gauge's row it writes to AIRSTART_DASH_STATS at each
# new size): the stats are of the size named, the panels lie on the screen
# without overlap, each gauge of the binary's list stands once, at its row
# and column, inside the gauges' panel (none in the events), and the
# headings stand where their panels begin; below 80x24 it says how big
# the terminal must be
layout_ok() {
	w=$1
	h=$2
	n=100
	until grep -q "^layout $w $h ok 1 " "$stats" 2>/dev/null ||
		[ $n -le 0 ]; do
		sleep 0.05
		n=$((n - 1))
	done
	tui_cap $S >"$tui_home/pane"
	python3 - "$stats" "$tui_home/pane" "$w" "$h" <<'PY'
import sys
stats, pane_f, w, h = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
lines = open(stats, encoding="utf-8").read().splitlines()
pane = open(pane_f, encoding="utf-8").read().split("\n")
if pane and pane[-1] == "":
    pane.pop()
def bad(msg):
    print("    %dx%d: %s" % (w, h, msg)); sys.exit(1)
lay = [l.split() for l in lines if l.startswith("layout ")]
if not lay or lay[-1][1:5] != [str(w), str(h), "ok", "1"]:
    bad("the dashboard's layout is not of this size: %s" % (lay[-1:] or "none"))
gh, ng = int(lay[-1][6]), int(lay[-1][8])
rects = {}
for l in lines:
    f = l.split()
    if f[0] == "rect":
        rects.setdefault(f[1], []).append(tuple(int(v) for v in f[2:6]))
gauges = [(l.split()[1], int(l.split()[2]), int(l.split()[3]))
          for l in lines if l.startswith("gauge ")]
if len(gauges) != ng or ng < 1:
    bad("%d gauge rows for %d gauges" % (len(gauges), ng))
if len(pane) != h or max(len(l) for l in pane) > w:
    bad("the screen is %d lines, %d wide" % (len(pane), max(len(l) for l in pane)))
allr = [(k, r) for k, rs in rects.items() for r in rs if r[2] > 0 and r[3] > 0]
for k, (y, x, rh, rw) in allr:
    if y < 0 or x < 0 or y + rh > h or x + rw > w:
        bad("%s %s off the screen" % (k, (y, x, rh, rw)))
for i, (k, a) in enumerate(allr):
    for m, b in allr[i + 1:]:
        if a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and \
           a[1] < b[1] + b[3] and b[1] < a[1] + a[3]:
            bad("%s %s overlaps %s %s" % (k, a, m, b))
gy, gx, gr, gw = rects["gauges"][0]
for name, y, x in gauges:
    if not (gy <= y and y + min(gh, 3) <= gy + gr and x == gx):
        bad("gauge %s at row %d lies outside the gauges' panel %s" % (name, y, rects["gauges"][0]))
    if not pane[y][x:].startswith(name + " "):
        bad("row %d is not gauge %s: %r" % (y, name, pane[y][:60]))
    rows = [i for i, l in enumerate(pane) if l[gx:].startswith(name + " ")]
    if rows != [y]:
        bad("gauge %s stands at rows %s" % (name, rows))
def heading(panel, text):
    y, x, _, _ = rects[panel][0]
    if not pane[y][x:].startswith(text):
        bad("%s does not begin with %r: %r" % (panel, text, pane[y][x:x + 40]))
# the instructor's panel (faults given, an exercise) heads the event
# pane when it is shown; the event list's heading follows it there
ey, ex_, erh, _ = rects["events"][0]
if pane[ey][ex_:].startswith("INSTRUCTOR"):
    if not any(pane[y][ex_:].startswith("EVENTS AND ALARMS")
               for y in range(ey + 1, ey + erh)):
        bad("no EVENTS AND ALARMS under the instructor's panel in the event pane")
else:
    heading("events", "EVENTS AND ALARMS")
heading("trend", "SPEED rpm")
if "AIRSTART" not in pane[rects["title"][0][0]]:
    bad("no title on row 0")
if "q REPL" not in pane[rects["footer"][0][0]]:
    bad("no keys on the footer row")
PY
}
r=ok
tmx send-keys -t $S Escape
tmx resize-window -t $S -x 80 -y 24
tui_wait $S 'ALARMS' || r=fail
sleep 0.2
layout_ok 80 24 || { r=fail; sed 's/^/    | /' "$tui_home/pane" >&2; }
tui_check $r "80x24 lays out without overlap"
r=ok
tmx resize-window -t $S -x 200 -y 60
tui_wait $S 'ALARMS' || r=fail
sleep 0.2
layout_ok 200 60 || { r=fail; sed 's/^/    | /' "$tui_home/pane" >&2; }
tui_check $r "200x60 lays out without overlap"
r=ok
tmx resize-window -t $S -x 60 -y 20
tui_wait $S 'needs at least 80x24' || r=fail
tmx resize-window -t $S -x 100 -y 30
tui_wait $S 'ALARMS' || r=fail
tui_check $r "below 80x24 it asks for a bigger terminal"

# q: back to the prompt with the simulation exactly where it was
r=ok
t_dash=$(num "$st" '^t [0-9.]+')
tmx send-keys -t $S q
tui_wait $S 'c26-33l9 onoff [A-Z ]+[0-9.]+s> *$' || r=fail
tmx send-keys -t $S 'status' Enter
tui_wait $S "^t $t_dash s  speed $s_rpm rpm" || r=fail
tmx send-keys -t $S 'quit' Enter
tui_check $r "q gives back a usable prompt at t $t_dash s"

# the `:' line and the prompt share one history: Up at `:' recalls what
# was typed at the prompt, and the prompt recalls what was typed at `:'
n=100
while tmx has-session -t $S 2>/dev/null && [ $n -gt 0 ]; do
	sleep 0.05       # the server leaves with its last session
	n=$((n - 1))
done
sleep 0.2
S=hist
r=ok
tui_open $S 100 30 "$airstart"
tui_wait $S 'READY [0-9.]+s> *$' || r=fail
tmx send-keys -t $S 'echo typed-at-the-prompt' Enter
tui_wait $S '^typed-at-the-prompt' || r=fail
tmx send-keys -t $S 'watch' Enter
tui_wait $S 's start  \? keys' || r=fail
tmx send-keys -t $S ':' Up Up
tui_wait $S '^:echo typed-at-the-prompt_' || r=fail
tmx send-keys -t $S Escape ':echo typed-at-the-colon' Enter
tui_wait $S '^typed-at-the-colon' || r=fail
tmx send-keys -t $S q
tui_wait $S 'READY [0-9.]+s> *$' || r=fail
tmx send-keys -t $S Up
tui_wait $S 's> echo typed-at-the-colon *$' || r=fail
tmx send-keys -t $S C-u 'quit' Enter
tui_check $r "the : line shares the prompt's history, both ways"

exit $tui_fail
