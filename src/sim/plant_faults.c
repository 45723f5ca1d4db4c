/*
 * plant_faults.c - the plant's fault table: an engine's faults kept for
 * each start of that engine (and handed to its as_sim, where its own
 * fault machinery decides them), and the plant's own (a receiver
 * isolated or leaking, a compressor failed) decided here on the plant's
 * clock (their triggers: plant_fault_when.c).
 *
 * No heap, no global state: the table is plain data inside struct
 * as_plant, so a copy or an image of the plant carries it and goes on
 * bit for bit.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define T_EPS 1e-9           /* s: as plant.c's */

static plant_faults *tab(as_plant *p) { return &p->faults; }
static const plant_faults *ctab(const as_plant *p) { return &p->faults; }

static int
engine_live(const as_sim *s)
{
	const as_metrics *m = as_sim_metrics(s);
	return m->started && !m->ended && as_sim_state(s) != AS_SEQ_STOPPED;
}

/* The first id: above every id the engines' own scenarios gave their
 * faults, so an engine's table never holds one twice. */
static int
first_id(const as_plant *p)
{
	int top = 0;

	for (int i = 0; i < p->d->ne; i++)
		for (int k = 0; k < as_scenario_fault_count(p->d->sc[i]); k++) {
			int id = as_scenario_fault_at(p->d->sc[i], k, NULL);
			if (id > top)
				top = id;
		}
	return top + 1;
}

/* The plant's own fault checked against the plant as it stands. */
static int
check_air(const as_plant *p, const as_plant_fault *pf, char *err,
          size_t errlen)
{
	const as_fault *f = &pf->f;
	int nparts = pf->part == AS_PP_RECEIVER ? p->d->nr : p->d->nc;

	if (!p->coupled) {
		snprintf(err, errlen, "a plant of one engine runs its engine's "
		         "own air plant: use the engine's faults (inject leak "
		         "RATE receiver 1|2; set compressor.mode off)");
		return -1;
	}
	if (pf->index < 0 || pf->index >= nparts ||
	    (pf->part == AS_PP_RECEIVER) != (pf->kind == AS_PF_ISOLATED ||
	                                     pf->kind == AS_PF_LEAK) ||
	    (pf->part == AS_PP_COMPRESSOR) != (pf->kind == AS_PF_FAILED)) {
		snprintf(err, errlen, "no such part of the plant for that fault");
		return -1;
	}
	if (pf->kind == AS_PF_LEAK &&
	    !(f->value >= AS_PLANT_LEAK_MIN && f->value <= AS_PLANT_LEAK_MAX)) {
		snprintf(err, errlen, "leak rate %g kg/s is out of range; allowed "
		         "%g .. %g kg/s", f->value, AS_PLANT_LEAK_MIN,
		         AS_PLANT_LEAK_MAX);
		return -1;
	}
	if (f->trigger == AS_TRIG_AT && f->at < p->t - T_EPS) {
		snprintf(err, errlen, "at %g s is past: the plant is at %.3f s "
		         "(use after T)", f->at, p->t);
		return -1;
	}
	return 0;
}

void
plant_fslot_log(as_plant *p, const plant_fslot *sl, int cleared,
                const char *why)
{
	plant_faults *t = tab(p);
	as_plant_fault_event *e = &t->ev[t->nev % PLANT_FEV_MAX];
	char d[96];

	as_plant_fault_describe(&sl->pf, d, sizeof d);
	memset(e, 0, sizeof *e);
	e->t = p->t;
	e->id = sl->id;
	e->part = sl->pf.part;
	e->index = sl->pf.index;
	e->kind = cleared ? AS_EV_FAULT_CLEARED : AS_EV_FAULT;
	snprintf(e->text, sizeof e->text, "#%d %s%s%s", sl->id, d,
	         cleared ? " " : "", cleared ? why : "");
	if (t->nev < 1 << 30)
		t->nev++;
}

int
as_plant_fault_event_count(const as_plant *p)
{
	return ctab(p)->nev;
}

int
as_plant_fault_event_at(const as_plant *p, int k, as_plant_fault_event *out)
{
	const plant_faults *t = ctab(p);

	if (k < 0 || k >= t->nev || k < t->nev - PLANT_FEV_MAX)
		return -1;
	*out = t->ev[k % PLANT_FEV_MAX];
	return 0;
}

