#!/bin/sh
# csv-studies-a.sh - size, compare (of modes and of designs) and campaign,
# each also with --ensemble, as an engineer takes them to pandas:
# `--csv FILE' and `--summary FILE' are each one rectangular table
# (csv_check.py: one header, every row as long, unit-suffixed columns
# numeric, pandas reading the same shape where installed), laid out as
# the man page says; `--csv -' puts the table alone on standard output
# (the text on standard error); and what the tables hold is what
# `expect' reads by name, checked against numbers worked out here from
# the rows (nearest-rank quantiles, Wilson's interval) rather than taken
# from airstart.  Needs python3.
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
check=$(cd "$(dirname "$0")" && pwd)/csv_check.py
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-csva.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
cd "$tmp" || exit 1
export LC_ALL=C
fail=0
bad() { echo "$*"; fail=1; }
B='set tank.volume 1.5 m3; set tank.pressure 30 bar'

# run NAME COMMANDS: the session's output in NAME.out, errors in NAME.err
run() {
	"$airstart" -q -c "$2" </dev/null >"$1.out" 2>"$1.err" ||
		bad "$2: exit $?: $(cat "$1.err")"
}
# layout FILE EXPECTED [csv_check options]: the table's shape and kinds
layout() {
	f=$1 want=$2
	shift 2
	python3 "$check" "$f" "$@" >"$f.kinds" 2>"$f.why" ||
		{ bad "$f: not one tidy table: $(cat "$f.why")"; return; }
	printf '%s\n' "$want" | diff - "$f.kinds" >"$f.diff" ||
		bad "$f: layout differs from the man page's (< expected, > got):
$(cat "$f.diff")"
}
# answer OUT NAME: the value `answers' printed for NAME (no unit)
answer() {
	awk -v n="$2" '$1 == n { print $2; exit }' "$1"
}

# ---- size: a row per mode; the answers are the rows' volumes
run size "$B; size 3 onoff pid --csv s.csv; answers size"
layout s.csv "rows 2 cols 10
mode text
starts num
from_bar num
found num
volume_m3 num
fails_at_m3 num
vmax_m3 num
starts_at_vmax empty
campaigns num
sims num" --rows 2
python3 - s.csv size.out <<'PY' || bad "size: the answers are not the CSV's: $(cat size.out)"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ans = dict(l.split()[:2] for l in open(sys.argv[2]) if l.startswith("size."))
assert [r["mode"] for r in rows] == ["onoff", "pid"], rows
for r in rows:
    m = r["mode"]
    assert r["starts"] == "3" and float(r["from_bar"]) == 30.0, r
    assert float(ans[f"size.{m}.volume_m3"]) == float(r["volume_m3"]), (m, ans)
    assert float(r["fails_at_m3"]) < float(r["volume_m3"]), r
    assert int(ans[f"size.{m}.sims"]) == int(r["sims"]), (m, ans)
PY
# the issue's own check, in another unit, and one that must fail
v=$(answer size.out size.onoff.volume_m3)
"$airstart" -q -c "$B; size 3 onoff --csv -; expect size.onoff.volume_m3 < 3 m3; expect size.onoff.volume_m3 <= $v m3; expect size.onoff.volume_m3 > 10 l" </dev/null >s2.csv 2>s2.err ||
	bad "expect size.onoff.volume_m3: $(cat s2.err)"
layout s2.csv "rows 1 cols 10
mode text
starts num
from_bar num
found num
volume_m3 num
fails_at_m3 num
vmax_m3 num
starts_at_vmax empty
campaigns num
sims num" --rows 1
grep -q '^size: least tank.volume' s2.err || bad "size --csv -: the text is not on standard error: $(cat s2.err)"
"$airstart" -q -c "$B; size 3 onoff; expect size.onoff.volume_m3 < 0.01 m3" </dev/null >e.out 2>&1
[ $? -eq 1 ] || bad "expect size.onoff.volume_m3 < 0.01 m3 did not fail with status 1: $(cat e.out)"
"$airstart" -q -c "size 3 --summary x.csv" </dev/null >e.out 2>&1 && bad "size 3 --summary passed"
grep -q -- '--summary goes with --ensemble' e.out || bad "size --summary: $(cat e.out)"

