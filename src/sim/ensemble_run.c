/*
 * ensemble_run.c - a campaign and a bottle sizing over an ensemble: each
 * member's copy of the scenario runs the ordinary campaign or sizing, in
 * parallel on the member pool, its answer into its own slot.
 */
#include "airstart/ensemble.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/ensemble_impl.h"

typedef struct ens_job {
	const as_scenario *sc;
	const as_ens_opts *o;
	const as_campaign_opts *co;   /* campaign; NULL for size */
	as_size_opts so;              /* size, its interrupt the ensemble's */
	as_ens_campaign *c;
	as_ens_size *s;
	long *sims;                   /* per member, added up after */
	char (*err)[256];             /* per member */
	unsigned char *failed;        /* per member: could not run */
} ens_job;

/* A job's status for the pool, its failure noted for ens_run. */
static int
ens_status(ens_job *j, int i, int st)
{
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED)
		j->failed[i] = 1;
	return st;
}

static int
ens_campaign_job(void *ud, int i)
{
	ens_job *j = ud;
	as_scenario *m = as_ens_member(j->sc, j->o, i, NULL, j->err[i],
	                               sizeof j->err[i]);
	as_campaign_opts co = *j->co;
	as_campaign c;
	double ok_air = 0.0;
	int st;

	if (m == NULL)
		return ens_status(j, i, -1);
	co.interrupt = j->o->interrupt;
	st = as_campaign_run(m, &co, &c, j->err[i], sizeof j->err[i]);
	as_scenario_free(m);
	if (st == 0) {
		for (int k = 0; k < c.n; k++)
			if (c.starts[k].m.success)
				ok_air += c.starts[k].m.air_used_kg;
		j->c->starts_ok[i] = c.starts_ok;
		j->c->starts[i] = c.n;
		j->c->air_kg[i] = c.air_used_kg;
		j->c->air_per_start_kg[i] = c.starts_ok > 0 ?
		                            ok_air / c.starts_ok : NAN;
		j->sims[i] = c.sims;
	}
	as_campaign_free(&c);
	return ens_status(j, i, st);
}

static int
ens_size_job(void *ud, int i)
{
	ens_job *j = ud;
	as_scenario *m = as_ens_member(j->sc, j->o, i, NULL, j->err[i],
	                               sizeof j->err[i]);
	as_size_result r;
	int st;

	if (m == NULL)
		return ens_status(j, i, -1);
	st = as_size_run(m, &j->so, &r, j->err[i], sizeof j->err[i]);
	as_scenario_free(m);
	if (st == 0 && r.interrupted)
		st = AS_CAMPAIGN_INTERRUPTED;
	if (st == 0) {
		j->s->volume[i] = r.found ? r.volume : INFINITY;
		j->sims[i] = r.sims;
	}
	return ens_status(j, i, st);
}

/* Run the job over the members; 0, -1 (the lowest member's error) or
 * AS_CAMPAIGN_INTERRUPTED; *n gets the members completed. */
static int
ens_run(ens_job *j, ens_job_fn fn, int *n, long *sims, char *err,
        size_t errlen)
{
	int members = j->o->members, lead;
	unsigned char *done = calloc((size_t)members, 1);

	j->sims = calloc((size_t)members, sizeof j->sims[0]);
	j->err = calloc((size_t)members, sizeof j->err[0]);
	j->failed = calloc((size_t)members, 1);
	if (done == NULL || j->sims == NULL || j->err == NULL ||
	    j->failed == NULL) {
		free(done);
		free(j->sims);
		free(j->err);
		free(j->failed);
		snprintf(err, errlen, "ensemble: out of memory");
		return -1;
	}
	lead = ens_pool_run(members, j->o->threads, fn, j, done,
	                    j->o->interrupt, j->o->progress, j->o->ud);
	*n = lead;
	*sims = 0;
	for (int i = 0; i < members; i++) {
		if (j->failed[i] && i < lead) {
			snprintf(err, errlen, "member %d: %s", i + 1, j->err[i]);
			*n = 0;
			lead = -1;
			break;
		}
		*sims += i < lead ? j->sims[i] : 0;
	}
	free(done);
	free(j->sims);
	free(j->err);
	free(j->failed);
	if (lead < 0)
		return -1;
	if (lead < members) {
		snprintf(err, errlen, "interrupted after %d of %d members", lead,
		         members);
		return AS_CAMPAIGN_INTERRUPTED;
	}
	return 0;
}

int
as_ens_campaign_run(const as_scenario *sc, const as_campaign_opts *co,
                    const as_ens_opts *o, as_ens_campaign *out, char *err,
                    size_t errlen)
{
	size_t n = (size_t)o->members;
	ens_job j;
	int st;

	memset(out, 0, sizeof *out);
	if (as_ens_check(o, err, errlen) != 0)
		return -1;
	as_ens_table(o, &out->nbounds);
	out->factor = ens_factors(o, o->members);
	out->starts_ok = calloc(n, sizeof *out->starts_ok);
	out->starts = calloc(n, sizeof *out->starts);
	out->air_kg = calloc(n, sizeof *out->air_kg);
	out->air_per_start_kg = calloc(n, sizeof *out->air_per_start_kg);
	if (out->factor == NULL || out->starts_ok == NULL ||
	    out->starts == NULL || out->air_kg == NULL ||
	    out->air_per_start_kg == NULL) {
		as_ens_campaign_free(out);
		snprintf(err, errlen, "ensemble: out of memory");
		return -1;
	}
	memset(&j, 0, sizeof j);
	j.sc = sc;
	j.o = o;
	j.co = co;
	j.c = out;
	st = ens_run(&j, ens_campaign_job, &out->n, &out->sims, err, errlen);
	out->interrupted = st == AS_CAMPAIGN_INTERRUPTED;
	return st;
}

void
as_ens_campaign_free(as_ens_campaign *c)
{
	free(c->factor);
	free(c->starts_ok);
	free(c->starts);
	free(c->air_kg);
	free(c->air_per_start_kg);
	memset(c, 0, sizeof *c);
}

int
as_ens_size_run(const as_scenario *sc, const as_size_opts *so,
                const as_ens_opts *o, as_ens_size *out, char *err,
                size_t errlen)
{
	ens_job j;
	int st;

	memset(out, 0, sizeof *out);
	if (as_ens_check(o, err, errlen) != 0)
		return -1;
	as_ens_table(o, &out->nbounds);
	out->factor = ens_factors(o, o->members);
	out->volume = calloc((size_t)o->members, sizeof *out->volume);
	if (out->factor == NULL || out->volume == NULL) {
		as_ens_size_free(out);
		snprintf(err, errlen, "ensemble: out of memory");
		return -1;
	}
	memset(&j, 0, sizeof j);
	j.sc = sc;
	j.o = o;
	j.so = *so;
	j.so.campaign.interrupt = o->interrupt;
	j.s = out;
	st = ens_run(&j, ens_size_job, &out->n, &out->sims, err, errlen);
	for (int i = 0; i < out->n; i++)
		out->found += isfinite(out->volume[i]);
	out->interrupted = st == AS_CAMPAIGN_INTERRUPTED;
	return st;
}

void
as_ens_size_free(as_ens_size *s)
{
	free(s->factor);
	free(s->volume);
	memset(s, 0, sizeof *s);
}