double
as_plant_engine_clock(const as_plant *p, int i)
{
	return i >= 0 && i < p->d->ne ? p->t0[i] : 0.0;
}

void
plant_fslot_activate(as_plant *p, plant_fslot *sl)
{
	sl->state = AS_FAULT_ACTIVE;
	sl->fired++;
	sl->t_applied = p->t;
	sl->t_due = NAN;
	sl->t_clear = sl->pf.f.duration > 0.0 ? p->t + sl->pf.f.duration :
	              INFINITY;
	sl->ev_logged = 0;
	plant_fslot_log(p, sl, 0, "");
}

void
plant_fslot_schedule(as_plant *p, plant_fslot *sl)
{
	const as_fault *f = &sl->pf.f;

	sl->state = AS_FAULT_SCHEDULED;
	sl->t_applied = NAN;
	sl->t_clear = INFINITY;
	sl->t_due = f->trigger == AS_TRIG_AT ? f->at :
	            f->trigger == AS_TRIG_NOW ? p->t : NAN;
	sl->ev_logged = 0;
}

/* An engine's fault into its start: one not yet pressed and never run
 * (a start that has run is made afresh at the button, and gets it
 * then), or one under way whose time for it has not passed. */
static int
engine_add(as_plant *p, const plant_fslot *sl, char *err, size_t errlen)
{
	as_sim *s = p->sim[sl->pf.index];
	const as_fault *f = &sl->pf.f;
	double now = plant_seam_time(s);
	int fresh = !as_sim_metrics(s)->started && now == 0.0;
	int live = engine_live(s);

	if (!fresh && !(live && !(f->trigger == AS_TRIG_AT && f->at < now)))
		return 0;
	return as_sim_fault_add_id(s, sl->id, f, err, errlen) < 0 ? -1 : 0;
}

int
as_plant_fault_add(as_plant *p, const as_plant_fault *pf, char *err,
                   size_t errlen)
{
	plant_faults *t = tab(p);
	plant_fslot *sl;
	char why[400];

	if (t->n == AS_PLANT_MAX_FAULTS) {
		snprintf(err, errlen, "at most %d faults in a plant; 'clear' "
		         "some first", AS_PLANT_MAX_FAULTS);
		return -1;
	}
	if (pf->part == AS_PP_ENGINE) {
		if (pf->kind != AS_PF_ENGINE || pf->index < 0 ||
		    pf->index >= p->d->ne) {
			snprintf(err, errlen, "no such engine in the plant");
			return -1;
		}
		if (as_fault_check(&pf->f, plant_desc_cylinders(p->d, pf->index),
		                   err, errlen) != 0)
			return -1;
	} else if (check_air(p, pf, err, errlen) != 0) {
		return -1;
	}
	if (t->next_id == 0)
		t->next_id = first_id(p);
	if (t->n == 0)
		plant_faults_watch(p);
	sl = &t->slot[t->n];
	memset(sl, 0, sizeof *sl);
	sl->id = t->next_id;
	sl->pf = *pf;
	if (pf->part == AS_PP_ENGINE) {
		sl->state = AS_FAULT_SCHEDULED;
		sl->t_due = sl->t_applied = NAN;
		sl->t_clear = INFINITY;
		if (engine_add(p, sl, why, sizeof why) != 0) {
			snprintf(err, errlen, "%s: %s", p->d->eng[pf->index].name,
			         why);
			return -1;
		}
	} else {
		plant_fslot_schedule(p, sl);
		if (pf->f.trigger == AS_TRIG_NOW)
			plant_fslot_activate(p, sl);
		else if (pf->f.trigger == AS_TRIG_WHEN)
			sl->cond_prev = 0;
	}
	t->n++;
	t->next_id++;
	return sl->id;
}

/* to's table emptied (the faults its description prepared), its
 * engines' starts rid of them: carry puts what from holds in their
 * place. */
static void
faults_empty(as_plant *to)
{
	plant_faults *t = tab(to);

	for (int k = 0; k < t->n; k++)
		if (t->slot[k].pf.part == AS_PP_ENGINE)
			as_sim_fault_clear(to->sim[t->slot[k].pf.index], t->slot[k].id,
			                   NULL, 0);
	t->n = 0;
	t->next_id = 0;
	t->nev = 0;
}

