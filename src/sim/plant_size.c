/*
 * plant_size.c - `size --plant': the least volume of the main receivers,
 * all equal, that makes every line of the class rules' table pass, by
 * bisection on the simulated figures (plant_rules.c), and its spread over
 * an ensemble of drawn catalogues.
 *
 * The lines and the volume.  The starts lines (each engine alone, the
 * plant in the worst order) grow with the volume; the charge-time line is
 * linear in it and gets worse, so it gives a largest volume
 * (v_charge_max) computed, not searched; the counts of receivers and
 * compressors and the emergency generator's own air do not move with it.
 * So: the table at the plant's own volume says whether a line no volume
 * changes fails (then no volume is found); the starts lines are then
 * bracketed (halving or doubling from the plant's volume) and bisected,
 * each evaluation stopping its sequences at what the line needs (enough
 * to decide); the answer is the bisection's upper end, and
 * the line deciding it is the one that fails at its lower end.  Found
 * only when it is within v_charge_max.  The starts are taken to grow
 * with the volume (more air never makes a start fail).
 */
#include "airstart/plant_rules.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/ensemble_impl.h"
#include "sim/plant_impl.h"

#define PS_V_MIN 0.001   /* m3: the least tank.volume a scenario takes */

int
as_plant_main_receiver(const as_plant_desc *d, int r)
{
	for (int i = 0; i < d->ne; i++)
		if ((d->eng[i].draws & (1u << r)) &&
		    d->eng[i].role != AS_ROLE_EMERGENCY)
			return 1;
	return 0;
}

as_plant_desc *
as_plant_desc_with_volume(const as_plant_desc *d, double v)
{
	as_plant_desc *c = as_plant_desc_dup(d);

	if (c == NULL)
		return NULL;
	for (int r = 0; r < c->nr; r++)
		if (as_plant_main_receiver(d, r))
			c->rcv[r].volume = v;
	return c;
}

/* A line a volume moves: an engine's or the plant's starts, the charge
 * time; the others are counts of the plant's parts (and the emergency
 * generator's, whose receivers are not sized here). */
static int
ps_moves(const as_plant_desc *d, const as_rule_line *l)
{
	if (l->rule == AS_RULE_CHARGE_TIME)
		return 1;
	if (strcmp(l->unit, "starts") != 0)
		return 0;
	return l->engine < 0 || d->eng[l->engine].role != AS_ROLE_EMERGENCY;
}

