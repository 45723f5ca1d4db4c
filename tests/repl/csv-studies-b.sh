#!/bin/sh
# csv-studies-b.sh - every CSV `sweep' writes is one tidy table that
# Python's csv module and pandas read (csv_check.py): a grid, a grid over
# a word (modes), a random Monte Carlo, an ensemble sweep (its members'
# factors as NAME_factor columns), the shards and their merge (byte for
# byte the unsharded CSV), --summary FILE; `--csv - >FILE' is a table too
# (the summary goes to standard error).  Rows stream: a sweep far too long
# to finish in the time given shows its first row at once through a pipe.
# The answers: the success rate's Wilson bounds against Python's own.
top=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-csvb.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
fail=0
bad() { echo "$*"; fail=1; }
check() { python3 "$top/tests/repl/csv_check.py" "$@" >/dev/null 2>"$tmp/why" ||
	bad "$1: $(cat "$tmp/why")"; }
run() { "$airstart" -q -c "$1" >"$tmp/out" 2>"$tmp/err" ||
	bad "'$1' failed: $(tail -n 2 "$tmp/err")"; }
M=air_used_kg,t_fuel_on_s,gas_peak_lel_pct,revs_to_fuel_on_rev,bottle_end_bar

run 'sweep tank.pressure=15..30/4 --csv grid.csv'
check grid.csv --rows 4 --numeric tank.pressure_bar,$M --text outcome,reason
head -n 1 grid.csv | tr ',' '\n' | grep -qx 'gas_peak_lel' &&
	bad "a metric column without its unit: $(head -n 1 grid.csv)"

# a grid over modes to standard output, redirected: only the table
run 'sweep tank.pressure=12..30/4 control.mode=onoff,pid --csv -'
cp "$tmp/out" modes.csv
check modes.csv --rows 8 --numeric tank.pressure_bar,$M --text control.mode,outcome
grep -q '^success rate' "$tmp/err" || bad "no summary beside --csv -: $(cat "$tmp/err")"

run 'sweep engine.crank_angle=uniform(0,720) tank.pressure=normal(25,1) --starts 40 --seed 3 --csv mc.csv --summary mc-sum.csv'
check mc.csv --rows 40 --numeric engine.crank_angle_deg,tank.pressure_bar,$M
check mc-sum.csv --rows 1 --numeric runs,starts,successes,success_rate_pct,success_rate_lo_pct,success_rate_hi_pct,air_used_kg_p50,air_used_kg_p50_lo,air_used_kg_p50_hi

run 'sweep tank.pressure=15..30/4 control.mode=onoff,pid --summary grid-sum.csv'
check grid-sum.csv --rows 8 --numeric point,success_rate_pct,success_rate_hi_pct,air_used_kg_p50 --text label

run 'sweep tank.pressure=20,25 --ensemble 3 --csv ens.csv'
check ens.csv --rows 6 --numeric member,starter.flow_scale_factor,engine.inertia_factor,tank.pressure_bar,$M
head -n 1 ens.csv | tr ',' '\n' | grep -qx 'starter.flow_scale' &&
	bad "a factor under the parameter's own name: $(head -n 1 ens.csv)"
run 'sweep tank.pressure=20 --campaign --max 2 --ensemble 2 --csv ens-c.csv'
check ens-c.csv --rows 2 --numeric member,friction.static_factor,starts_ok,air_used_kg

# shards and their merge: every part a table, the merge the whole's bytes
s='sweep tank.pressure=18..30/3 engine.crank_angle=uniform(0,720) --starts 3 --seed 5'
run "$s --csv whole.csv"
run "$s --shard 1/2 --csv part-1.csv"
run "$s --shard 2/2 --csv part-2.csv"
run "sweep --merge part-1.csv part-2.csv --csv merged.csv --summary merged-sum.csv"
check part-1.csv --rows 5 --numeric tank.pressure_bar,$M
check part-2.csv --rows 4 --numeric tank.pressure_bar,$M
check merged.csv --rows 9 --numeric tank.pressure_bar,$M
check merged-sum.csv --rows 3 --numeric success_rate_pct
cmp -s whole.csv merged.csv || bad "the merged CSV is not the unsharded one"
# streamed rows (any thread count) are the rows written to a file
"$airstart" -q -c "$s --threads 3 --csv -" >streamed.csv 2>/dev/null
cmp -s whole.csv streamed.csv || bad "the streamed rows differ from the file's"

# streaming: 200000 runs would take minutes; the first row comes at once
timeout 60 sh -c "\"$airstart\" -q -c 'sweep engine.crank_angle=uniform(0,720) --starts 200000 --threads 2 --csv -' 2>head.err | head -n 2 >head.csv"
[ "$(wc -l <head.csv)" -eq 2 ] && tail -n 1 head.csv | grep -q ',success,\|,failure,' ||
	bad "no streamed row through a pipe: $(cat head.csv head.err | head -c 300)"
[ -s head.err ] && bad "error text when the reader left: $(head -c 300 head.err)"

# the answers: Wilson's bounds as Python computes them, a median's
# interval around it
run 'sweep tank.pressure=12..30/7 control.mode=onoff,pid; answers sweep'
python3 - "$tmp/out" <<'PY' || fail=1
import math, sys
a = {}
for line in open(sys.argv[1]):
    w = line.split()
    if len(w) >= 2 and w[0].startswith("sweep."):
        try: a[w[0]] = float(w[1])
        except ValueError: a[w[0]] = None
k, n, z = a["sweep.successes"], a["sweep.starts"], 1.959963984540054
p = k / n
mid = (p + z * z / (2 * n)) / (1 + z * z / n)
half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
for name, want in (("sweep.success_rate", 100 * p),
                   ("sweep.success_rate_lo", 100 * (mid - half)),
                   ("sweep.success_rate_hi", 100 * (mid + half))):
    if abs(a[name] - want) > 1e-3:
        print(f"{name} {a[name]} against {want:.6g}"); sys.exit(1)
lo, q, hi = (a["sweep.air_used_kg.p50" + t] for t in ("_lo", "", "_hi"))
if not lo <= q <= hi:
    print(f"air_used_kg median {q} outside its interval {lo} .. {hi}"); sys.exit(1)
for g in range(1, 15):
    if f"sweep.point{g}.success_rate_lo" not in a:
        print(f"no answers of point {g}"); sys.exit(1)
PY
"$airstart" -q -c 'sweep tank.pressure=12..30/7 control.mode=onoff,pid; expect sweep.success_rate_lo > 50 %; expect sweep.ensemble.success_rate.p05 > 1 %' >/dev/null 2>"$tmp/err"
grep -q "has no answer .ensemble.success_rate.p05" "$tmp/err" ||
	bad "an ensemble answer after a plain sweep: $(cat "$tmp/err")"
run 'sweep tank.pressure=20,25 --ensemble 3; expect sweep.members == 3; expect sweep.ensemble.success_rate.p50 > 90 %'
exit $fail
