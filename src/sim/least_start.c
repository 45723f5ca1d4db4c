/*
 * least_start.c - the least bottle pressure from which the air does its
 * part of a start: the level of the engine's low-air alarm and of the
 * low-air interlock, and the M mark of the dashboard's bottle gauge, one
 * number computed in one place.
 *
 * The air's part is what a low-air pressure switch guards: the starter
 * breaks the shaft away, turns the engine through the purge and brings it
 * to the fuel-on speed, so the sequence gives fuel-on.  What the gas does
 * after that (slip, a weak mixture, a gas alarm) is no property of the
 * air: a probe ends at fuel-on, and `set combustion.slip 60' leaves the
 * level where the starter puts it instead of raising it above a full
 * receiver.  Below a pressure that reaches fuel-on more air never makes a
 * probe fall short (the starter's torque rises with its supply pressure),
 * so a bisection on whole probes under such a pressure finds the
 * threshold.  Each probe is a real start on a private copy of the
 * scenario: the search never touches the caller's simulations.
 *
 * The probes leave the prepared faults out: the alarm's level is a set
 * point for the healthy engine, as a real low-air pressure switch is, so
 * a fault the instructor prepared neither moves it nor, by switching the
 * alarm off when no pressure would start the faulty engine, gives the
 * fault away to the trainee.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/campaign_impl.h"
#include "sim/scenario_impl.h"

#define LS_TOP_PA 40e5       /* the highest top tried past the bottle's */
#define LS_STEP_PA 2.5e5     /* and the steps down from it */

/* A private copy of base for a probe from pa: the parameter set
 * directly, not through its text, so every probe sees exactly the
 * pressure asked for; NULL when out of memory. */
static as_scenario *
ls_copy(const as_scenario *base, double pa, int with_faults)
{
	as_scenario *sc = as_scenario_dup(base);

	if (sc == NULL)
		return NULL;
	sc->p.tank_pressure = pa;
	if (!with_faults)
		sc->nfaults = 0;
	/* the receiver's own air: a compressor is no part of the figure */
	sc->p.comp_mode = AS_COMP_OFF;
	/* of one receiver, the selected one (both: one of both volumes): the
	 * other's air, through the switch-over, would make any pressure a
	 * starting one */
	if (sc->p.tank_count >= 2) {
		if (sc->p.tank_selector == 1)
			sc->p.tank_volume = sc->p.tank2_volume;
		else if (sc->p.tank_selector == 2)
			sc->p.tank_volume += sc->p.tank2_volume;
		sc->p.tank_count = 1;
	}
	return sc;
}

int
sc_trial_start(const as_scenario *base, double pa, int with_faults,
               double *end_pa, char *err, size_t errlen)
{
	as_scenario *sc = ls_copy(base, pa, with_faults);
	as_sim *s = NULL;
	int r = -1;

	if (sc == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	s = as_sim_new(sc, err, errlen);
	if (s != NULL && as_sim_start(s, err, errlen) == 0 &&
	    as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, errlen) <
	    AS_ERR_STATE) {
		const as_metrics *m = as_sim_metrics(s);

		r = m->ended && m->success;
		if (end_pa != NULL)
			*end_pa = m->bottle_end_bar * 1e5;
	}
	as_sim_free(s);
	as_scenario_free(sc);
	return r;
}

/*
 * A probe of the search: does the air do its part of a start from pa?
 * The starter must break the shaft away, turn the engine through the
 * purge and bring it to the fuel-on speed: then the sequence gives
 * fuel-on, and from there the gas decides.  So a probe ends at fuel-on
 * (or at an outcome before it), and what the gas does after it (slip, a
 * weak mixture, a gas alarm) neither moves the pressure switch nor makes
 * the interlock refuse a full receiver.  The healthy engine (see above).
 * 1 fuel-on reached, 0 not, -1 an error.
 */
/* The probes of one search: one private copy of the scenario and one
 * model for all of them.  A probe differs from the next only in the
 * bottle's pressure, which it takes as the bottle's state
 * (as_sim_new_like), so every probe after the first shares the first's
 * model instead of building its engine tables and catalogue again: the
 * build was most of a probe's cost, and a search makes ten to twenty. */
typedef struct ls_search {
	as_scenario *sc;
	as_sim *like;        /* the first probe, kept for its model */
} ls_search;

