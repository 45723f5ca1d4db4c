#!/bin/sh
# The trace CSV itself (tests/scripts/trace.air checks only the command's
# errors): the header names every column's unit and begins with the start
# number; rows come at the interval asked for, restart at t = 0 with each
# start and carry its number; the first row is the state set before the
# button (20 bar, crank at 90 deg, at rest); and the air drawn balances
# the bottle's loss of mass, p V / (R T), row by row.  Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-trace.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM

"$airstart" -q -c "set tank.volume 1 m3; set tank.pressure 20 bar
set engine.crank_angle 90 deg; set air.gas_constant 287.058
trace $tmp/t.csv 50 ms; start; run; start; run 0.5 s; trace off" \
	</dev/null >"$tmp/out" 2>"$tmp/err" || { cat "$tmp/err"; exit 1; }

want='start,t_s,crank_deg,speed_rpm,p_tank_bar,p_pipe_bar,p_starter_bar,t_tank_K,valve_pct,rack_units,tq_starter_Nm,tq_piston_Nm,tq_friction_Nm,tq_load_Nm,air_flow_kg_s,air_used_kg,purge_pct,purge_revs,gas_lel_pct,state,setpoint_bar'
got=$(head -1 "$tmp/t.csv")
[ "$got" = "$want" ] || { printf 'header\n  %s\nwant\n  %s\n' "$got" "$want"; exit 1; }

# columns: 1 start, 2 t_s, 3 crank_deg, 4 speed_rpm, 5 p_tank_bar,
# 8 t_tank_K, 16 air_used_kg; p_atm 1.01325 bar, V 1 m3, R 287.058
awk -F, '
function fail(msg) { print "row " NR ": " msg; bad = 1; exit 1 }
NR == 1 { next }
{
	if ($1 != cur) {
		if ($1 != cur + 1) fail("start " $1 " after start " cur)
		if ($2 != 0) fail("start " $1 " begins at t = " $2 " s")
		cur = $1
		m0 = ($5 + 1.01325) * 1e5 / (287.058 * $8)
		if (cur == 1 && ($3 != 90 || $4 != 0 || $5 != 20))
			fail("first row " $3 " deg, " $4 " rpm, " $5 " bar; " \
			     "want 90 deg, 0 rpm, 20 bar")
		rows[cur] = 0
	} else if ($2 - prev < 0.05 - 1e-9 || $2 - prev > 0.05 + 1e-9)
		fail("t from " prev " to " $2 " s, not the 50 ms asked")
	prev = $2
	rows[cur]++
	m = ($5 + 1.01325) * 1e5 / (287.058 * $8)
	d = $16 - (m0 - m)
	if (d < 0) d = -d
	if (d > 5e-4 + 1e-4 * $16)
		fail("air used " $16 " kg, the bottle lost " m0 - m " kg")
}
END {
	if (bad) exit 1
	if (cur != 2) { print "rows of " cur + 0 " starts, want 2"; exit 1 }
	# the second start ran 0.5 s: rows at 0, 0.05, ... 0.5 s
	if (rows[2] != 11) { print rows[2] " rows in 0.5 s, want 11"; exit 1 }
	if (rows[1] < 40) { print "the first start has " rows[1] " rows"; exit 1 }
}' "$tmp/t.csv"
