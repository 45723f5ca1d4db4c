/*
 * campaign.c - one start from rest, and consecutive starts from one bottle
 * (Sections 6.7.1 and 6.8.3): each start from rest on the bottle the
 * previous one left (bottle.c: its end pressure, the temperature back at
 * tank.temperature or kept), until a start fails.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "sim/campaign_impl.h"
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

int
campaign_start(const as_scenario *sc, const as_bottle *b,
               int keep_temperature, const as_interrupt_flag *interrupt,
               as_start_result *out, char *err, size_t errlen)
{
	as_sim *s;
	as_sample smp;
	as_status st;

	memset(out, 0, sizeof *out);
	s = as_sim_new_bottle(sc, b, err, errlen);
	if (s == NULL)
		return -1;
	as_sim_set_interrupt(s, interrupt);
	as_sim_sample(s, &smp);
	out->p_start = smp.p_tank;
	out->temp_start = smp.t_tank;
	out->crank_angle = smp.crank_angle;
	if (as_sim_start(s, err, errlen) != 0) {
		as_sim_free(s);
		return -1;
	}
	st = as_sim_run(s, AS_RUN_OUTCOME, 0.0, AS_EV_START, err, errlen);
	if (st >= AS_ERR_STATE) {
		as_sim_free(s);
		memset(out, 0, sizeof *out);
		return st == AS_INTERRUPTED ? AS_CAMPAIGN_INTERRUPTED : -1;
	}
	as_sim_sample(s, &smp);
	out->p_end = smp.p_tank;
	out->temp_end = smp.t_tank;
	out->m = *as_sim_metrics(s);
	out->steps = as_sim_steps(s);
	as_sim_bottle(s, keep_temperature, &out->left);
	as_sim_free(s);
	return 0;
}

int
as_start_once(const as_scenario *sc, as_start_result *out, char *err,
              size_t errlen)
{
	return campaign_start(sc, NULL, 0, NULL, out, err, errlen);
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

		if (campaign_prepare(work, o, k, err, errlen) != 0)
			goto fail;
		out->sims++;
		st = campaign_start(work, &bottle, o->keep_temperature,
		                    o->interrupt, r, err, errlen);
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
		out->n++;
		out->steps += r->steps;
		out->air_used_kg += r->m.air_used_kg;
		out->air_used_m3 += r->m.air_used_m3;
		bottle = r->left;
		if (!r->m.success) {
			out->failed = 1;
			break;
		}
		out->starts_ok++;
	}
	as_scenario_free(work);
	return 0;
fail:
	as_scenario_free(work);
	as_campaign_free(out);
	return -1;
}