int
plant_faults_prepare(as_plant *p, char *err, size_t errlen)
{
	const as_plant_desc *d = p->d;
	plant_faults *t = tab(p);
	int top = first_id(p);

	for (int k = 0; k < d->nfaults; k++) {
		t->next_id = d->faults[k].id;
		if (as_plant_fault_add(p, &d->faults[k].pf, err, errlen) < 0)
			return -1;
	}
	if (t->next_id < top)
		t->next_id = top;
	return 0;
}

int
plant_faults_carry(as_plant *to, const as_plant *from, char *err,
                   size_t errlen)
{
	const plant_faults *t = ctab(from);

	faults_empty(to);
	for (int k = 0; k < t->n; k++) {
		/* the same id, so that `faults' and `clear ID' read as before */
		tab(to)->next_id = t->slot[k].id;
		if (as_plant_fault_add(to, &t->slot[k].pf, err, errlen) < 0)
			return -1;
	}
	tab(to)->next_id = t->next_id;
	return 0;
}

void
plant_fslot_remove(plant_faults *t, int k)
{
	memmove(&t->slot[k], &t->slot[k + 1],
	        (size_t)(t->n - k - 1) * sizeof t->slot[0]);
	t->n--;
}

int
as_plant_fault_clear(as_plant *p, int id, char *err, size_t errlen)
{
	plant_faults *t = tab(p);
	int removed = 0;

	if (id == -1) {
		/* the table's, and any an engine's scenario gave its start */
		removed = t->n;
		for (int k = 0; k < t->n; k++)
			if (t->slot[k].pf.part != AS_PP_ENGINE &&
			    t->slot[k].state == AS_FAULT_ACTIVE)
				plant_fslot_log(p, &t->slot[k], 1, "cleared");
		for (int i = 0; i < p->d->ne; i++) {
			int own = as_sim_fault_count(p->sim[i]);
			as_fault_info fi;
			for (int k = 0; k < t->n; k++)
				own -= t->slot[k].pf.part == AS_PP_ENGINE &&
				       t->slot[k].pf.index == i &&
				       as_sim_fault_find(p->sim[i], t->slot[k].id,
				                         &fi) == 0;
			if (as_sim_fault_count(p->sim[i]) > 0)
				as_sim_fault_clear(p->sim[i], -1, NULL, 0);
			removed += own;
		}
		t->n = 0;
		return removed;
	}
	for (int k = 0; k < t->n; k++) {
		plant_fslot *sl = &t->slot[k];
		as_fault_info fi;

		if (sl->id != id)
			continue;
		if (sl->pf.part == AS_PP_ENGINE &&
		    as_sim_fault_find(p->sim[sl->pf.index], id, &fi) == 0)
			as_sim_fault_clear(p->sim[sl->pf.index], id, NULL, 0);
		if (sl->pf.part != AS_PP_ENGINE && sl->state == AS_FAULT_ACTIVE)
			plant_fslot_log(p, sl, 1, "cleared");
		plant_fslot_remove(t, k);
		return 1;
	}
	snprintf(err, errlen, "no fault #%d in the plant; 'faults' lists them",
	         id);
	return -1;
}

int as_plant_fault_count(const as_plant *p) { return ctab(p)->n; }

int
as_plant_fault_at(const as_plant *p, int i, as_plant_fault_info *out)
{
	const plant_faults *t = ctab(p);
	const plant_fslot *sl;
	as_fault_info fi;

	if (i < 0 || i >= t->n)
		return -1;
	sl = &t->slot[i];
	memset(out, 0, sizeof *out);
	out->id = sl->id;
	out->pf = sl->pf;
	out->state = sl->state;
	out->t_due = sl->t_due;
	out->t_applied = sl->t_applied;
	out->t_clear = sl->t_clear;
	out->leaked = sl->leaked;
	out->in_start = 1;
	if (sl->pf.part == AS_PP_ENGINE) {
		out->in_start = as_sim_fault_find(p->sim[sl->pf.index], sl->id,
		                                  &fi) == 0;
		if (out->in_start) {
			out->state = fi.state;
			out->t_due = fi.t_due;
			out->t_applied = fi.t_applied;
			out->t_clear = fi.t_clear;
		}
	}
	return sl->id;
}

