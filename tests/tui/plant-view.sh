#!/bin/sh
# plant-view.sh - `watch' with a plant loaded (issue 19, Views): at 80x24
# the plant view holds gensets-4's four engines, a row each with its
# role, state, speed in rpm, starter pressure in bar, purge and gas, the
# two receivers' gauges in bar and the two compressors, the alarms and
# the plant's clock; the clock runs the plant (a start pressed with s
# goes on in real time, 10x too); a digit opens that engine's full panel,
# which follows the plant's engine, v goes back with the engine chosen
# the session's (`engine'); b begins `blackout --live' through the command
# table and the clock unfolds it (the sets cranking on the rows before the
# outcome, at 1x and 10x);
# ferry's five engines fit 80x24; a plant of sixteen says how many rows
# are hidden at 80x24 and scrolls to the last, and shows all at 120x40.
# Usage: sh tests/tui/plant-view.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

top=$(cd "$(dirname "$0")/../.." && pwd)
G=$top/scenarios/plants/gensets-4.ini
F=$top/scenarios/plants/ferry.ini

# plant NAME W H FILE: the REPL at W x H, FILE loaded, watch open
plant() {
	tui_open "$1" "$2" "$3" "$airstart -q" || return 1
	tui_wait "$1" 's> *$' || return 1
	tmx send-keys -t "$1" "plant $4" Enter watch Enter
	tui_wait "$1" 'AIRSTART PLANT'
}
# row NAME ENGINE: the engine's row in the plant view
row() {
	tui_cap "$1" | grep -E "^[ >] *[0-9]+ $2 "
}
clock() {
	tui_cap "$1" | grep -oE '^ *t [0-9]+\.[0-9]+ s' | tail -n 1 |
		grep -oE '[0-9]+\.[0-9]+'
}
later() {
	[ -n "$1" ] && [ -n "$2" ] &&
		awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { exit !(b > a + d) }'
}

# 1. the layout at 80x24: four rows, the air, the alarms, the clock
r=ok
plant pv 80 24 "$G" || r=fail
for e in G1 G2 G3 G4; do
	row pv $e | grep -qE "^[ >] +[0-9] $e +genset +READY +0\.0 rpm +0\.00 bar +purge +0 % gas off" ||
		{ r=fail; say "no row for $e: $(row pv $e)"; }
done
row pv G1 | grep -q '^> 1 ' || { r=fail; say "G1 (engine's choice) not marked"; }
tui_cap pv | grep -qE '^R1 +2\.00 m3 318\.0 K [0-9.]+ kg +30\.00 bar +R2 ' ||
	{ r=fail; say "no receiver gauges R1 R2 in bar"; }
for c in C1 C2; do
	tui_cap pv | grep -qE "^$c +stopped +60\.0 m3/h free air +cut-in" ||
		{ r=fail; say "no compressor $c"; }
done
tui_cap pv | grep -q '^ALARMS  none standing' || { r=fail; say "no alarm pane"; }
tui_cap pv | tail -n 1 | grep -qE '^ t [0-9.]+ s \| 1x \| 1-9 panel +s start +b blackout' ||
	{ r=fail; say "footer: $(tui_cap pv | tail -n 1)"; }
[ "$(tui_cap pv | wc -l)" -le 24 ] || r=fail
tui_cap pv | grep -q 'hidden' && { r=fail; say "an engine hidden at 80x24"; }
tui_check $r "plant view at 80x24: gensets-4's four engines, R1 R2 gauges in bar, C1 C2, alarms, clock"

# 2. s presses G1's button; the clock brings the start on, real time
r=ok
t0=$(clock pv)
tmx send-keys -t pv s
tui_wait pv 'G1:? +start button pressed' || r=fail
tui_wait pv '^> 1 G1 +genset +(CRANKING|PURGING|FUEL-ON|FIRING|RUNNING) ' 10 || r=fail
tui_wait pv '^> 1 G1 +genset +[A-Z-]+ +[1-9][0-9]*\.[0-9] rpm' || r=fail
row pv G2 | grep -q ' READY ' || { r=fail; say "G2 moved with G1"; }
tui_wait pv '^> 1 G1 +genset +RUNNING .* fuel on +gas on' 20 || r=fail
t1=$(clock pv)
later "$t0" "$t1" 2 || { r=fail; say "the plant's clock stood: $t0 -> $t1"; }
tui_check $r "s starts the chosen engine in real time; its row follows the start to RUNNING, fuel and gas on"