/* The table at volume v (decide as as_plant_figures_sim). */
static int
ps_table(const as_plant_desc *d, double v, int decide, as_rules_table *t,
         as_plant_size *s, const as_interrupt_flag *intr, char *err,
         size_t errlen)
{
	as_plant_desc *c = as_plant_desc_with_volume(d, v);
	as_plant_figures f;
	int rc;

	if (c == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	rc = as_plant_figures_sim(c, decide, intr, &f, err, errlen);
	if (rc == AS_CAMPAIGN_INTERRUPTED)
		s->interrupted = 1;
	if (rc == 0)
		rc = as_plant_rules_table(c, &f, t, err, errlen);
	as_plant_desc_free(c);
	s->evaluations++;
	s->sims += f.sims;
	return rc != 0 ? -1 : 0;
}

/* The first starts line that fails in t, or NULL. */
static const as_rule_line *
ps_short(const as_plant_desc *d, const as_rules_table *t)
{
	for (int i = 0; i < t->n; i++)
		if (t->line[i].verdict == AS_RULE_FAIL &&
		    t->line[i].rule != AS_RULE_CHARGE_TIME &&
		    ps_moves(d, &t->line[i]))
			return &t->line[i];
	return NULL;
}

/* 1: the starts pass at v, 0: one fails (*why its text), -1: error. */
static int
ps_passes(const as_plant_desc *d, double v, as_plant_size *s, char *why,
          const as_interrupt_flag *intr, char *err, size_t errlen)
{
	as_rules_table t;
	const as_rule_line *l;

	if (ps_table(d, v, 1, &t, s, intr, err, errlen) != 0)
		return -1;
	l = ps_short(d, &t);
	if (l != NULL && why != NULL)
		snprintf(why, AS_RULES_WHAT_MAX, "%s", l->what);
	return l == NULL;
}

/* The plant's own main volume (the largest of them), and the charge
 * line's limit from the table at that volume. */
static int
ps_fixed(const as_plant_desc *d, as_plant_size *s, double *v0,
         const as_interrupt_flag *intr, char *err, size_t errlen)
{
	as_rules_table t;

	*v0 = 0.0;
	for (int r = 0; r < d->nr; r++)
		if (d->rcv[r].volume > *v0)
			*v0 = d->rcv[r].volume;
	if (ps_table(d, *v0, 1, &t, s, intr, err, errlen) != 0)
		return -1;
	s->v_charge_max = INFINITY;
	for (int i = 0; i < t.n; i++) {
		const as_rule_line *l = &t.line[i];
		if (l->rule == AS_RULE_CHARGE_TIME && isfinite(l->figure) &&
		    l->figure > 0)  /* linear in the volume */
			s->v_charge_max = *v0 * l->required / l->figure;
		else if (l->rule == AS_RULE_CHARGE_TIME)
			s->v_charge_max = 0.0;  /* no compressor charges them */
		if (l->verdict == AS_RULE_FAIL && !ps_moves(d, l)) {
			snprintf(s->deciding, sizeof s->deciding, "%s", l->what);
			snprintf(s->why, sizeof s->why, "'%s' fails at every "
			         "volume of the main receivers", l->what);
			return 1;
		}
	}
	return 0;
}

/* lo failing and hi passing around the answer; 1 when found, 0 when not
 * (s says why), -1 on an error. */
static int
ps_bracket(const as_plant_desc *d, double v0, double *lo, double *hi,
           as_plant_size *s, const as_interrupt_flag *intr, char *err,
           size_t errlen)
{
	int ok = ps_passes(d, v0, s, s->deciding, intr, err, errlen);

	if (ok < 0)
		return -1;
	*lo = *hi = v0;
	/* passing: halve until a volume fails (its line decides) */
	while (ok == 1) {
		*hi = *lo;
		if (*lo <= PS_V_MIN) {  /* the least volume does it */
			*lo = 0.0;
			return 1;
		}
		*lo = fmax(*lo / 2.0, PS_V_MIN);
		if ((ok = ps_passes(d, *lo, s, s->deciding, intr, err,
		                    errlen)) < 0)
			return -1;
		if (ok == 0)
			return 1;
	}
	/* failing: double until one passes */
	while (ok == 0) {
		*lo = *hi;
		if (*hi >= AS_PLANT_SIZE_V_MAX) {
			snprintf(s->why, sizeof s->why, "'%s' fails even at %g m3 "
			         "per receiver", s->deciding, AS_PLANT_SIZE_V_MAX);
			return 0;
		}
		*hi = fmin(*hi * 2.0, AS_PLANT_SIZE_V_MAX);
		char why[AS_RULES_WHAT_MAX];
		if ((ok = ps_passes(d, *hi, s, why, intr, err, errlen)) < 0)
			return -1;
		if (ok == 0)
			snprintf(s->deciding, sizeof s->deciding, "%s", why);
	}
	return 1;
}

int
as_plant_size_run(const as_plant_desc *d, const as_interrupt_flag *intr,
                  as_plant_size *s, char *err, size_t errlen)
{
	char why[AS_RULES_WHAT_MAX];
	double v0, lo, hi;
	int rc;

	memset(s, 0, sizeof *s);
	if ((rc = ps_fixed(d, s, &v0, intr, err, errlen)) != 0)
		return rc > 0 ? 0 : s->interrupted ? AS_CAMPAIGN_INTERRUPTED : -1;
	if ((rc = ps_bracket(d, v0, &lo, &hi, s, intr, err, errlen)) <= 0)
		return rc == 0 ? 0 : s->interrupted ? AS_CAMPAIGN_INTERRUPTED : -1;
	while (hi - lo > AS_PLANT_SIZE_TOL * hi) {
		double mid = 0.5 * (lo + hi);
		int ok = ps_passes(d, mid, s, why, intr, err, errlen);
		if (ok < 0)
			return s->interrupted ? AS_CAMPAIGN_INTERRUPTED : -1;
		if (ok) {
			hi = mid;
		} else {
			lo = mid;
			snprintf(s->deciding, sizeof s->deciding, "%s", why);
		}
	}
	s->volume = hi;
	s->v_lo = lo;
	if (hi > s->v_charge_max) {
		snprintf(s->why, sizeof s->why, "the starts need %.3f m3 per "
		         "receiver, the charge time allows at most %.3f m3: no "
		         "volume meets both", hi, s->v_charge_max);
		return 0;
	}
	s->found = 1;
	return 0;
}

/* ---- the ensemble ---- */

typedef struct ps_ens {
	const as_plant_desc *d;
	const as_ens_opts *o;
	as_ens_size *out;
	long *sims;
	char (*err)[256];
	unsigned char *failed;
} ps_ens;

/* d with member i's draw applied to every engine's scenario. */
static as_plant_desc *
ps_member(const ps_ens *e, int i, char *err, size_t errlen)
{
	as_plant_desc *c = as_plant_desc_dup(e->d);

	if (c == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	for (int k = 0; k < c->ne; k++) {
		as_scenario *m = as_ens_member(e->d->sc[k], e->o, i, NULL, err,
		                               errlen);
		if (m == NULL) {
			as_plant_desc_free(c);
			return NULL;
		}
		as_scenario_free(c->sc[k]);
		c->sc[k] = m;
	}
	return c;
}

static int
ps_ens_job(void *ud, int i)
{
	ps_ens *e = ud;
	as_plant_desc *c = ps_member(e, i, e->err[i], sizeof e->err[i]);
	as_plant_size s;
	int rc;

	if (c == NULL) {
		e->failed[i] = 1;
		return -1;
	}
	rc = as_plant_size_run(c, e->o->interrupt, &s, e->err[i],
	                       sizeof e->err[i]);
	as_plant_desc_free(c);
	if (rc == AS_CAMPAIGN_INTERRUPTED)
		return rc;   /* not done: the pool counts the members before it */
	if (rc != 0) {
		e->failed[i] = 1;
		return -1;
	}
	e->out->volume[i] = s.found ? s.volume : INFINITY;
	e->sims[i] = s.sims;
	return 0;
}

int
as_plant_size_ensemble(const as_plant_desc *d, const as_ens_opts *o,
                       as_ens_size *out, char *err, size_t errlen)
{
	size_t n = (size_t)o->members;
	unsigned char *done;
	ps_ens e = { d, o, out, NULL, NULL, NULL };
	int lead, rc = 0;

	memset(out, 0, sizeof *out);
	if (as_ens_check(o, err, errlen) != 0)
		return -1;
	as_ens_table(o, &out->nbounds);
	out->factor = ens_factors(o, o->members);
	out->volume = calloc(n, sizeof *out->volume);
	done = calloc(n, 1);
	e.sims = calloc(n, sizeof *e.sims);
	e.err = calloc(n, sizeof *e.err);
	e.failed = calloc(n, 1);
	if (!out->factor || !out->volume || !done || !e.sims || !e.err ||
	    !e.failed) {
		snprintf(err, errlen, "ensemble: out of memory");
		rc = -1;
		goto out;
	}
	lead = ens_pool_run(o->members, o->threads, ps_ens_job, &e, done,
	                    o->interrupt, o->progress, o->ud);
	out->n = lead;
	for (int i = 0; i < lead; i++) {
		if (e.failed[i]) {
			snprintf(err, errlen, "member %d: %s", i + 1, e.err[i]);
			rc = -1;
			goto out;
		}
		out->sims += e.sims[i];
		out->found += isfinite(out->volume[i]);
	}
	if (lead < o->members) {
		out->interrupted = 1;
		snprintf(err, errlen, "interrupted after %d of %d members", lead,
		         o->members);
		rc = AS_CAMPAIGN_INTERRUPTED;
	}
out:
	free(done);
	free(e.sims);
	free(e.err);
	free(e.failed);
	if (rc == -1)
		as_ens_size_free(out);
	return rc;
}
