/*
 * plant_rules.c - the simulated figures of the class rules' table for a
 * plant: consecutive starts of each engine alone, of the plant in the
 * worst order of its engines, of the emergency generator from its own
 * receivers; all from the receivers as filled, the compressors off.
 *
 * A start is the operator's: press the button, run to the outcome, and,
 * when the engine ran up, stop it and let it come to rest before the
 * next (the receivers warm back toward the room meanwhile, as they do on
 * board).  A sequence ends at the first start that fails, or that would
 * begin below the engine's least starting pressure on its receivers
 * (campaign.h's search): as_rules_consecutive counts it.
 *
 * Cost.  One plant is made per figure's description and every sequence
 * runs on a duplicate of it (as_plant_dup: no scenario is read again);
 * identical engines (the same scenario, overrides, role and receivers)
 * are one kind, and an engine's figure alone is measured once per kind.
 *
 * The worst order.  The plant's pattern is every main engine making its
 * own count of starts (rules.h's per-engine need) in turn, repeated until
 * a start fails; its order is a permutation of the kinds (engines of one
 * kind are interchangeable).  With at most PR_PERM_KINDS kinds every
 * permutation is tried (hungriest kind first, by its first start's air)
 * and the least count taken; with more, the kinds by their first start's
 * air, hungriest first and last, and the file's order: the least of
 * those three is then an estimate, not a bound.
 */
#include "airstart/plant_rules.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/plant_impl.h"

#define PR_PERM_KINDS 4      /* all permutations up to 4! = 24 */
#define PR_REST_MAX_S 600.0  /* s: an engine that never comes to rest */
#define PR_REST_STEP_S 1.0

typedef struct pr_job {
	as_plant_desc *d;        /* private copy, compressors off */
	as_plant *base;          /* at rest, as filled */
	int decide;              /* stop at the need: pass or fail only */
	const as_interrupt_flag *interrupt;
	int cut;                 /* the interrupt was seen */
	int need[AS_PLANT_MAX_ENGINES];
	as_rules_need nd;
	int kind[AS_PLANT_MAX_ENGINES];  /* engine -> kind (its first engine) */
	as_plant_figures *f;
} pr_job;

/* The receivers engine i draws on, as one: Pa gauge, m3, kg. */
static void
pr_group(const as_plant *p, int i, double *pg, double *vol, double *mass)
{
	double pv = 0.0, v = 0.0, m = 0.0;

	for (int r = 0; r < p->d->nr; r++)
		if (p->d->eng[i].draws & (1u << r)) {
			double g, mr;
			as_plant_receiver_state(p, r, &g, NULL, &mr);
			pv += (g + p->p_atm) * p->d->rcv[r].volume;
			v += p->d->rcv[r].volume;
			m += mr;
		}
	if (pg)
		*pg = v > 0.0 ? pv / v - p->p_atm : 0.0;
	if (vol)
		*vol = v;
	if (mass)
		*mass = m;
}

static int
pr_same_kind(const as_plant_desc *d, int a, int b)
{
	const as_plant_engine *x = &d->eng[a], *y = &d->eng[b];

	if (x->role != y->role || x->draws != y->draws ||
	    strcmp(x->scenario, y->scenario) != 0 || x->nsets != y->nsets)
		return 0;
	for (int k = 0; k < x->nsets; k++)
		if (strcmp(x->sets[k], y->sets[k]) != 0)
			return 0;
	return 1;
}

