/*
 * alarms.c - the engine's alarms: unburned gas in the exhaust manifold
 * (warning and alarm levels of a fixed gas detector) and low starting air
 * (below the least pressure a start needs, least_start.c, or the
 * break-away supply when the scenario has not been asked for it).
 *
 * An alarm is a bit in s->alarms, raised and cleared with an event, so a
 * script, the session record and the dashboard all see the same thing.
 * Each clears a little below the level that raised it (a detector's
 * hysteresis): a value that hovers at a level does not fill the log.
 */
#include "sim/engine_impl.h"

#include <math.h>

#define BAR 1e5
#define GAS_CLEAR 0.8        /* a gas level clears below 80 % of itself */
#define AIR_CLEAR 1.05       /* low air clears 5 % above its level */

/* Raise or clear one alarm bit on a level with hysteresis. */
static int
alarm_update(as_sim *s, unsigned bit, int above, int below_clear)
{
	int on = (s->alarms & bit) != 0;

	if (!on && above) {
		s->alarms |= bit;
		return 1;
	}
	if (on && below_clear) {
		s->alarms &= ~bit;
		return -1;
	}
	return 0;
}

/* After each change of the manifold's gas: the alarm level first, so a
 * jump past both levels logs the alarm and the warning in that order of
 * gravity, and a fall below both clears them alarm first. */
void
alarms_check_gas(as_sim *s)
{
	const as_params *p = &s->p;
	double lel = s->gas / p->lel, pct = lel * 100.0;
	int r;

	r = alarm_update(s, AS_ALARM_GAS, lel >= p->gas_alarm,
	                 lel < GAS_CLEAR * p->gas_alarm);
	if (r > 0)
		sim_log(s, AS_EV_ALARM, "gas alarm: %.1f %%LEL in the exhaust "
		        "manifold (alarm at %.0f %%LEL)", pct, p->gas_alarm * 100.0);
	else if (r < 0)
		sim_log(s, AS_EV_ALARM_CLEARED, "gas alarm cleared: %.1f %%LEL",
		        pct);
	r = alarm_update(s, AS_ALARM_GAS_WARNING, lel >= p->gas_warning,
	                 lel < GAS_CLEAR * p->gas_warning);
	if (r > 0)
		sim_log(s, AS_EV_ALARM, "gas warning: %.1f %%LEL in the exhaust "
		        "manifold (warning at %.0f %%LEL)", pct,
		        p->gas_warning * 100.0);
	else if (r < 0)
		sim_log(s, AS_EV_ALARM_CLEARED, "gas warning cleared: %.1f %%LEL",
		        pct);
}

/* When the simulation is made: the low-air level from the scenario's
 * least starting pressure when it knows one, else the break-away supply
 * (s->p_break must be set). */
void
alarms_init_air(as_sim *s, double least_pa)
{
	s->low_air_least = !isnan(least_pa);
	s->p_low_air = s->low_air_least ? least_pa : s->p_break;
}

/* After each step (and when the simulation is made): the bottle against
 * the low-air level.  The bottle falls smoothly and slowly, so the step
 * end (a few degrees of crank travel at most) places the event closely
 * enough without a root function. */
void
alarms_check_air(as_sim *s)
{
	double bar = (tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	              s->p.p_atm_abs);
	int r;

	if (!isfinite(s->p_low_air))
		return;
	r = alarm_update(s, AS_ALARM_LOW_AIR, bar < s->p_low_air,
	                 bar >= AIR_CLEAR * s->p_low_air);
	/* raised as the bottle falls through the level, the two would print
	 * alike: "bottle 14.44 bar, below the 14.44 bar"; then the level is
	 * said once */
	if (r > 0 && fabs(bar - s->p_low_air) < 0.005 * BAR)
		sim_log(s, AS_EV_ALARM, "low air: bottle down to %.2f bar, the "
		        "least %s", s->p_low_air / BAR, s->low_air_least ?
		        "a start needs" : "that breaks the shaft away");
	else if (r > 0 && s->low_air_least)
		sim_log(s, AS_EV_ALARM, "low air: bottle %.2f bar, below the "
		        "%.2f bar a start needs", bar / BAR, s->p_low_air / BAR);
	else if (r > 0)
		sim_log(s, AS_EV_ALARM, "low air: bottle %.2f bar, below the "
		        "%.2f bar the starter needs to break away", bar / BAR,
		        s->p_low_air / BAR);
	else if (r < 0)
		sim_log(s, AS_EV_ALARM_CLEARED, "low air cleared: bottle %.2f bar",
		        bar / BAR);
}

unsigned
as_sim_alarms(const as_sim *s)
{
	return s->alarms;
}

double
as_sim_low_air_pressure(const as_sim *s)
{
	return s->p_low_air;
}

int
as_sim_low_air_is_least_start(const as_sim *s)
{
	return s->low_air_least;
}
