#!/bin/sh
# plant.sh - the plant from the REPL: `plant FILE' loads a shipped plant,
# `status' prints a line per engine beginning with its name (and today's
# line without a plant), `start all' / `start NAME' press and `run' carries
# the engines on one clock, `engine NAME' chooses one, `air' shows receivers and compressors,
# errors name what is allowed, and a snapshot file carries the plant.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-plant.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini
F=$top/scenarios/plants/ferry.ini

"$airstart" -q -c "plant $G; status" </dev/null >"$tmp/st" 2>&1 || bad "plant; status: $(cat "$tmp/st")"
for e in G1 G2 G3 G4; do
	grep -q "^$e  *genset  *READY  *0.0 rpm  starter  *0.00 bar" "$tmp/st" || bad "no status line for $e: $(cat "$tmp/st")"
done
"$airstart" -q -c "status" </dev/null >"$tmp/one" 2>&1
grep -q "^G1 " "$tmp/one" && bad "status without a plant speaks of engines: $(cat "$tmp/one")"

"$airstart" -c "plant $G; start all; run; status; air" </dev/null >"$tmp/all" 2>&1 || bad "start all: $(cat "$tmp/all")"
[ "$(grep -c '^G[1-4]  *success at' "$tmp/all")" -eq 4 ] || bad "start all: not four successes: $(cat "$tmp/all")"
[ "$(grep -c '^G[1-4]  *genset  *RUNNING' "$tmp/all")" -eq 4 ] || bad "status after start all: $(cat "$tmp/all")"
grep -q '^receiver R1 .* bar' "$tmp/all" || bad "air shows no receiver: $(cat "$tmp/all")"
grep -q '^compressor C1 .*m3/h.*running' "$tmp/all" || bad "air shows no running compressor: $(cat "$tmp/all")"

# start presses and returns at once, a line per press, the plant's clock
# still; run carries the starts: the events with the engines' names in
# time order, then, once every start has ended, the outcome lines and the
# receivers after; run 2 s stops before the outcome, a bare run goes to
# it, and a run with nothing under way is refused
"$airstart" -c "plant $G; start all; status; run 2 s; status; run; run" </dev/null >"$tmp/live" 2>&1 && bad "run with nothing under way passed"
sed -n '1,/^t = /p' "$tmp/live" >"$tmp/live1"
[ "$(grep -c '^G[1-4]  *start button pressed at t = 0.000 s$' "$tmp/live1")" -eq 4 ] || bad "start all: not four presses: $(cat "$tmp/live1")"
grep -q 'success\|failure\|running on its own' "$tmp/live1" && bad "start all ran to the outcome: $(cat "$tmp/live1")"
[ "$(grep -c '^G[1-4]  *genset  *CRANKING' "$tmp/live1")" -eq 4 ] || bad "status after start all: $(cat "$tmp/live1")"
grep -q '^t = 0.000 s$' "$tmp/live1" || bad "start moved the plant's clock: $(cat "$tmp/live1")"
sed -n '/^t = 0.000 s$/,/^t = 2.000 s$/p' "$tmp/live" >"$tmp/live2"
grep -qE '^ +0\.262 s  G1    breakaway ' "$tmp/live2" || bad "run 2 s: no G1 event by name: $(cat "$tmp/live2")"
grep -q 'success at\|engines pressed running' "$tmp/live2" && bad "the outcome before the starts ended: $(cat "$tmp/live2")"
sed -n '/^t = 2.000 s$/,$p' "$tmp/live" >"$tmp/live3"
for e in G1 G2 G3 G4; do
	grep -qE "^ +6\.[0-9]+ s  $e    success  " "$tmp/live3" || bad "run: no success event of $e: $(cat "$tmp/live3")"
