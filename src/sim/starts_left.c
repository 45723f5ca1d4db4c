/*
 * starts_left.c - "starts remaining": how many more starts the air plant
 * holds from its state now, computed by the model, not by a rule of
 * thumb: consecutive whole starts on private simulations, each from the
 * plant the one before left (at the scenario's bottle temperature, as the
 * session's starts are), each asked of the one predicate the start button
 * and the studies share (as_sim_try_start), counted until one fails or
 * the low-air interlock refuses one.  With two receivers the
 * plant is both, as the selector and the automatic switch-over use them:
 * the starts a drained receiver no longer gives, the other gives.  Two
 * modes may get as many starts from a bottle (both 2 from the nominal
 * 0.5 m3 at 24.9 bar) while one leaves far more air in it, hence the
 * pressure left too.  The compressor is off in these starts: the count is
 * what the receivers hold, not what they will hold.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>

#include "airstart/params.h"
#include "airstart/plant_engine.h"
#include "airstart/plant_faults.h"
#include "sim/scenario_impl.h"

/* The pressure the next start draws on: the receiver in use, or the
 * other when the switch-over would hand over to it at the button. */
static double
next_draw_pa(const as_scenario *sc, const as_bottle *b)
{
	double p1 = b->pressure, p2 = b->r2_set ? b->r2_pressure :
	            sc->p.tank2_pressure;
	int use = b->recv_use ? b->recv_use : sc->p.tank_selector + 1;

	if (sc->p.tank_count < 2 || use == 3)
		return p1;
	if (use == 2) {
		double t = p1;
		p1 = p2;
		p2 = t;
	}
	return p1 < sc->p.tank_switch_over && p2 > sc->p.tank_switch_over ?
	       p2 : p1;
}

/* Both receivers' pressures together: falls with every start. */
static double
plant_pa(const as_scenario *sc, const as_bottle *b)
{
	if (sc->p.tank_count < 2 || b->recv_use == 3)
		return b->pressure;
	return b->pressure + (b->r2_set ? b->r2_pressure : sc->p.tank2_pressure);
}

/* One whole start from plant b on sc (the compressor off, nothing the
 * operator clears pending), asked of the one predicate; b as it leaves
 * the plant when the start was made. */
static int
trial(const as_scenario *sc, as_bottle *b, as_start_check *chk, char *err,
      size_t errlen)
{
	as_sim *s = as_sim_new_bottle(sc, b, err, errlen);
	int rc = -1;

	if (s != NULL && as_sim_try_start(s, chk, err, errlen) == 0) {
		rc = 0;
		if (chk->verdict != AS_START_REFUSED)
			as_sim_bottle(s, 0, b);
	}
	as_sim_free(s);
	return rc;
}

/* Count from b on the probe copy: out->starts and out->next. */
static int
count_starts(const as_scenario *probe, as_bottle b, as_starts_left *out,
             char *err, size_t errlen)
{
	int n = 0;

	out->next = AS_START_SUCCEEDS;
	while (n < AS_MAX_STARTS_LEFT) {
		as_bottle next = b;
		as_start_check chk;

		if (trial(probe, &next, &chk, err, errlen) != 0)
			return -1;
		out->next = chk.verdict;
		if (chk.verdict != AS_START_SUCCEEDS)
			break;
		/* a start that draws nothing would count for ever */
		if (!(plant_pa(probe, &next) < plant_pa(probe, &b))) {
			out->next = AS_START_FAILS;
			break;
		}
		n++;
		b = next;
	}
	out->starts = n;
	out->left_pa = next_draw_pa(probe, &b);
	return 0;
}