# ---- size --ensemble: a row per mode and member, its factors as
# factors; the summary's quantiles and intervals worked out again here
run es "$B; size 3 onoff --ensemble 12 --csv es.csv --summary ess.csv; answers size"
layout es.csv "rows 12 cols 12
mode text
member num
starter.torque_scale_factor num
starter.flow_scale_factor num
friction.static_factor num
friction.coulomb_factor num
friction.viscous_factor num
friction.stribeck_factor num
engine.inertia_factor num
pipe.diameter_factor num
found num
volume_m3 num" --rows 12
layout ess.csv "rows 1 cols 17
mode text
members num
found num
found_rate num
found_rate_lo num
found_rate_hi num
min_m3 num
p10_m3 num
p10_lo_m3 empty
p10_hi_m3 empty
p50_m3 num
p50_lo_m3 num
p50_hi_m3 num
p90_m3 num
p90_lo_m3 empty
p90_hi_m3 empty
max_m3 num" --rows 1
python3 - es.csv ess.csv es.out <<'PY' || bad "size --ensemble: the summary or the answers are not the rows': $(cat es.out)"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
summ = list(csv.DictReader(open(sys.argv[2])))[0]
ans = dict(l.split()[:2] for l in open(sys.argv[3]) if l.startswith("size."))
v = sorted(float(r["volume_m3"]) for r in rows)
n = len(v)
for f in (k for k in rows[0] if k.endswith("_factor")):
    assert all(0.5 < float(r[f]) < 1.5 for r in rows), f
def rank(p):                    # nearest rank: the ceil(n p)-th value
    return v[max(1, math.ceil(n * p - 1e-9)) - 1]
def close(a, b):
    return abs(float(a) - float(b)) <= 1e-5 * abs(float(b))
for q, p in (("min", 1e-9), ("p10", .1), ("p50", .5), ("p90", .9), ("max", 1)):
    assert close(summ[f"{q}_m3"], rank(p)), (q, summ[f"{q}_m3"], rank(p))
    assert close(ans[f"size.ensemble.onoff.volume_m3.{q}"], rank(p)), q
# the median's 95 % interval: order statistics X(l) .. X(u), each tail
# missing at most 2.5 % under the binomial(n, 1/2) the ranks follow
def cdf(k):
    return sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n
lo = max(l for l in range(1, n + 1) if cdf(l - 1) <= 0.025)
hi = min(u for u in range(1, n + 1) if 1 - cdf(u - 1) <= 0.025)
assert close(summ["p50_lo_m3"], v[lo - 1]) and close(summ["p50_hi_m3"], v[hi - 1]), (lo, hi, summ)
assert close(ans["size.ensemble.onoff.volume_m3.p50_lo"], v[lo - 1])
# Wilson's score interval of the share found
k, z = sum(int(r["found"]) for r in rows), 1.959963984540054
c = (k / n + z * z / (2 * n)) / (1 + z * z / n)
h = z / (1 + z * z / n) * math.sqrt(k / n * (1 - k / n) / n + z * z / (4 * n * n))
assert close(summ["found_rate_lo"], c - h) and close(summ["found_rate_hi"], c + h), summ
assert close(ans["size.ensemble.onoff.found_rate_lo"], c - h)
assert int(ans["size.ensemble.members"]) == n == 12
PY
grep -q '^onoff     found [0-9]* .. 100 %, p10 -, p50 [0-9.]* .. [0-9.]*, p90 - m3$' es.out ||
	bad "size --ensemble: no line of intervals: $(cat es.out)"

# ---- compare of modes: a row per mode and revolution, long
run cm "$B; compare onoff pid --csv cm.csv --summary cms.csv; answers compare"
layout cm.csv "$(python3 - cm.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"rows {len(rows)} cols 9")
for c, k in (("mode", "text"), ("rev", "num"), ("t_s", "num"), ("speed_rpm", "num"),
             ("bottle_bar", "num"), ("air_used_kg", "num"), ("purge_pct", "num"),
             ("valve_pct", "num"), ("setpoint_bar", "num")):
    print(c, k)
