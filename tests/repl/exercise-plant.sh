#!/bin/sh
# exercise-plant.sh - an exercise on a plant: `exercise plant FILE' in the
# header (relative to the exercise file's folder) loads it; a limit on
# the engines running is scored by the second on the plant's clock (the
# seconds outside checked against `status' and `report' of the engines:
# the button time of G2 plus its time to run), a requirement on them and
# on the least receiver as the exercise ends (checked against `air');
# the good path scores 100 less the seconds with fewer running, a bad one
# is marked down; a start the plant refuses and a failed start are scored; a header's errors
# at FILE:LINE; `exercise FILE' drops the session's plant (--keep keeps
# it) and the plant's exercise is what `exercise' shows.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-explant.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C
fail=0
bad() { echo "$*"; fail=1; }
mkdir -p ex plants
cp "$top"/scenarios/c26-33l9.ini .
sed 's#^scenario = \.\./c26-33l9\.ini#scenario = ../c26-33l9.ini#' \
	"$top"/scenarios/plants/gensets-4.ini >plants/g4.ini

cat >ex/two.air <<'EOT'
exercise title Two sets on the bus
exercise plant ../plants/g4.ini
exercise limit running >= 2 weight 0.5
exercise require running >= 2 weight 30
exercise require receivers >= 26 bar weight 20
exercise results off
exercise begin
EOT

# ---- the good path: G1, then G2
"$airstart" -q -c "exercise ex/two.air; start G1; run; status; start G2; run; engine G2; report; air; score" >good 2>&1 ||
	bad "good path: $(cat good)"
grep -q '^  plant: ex/../plants/g4.ini$' good || bad "briefing: no plant line: $(head -3 good)"
t1=$(grep '^t = ' good | head -1 | awk '{print $3}')
t2=$(grep '^t_end_s ' good | awk '{print $2}')
out=$(sed -n 's/^  running >= 2 engines: \([0-9.]*\) s outside x 0.5 points\/s = .*/\1/p' good)
python3 -c "import sys; a, b, o = map(float, sys.argv[1:]); sys.exit(0 if abs(a + b - o) < 2e-3 else 1)" \
	"$t1" "$t2" "${out:-0}" || bad "running >= 2: $out s outside; G2 pressed at $t1 s ran $t2 s later"
least=$(awk '/^receiver / { if (m == "" || $5 < m) m = $5 } END { print m }' good)
seen=$(sed -n 's/^  receivers >= 26 bar at the end: 0 x 20 points = 0.0 points (last seen \([0-9.]*\) bar)$/\1/p' good)
python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - float(sys.argv[2])) < 0.006 else 1)" \
	"${least:-0}" "${seen:-99}" || bad "receivers: air says $least bar: $(grep '^  receivers' good)"
grep -q '^  running >= 2 engines at the end: 0 x 30 points = 0.0 points (last seen 2 engines)' good ||
	bad "running at the end: $(grep '^  running >= 2 engines at' good)"
grep -q '^  simulated time .*, 2 starts$' good || bad "starts: $(grep simulated good)"

# ---- a bad path: one set only, and all four (the receivers drawn down)
"$airstart" -q -c "exercise ex/two.air; start G1; run 10 s; exercise end" >one 2>&1 || bad "one set: $(cat one)"
grep -q '^  running >= 2 engines at the end: 1 x 30 points = 30.0 points (last seen 1 engines)' one ||
	bad "one set: $(grep '^  running' one)"
sc=$(sed -n 's/^score: \([0-9.]*\) points.*/\1/p' one)
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 70 else 1)" "${sc:-100}" || bad "one set scores $sc"
"$airstart" -q -c "exercise ex/two.air; start all; run; exercise end" >all 2>&1 || bad "all four: $(cat all)"
grep -q '^  receivers >= 26 bar at the end: 1 x 20 points = 20.0 points' all ||
	bad "all four: $(grep '^  receivers' all)"
sa=$(sed -n 's/^score: \([0-9.]*\) points.*/\1/p' all)
sg=$(sed -n 's/^score: \([0-9.]*\) points.*/\1/p' good)
python3 -c "import sys; g, o = map(float, sys.argv[1:]); sys.exit(0 if abs(g - (100 - 0.5 * o)) < 0.051 and g >= 90 else 1)" \
	"${sg:-0}" "${out:-0}" || bad "good path: $(grep '^score' good), $out s with fewer than 2"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= float(sys.argv[2]) - 10 else 1)" "${sa:-100}" "${sg:-0}" ||
	bad "all four score $sa, the good path $sg"