# 3. a digit: that engine's full panel, from the plant; v back
r=ok
tmx send-keys -t pv 3
tui_wait pv '^ AIRSTART G3 genset \(c26-33l9\) +onoff +READY' || r=fail
for g in SPEED BOTTLE PURGE GAS STARTER VALVE RACK; do
	tui_cap pv | grep -q "^$g " || { r=fail; say "no $g gauge in G3's panel"; }
done
tui_cap pv | tail -n 1 | grep -q '| G3 | v plant' || r=fail
tmx send-keys -t pv s
tui_wait pv '^ AIRSTART G3 genset \(c26-33l9\) +onoff +(CRANKING|PURGING)' || r=fail
tui_wait pv '^ +0\.000 s +start ' || { r=fail; say "G3's events not in its panel"; }
tmx send-keys -t pv v
tui_wait pv 'AIRSTART PLANT gensets-4' || r=fail
row pv G3 | grep -qE '^> 3 G3 +genset +(CRANKING|PURGING|FUEL-ON|FIRING|RUNNING) ' ||
	{ r=fail; say "G3 not chosen and started: $(row pv G3)"; }
row pv G1 | grep -q ' RUNNING ' || { r=fail; say "G1 stopped running: $(row pv G1)"; }
tui_check $r "3 opens G3's full panel (seven gauges, its events); s starts it there; v back to the plant view"

# 4. the choice is the session's: the REPL's `engine' names G3; b runs
# blackout by the command table (its answer or its error in the pane)
r=ok
tmx send-keys -t pv Down
tui_wait pv '^> 4 G4 ' || r=fail
tmx send-keys -t pv b
tui_wait pv 'blackout' || r=fail
tmx send-keys -t pv + + +
tui_wait pv '^ t [0-9.]+ s \| 10x' || r=fail
tmx send-keys -t pv q
tui_wait pv 's> *$' || r=fail
tmx send-keys -t pv engine Enter
tui_wait pv '^engine G4$' || r=fail
tui_check $r "Down chooses G4 (the REPL's engine says G4); b runs blackout; + to 10x"
tmx kill-session -t pv 2>/dev/null

# 4b. b begins the blackout and the clock unfolds it at the view's speed:
# the standby sets crank on the rows before the outcome comes up in the
# pane (1x), and at 10x the same outcome comes ten times sooner
r=ok
plant bk 80 24 "$G" || r=fail
tmx send-keys -t bk b
tui_wait bk '^> 1 G1 +genset +(CRANKING|PURGING) ' 10 || { r=fail; say "no G1 cranking after b"; }
tui_cap bk >"$tui_home/bk.early"
grep -q 'standby engines running' "$tui_home/bk.early" &&
	{ r=fail; say "the outcome came with the key, not with the clock"; }
grep -qE '^  4 G4 +genset +(CRANKING|PURGING) ' "$tui_home/bk.early" || { r=fail; say "G4 not cranking with G1"; }
tui_wait bk '4 of 4 standby engines running \(4 needed: recovered\)' 20 || { r=fail; say "no outcome at 1x"; }
tb=$(clock bk)
later 6 "$tb" 0 || { r=fail; say "the outcome before the sets could run: t $tb s"; }
tui_check $r "b begins the blackout: the four sets crank on the rows, the outcome follows on the clock (1x)"
tmx kill-session -t bk 2>/dev/null
r=ok
plant bt 80 24 "$G" || r=fail
tmx send-keys -t bt + + +
tui_wait bt '^ t [0-9.]+ s \| 10x' || r=fail
tmx send-keys -t bt b
tui_wait bt '^> 1 G1 +genset +(CRANKING|PURGING|FUEL ON|FIRING) ' 5 || { r=fail; say "no G1 under way at 10x"; }
tui_wait bt '4 of 4 standby engines running' 5 || { r=fail; say "no outcome within 5 s at 10x"; }
tui_check $r "at 10x the blackout unfolds and ends within seconds of the wall clock"
tmx kill-session -t bt 2>/dev/null

# 5. ferry: five engines at 80x24, the propulsion engines' role named
r=ok
plant fv 80 24 "$F" || r=fail
for e in P1 P2 G1 G2 G3; do
	row fv $e | grep -qE "^[ >] +[0-9] $e +(prop-clutched|genset) +READY " ||
		{ r=fail; say "ferry: no row for $e"; }
done
tui_cap fv | grep -q 'hidden' && r=fail
tui_check $r "ferry at 80x24: five engine rows, none hidden"
tmx kill-session -t fv 2>/dev/null