PY
)" --min-rows 10
python3 - cm.csv cms.csv cm.out <<'PY' || bad "compare: the rows, the summary or the answers disagree: $(cat cm.out)"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
summ = list(csv.DictReader(open(sys.argv[2])))
ans = dict(l.split()[:2] for l in open(sys.argv[3]) if l.startswith("compare."))
assert [s["mode"] for s in summ] == ["onoff", "pid"], summ
for s in summ:
    m = s["mode"]
    mine = [r for r in rows if r["mode"] == m]
    # every revolution from 0, one row each, the last the outcome
    assert [int(r["rev"]) for r in mine] == list(range(len(mine))), m
    assert all(r["setpoint_bar"] == "" for r in mine) == (m == "onoff"), m
    assert abs(float(s["air_used_kg"]) - float(ans[f"compare.{m}.air_used_kg"])) < 1e-5
    assert ans[f"compare.{m}.success"] == ("1" if s["outcome"] == "success" else "0")
    # the air a mode's rows end with is no more than its start's in all
    assert float(mine[-1]["air_used_kg"]) <= float(s["air_used_kg"]) + 1e-6, m
PY
python3 "$check" cms.csv --rows 2 --text mode,outcome,reason --numeric air_used_kg,t_fuel_on_s >/dev/null ||
	bad "compare --summary: $(python3 "$check" cms.csv 2>&1)"
# --csv -: the table alone on the output, the metrics on standard error
"$airstart" -q -c "$B; compare onoff pid --csv - --revs 3" </dev/null >cm2.csv 2>cm2.err || bad "compare --csv -: $(cat cm2.err)"
python3 "$check" cm2.csv --rows 8 >/dev/null || bad "compare --csv -: $(python3 "$check" cm2.csv 2>&1)"
grep -q '^metric ' cm2.err || bad "compare --csv -: no metrics on standard error: $(cat cm2.err)"

# ---- compare of designs: the parameters they differ in as columns
printf '[tank]\nvolume = 1.5 m3\npressure = 30 bar\n' >A.ini
printf '[tank]\nvolume = 1.5 m3\npressure = 30 bar\n[pipe]\ndiameter = 50 mm\n' >B.ini
run cd "compare A.ini B.ini --csv cd.csv --summary cds.csv; expect compare.design2.success == 1"
python3 "$check" cd.csv --text design --numeric pipe.diameter_mm,rev,t_s,bottle_bar --min-rows 10 >cd.kinds ||
	bad "compare A.ini B.ini --csv: $(cat cd.kinds)"
head -n 1 cd.csv | grep -qx 'design,pipe.diameter_mm,rev,t_s,speed_rpm,bottle_bar,air_used_kg,purge_pct,valve_pct,setpoint_bar' ||
	bad "compare A.ini B.ini --csv: header $(head -n 1 cd.csv)"
awk -F, 'NR > 1 { d[$1] = $2 } END { exit !(d["A"] == 36 && d["B"] == 50) }' cd.csv ||
	bad "compare A.ini B.ini: the pipe's diameters are not 36 and 50 mm: $(sed -n 2p cd.csv)"
python3 "$check" cds.csv --rows 2 --text design --numeric pipe.diameter_mm,air_used_kg >/dev/null ||
	bad "compare A.ini B.ini --summary: $(python3 "$check" cds.csv 2>&1)"
grep -q '^pipe.diameter  *36 mm  *50 mm$' cd.out || bad "compare A.ini B.ini: the text does not say how they differ: $(cat cd.out)"
run cv "$B; compare tank.volume=1,1.5 --csv cv.csv"
python3 "$check" cv.csv --numeric tank.volume_m3 >/dev/null || bad "compare tank.volume=1,1.5: $(python3 "$check" cv.csv 2>&1)"
awk -F, 'NR > 1 { v[$2] = 1 } END { exit !(1 in v && 1.5 in v && length(v) == 2) }' cv.csv ||
	bad "compare tank.volume=1,1.5: the volumes are not 1 and 1.5 m3"