done
awk '/^ +[0-9.]+ s  G/ { if ($1 < last) bad = 1; last = $1 } END { exit bad }' "$tmp/live" || bad "events not in time order: $(cat "$tmp/live")"
last_ev=$(grep -nE '^ +[0-9.]+ s  G' "$tmp/live3" | tail -n 1 | cut -d: -f1)
first_out=$(grep -n '^G[1-4]  *success at 6.425 s' "$tmp/live3" | head -n 1 | cut -d: -f1)
[ -n "$first_out" ] && [ "$first_out" -gt "${last_ev:-999}" ] || bad "the outcome not after the events: $(cat "$tmp/live3")"
[ "$(grep -c '^G[1-4]  *success at 6.425 s' "$tmp/live3")" -eq 4 ] || bad "run: not four outcome lines: $(cat "$tmp/live3")"
grep -q '^4 of 4 engines pressed running at t = 6.900 s; receivers R1 2[0-9].[0-9][0-9] bar, R2 2[0-9].[0-9][0-9] bar$' "$tmp/live3" || bad "no receivers after: $(cat "$tmp/live3")"
tail -n 1 "$tmp/live" | grep -q 'run: no start under way; use start first' || bad "a run with nothing under way: $(tail -n 1 "$tmp/live")"
# run until EVENT stops at the first engine's; step turns the chosen one
"$airstart" -q -c "plant $G; engine G2; start; run until fuel-on; status; step 2 rev; status" </dev/null >"$tmp/until" 2>&1 || bad "run until: $(cat "$tmp/until")"
grep -q '^G2  *genset  *FUEL ON ' "$tmp/until" || bad "run until fuel-on: $(cat "$tmp/until")"
t1=$(grep '^t = ' "$tmp/until" | head -1 | awk '{print $3}'); t2=$(grep '^t = ' "$tmp/until" | tail -1 | awk '{print $3}')
python3 -c "import sys; a, b = map(float, sys.argv[1:]); sys.exit(0 if 4.2 < a < 4.4 and 0.5 < b - a < 1.5 else 1)" "$t1" "$t2" || bad "run until fuel-on at $t1 s, step 2 rev to $t2 s"
"$airstart" -q -c "plant $G; start G2; run 1 s; step" </dev/null >"$tmp/st0" 2>&1 && bad "step with the chosen engine at rest passed"
grep -q "step: G1 stands still; step N s advances the plant's clock" "$tmp/st0" || bad "step at rest: $(cat "$tmp/st0")"

"$airstart" -c "plant $F; engine P2; start; run; status" </dev/null >"$tmp/p2" 2>&1 || bad "engine P2; start: $(cat "$tmp/p2")"
grep -q '^P2  *success' "$tmp/p2" || bad "start of the chosen engine: $(cat "$tmp/p2")"
grep -q '^P2  *prop-clutched  *RUNNING.*\*$' "$tmp/p2" || bad "the chosen engine not marked: $(cat "$tmp/p2")"
grep -q '^G1  *genset  *READY' "$tmp/p2" || bad "another engine started: $(cat "$tmp/p2")"

"$airstart" -q -c "plant $G; start G9" </dev/null >"$tmp/e1" 2>&1 && bad "start G9 passed"
grep -q "no engine 'G9' in plant gensets-4; its engines: G1, G2, G3, G4" "$tmp/e1" || bad "start G9: $(cat "$tmp/e1")"
"$airstart" -q -c "start G1" </dev/null >"$tmp/e2" 2>&1 && bad "start G1 without a plant passed"
grep -q "no plant loaded" "$tmp/e2" || bad "start G1 without a plant: $(cat "$tmp/e2")"
printf '[receiver R1]\nvolum = 2 m3\n' >"$tmp/bad.ini"
"$airstart" -q -c "plant $tmp/bad.ini" </dev/null >"$tmp/e3" 2>&1 && bad "a bad plant loaded"
grep -q "bad.ini:2: unknown key 'volum' in \[receiver R1\]; did you mean 'volume'?" "$tmp/e3" || bad "bad plant: $(cat "$tmp/e3")"

# run TIME: the plant's clock goes on, the compressors charge (2 x 60 m3/h
# of free air at 1.2 kg/m3 for 60 s: 2.4 kg into the two receivers)
"$airstart" -q -c "plant $G; start all; run; status; air; run 60 s; air; status; run 2 furlongs" </dev/null >"$tmp/run" 2>&1 && bad "run 2 furlongs with a plant passed"
before=$(grep '^receiver' "$tmp/run" | head -2 | awk '{s += $9} END {print s}')
after=$(grep '^receiver' "$tmp/run" | tail -2 | awk '{s += $9} END {print s}')
python3 -c "import sys; d=float(sys.argv[2])-float(sys.argv[1]); sys.exit(0 if abs(d-2.4)<0.02 else 1)" "$before" "$after" || bad "60 s of two compressors added $before -> $after kg, not 2.4 kg"
t1=$(grep '^t = ' "$tmp/run" | head -1 | awk '{print $3}'); t2=$(grep '^t = ' "$tmp/run" | tail -1 | awk '{print $3}')
python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[2]) - float(sys.argv[1]) - 60) < 1e-6 else 1)" "$t1" "$t2" || bad "the plant's clock: $t1 s, then $t2 s after run 60 s"
grep -q 'with a plant, run takes a time' "$tmp/run" || bad "run 2 furlongs: $(tail -n 1 "$tmp/run")"

