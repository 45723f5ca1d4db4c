/*
 * campaign.c - one start from rest, and consecutive starts from one bottle
 * (Sections 6.7.1 and 6.8.3): each start from rest on the bottle the
 * previous one left (bottle.c: its end pressure, the temperature back at
 * tank.temperature, kept, or as a rest at constant mass left it), each
 * asked of the one predicate the start button shares (as_sim_try_start),
 * until a start fails or the interlocks refuse one.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "sim/campaign_impl.h"
#include "sim/engine_impl.h"
#include "sim/scenario_impl.h"
#include "sim/param_table.h"
#include "sim/rng.h"

#define CAMPAIGN_FULL_TURN (4.0 * M_PI)   /* one working cycle, 720 deg */

int
campaign_set_number(as_scenario *sc, const char *name, double si,
                    char *err, size_t errlen)
{
	const as_param_info *pi = as_param_find(name);
	char text[64];

	/* text that reads back as exactly si, in the C locale, so the start
	 * sees the very value the previous one ended with */
	if (pi == NULL || param_format_exact(pi, si, text, sizeof text) != 0) {
		snprintf(err, errlen, "%s: not a numeric parameter", name);
		return -1;
	}
	return as_scenario_set(sc, name, text, err, errlen);
}

/*
 * Between two starts with a rest (o->rest_s > 0): the engine stopped if
 * it runs on its own, then the plant run on at rest for rest_s (the
 * coast-down included), the receiver at constant mass unless the
 * compressor charges it, warming as the model's heat exchange with the
 * room has it; the next start takes the temperature it then has.  The
 * state after the rest is checked by the predicate's first half: a shaft
 * still turning refuses the next start as the button would.
 */
static int
campaign_rest(as_sim *s, double rest_s, as_start_check *chk, char *err,
              size_t errlen)
{
	char why[256];
	as_status st;

	if (as_sim_state(s) == AS_SEQ_RUNNING &&
	    as_sim_stop(s, why, sizeof why) != 0) {
		snprintf(err, errlen, "rest: %s", why);
		return -1;
	}
	st = as_sim_run(s, AS_RUN_TIME, rest_s, AS_EV_START, err, errlen);
	if (st == AS_INTERRUPTED)
		return AS_CAMPAIGN_INTERRUPTED;
	if (st >= AS_ERR_STATE)
		return -1;
	if (as_sim_can_start(s, chk->why, sizeof chk->why) != 0) {
		chk->verdict = AS_START_REFUSED;
		chk->interlock = as_sim_refusing_interlock(s);
	}
	return 0;
}

/* The air the thesis's rule between starts takes out of the receivers:
 * what they hold cold, at the end of the start, less what the same
 * pressure holds back at the room's temperature (0 when the temperature
 * is kept). */
static double
reset_loss(const as_scenario *sc, const as_sim *s, const as_bottle *left)
{
	const as_params *p = &sc->p;
	as_bottle cold;
	double kg;

	as_sim_bottle(s, 1, &cold);
	kg = bottle_mass_at(p, cold.pressure, cold.temperature, p->tank_volume) -
	     bottle_mass_at(p, left->pressure, left->temperature,
	                    p->tank_volume);
	if (left->r2_set && p->tank_count >= 2)
		kg += bottle_mass_at(p, cold.r2_pressure, cold.r2_temperature,
		                     p->tank2_volume) -
		      bottle_mass_at(p, left->r2_pressure, left->r2_temperature,
		                     p->tank2_volume);
	return kg;
}

int
campaign_start(const as_scenario *sc, const as_bottle *b,
               const as_campaign_opts *o, as_start_result *out,
               as_start_check *chk, char *err, size_t errlen)
{
	as_start_check own;
	as_sim *s;
	as_sample smp;
	int rc = 0;

	if (chk == NULL)
		chk = &own;
	memset(out, 0, sizeof *out);
	s = as_sim_new_bottle(sc, b, err, errlen);
	if (s == NULL)
		return -1;
	as_sim_set_interrupt(s, o->interrupt);
	as_sim_sample(s, &smp);
	out->p_start = smp.p_tank;
	out->temp_start = smp.t_tank;
	out->crank_angle = smp.crank_angle;
	if (as_sim_try_start(s, chk, err, errlen) != 0)
		rc = -1;
	else if (chk->verdict == AS_START_INTERRUPTED)
		rc = AS_CAMPAIGN_INTERRUPTED;
	if (rc != 0 || chk->verdict == AS_START_REFUSED) {
		memset(out, 0, sizeof *out);
		if (rc == 0) {
			/* no start: the metrics of none, and the refusal */
			out->m = *as_sim_metrics(s);
			snprintf(out->m.reason, sizeof out->m.reason, "%.*s",
			         (int)sizeof out->m.reason - 1, chk->why);
		}
		as_sim_free(s);
		return rc;
	}
	as_sim_sample(s, &smp);
	out->p_end = smp.p_tank;
	out->temp_end = smp.t_tank;
	out->m = *as_sim_metrics(s);
	out->steps = as_sim_steps(s);
	if (o->rest_s > 0.0 && chk->verdict == AS_START_SUCCEEDS)
		rc = campaign_rest(s, o->rest_s, chk, err, errlen);
	if (rc == 0) {
		as_sim_bottle(s, o->keep_temperature || o->rest_s > 0.0,
		              &out->left);
		out->reset_loss_kg = reset_loss(sc, s, &out->left);
	}
	as_sim_free(s);
	return rc;
}

