/*
 * estimate.c - gauge marks from the parameter table, and the bottle
 * estimates, which are the engine library's answers read, not computed
 * here:
 *  - the least starting pressure (as_least_start_pressure), the level of
 *    the engine's low-air alarm and interlock too, so the M mark, the
 *    alarm and the interlock are one number;
 *  - the starts left (starts_left.c: as_sim_starts_remaining and its
 *    kin), counted by the one predicate the start button and the studies
 *    share, so the panel, the trainee's panel and `air' say one number;
 *  - whether the mode has a set point to mark (as_scenario_has_setpoint).
 */
#include "view/estimate.h"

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
view_marks_from(const as_scenario *sc, view_marks *mk)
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
	mk->no_purge = !as_scenario_purges(sc);
	mk->no_gas = !as_scenario_has_gas(sc);
	if (as_scenario_format(sc, "control.mode", mk->mode, sizeof mk->mode))
		strcpy(mk->mode, "?");
	mk->setpoint_bar = as_scenario_has_setpoint(sc) ?
	                   param(sc, "control.setpoint") : NAN;
	mk->min_start_bar = NAN;
	mk->left_bar = NAN;
	mk->starts_left = -1;
	mk->starts_required = (int)param(sc, "air.starts_required");
}

void
view_marks_fill(int rc, const as_starts_left *sl, view_marks *mk)
{
	mk->min_start_bar = NAN;
	mk->starts_left = -1;
	mk->left_bar = NAN;
	if (rc != 0 || !isfinite(sl->least_pa))
		return;
	mk->min_start_bar = sl->least_pa * VIEW_BAR;
	mk->starts_left = sl->starts;
	mk->left_bar = sl->left_pa * VIEW_BAR;
	if (sl->required > 0)
		mk->starts_required = sl->required;
}

void
view_estimate(as_scenario *sc, double from_bar, view_marks *mk)
{
	char err[256];
	as_starts_left sl;

	view_marks_fill(as_starts_remaining(sc, from_bar / VIEW_BAR, &sl, err,
	                                  sizeof err), &sl, mk);
}

void
view_estimate_plant(as_scenario *sc, const as_bottle *b, view_marks *mk)
{
	char err[256];
	as_starts_left sl;

	view_marks_fill(as_starts_remaining_plant(sc, b, &sl, err, sizeof err),
	              &sl, mk);
}

void
view_estimate_sim(as_scenario *sc, const as_sim *s, view_marks *mk)
{
	char err[256];
	as_starts_left sl;

	view_marks_fill(as_sim_starts_remaining(sc, s, &sl, err, sizeof err),
	              &sl, mk);
}