# ---- a start the plant refuses counts under its interlock; a failed
# start costs its points (a stall from a receiver drawn down: the first
# engine drains 0.5 m3 receivers isolated from the rest)
"$airstart" -q -k -c "exercise ex/two.air; start G1; run; start G1; score" >ref 2>&1
grep -q "start refused: G1: start refused by the turning interlock" ref || bad "no refusal: $(cat ref)"
grep -q '^  starts refused by an interlock: 1 x 10 points = 10.0 points (turning 1)$' ref ||
	bad "refusal not scored: $(grep refused ref)"
sed -e 's/^volume = 2 m3/volume = 0.25 m3/' -e 's/^pressure = 30 bar/pressure = 16 bar/' plants/g4.ini >plants/small.ini
printf 'exercise title x
exercise plant ../plants/small.ini
exercise penalty failed 15
exercise results off
exercise begin
' >ex/f.air
"$airstart" -q -c "exercise ex/f.air; start G1; run; start G2; run; report; engine G2; report; score" >fl 2>&1 || bad "failed start: $(cat fl)"
n=$(grep -c '^outcome  *failure$' fl)
[ "$n" -ge 1 ] || bad "no start failed from 0.25 m3 at 16 bar: $(grep '^outcome' fl)"
grep -q "^  failed starts: 15 points each$" fl || bad "briefing: $(head -8 fl)"
grep -q "^  starts that failed: $n x 15 points = $((n * 15)).0 points$" fl ||
	bad "$n failed, scored: $(grep 'starts that failed' fl)"

# ---- the header's errors at FILE:LINE
printf '[receiver R1]\nvolum = 2 m3\n' >plants/bad.ini
printf 'exercise title x\nexercise plant ../plants/bad.ini\nexercise begin\n' >ex/b1.air
printf 'exercise title x\nexercise limit running >= 2 weight 1\nexercise begin\n' >ex/b2.air
printf 'exercise title x\nexercise plant ../plants/g4.ini\nexercise limit bottle >= 2 bar weight 1\nexercise require running >= 2.5\nexercise plant\nexercise begin\n' >ex/b3.air
printf 'exercise title x\nexercise limit bottle >= 2 bar weight 1\nexercise plant ../plants/g4.ini\nexercise begin\n' >ex/b4.air
for b in b1 b2 b3 b4; do
	"$airstart" -q -k -c "exercise ex/$b.air" >"$b.out" 2>&1 && bad "$b: exit 0"
done
grep -q "^ex/b1.air:2: exercise plant: ex/../plants/bad.ini:2: unknown key 'volum' in \[receiver R1\]; did you mean 'volume'?$" b1.out ||
	bad "b1: $(cat b1.out)"
grep -q "^ex/b2.air:2: exercise limit: running is a plant's figure; 'exercise plant FILE' first$" b2.out ||
	bad "b2: $(cat b2.out)"
grep -q "^ex/b3.air:3: exercise limit: bottle is the single engine's; with a plant use running or receivers$" b3.out ||
	bad "b3 line 3: $(cat b3.out)"
grep -q "^ex/b3.air:4: exercise: running '2.5': expected a number of engines" b3.out || bad "b3 line 4: $(cat b3.out)"
grep -q "^ex/b3.air:5: usage: exercise plant FILE$" b3.out || bad "b3 line 5: $(cat b3.out)"
grep -q "^ex/b4.air:3: exercise plant: the header has a limit on the single engine's bottle" b4.out ||
	bad "b4: $(cat b4.out)"

# ---- exercise FILE drops the session's plant; --keep keeps it
"$airstart" -q -c "plant plants/g4.ini; exercise $top/scenarios/exercises/normal-start.air; status" >drop 2>&1 ||
	bad "drop: $(cat drop)"
grep -q '^exercise: dropped plant gensets-4$' drop || bad "drop not said: $(cat drop)"
grep -q '^G1 ' drop && bad "the plant stayed: $(cat drop)"
# kept, a single engine's limit is refused as such
"$airstart" -q -k -c "plant plants/g4.ini; exercise $top/scenarios/exercises/normal-start.air --keep; status" >keep 2>&1
grep -q '^exercise: kept plant gensets-4$' keep || bad "keep not said: $(cat keep)"
grep -q "normal-start.air:[0-9]*: exercise limit: bottle is the single engine's" keep || bad "--keep: $(cat keep)"
grep -q '^G1 ' keep || bad "--keep lost the plant: $(cat keep)"
exit $fail
