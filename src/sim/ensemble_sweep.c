/*
 * ensemble_sweep.c - a sweep over an ensemble: the whole sweep once per
 * member, on the member's copy of the scenario, one member after another
 * (the sweep's rows already fill the threads), and each grid point's
 * figures kept per member for their spread.
 */
#include "airstart/ensemble.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/ensemble_impl.h"
#include "sim/sweep_impl.h"

/* Runs done over the whole ensemble for the caller's progress. */
typedef struct ens_sweep_prog {
	const as_ens_opts *o;
	int member;
} ens_sweep_prog;

static void
ens_sweep_progress(void *ud, int done, int total)
{
	ens_sweep_prog *p = ud;

	p->o->progress(p->o->ud, p->member * total + done,
	               p->o->members * total);
}

/* Member i's figures at every point of the sweep it has just run. */
static void
ens_sweep_keep(const as_sweep *sw, as_ens_sweep *out, int i)
{
	for (int g = 0; g < out->points; g++) {
		double *f = out->fig + ((size_t)i * (size_t)out->points +
		                        (size_t)g) * AS_ENS_SW_NFIG;
		as_sweep_summary s;

		as_sweep_summarize_point(sw, g, &s);
		f[AS_ENS_SW_SUCCESS] = s.starts > 0 ? s.success_rate : NAN;
		f[AS_ENS_SW_AIR] = s.air_kg[1];
		f[AS_ENS_SW_FUEL_ON] = s.t_fuel_on_s[1];
		f[AS_ENS_SW_STARTS_OK] = sw->campaign ? s.starts_ok[1] : NAN;
	}
}

int
as_ens_sweep_run(as_sweep *sw, const as_ens_opts *o,
                 as_ens_member_fn on_member, void *ud, as_ens_sweep *out,
                 char *err, size_t errlen)
{
	as_scenario *base = sw->base;
	ens_sweep_prog prog = { o, 0 };
	int st = 0;

	memset(out, 0, sizeof *out);
	if (as_ens_check(o, err, errlen) != 0)
		return -1;
	if (sw->shard_n > 1) {
		snprintf(err, errlen, "--ensemble runs the whole sweep per member; "
		         "it does not take --shard");
		return -1;
	}
	as_ens_table(o, &out->nbounds);
	out->factor = ens_factors(o, o->members);
	if (out->factor == NULL) {
		snprintf(err, errlen, "ensemble: out of memory");
		return -1;
	}
	for (int i = 0; i < o->members && st == 0; i++) {
		double *f = out->factor + (size_t)i * (size_t)out->nbounds;
		as_scenario *m = as_ens_member(base, o, i, NULL, err, errlen);

		if (m == NULL) {
			st = -1;
			break;
		}
		sw->base = m;
		prog.member = i;
		st = as_sweep_run(sw, o->progress != NULL ? ens_sweep_progress :
		                  NULL, &prog, err, errlen);
		sw->base = base;
		as_scenario_free(m);
		if (st != 0)
			break;   /* an interrupted member is not one of the answers */
		if (out->fig == NULL) {
			out->points = as_sweep_points(sw);
			out->fig = calloc((size_t)o->members * (size_t)out->points *
			                  AS_ENS_SW_NFIG, sizeof *out->fig);
			if (out->fig == NULL) {
				snprintf(err, errlen, "ensemble: out of memory");
				st = -1;
				break;
			}
		}
		ens_sweep_keep(sw, out, i);
		out->n = i + 1;
		if (on_member != NULL && on_member(ud, i, f, sw) != 0) {
			snprintf(err, errlen, "ensemble: stopped at member %d", i + 1);
			st = -1;
		}
	}
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		snprintf(err, errlen, "interrupted after %d of %d members", out->n,
		         o->members);
		out->interrupted = 1;
	}
	return st;
}

double
as_ens_sweep_fig(const as_ens_sweep *s, int i, int g, int k)
{
	return s->fig[((size_t)i * (size_t)s->points + (size_t)g) *
	              AS_ENS_SW_NFIG + (size_t)k];
}

void
as_ens_sweep_free(as_ens_sweep *s)
{
	free(s->factor);
	free(s->fig);
	memset(s, 0, sizeof *s);
}
