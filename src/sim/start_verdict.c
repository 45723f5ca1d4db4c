/*
 * start_verdict.c - the one predicate on a start: can it be made (the
 * start button's interlocks, low-air included, interlock.c decides them)
 * and, made, does it succeed.  The live start asks the first half before
 * it presses the button (as_sim_can_start); every study (campaign, size,
 * sweep, starts remaining) asks both here, so a study counts the starts
 * the button would give and stops where the button would refuse.  What
 * the studies say about it (the low-air interlock on or off) is worded
 * here too, so every study's output says it alike.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/campaign.h"
#include "sim/campaign_impl.h"
#include "sim/scenario_impl.h"

#define BAR 1e5

int
as_sim_try_start(as_sim *s, as_start_check *out, char *err, size_t errlen)
{
	const as_metrics *m;
	as_status st;

	memset(out, 0, sizeof *out);
	out->interlock = -1;
	if (as_sim_can_start(s, out->why, sizeof out->why) != 0) {
		out->verdict = AS_START_REFUSED;
		out->interlock = as_sim_refusing_interlock(s);
		return 0;
	}
	if (as_sim_start(s, err, errlen) != 0)
		return -1;
	st = as_sim_run(s, AS_RUN_OUTCOME, 0.0, AS_EV_START, err, errlen);
	if (st == AS_INTERRUPTED) {
		out->verdict = AS_START_INTERRUPTED;
		return 0;
	}
	if (st >= AS_ERR_STATE)
		return -1;
	m = as_sim_metrics(s);
	out->verdict = m->ended && m->success ? AS_START_SUCCEEDS :
	               AS_START_FAILS;
	snprintf(out->why, sizeof out->why, "%s", m->reason);
	return 0;
}

int
as_study_prepare(as_scenario *sc, char *err, size_t errlen)
{
	double pa;

	/* a simulation takes its low-air level from the scenario's known
	 * least starting pressure (alarms_init_air): without it the
	 * interlock would have no level and refuse nothing */
	if (!sc->p.il_low_air)
		return 0;
	return as_scenario_least_start(sc, &pa, err, errlen);
}

int
study_prepare_at(as_scenario *sc, double pa, char *err, size_t errlen)
{
	double q = pa - sc->p.il_low_air_margin - 2.0 * AS_LEAST_START_TOL;

	if (!sc->p.il_low_air || !isnan(sc_least_start_cached(sc)))
		return 0;
	if (sc->p.tank_count < 2 && q > 0.0) {
		int r = least_probe(sc, q, err, errlen);

		if (r < 0)
			return -1;
		if (r == 1)
			return 0;
	}
	return as_study_prepare(sc, err, errlen);
}

int
as_study_interlock_note(const as_scenario *sc, int with_level, char *buf,
                        size_t len)
{
	const as_params *p = &sc->p;
	double least = with_level ? sc_least_start_cached(sc) : NAN;

	if (!p->il_low_air)
		return snprintf(buf, len, "low-air interlock off (interlock."
		                "low_air): starts counted to the first that "
		                "fails, below the least starting pressure too");
	if (isinf(least))
		return snprintf(buf, len, "low-air interlock on: no bottle "
		                "pressure starts the engine, so it refuses no "
		                "start; starts counted to the first that fails");
	if (isnan(least))   /* not known, or each volume of a study has its own */
		return snprintf(buf, len, "low-air interlock on: a start from "
		                "below the least starting pressure plus the "
		                "%.2f bar margin is refused, as at the start "
		                "button; 'set interlock.low_air off' to count "
		                "past it", p->il_low_air_margin / BAR);
	return snprintf(buf, len, "low-air interlock on: a start from below "
	                "%.2f bar (the least starting pressure %.2f bar plus "
	                "the %.2f bar margin) is refused, as at the start "
	                "button; 'set interlock.low_air off' to count past it",
	                (least + p->il_low_air_margin) / BAR, least / BAR,
	                p->il_low_air_margin / BAR);
}
