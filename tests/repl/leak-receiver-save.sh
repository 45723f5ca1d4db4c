#!/bin/sh
# A leak's receiver goes with the lesson: given on receiver 1 and saved
# after 'receiver 2' selects the other, the loaded lesson's leak still
# drains receiver 1 (not the one in use at the load), its words read
# "leak 0.02 kg/s receiver 1" in the file and in `faults', and the same
# words given by hand do the same.  Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-leaksave.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

"$airstart" -q -c "set tank.count 2; set tank.pressure 20 bar
set tank2.pressure 24.9 bar; run 1 s; inject leak 0.02 kg/s; receiver 2
save l.air" </dev/null >o 2>e || bad "save: $(cat e)"
grep -q '^1 = leak 0.02 kg/s receiver 1$' l.air ||
	bad "the saved leak: $(grep leak l.air)"
"$airstart" -q -c "load l.air; faults; run 10 s; receiver" </dev/null \
	>o2 2>e2 || bad "load: $(cat e2)"
grep -q 'leak 0.02 kg/s from receiver 1' o2 || bad "faults: $(cat o2)"
# 10 s at 0.02 kg/s from receiver 1 (0.5 m3 at 20 bar): about 0.5 bar
grep -q '^receiver 1 19\.[0-9]* bar 0.5 m3, receiver 2 24.90 bar 0.5 m3; in use: 2$' o2 ||
	bad "after the load the leak drains: $(tail -1 o2)"
# the words by hand, on a plant whose receiver 1 is in use: receiver 2
"$airstart" -q -c "set tank.count 2; set tank.pressure 20 bar
set tank2.pressure 24.9 bar; run 1 s; inject leak 0.02 kg/s receiver 2
run 10 s; receiver" </dev/null >o3 2>e3 || bad "by hand: $(cat e3)"
grep -q '^receiver 1 20.00 bar 0.5 m3, receiver 2 24\.[0-8][0-9] bar 0.5 m3; in use: 1$' o3 ||
	bad "leak receiver 2 by hand: $(tail -1 o3)"
exit $fail