int
as_start_once(const as_scenario *sc, as_start_result *out, char *err,
              size_t errlen)
{
	as_scenario *work = as_scenario_dup(sc);
	as_campaign_opts o;
	int rc = -1;

	memset(out, 0, sizeof *out);
	if (work == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	as_campaign_opts_default(&o);
	if (study_prepare_at(work, work->p.tank_pressure, err, errlen) == 0)
		rc = campaign_start(work, NULL, &o, out, NULL, err, errlen);
	as_scenario_free(work);
	return rc;
}

void
as_campaign_opts_default(as_campaign_opts *o)
{
	memset(o, 0, sizeof *o);
	o->angle = AS_ANGLE_FIXED;
	o->seed = 1;
	o->max_starts = 100;
}

void
as_campaign_free(as_campaign *c)
{
	if (c == NULL)
		return;
	free(c->starts);
	memset(c, 0, sizeof *c);
}

/*
 * Start k (0-based) draws on the bottle start k-1 left (as_sim_bottle, the
 * rule a live session follows too) and, for a drawn angle, takes the angle
 * from stream k of the seed, so start k's angle does not depend on how
 * many starts ran before it.  The scenario copy is reused: each simulation
 * takes its own copy of the parameters.
 */
static int
campaign_prepare(as_scenario *sc, const as_campaign_opts *o, int k,
                 char *err, size_t errlen)
{
	if (o->angle == AS_ANGLE_RANDOM) {
		rng_state r;

		rng_seed(&r, o->seed, (uint64_t)k);
		if (campaign_set_number(sc, "engine.crank_angle",
		                        CAMPAIGN_FULL_TURN * rng_uniform(&r),
		                        err, errlen) != 0)
			return -1;
	}
	return 0;
}

static void
campaign_refused(as_campaign *c, int start, const as_start_check *chk)
{
	c->refused = start;
	c->refused_by = chk->interlock;
	snprintf(c->refused_why, sizeof c->refused_why, "%s", chk->why);
}

int
as_campaign_run(const as_scenario *sc, const as_campaign_opts *o,
                as_campaign *out, char *err, size_t errlen)
{
	as_scenario *work;
	as_bottle bottle;
	int k, st;

	memset(out, 0, sizeof *out);
	if (o->max_starts < 1) {
		snprintf(err, errlen, "campaign: at most %d starts; give 1 or "
		         "more", o->max_starts);
		return -1;
	}
	out->starts = calloc((size_t)o->max_starts, sizeof out->starts[0]);
	work = as_scenario_dup(sc);
	if (out->starts == NULL || work == NULL) {
		snprintf(err, errlen, "campaign: out of memory");
		goto fail;
	}
	as_bottle_full(sc, &bottle);
	for (k = 0; k < o->max_starts; k++) {
		as_start_result *r = &out->starts[k];
		as_start_check chk;

		/* the low-air level this start meets (searched once it can
		 * matter, then kept in work for the starts after) */
		if (campaign_prepare(work, o, k, err, errlen) != 0 ||
		    study_prepare_at(work, bottle.pressure, err, errlen) != 0)
			goto fail;
		out->sims++;
		st = campaign_start(work, &bottle, o, r, &chk, err, errlen);
		if (st == AS_CAMPAIGN_INTERRUPTED) {
			/* start k+1 did not finish: the table ends before it */
			out->interrupted = 1;
			snprintf(err, errlen, "interrupted after %d of at most %d "
			         "starts", out->n, o->max_starts);
			as_scenario_free(work);
			return AS_CAMPAIGN_INTERRUPTED;
		}
		if (st != 0)
			goto fail;
		if (chk.verdict == AS_START_REFUSED && r->m.started == 0) {
			/* the button would refuse it: no start, the count ends */
			campaign_refused(out, k + 1, &chk);
			break;
		}
		out->n++;
		out->steps += r->steps;
		out->air_used_kg += r->m.air_used_kg;
		out->air_used_m3 += r->m.air_used_m3;
		out->reset_loss_kg += r->reset_loss_kg;
		bottle = r->left;
		if (!r->m.success) {
			out->failed = 1;
			break;
		}
		out->starts_ok++;
		if (chk.verdict == AS_START_REFUSED && k + 1 < o->max_starts) {
			/* made and good, but the rest left the next one refused */
			campaign_refused(out, k + 2, &chk);
			break;
		}
	}
	as_scenario_free(work);
	return 0;
fail:
	as_scenario_free(work);
	as_campaign_free(out);
	return -1;
}