# ---- campaign: a row per start, the summary its own table
run c "$B; campaign --csv c.csv --summary cs.csv; answers campaign; expect campaign.reset_loss_kg > 0 kg; expect campaign.starts_ok >= 1"
python3 "$check" c.csv --text outcome,reason --numeric start,t_fuel_on_s,air_used_kg,bottle_start_bar --min-rows 1 >/dev/null ||
	bad "campaign --csv: $(python3 "$check" c.csv 2>&1)"
layout cs.csv "rows 1 cols 8
starts_ok num
starts num
air_used_kg num
air_used_m3 num
reset_loss_kg num
ended_by text
refused_start num
refused_by text" --rows 1
python3 - c.csv cs.csv c.out <<'PY' || bad "campaign: the rows, the summary or the answers disagree: $(cat c.out)"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
s = list(csv.DictReader(open(sys.argv[2])))[0]
ans = dict(l.split()[:2] for l in open(sys.argv[3]) if l.startswith("campaign."))
assert [int(r["start"]) for r in rows] == list(range(1, len(rows) + 1))
assert int(s["starts"]) == len(rows) == int(ans["campaign.starts"])
assert int(s["starts_ok"]) == sum(r["outcome"] == "success" for r in rows) == int(ans["campaign.starts_ok"])
air = sum(float(r["air_used_kg"]) for r in rows)
assert abs(air - float(s["air_used_kg"])) < 1e-4 * air, (air, s)
assert abs(float(ans["campaign.air_used_kg"]) - float(s["air_used_kg"])) < 1e-4 * air
assert s["ended_by"] in ("failure", "refused", "max"), s
PY
"$airstart" -q -c "$B; campaign --csv -" </dev/null >c2.csv 2>c2.err || bad "campaign --csv -: $(cat c2.err)"
cmp -s c.csv c2.csv || bad "campaign --csv - and --csv FILE differ"
grep -q '^starts_ok [0-9]* of ' c2.err || bad "campaign --csv -: the summary is not on standard error: $(cat c2.err)"
"$airstart" -q -c "campaign --csv --max 3" </dev/null >e.out 2>&1 && bad "campaign --csv --max 3 passed"
grep -q -- '--csv needs a file name' e.out || bad "campaign --csv --max 3: $(cat e.out)"
"$airstart" -q -c "campaign --csv - --summary -" </dev/null >e.out 2>&1 && bad "two tables on the output passed"

# ---- campaign --ensemble: a row per member, the summary a row per count
run ec "$B; campaign --ensemble 6 --max 4 --csv ec.csv --summary ecs.csv; answers campaign"
layout ec.csv "rows 6 cols 13
member num
starter.torque_scale_factor num
starter.flow_scale_factor num
friction.static_factor num
friction.coulomb_factor num
friction.viscous_factor num
friction.stribeck_factor num
engine.inertia_factor num
pipe.diameter_factor num
starts_ok num
starts num
air_used_kg num
air_per_start_kg num" --rows 6
python3 - ec.csv ecs.csv ec.out <<'PY' || bad "campaign --ensemble: the summary or the answers are not the rows': $(cat ec.out)"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
summ = list(csv.DictReader(open(sys.argv[2])))
ans = dict(l.split()[:2] for l in open(sys.argv[3]) if l.startswith("campaign."))
n, z = len(rows), 1.959963984540054
counts = {}
for r in rows:
    counts[int(r["starts_ok"])] = counts.get(int(r["starts_ok"]), 0) + 1
assert {int(s["starts_ok"]): int(s["members"]) for s in summ} == counts, (summ, counts)
for s in summ:
    k = int(s["members"])
    c = (k / n + z * z / (2 * n)) / (1 + z * z / n)
    h = z / (1 + z * z / n) * math.sqrt(k / n * (1 - k / n) / n + z * z / (4 * n * n))
    assert abs(float(s["fraction_lo"]) - (c - h)) < 1e-5 and abs(float(s["fraction_hi"]) - (c + h)) < 1e-5, s
ok = sorted(int(r["starts_ok"]) for r in rows)
assert float(ans["campaign.ensemble.starts_ok.p50"]) == ok[math.ceil(n / 2) - 1]
assert float(ans["campaign.ensemble.starts_ok.min"]) == ok[0]
assert int(ans["campaign.ensemble.members"]) == n
PY
exit $fail