# a plant of one engine is the single start: the same report, byte for byte
cat >"$tmp/one.ini" <<EOT
[receiver R1]
volume = 0.5 m3
pressure = 24.9 bar
temperature = 318 K
[engine G1]
scenario = $top/scenarios/c26-33l9.ini
role = genset
draws = R1
EOT
"$airstart" -q -c "start; run; report" </dev/null >"$tmp/r1" 2>&1 || bad "the single start: $(cat "$tmp/r1")"
"$airstart" -q -c "plant $tmp/one.ini; start; run; report" </dev/null >"$tmp/r2" 2>&1 || bad "the plant of one: $(cat "$tmp/r2")"
cmp -s "$tmp/r1" "$tmp/r2" || bad "a plant of one engine reports otherwise: $(diff "$tmp/r1" "$tmp/r2" | head -5)"
grep -q '^outcome  *success' "$tmp/r2" || bad "no report of the plant's start: $(cat "$tmp/r2")"
# report and expect address the chosen engine
"$airstart" -q -c "plant $F; engine G2; start; run; expect outcome == success; report" </dev/null >"$tmp/x" 2>&1 || bad "expect on the chosen engine: $(cat "$tmp/x")"
"$airstart" -q -c "plant $F; engine G2; start; run; engine P1; expect outcome == success" </dev/null >"$tmp/y" 2>&1 && bad "expect on an engine not started passed"

# a snapshot file carries the plant and the engine chosen
"$airstart" -q -c "plant $G; engine G3; snapshot a; snapshot save a $tmp/p.snap" </dev/null >"$tmp/s0" 2>&1 || bad "snapshot save: $(cat "$tmp/s0")"
"$airstart" -q -c "snapshot load $tmp/p.snap z; restore z; status; engine" </dev/null >"$tmp/s1" 2>&1 || bad "snapshot load: $(cat "$tmp/s1")"
grep -q '^G3  *genset .*\*$' "$tmp/s1" || bad "restored plant lost the engine chosen: $(cat "$tmp/s1")"
grep -q '^engine G3$' "$tmp/s1" || bad "engine after restore: $(cat "$tmp/s1")"
# and the running plant: restored from the file it goes on as it was
"$airstart" -q -c "plant $G; start G1; run; snapshot a; snapshot save a $tmp/q.snap; start G2; run; status; air" </dev/null >"$tmp/q0" 2>&1 || bad "the session: $(cat "$tmp/q0")"
"$airstart" -q -c "snapshot load $tmp/q.snap z; restore z; start G2; run; status; air" </dev/null >"$tmp/q1" 2>&1 || bad "from the file: $(cat "$tmp/q1")"
cmp -s "$tmp/q0" "$tmp/q1" || bad "the plant restored from a file goes on otherwise: $(diff "$tmp/q0" "$tmp/q1" | head -6)"
grep -q '^G1  *genset  *RUNNING' "$tmp/q1" || bad "the restored plant lost G1's start: $(cat "$tmp/q1")"
# a snapshot file taken while a blackout is under way carries it: restored,
# run brings the same events and outcome
"$airstart" -c "plant $G; inject misfire all engine G2; blackout --live; run 2 s; snapshot a; snapshot save a $tmp/b.snap; run; status" </dev/null >"$tmp/b0" 2>&1 || bad "the blackout's session: $(cat "$tmp/b0")"
"$airstart" -c "snapshot load $tmp/b.snap z; restore z; run; status" </dev/null >"$tmp/b1" 2>&1 || bad "the blackout from the file: $(cat "$tmp/b1")"
sed -n '/saved to/,$p' "$tmp/b0" | sed 1d >"$tmp/b0.tail"
sed -n '/^restored snapshot z/,$p' "$tmp/b1" | sed 1d >"$tmp/b1.tail"
grep -q '^3 of 4 standby engines running' "$tmp/b1.tail" && cmp -s "$tmp/b0.tail" "$tmp/b1.tail" ||
	bad "the blackout restored from a file goes on otherwise: $(diff "$tmp/b0.tail" "$tmp/b1.tail" | head -6)"
exit $fail
