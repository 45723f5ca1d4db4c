/*
 * plant_make.c - making a plant's engines, once: the plant's base (its
 * description, each engine's scenario as the plant runs it, and every
 * engine at rest as the plant was made), shared by every copy of the
 * plant and every plant `reset' makes again from it.
 *
 * Why a base.  Making an engine is dear beside running one: a copy of
 * its scenario (75 KB) with the plant's receivers set in it, the checks
 * of its parameters, its model (the crank table, the catalogue: 120 KB)
 * and its state at rest.  A plant was made afresh at every reset and
 * copied whole (its description with every engine's scenario, 400 KB for
 * four) at every command that runs it; it cost as much as the start it
 * was made for.  Nothing of that changes while the plant runs, so it is
 * made once and shared: a copy of the plant or a plant at rest again
 * copies only each engine's state (25 KB).
 *
 * Engines of equal scenarios (four generator sets of one file) share
 * one prepared scenario and one model, and the second and later are
 * copies of the first at rest: as_sim_new_like makes the same bytes from
 * the same scenario on the same bottle, so a copy is that engine made.
 *
 * Shared by reference counting with C11 atomics, as the model is
 * (model.h says why): a copy of a plant may be freed in another thread.
 * Nothing in a base is written after plant_base_new returns.
 */
#include "sim/plant_impl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/param_check.h"
#include "sim/scenario_impl.h"

static int
popcount(unsigned x)
{
	int n = 0;
	for (; x; x &= x - 1)
		n++;
	return n;
}

/* A parameter of the prepared scenario set, the checks between
 * parameters left to prepared_scenario, which runs them once on the whole
 * (each set checking them cost more than making the engine's tables). */
static int
set_text(as_scenario *sc, const char *name, const char *value, char *err,
         size_t errlen)
{
	return scenario_set_text(sc, name, value, 0, err, errlen);
}

static int set_num(as_scenario *sc, const char *name, double v,
                   const char *unit, char *err, size_t errlen)
{
	char buf[64];
	snprintf(buf, sizeof buf, "%.17g %s", v, unit);
	return set_text(sc, name, buf, err, errlen);
}

/* The one engine's scenario with the plant's receivers and compressor as
 * its own (at most two receivers; the compressors' rates added). */
static int
own_air(const as_plant_desc *d, as_scenario *sc, char *err, size_t errlen)
{
	const as_plant_engine *e = &d->eng[0];
	int k = 0, rc = 0;
	double rate = 0.0;
	const as_plant_compressor *first = NULL;

	if (popcount(e->draws) > 2) {
		snprintf(err, errlen, "engine %s: an engine alone draws on at most "
		         "two receivers", e->name);
		return -1;
	}
	rc |= set_text(sc, "tank.count", popcount(e->draws) == 2 ? "2" : "1",
	               err, errlen);
	for (int r = 0; r < d->nr && rc == 0; r++) {
		const as_plant_receiver *rv = &d->rcv[r];
		const char *pre = k == 0 ? "tank" : "tank2";
		char n[32];
		if (!(e->draws & (1u << r)))
			continue;
		snprintf(n, sizeof n, "%s.volume", pre);
		rc |= set_num(sc, n, rv->volume, "m3", err, errlen);
		snprintf(n, sizeof n, "%s.pressure", pre);
		rc |= set_num(sc, n, rv->pressure / 1e5, "bar", err, errlen);
		if (k == 0)
			rc |= set_num(sc, "tank.temperature", rv->temperature, "K",
			              err, errlen);
		k++;
	}
	for (int c = 0; c < d->nc; c++)
		if (d->cmp[c].charges & e->draws) {
			rate += d->cmp[c].rate;
			if (first == NULL)
				first = &d->cmp[c];
		}
	if (first != NULL && rc == 0) {
		rc |= set_num(sc, "compressor.rate", rate * 3600.0, "m3/h", err,
		              errlen);
		/* unchecked, the pair in either order: the check between
		 * them (cut-in below cut-out) comes once both are set */
		rc |= set_num(sc, "compressor.cut_out", first->cut_out / 1e5, "bar",
		              err, errlen) |
		      set_num(sc, "compressor.cut_in", first->cut_in / 1e5, "bar",
		              err, errlen);
		rc |= set_text(sc, "compressor.mode", "auto", err, errlen);
	}
	if (popcount(e->draws) == 2 && rc == 0)
		rc |= set_text(sc, "tank.selector", "both", err, errlen);
	return rc ? -1 : 0;
}

/* Engine i's scenario as the plant runs it: in a plant of more than one,
 * one receiver of its own (the plant's boundary) and no compressor; alone,
 * the plant's receivers and compressors as its own.  NULL with why. */
static as_scenario *
prepared_scenario(const as_plant_desc *d, int i, char *err, size_t errlen)
{
	as_scenario *sc = as_scenario_dup(d->sc[i]);
	const as_param_info *names[PARAM_CHECK_NAMES + 1];
	int rc;

	if (sc == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (d->ne > 1)
		rc = (set_text(sc, "tank.count", "1", err, errlen) |
		      set_text(sc, "compressor.mode", "off", err, errlen));
	else
		rc = own_air(d, sc, err, errlen);
	/* the whole prepared scenario checked once, as a start checks it */
	if (rc == 0)
		rc = params_check(&sc->p, names, err, errlen);
	if (rc != 0) {
		as_scenario_free(sc);
		return NULL;
	}
	return sc;
}

/* The engine an earlier one of the same scenario is, or -1: the same
 * bytes make the same prepared scenario and the same engine at rest (in
 * a plant of more than one every engine is prepared alike; a plant of
 * one has no earlier engine). */
static int
equal_before(const as_plant_desc *d, int i)
{
	for (int j = 0; j < i; j++)
		if (memcmp(d->sc[j], d->sc[i], sizeof *d->sc[i]) == 0)
			return j;
	return -1;
}

void
plant_base_unref(plant_base *b)
{
	if (b == NULL ||
	    atomic_fetch_sub_explicit(&b->refs, 1, memory_order_acq_rel) != 1)
		return;
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++) {
		as_sim_free(b->rest[i]);
		as_scenario_free(b->own[i]);
	}
	as_plant_desc_free(b->d);
	free(b);
}

