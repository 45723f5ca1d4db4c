#!/bin/sh
# journal-plant.sh - record / replay of a session on a plant: the plant's
# starts (`start all' presses, `run' carries them) and a live blackout
# (`blackout --live', carried by `run' and `step') are journaled event by
# event, each event's text led by its engine's name (or the PMS's), its
# time on the plant's clock to 17 digits, and a replay in a new process
# meets every one again; an altered plant event is found; the cmd lines
# carry the plant's clock.  Needs no terminal.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-jplant.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini

"$airstart" -c "plant $G; record j.txt; inject misfire 3 engine G2
start all; run 2 s; run; engine G3; step 3 rev; blackout --live; run 5 s
step 200 ms; run; record off" </dev/null >o1 2>e1 ||
	bad "recording session: $(cat e1)"
for e in G1 G2 G3 G4; do
	grep -q "^event	[0-9.]*	[0-9]*	[0-9.e-]*	start	$e: start: bottle" j.txt ||
		bad "no start event of $e in the journal"
	grep -q "^event	[0-9.]*	[0-9]*	[0-9.e]*	success	$e: running on its own" j.txt ||
		bad "no success of $e in the journal"
done
grep -q "^event	[0-9.]*	[0-9]*	0	pms	PMS: blackout: 4 of 4 standby engines needed" j.txt ||
	bad "the PMS's first words not journaled: $(grep pms j.txt | head -2)"
grep -q "^event	[0-9.]*	[0-9]*	[0-9.e]*	pms	PMS: presses G2's start button" j.txt ||
	bad "the PMS's press of G2 not journaled"
grep -q "^cmd	[0-9.]*	[0-9]*	6\.[89][0-9]*	instructor	engine G3$" j.txt ||
	bad "the cmd line does not carry the plant's clock: $(grep 'engine G3' j.txt)"
n=$(grep -c '^event' j.txt)
[ "$n" -ge 80 ] || bad "only $n events journaled"

"$airstart" -c "replay j.txt" </dev/null >o2 2>e2 || bad "replay failed: $(cat e2)"
grep -q "^replay j.txt: 10 commands, $n events, every one as recorded$" o2 ||
	bad "replay: $(tail -n 3 o2) $(cat e2)"
# what the replay printed is what the recording printed: every event as
# it became final, with its engine's name, and the outcomes
grep -E '^ *[0-9]+\.[0-9]+ s  (G[1-4]|PMS) |^G[1-4]  *(runs|success|does not)' o1 >r1
grep -E '^ *[0-9]+\.[0-9]+ s  (G[1-4]|PMS) |^G[1-4]  *(runs|success|does not)' o2 >r2
[ "$(wc -l <r1)" -ge "$n" ] && cmp -s r1 r2 ||
	bad "the replay printed otherwise ($(wc -l <r1) lines): $(diff r1 r2 | head -4)"

# one plant event altered: the replay says which line
awk '/success	G3: / && !d { sub(/running on its own/, "running on his own"); d = 1 } { print }' j.txt >k.txt
cp j.txt.snap k.txt.snap
"$airstart" -q -c "replay k.txt" </dev/null >/dev/null 2>e3
[ $? = 2 ] && grep -q "replay: k.txt:[0-9]*: event differs: recorded '.* success G3: running on his own" e3 ||
	bad "altered plant event: $(cat e3)"
exit $fail
