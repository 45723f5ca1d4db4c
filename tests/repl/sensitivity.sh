#!/bin/sh
# sensitivity.sh - issue 20's sensitivity as a user runs it: --csv and
# --summary are tidy tables (csv_check.py), the answers are named for
# expect, an end that prints as the base draws no sign, the inertia's jump
# is said in words, and --sobol N gives the same indices on 1 and 2
# threads, in [0, 1] within their intervals, the flow first at two N.
top=$(cd "$(dirname "$0")/../.." && pwd)
A=${airstart:-$top/build/airstart}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-sens.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
fail=0
bad() { echo "sensitivity.sh: $*"; fail=1; }
check() { python3 "$top/tests/repl/csv_check.py" "$@"; }

"$A" -q -c "sensitivity air_used_kg --csv $tmp/p.csv --summary $tmp/s.csv" \
	>"$tmp/out" 2>&1 || bad "--csv --summary: $(tail -n 1 "$tmp/out")"
# ten parameters, eight starts each besides the base, and the base's row
check "$tmp/p.csv" --rows 90 --numeric rank,point,offset_pct,param_factor,param_value,air_used_kg,change_kg \
	--text param >/dev/null || bad "the points' CSV is not tidy"
check "$tmp/s.csv" --rows 10 --numeric rank,param_base,air_used_kg_low,air_used_kg_high,swing_kg,smooth,dir_low \
	--text param,note >/dev/null || bad "the summary CSV is not tidy"
grep -q '^1,starter.flow_scale,' "$tmp/s.csv" || bad "the flow is not ranked first: $(sed -n 2p "$tmp/s.csv")"
grep -q '^[0-9]*,engine.inertia,kgm2,390,351,429,.*,0,[01],[1-3],' "$tmp/s.csv" ||
	bad "the inertia's row is not smooth 0 with its jumps: $(grep inertia "$tmp/s.csv")"
grep -q 'engine.inertia: air_used_kg jumps by -0.05969 kg between 363.19 and 363.8 kgm2' "$tmp/out" ||
	bad "the inertia's jump is not said: $(grep inertia "$tmp/out")"
grep -q 'not smooth over the range' "$tmp/out" || bad "no word of the shape"
# --csv - is the table alone on standard output (the text on stderr)
"$A" -q -c "sensitivity air_used_kg pipe.diameter --csv -" >"$tmp/o.csv" 2>"$tmp/e" ||
	bad "--csv -: $(cat "$tmp/e")"
check "$tmp/o.csv" --rows 9 >/dev/null || bad "--csv - is not one table: $(head -3 "$tmp/o.csv")"
grep -q 'sensitivity of air_used_kg' "$tmp/e" || bad "--csv - lost the text"

# the answers, by the names the man page lists
"$A" -q -c 'sensitivity air_used_kg' \
	-c 'expect sensitivity.starter.flow_scale.rank == 1' \
	-c 'expect sensitivity.starter.flow_scale.swing_kg > 0.25 kg' \
	-c 'expect sensitivity.engine.inertia.smooth == 0' \
	-c 'expect sensitivity.pipe.diameter.smooth == 1' \
	-c 'expect sensitivity.base_kg > 4.1 kg' \
	-c 'expect sensitivity.not_smooth >= 1' >"$tmp/x" 2>&1 ||
	bad "expect on sensitivity's answers: $(tail -n 2 "$tmp/x")"

# the longest answer's name fits: the longest parameter, a unit of three
"$A" -q -c 'sensitivity gas_peak_lel sequence.success_fraction' \
	-c 'expect sensitivity.sequence.success_fraction.swing_pct == 0 %' \
	>"$tmp/x" 2>&1 || bad "the longest name: $(tail -n 2 "$tmp/x")"
# starts are a count: names without a unit
"$A" -q -c 'sensitivity starts engine.inertia' \
	-c 'expect sensitivity.engine.inertia.swing == 1' \
	-c 'expect sensitivity.engine.inertia.smooth == 0' >"$tmp/x" 2>&1 ||
	bad "starts' answers: $(tail -n 2 "$tmp/x")"
grep -q 'starts jumps by +1 start between' "$tmp/x" || bad "starts' jump: $(grep jumps "$tmp/x")"

# the Stribeck speed -0.5 %: 4.11548 kg as the base prints: no '-' drawn
"$A" -q -c 'sensitivity air_used_kg friction.stribeck --by 0.5%' >"$tmp/b" 2>&1
row=$(grep '^friction.stribeck' "$tmp/b")
case $row in
*'rad/s       4.11548 kg '*) ;;
*) bad "the row's -0.5 % end no longer prints as the base: $row" ;;
esac
case $row in *-*'|'*) bad "a '-' for no printed change: $row" ;; esac

# Sobol: identical on 1 and 2 threads; the indices in [0, 1] within their
# intervals; the flow ranked first at N 64 and N 128
for t in 1 2; do
	"$A" -q -c "sensitivity air_used_kg --sobol 64 --threads $t --summary $tmp/sob$t.csv" \
		>"$tmp/so$t" 2>&1 || bad "--sobol 64 --threads $t: $(tail -n 1 "$tmp/so$t")"
done
cmp -s "$tmp/sob1.csv" "$tmp/sob2.csv" || bad "--sobol differs on 1 and 2 threads"
"$A" -q -c "sensitivity air_used_kg --sobol 128 --summary $tmp/sob.csv" \
	-c 'expect sensitivity.starter.flow_scale.ST_rank == 1' \
	-c 'expect sensitivity.starter.flow_scale.ST_lo > 0.5' \
	-c 'expect sensitivity.sobol_rows == 128' >"$tmp/so" 2>&1 ||
	bad "--sobol 128: $(tail -n 2 "$tmp/so")"
grep -q 'not in the indices (no bound the ensemble states): pipe.length, valve.delay, tank.temperature' "$tmp/so" ||
	bad "the parameters without a bound are not named"
python3 - "$tmp/sob1.csv" "$tmp/sob.csv" <<'PY' || fail=1
import csv, sys
first = []
for path in sys.argv[1:]:
    rows = [r for r in csv.DictReader(open(path)) if r["S1"] != ""]
    if len(rows) != 8:
        print(f"sensitivity.sh: {path}: {len(rows)} rows with indices, not 8"); sys.exit(1)
    for r in rows:
        for k in ("S1", "ST"):
            v, lo, hi = float(r[k]), float(r[k + "_lo"]), float(r[k + "_hi"])
            if not (lo <= v <= hi and lo <= 1 and hi >= 0):
                print(f"sensitivity.sh: {r['param']} {k} {v} [{lo}, {hi}] not in [0, 1] within its interval"); sys.exit(1)
    first.append(min(rows, key=lambda r: int(r["ST_rank"]))["param"])
if first != ["starter.flow_scale"] * 2:
    print(f"sensitivity.sh: the Sobol ranking moved with N: {first}"); sys.exit(1)
PY
"$A" -q -c 'sensitivity air_used_kg pipe.length --sobol 16' >"$tmp/n" 2>&1 &&
	bad "--sobol on a parameter with no bound ran"
grep -q 'none of pipe.length has a bound' "$tmp/n" || bad "no bound: $(cat "$tmp/n")"
"$A" -q -c 'sensitivity air_used_kg --sobol 4' >"$tmp/n" 2>&1 && bad "--sobol 4 ran"
exit $fail