/* Engine i's least starting pressure on its receivers as one. */
static int
pr_least(pr_job *j, int i, char *err, size_t errlen)
{
	as_scenario *sc = as_scenario_dup(j->d->sc[i]);
	double vol, pg, m, pa = 0.0;
	char num[64], tk[64];
	int rc;

	if (sc == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	/* the receivers as one, at their temperature as filled */
	pr_group(j->base, i, &pg, &vol, &m);
	snprintf(num, sizeof num, "%.17g m3", vol);
	snprintf(tk, sizeof tk, "%.17g K", (pg + j->base->p_atm) * vol /
	         (m * j->base->r_gas));
	rc = as_scenario_set(sc, "tank.count", "1", err, errlen);
	if (rc == 0)
		rc = as_scenario_set(sc, "tank.volume", num, err, errlen);
	if (rc == 0)
		rc = as_scenario_set(sc, "tank.temperature", tk, err, errlen);
	if (rc == 0)
		rc = as_least_start_pressure(sc, &pa, err, errlen);
	as_scenario_free(sc);
	j->f->p_least[i] = pa;
	return rc;
}

/* Engine i comes to rest after its start (stopped when it ran up). */
static int
pr_rest(as_plant *p, int i, char *err, size_t errlen)
{
	char why[200];

	if (as_sim_state(p->sim[i]) == AS_SEQ_RUNNING &&
	    as_sim_stop(p->sim[i], why, sizeof why) != 0) {
		snprintf(err, errlen, "%s: %s", p->d->eng[i].name, why);
		return -1;
	}
	for (double t = 0.0; t < PR_REST_MAX_S; t += PR_REST_STEP_S) {
		/* at rest as the turning interlock reads it (the shaft held
		 * by friction), not by a speed near 0: it rocks through 0 */
		if (as_sim_refusing_interlock(p->sim[i]) != AS_IL_TURNING)
			return 0;
		if (as_plant_run(p, PR_REST_STEP_S, err, errlen) != AS_OK)
			return -1;
	}
	snprintf(err, errlen, "%s: not at rest %g s after its start",
	         p->d->eng[i].name, PR_REST_MAX_S);
	return -1;
}

/* One start of engine i: s->ok and s->p_after.  A start refused (an
 * interlock) or from below the least pressure is not made: not ok. */
static int
pr_start(pr_job *j, as_plant *p, int i, as_rules_start *s, char *err,
         size_t errlen)
{
	char why[300];
	double before;

	s->engine = i;
	s->ok = 0;
	pr_group(p, i, &before, NULL, NULL);
	s->p_after = before;
	if (before < j->f->p_least[i] ||
	    as_plant_start(p, i, why, sizeof why) != 0)
		return 0;
	j->f->sims++;
	if (as_plant_run_outcome(p, err, errlen) != AS_OK)
		return -1;
	s->ok = as_sim_metrics(p->sim[i])->success;
	pr_group(p, i, &s->p_after, NULL, NULL);
	if (s->ok && pr_rest(p, i, err, errlen) != 0)
		return -1;
	return 0;
}

/* Consecutive starts of the pattern pat[0..n) repeated, at most limit,
 * from the plant as filled. */
static int
pr_sequence(pr_job *j, const int *pat, int n, int limit, double *air_first,
            char *err, size_t errlen)
{
	as_rules_start seq[AS_PLANT_RULES_MAX_STARTS];
	as_plant *p = as_plant_dup(j->base);
	double p0, m0, m1;
	int k, rc = 0;

	if (p == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	pr_group(p, pat[0], &p0, NULL, &m0);
	for (k = 0; k < limit && rc == 0; k++) {
		if (j->interrupt != NULL && *j->interrupt) {
			snprintf(err, errlen, "interrupted");
			j->cut = 1;
			rc = -1;
			break;
		}
		rc = pr_start(j, p, pat[k % n], &seq[k], err, errlen);
		if (k == 0 && air_first) {
			pr_group(p, pat[0], NULL, NULL, &m1);
			*air_first = m0 - m1;
		}
		if (rc == 0 && !seq[k].ok) {
			k++;
			break;
		}
	}
	as_plant_free(p);
	if (rc != 0)
		return -1;
	/* the least pressures are in each start's ok already */
	return as_rules_consecutive(seq, k, p0, -INFINITY, j->d->ne, NULL);
}

static int
pr_limit(const pr_job *j, int need)
{
	int lim = j->decide ? need : AS_PLANT_RULES_MAX_STARTS;
	return lim < AS_PLANT_RULES_MAX_STARTS ? lim : AS_PLANT_RULES_MAX_STARTS;
}

/* Every engine's figure alone, measured once per kind. */
static int
pr_alone(pr_job *j, char *err, size_t errlen)
{
	for (int i = 0; i < j->d->ne; i++) {
		int k = j->kind[i];
		if (k != i) {
			j->f->starts[i] = j->f->starts[k];
			j->f->air_first[i] = j->f->air_first[k];
			continue;
		}
		int n = pr_sequence(j, &i, 1, pr_limit(j, j->need[i]),
		                    &j->f->air_first[i], err, errlen);
		if (n < 0)
			return -1;
		j->f->starts[i] = n;
	}
	return 0;
}

/* The pattern of the kinds in order ord[0..nk): each main engine of a
 * kind its count of starts. */
static int
pr_pattern(const pr_job *j, const int *ord, int nk, int *pat,
           int *engines, int *ne)
{
	int n = 0;

	*ne = 0;
	for (int a = 0; a < nk; a++)
		for (int i = 0; i < j->d->ne; i++) {
			if (j->kind[i] != ord[a])
				continue;
			engines[(*ne)++] = i;
			for (int s = 0; s < j->need[i] &&
			     n < AS_PLANT_RULES_MAX_STARTS; s++)
				pat[n++] = i;
		}
	return n;
}

/* Try one order of the kinds; keep it when it gives fewer starts. */
static int
pr_try(pr_job *j, const int *ord, int nk, char *err, size_t errlen)
{
	int pat[AS_PLANT_RULES_MAX_STARTS], eng[AS_PLANT_MAX_ENGINES], ne;
	int n = pr_pattern(j, ord, nk, pat, eng, &ne);

	if (n == 0)
		return 0;
	int c = pr_sequence(j, pat, n, pr_limit(j, j->nd.main_total), NULL,
	                    err, errlen);
	if (c < 0)
		return -1;
	j->f->orders_tried++;
	if (j->f->plant_starts < 0 || c < j->f->plant_starts) {
		j->f->plant_starts = c;
		j->f->n_order = ne;
		memcpy(j->f->worst_order, eng, sizeof eng[0] * (size_t)ne);
	}
	return 0;
}

/* Next permutation of a[0..n) in lexicographic order; 0 after the last. */
static int
pr_next_perm(int *a, int n)
{
	int i = n - 2, k = n - 1;

	while (i >= 0 && a[i] >= a[i + 1])
		i--;
	if (i < 0)
		return 0;
	while (a[k] <= a[i])
		k--;
	int x = a[i]; a[i] = a[k]; a[k] = x;
	for (int lo = i + 1, hi = n - 1; lo < hi; lo++, hi--) {
		x = a[lo]; a[lo] = a[hi]; a[hi] = x;
	}
	return 1;
}

/* The kinds by their first start's air, hungriest first (ties: file). */
static void
pr_by_air(const pr_job *j, int *kinds, int nk)
{
	for (int a = 1; a < nk; a++)
		for (int b = a; b > 0 && j->f->air_first[kinds[b]] >
		     j->f->air_first[kinds[b - 1]]; b--) {
			int x = kinds[b]; kinds[b] = kinds[b - 1]; kinds[b - 1] = x;
		}
}

static int
pr_worst_order(pr_job *j, char *err, size_t errlen)
{
	int kinds[AS_PLANT_MAX_ENGINES], nk = 0;

	j->f->plant_starts = -1;
	for (int i = 0; i < j->d->ne; i++)
		if (j->kind[i] == i && j->d->eng[i].role != AS_ROLE_EMERGENCY)
			kinds[nk++] = i;
	if (nk == 0)
		return 0;
	/* hungriest first: the likeliest worst, tried first, so that a
	 * decision (decide) is made after one sequence when it fails */
	pr_by_air(j, kinds, nk);
	if (nk <= PR_PERM_KINDS) {
		int idx[PR_PERM_KINDS], ord[PR_PERM_KINDS];
		for (int a = 0; a < nk; a++)
			idx[a] = a;
		do {
			for (int a = 0; a < nk; a++)
				ord[a] = kinds[idx[a]];
			if (pr_try(j, ord, nk, err, errlen) != 0)
				return -1;
			if (j->decide && j->f->plant_starts < j->nd.main_total)
				return 0;
		} while (pr_next_perm(idx, nk));
		return 0;
	}
	if (pr_try(j, kinds, nk, err, errlen) != 0)
		return -1;
	for (int lo = 0, hi = nk - 1; lo < hi; lo++, hi--) {
		int x = kinds[lo]; kinds[lo] = kinds[hi]; kinds[hi] = x;
	}
	if (pr_try(j, kinds, nk, err, errlen) != 0)
		return -1;
	for (int a = 0, k = 0; a < j->d->ne; a++)  /* the file's order */
		if (j->kind[a] == a && j->d->eng[a].role != AS_ROLE_EMERGENCY)
			kinds[k++] = a;
	return pr_try(j, kinds, nk, err, errlen);
}

/* The private copy the figures run on: every compressor off. */
static as_plant_desc *
pr_desc(const as_plant_desc *d, char *err, size_t errlen)
{
	as_plant_desc *c = as_plant_desc_dup(d);

	if (c == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	c->nc = 0;
	for (int i = 0; i < c->ne; i++)
		if (as_scenario_set(c->sc[i], "compressor.mode", "off", err,
		                    errlen) != 0) {
			as_plant_desc_free(c);
			return NULL;
		}
	return c;
}

static int
pr_setup(pr_job *j, const as_plant_desc *d, char *err, size_t errlen)
{
	as_plant_role roles[AS_PLANT_MAX_ENGINES];

	for (int i = 0; i < d->ne; i++) {
		roles[i] = d->eng[i].role;
		j->kind[i] = i;
		for (int k = 0; k < i; k++)
			if (pr_same_kind(d, k, i)) {
				j->kind[i] = j->kind[k];
				break;
			}
	}
	if (as_rules_starts_needed(&d->rules, roles, d->ne, j->need,
	                           &j->nd) != 0) {
		snprintf(err, errlen, "an engine's role is none of the four");
		return -1;
	}
	if ((j->d = pr_desc(d, err, errlen)) == NULL)
		return -1;
	if ((j->base = as_plant_new(j->d, err, errlen)) == NULL)
		return -1;
	for (int i = 0; i < d->ne; i++) {
		if (j->kind[i] != i) {
			j->f->p_least[i] = j->f->p_least[j->kind[i]];
			continue;
		}
		if (pr_least(j, i, err, errlen) != 0)
			return -1;
	}
	return 0;
}

int
as_plant_figures_sim(const as_plant_desc *d, int decide,
                     const as_interrupt_flag *interrupt, as_plant_figures *f,
                     char *err, size_t errlen)
{
	pr_job j;
	int rc;

	memset(f, 0, sizeof *f);
	memset(&j, 0, sizeof j);
	f->n_engines = d->ne;
	f->plant_starts = AS_RULES_NOT_SIMULATED;
	j.f = f;
	j.decide = decide;
	j.interrupt = interrupt;
	rc = pr_setup(&j, d, err, errlen);
	if (rc == 0)
		rc = pr_alone(&j, err, errlen);
	if (rc == 0)
		rc = pr_worst_order(&j, err, errlen);
	if (rc == 0 && f->plant_starts < 0)
		f->plant_starts = AS_RULES_NOT_SIMULATED;
	as_plant_free(j.base);
	as_plant_desc_free(j.d);
	return j.cut ? AS_CAMPAIGN_INTERRUPTED : rc;
}

/* Receiver r belongs to the emergency generator: only emergency
 * generators draw on it (and one does). */
static int
pr_emergency_receiver(const as_plant_desc *d, int r)
{
	int em = 0;

	for (int i = 0; i < d->ne; i++)
		if (d->eng[i].draws & (1u << r)) {
			if (d->eng[i].role != AS_ROLE_EMERGENCY)
				return 0;
			em = 1;
		}
	return em;
}

int
as_plant_rules_table(const as_plant_desc *d, const as_plant_figures *f,
                     as_rules_table *t, char *err, size_t errlen)
{
	as_plant_role roles[AS_PLANT_MAX_ENGINES];
	const char *names[AS_PLANT_MAX_ENGINES];
	as_rules_receiver rc[AS_PLANT_MAX_RECEIVERS];
	as_rules_compressor cp[AS_PLANT_MAX_COMPRESSORS];
	as_rules_plant p = { 0 };
	as_rules_figures fig = { 0 };
	double r_gas, kappa, p_atm, rho;
	as_sim *s0;

	if ((s0 = as_sim_new(d->sc[0], err, errlen)) == NULL)
		return -1;
	plant_seam_air_consts(s0, &r_gas, &kappa, &p_atm, &rho);
	as_sim_free(s0);
	for (int i = 0; i < d->ne; i++) {
		roles[i] = d->eng[i].role;
		names[i] = d->eng[i].name;
	}
	for (int r = 0; r < d->nr; r++)
		rc[r] = (as_rules_receiver){ d->rcv[r].volume, d->rcv[r].pressure,
		        d->rcv[r].temperature, pr_emergency_receiver(d, r) };
	for (int c = 0; c < d->nc; c++) {
		int em = d->cmp[c].charges != 0;
		for (int r = 0; r < d->nr; r++)
			if ((d->cmp[c].charges & (1u << r)) && !rc[r].emergency)
				em = 0;
		cp[c] = (as_rules_compressor){ d->cmp[c].rate, em };
	}
	p = (as_rules_plant){ d->ne, roles, names, d->nr, rc, d->nc, cp,
	                      p_atm, p_atm / (r_gas * rho) };
	if (f) {
		fig.starts = f->starts;
		fig.plant_starts = f->plant_starts;
	} else {
		fig.plant_starts = AS_RULES_NOT_SIMULATED;
	}
	return as_rules_check(&d->rules, &p, f ? &fig : NULL, t, err, errlen);
}