# 6. sixteen engines: at 80x24 eleven rows and how many are hidden,
# Down scrolls to the last; at 120x40 every one
r=ok
big=$tui_home/big.ini
sed -n '/^\[plant\]/,/^\[engine G1\]/p' "$G" | sed '$d' |
	sed 's/^name = .*/name = big-16/' >"$big"
for i in $(seq 1 16); do
	printf '[engine G%d]\nscenario = %s\nrole = genset\ndraws = R1 R2\n\n' \
		"$i" "$top/scenarios/c26-33l9.ini" >>"$big"
done
plant bv 80 24 "$big" || r=fail
tui_wait bv 'engines 1-11 of 16 shown, 5 hidden: Up Down scroll' || r=fail
row bv G12 >/dev/null && { r=fail; say "G12 drawn though hidden"; }
for _ in $(seq 1 15); do tmx send-keys -t bv Down; done
tui_wait bv '^>16 G16 ' || r=fail
tui_wait bv 'engines 6-16 of 16 shown' || r=fail
tui_check $r "sixteen engines at 80x24: eleven rows, five hidden said; Down scrolls to G16"
tmx kill-session -t bv 2>/dev/null

r=ok
plant bw 120 40 "$big" || r=fail
for i in $(seq 1 16); do
	row bw "G$i" | grep -q ' READY ' || { r=fail; say "120x40: no row for G$i"; }
done
tui_cap bw | grep -q 'hidden' && r=fail
tui_cap bw | grep -qE '^ +ENG +ROLE .* EXHAUST' || { r=fail; say "no %LEL column at 120"; }
tui_check $r "sixteen engines at 120x40: every row, with the exhaust's %LEL"
tmx kill-session -t bw 2>/dev/null

# 7. the trainee's view follows the plant: the plant view and an
# engine's panel, G2's prepared misfire (its scenario's [faults]) acting
# in the instructor's panel by name, never in the trainee's, whose
# symptoms (the gas warning) show; blackout stays the instructor's
r=ok
printf 'base = %s\nname = g-2\n[faults]\n1 = misfire 1,3,5 on fuel-on for 6 s\n' \
	"$top/scenarios/c26-33l9.ini" >"$tui_home/g2.ini"
sed "s#^scenario = .*#scenario = $top/scenarios/c26-33l9.ini#" "$G" |
	awk -v f="$tui_home/g2.ini" '/^\[engine G2\]/ { g = 1 }
	g && /^scenario/ { print "scenario = " f; g = 0; next } { print }' \
	>"$tui_home/fp.ini"
# view: WHO, G2 started and its events seen; the panel's pane into $1.out
view() {
	tui_open "$1" 140 50 "$airstart -q" || return 1
	tui_wait "$1" 's> *$' || return 1
	tmx send-keys -t "$1" "plant $tui_home/fp.ini" Enter "view $2" Enter \
		watch Enter
	tui_wait "$1" 'AIRSTART PLANT gensets-4' || return 1
	tmx send-keys -t "$1" 2
	tui_wait "$1" '^ AIRSTART G2 genset \(g-2\)' || return 1
	tmx send-keys -t "$1" s
	tui_wait "$1" ' s +alarm +gas warning' 20 || return 1
	tui_cap "$1" >"$tui_home/$1.out"
}
view ins instructor || r=fail
grep -qE '^ +[0-9.]+ s +fault +#1 misfire' "$tui_home/ins.out" ||
	{ r=fail; say "the instructor's G2 panel does not name the misfire"; }
view trn trainee || r=fail
grep -q 'misfire' "$tui_home/trn.out" &&
	{ r=fail; say "the trainee's panel names the cause"; }
grep -qE 'TRAINEE' "$tui_home/trn.out" || r=fail
grep -qE 'GAS WARNING' "$tui_home/trn.out" ||
	{ r=fail; say "the trainee's panel lacks the symptom"; }
tmx send-keys -t trn v
tui_wait trn '^> 2 G2 +genset +RUNNING ' || r=fail
tmx send-keys -t trn b
tui_wait trn "b: not a key of the trainee's view" || r=fail
tui_check $r "the trainee's view follows the plant: G2's panel without its misfire by name, its gas warning shown; b refused"