int
as_starts_remaining_plant(as_scenario *sc, const as_bottle *from,
                          as_starts_left *out, char *err, size_t errlen)
{
	as_scenario *probe;
	as_bottle b = *from;
	char buf[64];
	double pa;
	int rc;

	out->starts = -1;
	out->left_pa = NAN;
	out->least_pa = NAN;
	out->refuse_pa = NAN;
	out->next = AS_START_FAILS;
	out->required = 0;
	if (as_scenario_format(sc, "air.starts_required", buf, sizeof buf) == 0)
		sscanf(buf, "%d", &out->required);
	/* the level is the start button's, whether its interlock is on or
	 * not: the count stands beside it */
	if (as_scenario_least_start(sc, &pa, err, errlen) != 0)
		return -1;
	out->least_pa = pa;
	if (sc->p.il_low_air && isfinite(pa))
		out->refuse_pa = pa + sc->p.il_low_air_margin;
	if ((probe = as_scenario_dup(sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	/* the receivers' own air, and nothing the operator clears by hand */
	probe->p.comp_mode = AS_COMP_OFF;
	b.compressor_running = 0;
	b.failed = 0;
	b.repurge = 0;
	b.shutdown = 0;
	b.turning_gear = 0;
	b.gas_set = 0;
	rc = count_starts(probe, b, out, err, errlen);
	as_scenario_free(probe);
	if (rc != 0)
		out->starts = -1;
	return rc;
}

int
as_starts_remaining(as_scenario *sc, double from_pa, as_starts_left *out,
                    char *err, size_t errlen)
{
	as_bottle b;

	as_bottle_full(sc, &b);
	b.pressure = from_pa;
	return as_starts_remaining_plant(sc, &b, out, err, errlen);
}

int
as_sim_starts_remaining(as_scenario *sc, const as_sim *s,
                        as_starts_left *out, char *err, size_t errlen)
{
	as_bottle b;

	if (s != NULL)
		as_sim_bottle(s, 0, &b);
	else
		as_bottle_full(sc, &b);
	return as_starts_remaining_plant(sc, &b, out, err, errlen);
}

/*
 * A plant's engine: the same count on a copy of the plant, where the
 * other engines and the manifold share the receivers as they do.
 */

/* The longest an engine is given to come to rest after a start, and the
 * plant time between two looks. */
#define PL_REST_MAX_S 120.0
#define PL_REST_STEP_S 0.5

/* Engine i stopped when it runs or is under way, and at rest as its
 * turning interlock reads it. */
static int
pl_rest(as_plant *q, int i, char *err, size_t errlen)
{
	const as_sim *s = as_plant_sim(q, i);
	const as_metrics *m = as_sim_metrics(s);

	if (m->started && as_sim_state(s) != AS_SEQ_STOPPED &&
	    (!m->ended || as_sim_state(s) == AS_SEQ_RUNNING) &&
	    as_plant_stop(q, i, err, errlen) != 0)
		return -1;
	for (double t = 0.0; t < PL_REST_MAX_S; t += PL_REST_STEP_S) {
		if (as_sim_refusing_interlock(as_plant_sim(q, i)) != AS_IL_TURNING)
			return 0;
		if (as_plant_run(q, PL_REST_STEP_S, err, errlen) != AS_OK)
			return -1;
	}
	snprintf(err, errlen, "not at rest %g s after its start", PL_REST_MAX_S);
	return -1;
}

/* The receivers' own air on q: every compressor failed, now. */
static int
pl_compressors_off(as_plant *q, char *err, size_t errlen)
{
	for (int c = 0; c < as_plant_desc_compressors(as_plant_desc_of(q)); c++) {
		as_plant_fault pf = { .part = AS_PP_COMPRESSOR, .index = c,
		                      .kind = AS_PF_FAILED };
		pf.f.trigger = AS_TRIG_NOW;
		if (as_plant_fault_add(q, &pf, err, errlen) < 0)
			return -1;
	}
	return 0;
}

/* The lowest receiver engine i draws on, Pa gauge. */
static double
pl_low_pa(const as_plant *q, int i)
{
	const as_plant_desc *d = as_plant_desc_of(q);
	double low = INFINITY, pg;

	for (int r = 0; r < as_plant_desc_receivers(d); r++)
		if (as_plant_desc_engine(d, i)->draws & (1u << r)) {
			as_plant_receiver_state(q, r, &pg, NULL, NULL);
			low = fmin(low, pg);
		}
	return low;
}

static int
pl_count(as_plant *q, int i, as_starts_left *out, char *err, size_t errlen)
{
	char why[300];
	int n = 0;

	if (pl_compressors_off(q, err, errlen) != 0 ||
	    pl_rest(q, i, err, errlen) != 0)
		return -1;
	out->next = AS_START_SUCCEEDS;
	while (n < AS_MAX_STARTS_LEFT) {
		if (as_plant_start(q, i, why, sizeof why) != 0) {
			out->next = AS_START_REFUSED;
			break;
		}
		if (as_plant_run_outcome(q, err, errlen) != AS_OK)
			return -1;
		if (!as_sim_metrics(as_plant_sim(q, i))->success) {
			out->next = AS_START_FAILS;
			break;
		}
		n++;
		if (pl_rest(q, i, err, errlen) != 0)
			return -1;
	}
	out->starts = n;
	out->left_pa = pl_low_pa(q, i);
	return 0;
}

int
as_plant_starts_remaining(const as_plant *p, int i, as_starts_left *out,
                          char *err, size_t errlen)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	const as_sim *s;
	as_plant *q;
	char buf[64];
	int rc;

	out->starts = -1;
	out->left_pa = out->least_pa = out->refuse_pa = NAN;
	out->next = AS_START_FAILS;
	out->required = 0;
	if (i < 0 || i >= as_plant_desc_engines(d)) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	s = as_plant_sim(p, i);
	if (as_plant_desc_engines(d) == 1) {
		/* its engine's own air plant: the single engine's count */
		as_scenario *sc = as_scenario_dup(as_plant_desc_scenario(d, 0));
		if (sc == NULL) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		rc = as_sim_starts_remaining(sc, s, out, err, errlen);
		as_scenario_free(sc);
		return rc;
	}
	if (as_scenario_format(as_plant_desc_scenario(d, i),
	                       "air.starts_required", buf, sizeof buf) == 0)
		sscanf(buf, "%d", &out->required);
	/* the engine's low-air level, when that is its least starting
	 * pressure (else unknown: not searched here) */
	if (as_sim_low_air_is_least_start(s))
		out->least_pa = as_sim_low_air_pressure(s);
	if ((q = as_plant_dup(p)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	rc = pl_count(q, i, out, err, errlen);
	as_plant_free(q);
	if (rc != 0)
		out->starts = -1;
	return rc;
}