plant_base *
plant_base_ref(plant_base *b)
{
	atomic_fetch_add_explicit(&b->refs, 1, memory_order_relaxed);
	return b;
}

as_sim *
plant_base_sim(const plant_base *b, int i, const as_bottle *bt,
               const as_sim *like, char *err, size_t errlen)
{
	const as_plant_desc *d = b->d;
	char e2[400];
	as_sim *s;

	/* the model of an earlier engine of the same scenario file, when no
	 * other is offered (as_sim_new_like shares it only if it is the
	 * model this scenario builds) */
	for (int j = 0; j < i && like == NULL; j++)
		if (strcmp(d->eng[j].scenario, d->eng[i].scenario) == 0)
			like = b->rest[j];
	s = as_sim_new_like(b->prep[i], bt, like, e2, sizeof e2);
	if (s == NULL)
		snprintf(err, errlen, "engine %s: %s", d->eng[i].name, e2);
	return s;
}

plant_base *
plant_base_new(const as_plant_desc *d, int at_rest, char *err,
               size_t errlen)
{
	plant_base *b = calloc(1, sizeof *b);
	char e2[400];

	if (b == NULL || (b->d = as_plant_desc_dup(d)) == NULL) {
		free(b);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	atomic_init(&b->refs, 1);
	for (int i = 0; i < d->ne; i++) {
		int j = equal_before(b->d, i);

		if (j >= 0) {
			b->prep[i] = b->prep[j];
			continue;
		}
		if ((b->own[i] = prepared_scenario(b->d, i, e2, sizeof e2)) ==
		    NULL) {
			snprintf(err, errlen, "engine %s: %s", d->eng[i].name, e2);
			plant_base_unref(b);
			return NULL;
		}
		b->prep[i] = b->own[i];
	}
	for (int i = 0; i < d->ne && at_rest; i++) {
		int j = equal_before(b->d, i);

		b->rest[i] = j >= 0 ? as_sim_dup(b->rest[j]) :
		             plant_base_sim(b, i, NULL, NULL, err, errlen);
		if (b->rest[i] == NULL) {
			if (j >= 0)
				snprintf(err, errlen, "out of memory");
			plant_base_unref(b);
			return NULL;
		}
	}
	return b;
}

/* The engines by name (the order the plant sums their draws in). */
static void
sort_by_name(as_plant *p)
{
	const as_plant_desc *d = p->d;

	for (int i = 0; i < d->ne; i++)
		p->order[i] = i;
	for (int i = 1; i < d->ne; i++)
		for (int j = i; j > 0 && strcmp(d->eng[p->order[j - 1]].name,
		                                d->eng[p->order[j]].name) > 0; j--) {
			int x = p->order[j];
			p->order[j] = p->order[j - 1];
			p->order[j - 1] = x;
		}
}

as_plant *
plant_from_base(plant_base *b)
{
	const as_plant_desc *d = b->d;
	as_plant *p = calloc(1, sizeof *p);

	if (p == NULL)
		return NULL;
	p->base = plant_base_ref(b);
	p->d = d;
	p->coupled = d->ne > 1;
	sort_by_name(p);
	for (int i = 0; i < d->ne; i++) {
		if ((p->sim[i] = as_sim_dup(b->rest[i])) == NULL) {
			as_plant_free(p);
			return NULL;
		}
		plant_engine_at_clock(p, i);
	}
	plant_seam_air_consts(p->sim[0], &p->r_gas, &p->kappa, &p->p_atm,
	                      &p->rho_atm);
	for (int r = 0; r < d->nr; r++) {
		p->r[r].temp = d->rcv[r].temperature;
		p->r[r].m = (d->rcv[r].pressure + p->p_atm) * d->rcv[r].volume /
		            (p->r_gas * p->r[r].temp);
	}
	return p;
}

as_plant *
as_plant_new(const as_plant_desc *d, char *err, size_t errlen)
{
	plant_base *b = plant_base_new(d, 1, err, errlen);
	as_plant *p;

	if (b == NULL)
		return NULL;
	p = plant_from_base(b);
	plant_base_unref(b);
	if (p == NULL)
		snprintf(err, errlen, "out of memory");
	/* the faults its file prepares ([faults]) */
	if (p != NULL && plant_faults_prepare(p, err, errlen) != 0) {
		as_plant_free(p);
		return NULL;
	}
	return p;
}

as_plant *
as_plant_at_rest(const as_plant *p, char *err, size_t errlen)
{
	as_plant *q;

	/* a plant read from an image has no engines at rest kept: made as
	 * as_plant_new makes them, once, for this and its later resets */
	if (p->base->rest[0] == NULL)
		q = as_plant_new(p->d, err, errlen);
	else if ((q = plant_from_base(p->base)) == NULL)
		snprintf(err, errlen, "out of memory");
	/* the instructor's faults stay prepared, as a single engine's do */
	if (q != NULL && plant_faults_carry(q, p, err, errlen) != 0) {
		as_plant_free(q);
		return NULL;
	}
	return q;
}
