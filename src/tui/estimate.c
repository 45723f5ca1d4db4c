/*
 * estimate.c - gauge marks from the parameter table and the bottle
 * estimates.  Each estimate is a documented model calculation, not a rule
 * of thumb:
 *  - least starting pressure: the engine library's (bisection of whole
 *    starts, as_least_start_pressure), the level of the engine's low-air
 *    alarm too, so the M mark and the alarm are one number;
 *  - starts in the bottle: consecutive starts without recharging, from the
 *    pressure given (the bottle as it is now), each one beginning at the
 *    bottle pressure the previous one ended with (at the scenario's
 *    bottle temperature), counted until one fails (at most 50), and the
 *    pressure the last good one leaves: two modes may get as many starts
 *    from a bottle (both 2 from the nominal 0.5 m3 at 24.9 bar) while one
 *    leaves far more air in it.
 */
#include "tui/estimate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"

#define EST_TOL_BAR (AS_LEAST_START_TOL * TUI_BAR)
#define EST_MAX_STARTS 50

static double
param(const as_scenario *sc, const char *name)
{
	char buf[96];

	if (as_scenario_format(sc, name, buf, sizeof buf) != 0)
		return NAN;
	return strtod(buf, NULL);
}

void
tui_marks_from(const as_scenario *sc, tui_marks *mk)
{
	double n = param(sc, "engine.cylinders"), b = param(sc, "engine.bore");
	double swept = n * 0.25 * 3.14159265358979 * b * b *
	               param(sc, "engine.stroke") / 2.0;

	memset(mk, 0, sizeof *mk);
	mk->on_rpm = param(sc, "fuel.on_speed");
	mk->ref_rpm = mk->on_rpm + param(sc, "control.ripple");
	mk->disengage_rpm = param(sc, "starter.disengage_speed");
	mk->gov_rpm = param(sc, "governor.speed");
	mk->running_rpm = param(sc, "sequence.success_fraction") * mk->gov_rpm;
	mk->bottle_bar = param(sc, "tank.pressure");
	mk->rack_max = param(sc, "fuel.rack_max");
	mk->gas_warn_pct = param(sc, "exhaust.gas_warning");   /* "25 %" */
	mk->gas_alarm_pct = param(sc, "exhaust.gas_alarm");
	/* a four-stroke engine pumps each cylinder's swept volume once per
	 * two revolutions */
	mk->purge_revs = swept > 0 ? param(sc, "fuel.purge_factor") *
	                 param(sc, "exhaust.volume") / swept : NAN;
	if (as_scenario_format(sc, "control.mode", mk->mode, sizeof mk->mode))
		strcpy(mk->mode, "?");
	mk->setpoint_bar = strcmp(mk->mode, "onoff") == 0 ? NAN :
	                   param(sc, "control.setpoint");
	mk->min_start_bar = NAN;
	mk->left_bar = NAN;
	mk->starts_left = -1;
}

/* One start from bar on a private copy of base (its own mode and every
 * other parameter); 1 success, 0 not, -1 error.  *end_bar gets the bottle
 * pressure at the end. */
static int
try_start(const as_scenario *base, double bar, double *end_bar)
{
	char v[64], err[256];
	as_scenario *sc = as_scenario_dup(base);
	as_sim *s;
	int r = -1;

	if (sc == NULL)
		return -1;
	snprintf(v, sizeof v, "%.6f bar", bar);
	s = as_scenario_set(sc, "tank.pressure", v, err, sizeof err) == 0 ?
	    as_sim_new(sc, err, sizeof err) : NULL;
	if (s != NULL && as_sim_start(s, err, sizeof err) == 0 &&
	    as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err) <
	    AS_ERR_STATE) {
		const as_metrics *m = as_sim_metrics(s);

		r = m->ended && m->success;
		if (end_bar != NULL)
			*end_bar = m->bottle_end_bar;
	}
	as_sim_free(s);
	as_scenario_free(sc);
	return r;
}

void
tui_estimate(as_scenario *sc, double from_bar, tui_marks *mk)
{
	char err[256];
	double p = from_bar, pa;
	int n = 0;

	mk->min_start_bar = NAN;
	mk->starts_left = -1;
	mk->left_bar = NAN;
	if (as_scenario_least_start(sc, &pa, err, sizeof err) != 0 ||
	    !isfinite(pa))
		return;
	mk->min_start_bar = pa * TUI_BAR;
	while (n < EST_MAX_STARTS && p >= mk->min_start_bar - EST_TOL_BAR) {
		double end = p;

		if (try_start(sc, p, &end) != 1 || !(end < p))
			break;
		n++;
		p = end;
	}
	mk->starts_left = n;
	mk->left_bar = p;
}
