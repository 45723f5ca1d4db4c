/*
 * sizing.c - class-rule sizing: the smallest starting-air bottle that
 * gives N consecutive successful starts from a given pressure (six for a
 * non-reversible propulsion engine, three per generator set, twelve for a
 * reversible engine: the user gives N), by bisection on the real campaign.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/campaign_impl.h"
#include "sim/scenario_impl.h"

#define SIZE_V_MIN 0.001   /* m3, the parameter table's least tank.volume */

typedef struct size_job {
	as_scenario *sc;       /* working copy at the start pressure */
	const as_size_opts *o;
	as_campaign_opts co;   /* max_starts = N: stop once N held */
	as_size_result *res;
} size_job;

/* Starts that volume v gives (at most N), or -1 on an error or when
 * interrupted (res->interrupted then set). */
static int
size_starts(size_job *j, double v, char *err, size_t errlen)
{
	as_campaign c;
	int n, st;

	if (campaign_set_number(j->sc, "tank.volume", v, err, errlen) != 0)
		return -1;
	st = as_campaign_run(j->sc, &j->co, &c, err, errlen);
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		j->res->sims += c.sims;
		j->res->interrupted = 1;
		as_campaign_free(&c);
		return -1;
	}
	if (st != 0)
		return -1;
	j->res->campaigns++;
	j->res->sims += c.sims;
	n = c.starts_ok;
	as_campaign_free(&c);
	if (j->res->nprobes < AS_SIZE_PROBES) {
		as_size_probe *p = &j->res->probe[j->res->nprobes++];

		p->volume = v;
		p->starts = n;
	}
	return n;
}

/*
 * Find lo < hi with N failing at lo and holding at hi.  From the
 * scenario's volume: halve while N holds (down to the table's least
 * volume, which then is the answer with nothing failing), or double while
 * it fails (up to v_max, beyond which the rule cannot be met).
 * Returns 1 bracketed, 0 not possible, -1 error.
 */
static int
size_bracket(size_job *j, double v0, double *lo, double *hi, char *err,
             size_t errlen)
{
	int n = size_starts(j, v0, err, errlen), want = j->o->starts;

	if (n < 0)
		return -1;
	if (n >= want) {
		*hi = v0;
		for (;;) {
			double v = fmax(*hi / 2, SIZE_V_MIN);

			if (v >= *hi) {
				*lo = 0;
				return 1;
			}
			if ((n = size_starts(j, v, err, errlen)) < 0)
				return -1;
			if (n < want) {
				*lo = v;
				return 1;
			}
			*hi = v;
		}
	}
	*lo = v0;
	for (;;) {
		double v = fmin(*lo * 2, j->o->v_max);

		if (v <= *lo) {
			j->res->starts_at_max = n;
			return 0;
		}
		if ((n = size_starts(j, v, err, errlen)) < 0)
			return -1;
		if (n >= want) {
			*hi = v;
			return 1;
		}
		*lo = v;
		j->res->starts_at_max = n;
	}
}

void
as_size_opts_default(as_size_opts *o, int starts)
{
	memset(o, 0, sizeof *o);
	o->starts = starts;
	o->p_from = NAN;
	o->tol = 0.001;
	o->v_max = 100.0;
	as_campaign_opts_default(&o->campaign);
}

int
as_size_run(const as_scenario *sc, const as_size_opts *o,
            as_size_result *out, char *err, size_t errlen)
{
	size_job j;
	double lo, hi, v0;
	int st;

	memset(out, 0, sizeof *out);
	if (o->starts < 1 || !(o->tol >= AS_SIZE_TOL_MIN) ||
	    !(o->v_max >= SIZE_V_MIN)) {
		snprintf(err, errlen, "size: need N >= 1 starts, a tolerance "
		         ">= %g l and a volume limit >= 1 l", AS_SIZE_TOL_MIN * 1e3);
		return -1;
	}
	j.o = o;
	j.res = out;
	j.co = o->campaign;
	j.co.max_starts = o->starts;
	j.sc = as_scenario_dup(sc);
	if (j.sc == NULL) {
		snprintf(err, errlen, "size: out of memory");
		return -1;
	}
	if (!isnan(o->p_from) &&
	    campaign_set_number(j.sc, "tank.pressure", o->p_from, err,
	                        errlen) != 0)
		goto fail;
	v0 = fmin(fmax(sc->p.tank_volume, SIZE_V_MIN), o->v_max);
	st = size_bracket(&j, v0, &lo, &hi, err, errlen);
	if (st < 0)
		goto fail;
	if (st == 1) {
		/* lo == 0: even the least volume holds, nothing to halve */
		while (lo > 0 && hi - lo > o->tol) {
			double mid = 0.5 * (lo + hi);
			int n = size_starts(&j, mid, err, errlen);

			if (n < 0)
				goto fail;
			if (n >= o->starts)
				hi = mid;
			else
				lo = mid;
		}
		out->found = 1;
		out->volume = hi;
		out->volume_fail = lo;
	}
	as_scenario_free(j.sc);
	return 0;
fail:
	as_scenario_free(j.sc);
	if (out->interrupted) {
		/* what completed: the campaigns and their simulations */
		snprintf(err, errlen, "interrupted after %d campaigns (%ld "
		         "simulations)", out->campaigns, out->sims);
		out->found = 0;
		return AS_CAMPAIGN_INTERRUPTED;
	}
	memset(out, 0, sizeof *out);
	return -1;
}