# 8. a terminal joined to a shared session follows the instructor's
# plant: the plant view from the frames, 2 chooses G2 in the session (the
# instructor's `engine' says so) and opens its panel, s presses its
# button there and the instructor's `run' carries the start
r=ok
sock=$tui_home/share/s.sock       # share makes its folder, private
tui_open sh 100 30 "$airstart -q" || r=fail
tui_wait sh 's> *$' || r=fail
tmx send-keys -t sh:0 "plant $G" Enter "share $sock" Enter
tui_wait sh:0 "a trainee joins with: airstart --join" || r=fail
tmx new-window -d -t sh:1 "env HOME=$tui_home LANG=C.UTF-8 LC_ALL= \
TERM=screen-256color $airstart --join $sock; echo JOIN-EXIT \$?; sleep 30"
tui_wait sh:1 'AIRSTART PLANT gensets-4' || r=fail
for e in G1 G2 G3 G4; do
	row sh:1 $e | grep -qE "^[ >] +[0-9] $e +genset +READY +0\.0 rpm" ||
		{ r=fail; say "joined: no row for $e"; }
done
tui_cap sh:1 | grep -qE '^R1 +2\.00 m3 .* 30\.00 bar' || r=fail
tui_cap sh:1 | tail -n 1 | grep -q 'TRAINEE' || r=fail
tmx send-keys -t sh:1 2
tui_wait sh:1 '^ AIRSTART G2 genset \(c26-33l9\) +onoff +READY' || r=fail
tmx send-keys -t sh:1 s
# the press is the session's; the instructor's clock (here its `run')
# carries it, as a single engine's start
tui_wait sh:1 '^ AIRSTART G2 genset \(c26-33l9\) +onoff +(CRANKING|PURGING)' 20 || r=fail
tmx send-keys -t sh:0 run Enter
tui_wait sh:1 '^ AIRSTART G2 genset \(c26-33l9\) +onoff +RUNNING' 20 || r=fail
tmx send-keys -t sh:1 v
tui_wait sh:1 '^> 2 G2 +genset +RUNNING ' || r=fail
tmx send-keys -t sh:0 engine Enter
tui_wait sh:0 '^engine G2$' || r=fail
tmx send-keys -t sh:1 q
tui_wait sh:1 'JOIN-EXIT 0' || r=fail
tui_check $r "a joined terminal follows the instructor's plant: its rows, 2 chooses G2 in the session, s starts it, v back"
tmx kill-session -t sh 2>/dev/null

# 9. the plant view's keys are the REPL's commands: recorded, s and b and
# the clock's frames are in the journal, and a replay in a new process
# meets every event of the plant's engines and of the PMS again
r=ok
rm -f "$tui_home/pj.txt" "$tui_home/pj.txt.snap"
tui_open jr 80 24 "$airstart -q" || r=fail
tui_wait jr 's> *$' || r=fail
tmx send-keys -t jr "plant $G" Enter "record $tui_home/pj.txt" Enter watch Enter
tui_wait jr 'AIRSTART PLANT gensets-4' || r=fail
tmx send-keys -t jr + + +
tmx send-keys -t jr s
tui_wait jr '^> 1 G1 +genset +RUNNING ' 20 || r=fail
tmx send-keys -t jr b
tui_wait jr 'standby engines running' 20 || r=fail
tmx send-keys -t jr q
tui_wait jr 's> *$' || r=fail
tmx send-keys -t jr "record off" Enter
tui_wait jr 's> *$' || r=fail
tmx kill-session -t jr 2>/dev/null
grep -q '^cmd	.*	instructor	start$' "$tui_home/pj.txt" || { r=fail; say "s not journaled as start"; }
grep -q '^cmd	.*	instructor	blackout --live$' "$tui_home/pj.txt" || { r=fail; say "b not journaled"; }
grep -q '^event	.*	success	G1: running on its own' "$tui_home/pj.txt" || { r=fail; say "G1's success not journaled"; }
grep -q '^event	.*	pms	PMS: presses G1' "$tui_home/pj.txt" || { r=fail; say "the PMS's press not journaled"; }
n=$(grep -c '^event' "$tui_home/pj.txt")
(cd "$tui_home" && env HOME="$tui_home" "$airstart" -c "replay pj.txt") >"$tui_home/pj.out" 2>&1 ||
	{ r=fail; say "replay: $(tail -n 3 "$tui_home/pj.out")"; }
grep -q "^replay pj.txt: [0-9]* commands, $n events, every one as recorded$" "$tui_home/pj.out" ||
	{ r=fail; say "replay: $(tail -n 2 "$tui_home/pj.out")"; cp "$tui_home/pj.txt" "$tui_home/pj.out" /tmp/; }
tui_check $r "the plant view's s, b and clock are journaled; a replay meets all $n events again"

exit $tui_fail
