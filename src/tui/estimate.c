/*
 * estimate.c - gauge marks from the parameter table and the bottle
 * estimates (the starts remaining are the library's, starts_left.c).  Each estimate is a documented model calculation, not a rule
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
#include "airstart/physics.h"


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
	double swept = n * 0.25 * AS_PI * b * b *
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
	mk->starts_required = (int)param(sc, "air.starts_required");
}

void
tui_estimate(as_scenario *sc, double from_bar, tui_marks *mk)
{
	as_bottle b;

	as_bottle_full(sc, &b);
	b.pressure = from_bar / TUI_BAR;
	tui_estimate_plant(sc, &b, mk);
}

void
tui_estimate_plant(as_scenario *sc, const as_bottle *b, tui_marks *mk)
{
	char err[256];
	as_starts_left sl;

	mk->min_start_bar = NAN;
	mk->starts_left = -1;
	mk->left_bar = NAN;
	if (as_starts_remaining_plant(sc, b, &sl, err, sizeof err) != 0 ||
	    !isfinite(sl.least_pa))
		return;
	mk->min_start_bar = sl.least_pa * TUI_BAR;
	mk->starts_left = sl.starts;
	mk->left_bar = sl.left_pa * TUI_BAR;
	mk->starts_required = sl.required;
}