static int
acting(const plant_fslot *sl, as_plant_part part, int index,
       as_plant_fault_kind kind)
{
	return sl->pf.part == part && sl->pf.index == index &&
	       sl->pf.kind == kind && sl->state == AS_FAULT_ACTIVE;
}

int
as_plant_receiver_isolated(const as_plant *p, int r)
{
	for (int k = 0; k < ctab(p)->n; k++)
		if (acting(&ctab(p)->slot[k], AS_PP_RECEIVER, r, AS_PF_ISOLATED))
			return 1;
	return 0;
}

double
as_plant_receiver_leak(const as_plant *p, int r)
{
	double q = 0.0;

	for (int k = 0; k < ctab(p)->n; k++)
		if (acting(&ctab(p)->slot[k], AS_PP_RECEIVER, r, AS_PF_LEAK))
			q += ctab(p)->slot[k].pf.f.value;
	return q;
}

int
as_plant_compressor_failed(const as_plant *p, int c)
{
	for (int k = 0; k < ctab(p)->n; k++)
		if (acting(&ctab(p)->slot[k], AS_PP_COMPRESSOR, c, AS_PF_FAILED))
			return 1;
	return 0;
}

static unsigned
isolated_mask(const as_plant *p)
{
	unsigned m = 0;

	for (int k = 0; k < ctab(p)->n; k++) {
		const plant_fslot *sl = &ctab(p)->slot[k];
		if (sl->pf.kind == AS_PF_ISOLATED && sl->state == AS_FAULT_ACTIVE)
			m |= 1u << sl->pf.index;
	}
	return m;
}

unsigned
plant_faults_draws(const as_plant *p, int i)
{
	return p->d->eng[i].draws & ~isolated_mask(p);
}

unsigned
plant_faults_charges(const as_plant *p, int c)
{
	if (as_plant_compressor_failed(p, c))
		return 0;
	return p->d->cmp[c].charges & ~isolated_mask(p);
}

/* A leak fades out over the receiver's last 0.2 bar, so that it never
 * takes a receiver below the room's pressure (as an engine's leak). */
#define LEAK_FADE 0.2e5

void
plant_faults_leaks(as_plant *p, double dt, double *out)
{
	plant_faults *t = tab(p);

	for (int k = 0; k < t->n; k++) {
		plant_fslot *sl = &t->slot[k];
		int r = sl->pf.index;
		double pg, m, above, q;

		if (sl->pf.kind != AS_PF_LEAK || sl->state != AS_FAULT_ACTIVE)
			continue;
		as_plant_receiver_state(p, r, &pg, NULL, &m);
		/* the air above the room's pressure still in it after the
		 * draws of this interval */
		above = (m - out[r]) * fmax(pg, 0.0) / (pg + p->p_atm);
		q = sl->pf.f.value * dt * fmin(1.0, fmax(pg, 0.0) / LEAK_FADE);
		q = fmax(0.0, fmin(q, 0.5 * above));
		out[r] += q;
		sl->leaked += q;
		p->books.leaks += q;
	}
}

void
plant_faults_dead_group(const as_plant *p, int i, double *m, double *temp,
                        double *v)
{
	*v = 0.0;
	*temp = p->d->rcv[0].temperature;
	for (int r = 0; r < p->d->nr; r++)
		if (p->d->eng[i].draws & (1u << r)) {
			*v += p->d->rcv[r].volume;
			*temp = p->d->rcv[r].temperature;
		}
	*m = p->p_atm * *v / (p->r_gas * *temp);
}

int
plant_faults_engine_made(as_plant *p, int i, as_sim *s, char *err,
                         size_t errlen)
{
	plant_faults *t = tab(p);

	t->ev_seen[i] = 0;
	for (int k = 0; k < t->n; k++) {
		const plant_fslot *sl = &t->slot[k];
		if (sl->pf.part != AS_PP_ENGINE || sl->pf.index != i)
			continue;
		if (as_sim_fault_add_id(s, sl->id, &sl->pf.f, err, errlen) < 0)
			return -1;
	}
	return 0;
}
