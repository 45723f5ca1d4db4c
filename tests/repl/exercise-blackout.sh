#!/bin/sh
# exercise-blackout.sh - the two shipped blackout exercises, each loaded
# at the prompt as a trainee would (`exercise FILE', then the trainee's
# commands), scored against what the session itself says: the good path
# loses 0.2 points a second while too few sets run, counted from the
# `t =' of `status' when the exercise began to the third (second) set's
# success (its press on the plant's clock plus its own `t_end_s'), and
# passes; bad paths are marked down by the criteria they break: a start
# pressed on a receiver drawn down fails (15 points) and leaves the bus
# short (40), a retry of the set that failed is refused (10), a second
# blackout trips the sets that run and spends the air.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-exblack.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C
fail=0
bad() { echo "$*"; fail=1; }
A=$top/scenarios/exercises/blackout-stuck-valve.air
B=$top/scenarios/exercises/blackout-failed-set.air
score() { sed -n 's/^score: \([0-9.]*\) points of 100.*/\1/p' "$1" | tail -n 1; }
near() {  # near GOT WANT WHAT
	python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) < 0.051 else 1)" \
		"${1:-nan}" "$2" || bad "$3: score ${1:-none}, want $2"
}
# the seconds from the exercise's begin to engine E's success: the t of
# the first status (the begin), of the status before E's press, E's t_end_s
secs() {
	python3 - "$1" <<'PY'
import re, sys
out = open(sys.argv[1]).read()
ts = [float(x) for x in re.findall(r'^t = ([0-9.]+) s$', out, re.M)]
te = float(re.search(r'^t_end_s +([0-9.]+) s$', out, re.M).group(1))
print(ts[1] - ts[0] + te)
PY
}

# ---- the stuck valve: the good path waits for R2, then starts G3
printf '%s\n' "exercise $A" "exercise results off" status air "run 30 s" air status \
	"start G3" run "engine G3" report "exercise end" >a-good.air
"$airstart" -q -f a-good.air >a-good 2>&1 || bad "stuck valve, good path: $(cat a-good)"
grep -q '^receiver R1 .* isolated$' a-good || bad "air does not show R1 isolated"
grep -q '^outcome  *success$' a-good || bad "G3 did not run: $(grep '^outcome\|^reason' a-good)"
s=$(secs a-good)
near "$(score a-good)" "$(python3 -c "print(100 - 0.2 * $s)")" "stuck valve, good path ($s s short of 3)"
grep -q '; passed (pass mark 70 points)$' a-good || bad "good path not passed: $(grep '^score' a-good)"
# bad: G3 pressed at once on R2 drawn down: it stalls
# (too few run all the while: from the begin to the `t =' after it)
printf '%s\n' "exercise $A" "exercise results off" status "start G3" run status "engine G3" report \
	"exercise end" >a-bad.air
"$airstart" -q -f a-bad.air >a-bad 2>&1 || bad "stuck valve, bad path: $(cat a-bad)"
grep -q '^outcome  *failure$' a-bad || bad "G3 at once did not fail: $(grep '^outcome\|^reason' a-bad)"
s=$(grep '^t = ' a-bad | awk '{ t[NR] = $3 } END { print t[2] - t[1] }')
near "$(score a-bad)" "$(python3 -c "print(100 - 15 - 40 - 0.2 * $s)")" "stuck valve, G3 at once"
grep -q '; not passed (pass mark 70 points)$' a-bad || bad "bad path passed: $(grep '^score' a-bad)"
# bad: a second blackout
"$airstart" -q -k -c "exercise $A; exercise results off; blackout; exercise end" >a-bb 2>&1
sc=$(score a-bb)
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 50 else 1)" "${sc:-100}" || bad "stuck valve, second blackout: $sc"

# a snapshot file in the middle carries the exercise's view of the plant:
# restored, the same command scores the same
"$airstart" -q -c "exercise $A; exercise results off; run 30 s; snapshot a; snapshot save a $tmp/x.snap" \
	>/dev/null 2>&1 || bad "snapshot save in the exercise"
"$airstart" -q -c "snapshot load $tmp/x.snap z; restore z; start G3; run; exercise end" >a-snap 2>&1 ||
	bad "restored: $(cat a-snap)"
"$airstart" -q -c "exercise $A; exercise results off; run 30 s; start G3; run; exercise end" >a-nosnap 2>&1
[ -n "$(score a-snap)" ] && [ "$(score a-snap)" = "$(score a-nosnap)" ] ||
	bad "restored from a file: score $(score a-snap), in one session $(score a-nosnap)"

# ---- the failed set: the good path takes G3 at once
printf '%s\n' "exercise $B" "exercise results off" status air status "start G3" run \
	"engine G3" report "exercise end" >b-good.air
"$airstart" -q -f b-good.air >b-good 2>&1 || bad "failed set, good path: $(cat b-good)"
grep -q '^G2  *genset  *FAILED ' b-good || bad "G2 did not fail in the blackout: $(grep '^G2 ' b-good)"
grep -q '^outcome  *success$' b-good || bad "G3 did not run: $(grep '^outcome\|^reason' b-good)"
s=$(secs b-good)
near "$(score b-good)" "$(python3 -c "print(100 - 0.2 * $s)")" "failed set, good path ($s s short of 2)"
# bad: G2 pressed again first (refused: 10 points), then G3
printf '%s\n' "exercise $B" "exercise results off" status "start G2" status "start G3" run \
	"engine G3" report "exercise end" >b-retry.air
"$airstart" -q -k -f b-retry.air >b-retry 2>&1
grep -q 'start refused: G2: ' b-retry || bad "G2's retry not refused: $(cat b-retry)"
grep -q '^  starts refused by an interlock: 1 x 10 points = 10.0 points' b-retry ||
	bad "the refusal not scored: $(grep refused b-retry)"
s=$(secs b-retry)
near "$(score b-retry)" "$(python3 -c "print(100 - 10 - 0.2 * $s)")" "failed set, G2 again"
# bad: the blackout again: G1 tripped, G2 fails twice more, G3 on what is left
"$airstart" -q -k -c "exercise $B; exercise results off; blackout; start G3; run; exercise end" >b-bb 2>&1
grep -q '^  running >= 2 engines at the end: 1 x 40 points' b-bb || bad "second blackout: $(grep '^  running' b-bb)"
grep -q '^  starts that failed: [2-9] x 15 points' b-bb || bad "second blackout: $(grep 'failed' b-bb)"
grep -q '; not passed (pass mark 70 points)$' b-bb || bad "second blackout passed: $(grep '^score' b-bb)"
exit $fail
