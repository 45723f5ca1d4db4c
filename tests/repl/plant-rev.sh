#!/bin/sh
# plant-rev.sh - on a plant, `run N rev', `step' and `run until EVENT'
# stop where the chosen engine meets the condition, not at the plant's
# next 50 ms synchronisation: `run 3 rev' says 3.000 rev and the plant's
# clock where it stopped (status says the same time, every engine
# there); three runs of one revolution end where one of three does; `run
# until fuel-on' stops at the fuel-on event's own time; and `run N rev'
# with N the revolutions the fuel-on event reports (the engine's own
# count) stops at that event's time; an engine left at rest for a minute
# ends such a run.  Needs no terminal.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-plant-rev.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "$*"; fail=1; }
G=$top/scenarios/plants/gensets-4.ini
near() { python3 -c "import sys; a, b, e = map(float, sys.argv[1:]); sys.exit(0 if abs(a - b) <= e else 1)" "$1" "$2" "$3"; }
line_t() { sed -n 's/^G1: .* (plant t = \([0-9.]*\) s)$/\1/p' "$1" | tail -n 1; }
status_t() { sed -n 's/^t = \([0-9.]*\) s$/\1/p' "$1" | tail -n 1; }

# run 3 rev with G2 turning too: G1's 3 revolutions, one clock
"$airstart" -c "plant $G; start G1; run 0.37 s; start G2; run 3 rev; status" \
	</dev/null >"$tmp/r3" 2>&1 || bad "run 3 rev: $(cat "$tmp/r3")"
n=$(sed -n 's/^G1: \([0-9.]*\) rev in .*/\1/p' "$tmp/r3")
[ -n "$n" ] && near "$n" 3 0.01 || bad "run 3 rev turned G1 ${n:-?} rev: $(tail -n 6 "$tmp/r3")"
t3=$(line_t "$tmp/r3")
[ -n "$t3" ] && [ "$t3" = "$(status_t "$tmp/r3")" ] || bad "run 3 rev stopped at ${t3:-?} s, status says $(status_t "$tmp/r3") s"
grep -qE '^G2  *genset  *PURGING  *1[0-9][0-9]\.[0-9] rpm' "$tmp/r3" || bad "G2 not brought along: $(tail -n 5 "$tmp/r3")"

# three runs of one revolution (step, run 1 rev) end where one run of 3
# does (each rounded up to the next synchronisation before: 2.570 s
# against 2.520 s)
"$airstart" -c "plant $G; start G1; run 0.37 s; start G2; step; run 1 rev; step 1; status" \
	</dev/null >"$tmp/r111" 2>&1 || bad "step, run 1 rev, step 1: $(cat "$tmp/r111")"
[ "$(grep -c '^G1: 1.000 rev in ' "$tmp/r111")" -eq 3 ] || bad "three single revolutions: $(grep '^G1: ' "$tmp/r111")"
t111=$(status_t "$tmp/r111")
near "${t111:-0}" "${t3:-9}" 0.0015 || bad "three of one revolution end at ${t111:-?} s, one of three at ${t3:-?} s"

# run until fuel-on stops at the event's time (4.300 s before)
"$airstart" -c "plant $G; start G1; run until fuel-on; status" </dev/null >"$tmp/fo" 2>&1 ||
	bad "run until fuel-on: $(cat "$tmp/fo")"
tev=$(sed -n 's/^ *\([0-9.]*\) s  G1    fuel-on  .*/\1/p' "$tmp/fo")
revs=$(sed -n 's/^ *[0-9.]* s  G1    fuel-on  .* after \([0-9.]*\) rev .*/\1/p' "$tmp/fo")
[ -n "$tev" ] && [ "$tev" = "$(status_t "$tmp/fo")" ] || bad "run until fuel-on: event at ${tev:-?} s, stopped at $(status_t "$tmp/fo") s"
grep -qE '^G1  *genset  *FUEL ON ' "$tmp/fo" || bad "G1 not at fuel-on: $(tail -n 5 "$tmp/fo")"

# the fuel-on event's own revolution count, run from the button, stops
# at that event's time (its two decimals: within 3 ms at 2.4 rev/s)
"$airstart" -c "plant $G; start G1; run ${revs:-7.15} rev; status" </dev/null >"$tmp/rv" 2>&1 ||
	bad "run ${revs:-?} rev: $(cat "$tmp/rv")"
near "$(status_t "$tmp/rv")" "${tev:-0}" 0.003 || bad "run $revs rev stopped at $(status_t "$tmp/rv") s, fuel-on after $revs rev came at $tev s"

# an engine that nothing turns is refused, and the clock stays
"$airstart" -q -c "plant $G; start G2; run 1 s; step 2 rev" </dev/null >"$tmp/st" 2>&1 && bad "step of an engine at rest passed"
grep -q "step: G1 stands still; step N s advances the plant's clock" "$tmp/st" || bad "step at rest: $(cat "$tmp/st")"
# an engine that nothing turns after its press (no air: both receivers
# isolated) ends the run once it has stood a minute, and says so
"$airstart" -c "plant $G; inject receiver R1 isolated; inject receiver R2 isolated; start G1; run 3 rev" \
	</dev/null >"$tmp/still" 2>&1 || bad "run 3 rev without air: $(cat "$tmp/still")"
grep -q '^G1: 0.000 rev in [0-9.]* s, then at rest for a minute (plant t = ' "$tmp/still" ||
	bad "run 3 rev without air: $(tail -n 3 "$tmp/still")"
exit $fail