static int
ls_open(ls_search *q, const as_scenario *base, char *err, size_t errlen)
{
	q->like = NULL;
	if ((q->sc = ls_copy(base, base->p.tank_pressure, 0)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	return 0;
}

static void
ls_close(ls_search *q)
{
	as_sim_free(q->like);
	as_scenario_free(q->sc);
}

static int
ls_probe(ls_search *q, double pa, char *err, size_t errlen)
{
	as_bottle b;
	as_sim *s;
	int r = -1;

	as_bottle_full(q->sc, &b);
	b.pressure = pa;
	s = as_sim_new_like(q->sc, &b, q->like, err, errlen);
	if (s != NULL && as_sim_start(s, err, errlen) == 0) {
		char why[256];
		as_status st = as_sim_run(s, AS_RUN_EVENT, 0, AS_EV_FUEL_ON, why,
		                          sizeof why);

		if (st < AS_ERR_STATE)
			r = !isnan(as_sim_metrics(s)->t_fuel_on_s);
		else
			snprintf(err, errlen, "%s", why);
	}
	if (q->like == NULL)
		q->like = s;
	else
		as_sim_free(s);
	return r;
}

int
least_probe(const as_scenario *base, double pa, char *err, size_t errlen)
{
	ls_search q;
	int r;

	if (ls_open(&q, base, err, errlen) != 0)
		return -1;
	r = ls_probe(&q, pa, err, errlen);
	ls_close(&q);
	return r;
}

static int
ls_bisect(ls_search *q, double *pa, char *err, size_t errlen)
{
	double lo = 0.0, hi = q->sc->p.tank_pressure;
	int r = hi > 0.0 ? ls_probe(q, hi, err, errlen) : 0;

	*pa = INFINITY;
	/* Too much air could fail a start too (an on/off start from a large
	 * bottle at 40 bar purged above the disengagement speed and stalled
	 * once the pinion was out, until the starter waited for the first
	 * combustion: control/sequence.c).  So, as a guard, the top is a
	 * pressure that does start: the bottle's own, or the first from
	 * LS_TOP_PA down in LS_STEP_PA steps; below it more air never makes a
	 * start fail (the starter's torque rises with its supply). */
	for (double top = LS_TOP_PA; r == 0 && top > 0.0; top -= LS_STEP_PA) {
		hi = top;
		r = ls_probe(q, hi, err, errlen);
	}
	if (r <= 0)
		return r;
	while (hi - lo > AS_LEAST_START_TOL) {
		double mid = 0.5 * (lo + hi);

		r = ls_probe(q, mid, err, errlen);
		if (r < 0)
			return -1;
		if (r)
			hi = mid;
		else
			lo = mid;
	}
	*pa = hi;
	return 0;
}

int
as_least_start_pressure(const as_scenario *sc, double *pa, char *err,
                        size_t errlen)
{
	ls_search q;
	int r;

	*pa = INFINITY;
	if (ls_open(&q, sc, err, errlen) != 0)
		return -1;
	r = ls_bisect(&q, pa, err, errlen);
	ls_close(&q);
	return r;
}

/* The parameters as the search sees them: the bottle pressure left out,
 * the compressor (off in the search) and the starts required, and the
 * interlocks and the blow-through, which no start of the search
 * meets (a fresh simulation has nothing pending, and as_sim_start does
 * not hold a study by the low-air interlock). */
static int
ls_same(const as_params *a, const as_params *b)
{
	as_params x = *a;

	x.tank_pressure = b->tank_pressure;
	x.il_low_air = b->il_low_air;
	x.il_low_air_margin = b->il_low_air_margin;
	x.il_turning_gear = b->il_turning_gear;
	x.il_repurge = b->il_repurge;
	x.il_shutdown = b->il_shutdown;
	x.il_max_attempts = b->il_max_attempts;
	x.purge_revs = b->purge_revs;
	x.purge_until_lel = b->purge_until_lel;
	/* the compressor is off in every probe; the requirement is a count
	 * beside it */
	x.comp_mode = b->comp_mode;
	x.comp_rate = b->comp_rate;
	x.comp_cut_in = b->comp_cut_in;
	x.comp_cut_out = b->comp_cut_out;
	x.starts_required = b->starts_required;
	return memcmp(&x, b, sizeof x) == 0;
}

double
sc_least_start_cached(const as_scenario *sc)
{
	return sc->least_known && ls_same(&sc->p, &sc->least_for) ?
	       sc->least_pa : NAN;
}

int
as_scenario_least_start(as_scenario *sc, double *pa, char *err,
                        size_t errlen)
{
	double v = sc_least_start_cached(sc);

	if (!isnan(v)) {
		*pa = v;
		return 0;
	}
	if (as_least_start_pressure(sc, pa, err, errlen) != 0)
		return -1;
	sc->least_known = 1;
	sc->least_pa = *pa;
	sc->least_for = sc->p;
	return 0;
}
