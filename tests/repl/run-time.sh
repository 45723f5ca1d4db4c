#!/bin/sh
# A run for a time runs that time, through a start's outcome (the engine
# running on, the exercise's time limit reached), and a start's record is
# taken once its air figures are final, whichever command ends the run:
# `runs' and `report' of one start agree (issue 17).  Needs no terminal.
top=$(cd "$(dirname "$0")/../.." && pwd) || exit 1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-runtime.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }

# 1. `run 900 s' right after `start' ends at 900 s, not at the start's end
"$airstart" -q -c 'start; run 900 s; status' </dev/null >o 2>e ||
	bad "run 900 s failed: $(cat e)"
grep -q '^t 900\.000 s .* RUNNING' o || bad "start; run 900 s: $(cat o)"

# 2. an exercise's time limit is reached by one long run as by two
ex=$top/scenarios/exercises/misfire-runup.air
"$airstart" -q -c "exercise $ex; start; run 900 s; score" </dev/null >a 2>&1
"$airstart" -q -c "exercise $ex; start; run; run 900 s; score" </dev/null >b 2>&1
grep -q 'simulated time 300\.000 s of 300 s' a ||
	bad "start; run 900 s stopped short of the time limit: $(grep 'simulated time' a)"
sa=$(grep '^score:' a); sb=$(grep '^score:' b)
[ -n "$sa" ] && [ "$sa" = "$sb" ] || bad "one run scores '$sa', two runs '$sb'"

# 3. a run that ends between the outcome and the release valve's closing
# (as a dashboard frame may) does not take the record: the next one does,
# with the figures `report' gives
"$airstart" -q -c 'start; run until success; run; runs; report --csv' \
	</dev/null >r 2>e || bad "record session failed: $(cat e)"
python3 - r <<'PY' || fail=1
import csv, re, sys
lines = open(sys.argv[1]).read().splitlines()
row = [l for l in lines if re.match(r'^ +1 ', l)]
hdr = [i for i, l in enumerate(lines) if l.startswith("outcome,")]
if not row or not hdr:
    print("no runs row or report --csv"); sys.exit(1)
rep = dict(zip(next(csv.reader([lines[hdr[0]]])),
               next(csv.reader([lines[hdr[0] + 1]]))))
m = re.search(r'([0-9.]+) bar +([0-9.]+) bar +([0-9.]+) kg', row[0])
want = (float(rep["bottle_end_bar"]), float(rep["air_used_kg"]))
got = (float(m.group(2)), float(m.group(3)))
if abs(got[0] - want[0]) > 0.005 or abs(got[1] - want[1]) > 0.0005:
    print("runs says %.2f bar %.3f kg, report %.4f bar %.4f kg" % (got + want))
    sys.exit(1)
PY

# 4. a start stopped with its valve still closing, and the next start made
# at once, keeps its record: two starts, two records
n=$("$airstart" -q -c 'start; run 10 ms; stop; start; run; runs' </dev/null 2>&1 |
	grep -cE '^ +[0-9]+ ')
[ "$n" = 2 ] || bad "start; stop; start: $n records, want 2"
exit $fail
