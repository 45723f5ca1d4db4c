/*
 * plant_fault_when.c - when the plant's own faults act: each
 * synchronisation interval the engines' new events arm the faults
 * waiting for one, the conditions are looked at (the plant's time, the
 * part's pressure, the events logged), what is due applies and what has
 * run its time goes; and the interval is cut short to land on the next
 * time a fault applies or ends.
 */
#include "sim/plant_impl.h"

#include <math.h>

#define T_EPS 1e-9           /* s: as plant.c's */

static plant_faults *tab(as_plant *p) { return &p->faults; }
static const plant_faults *ctab(const as_plant *p) { return &p->faults; }

/* What the condition of a plant's fault reads as "bottle": the
 * receiver's own gauge pressure, or the lowest a compressor charges. */
static double
bottle_of(const as_plant *p, const as_plant_fault *pf)
{
	double low = INFINITY, pg;

	if (pf->part == AS_PP_RECEIVER) {
		as_plant_receiver_state(p, pf->index, &pg, NULL, NULL);
		return pg;
	}
	for (int r = 0; r < p->d->nr; r++)
		if (p->d->cmp[pf->index].charges & (1u << r)) {
			as_plant_receiver_state(p, r, &pg, NULL, NULL);
			low = fmin(low, pg);
		}
	return low;
}

static int
atom_holds(const as_plant *p, const plant_fslot *sl, const as_cond *c)
{
	double x;

	if (c->var == AS_CV_EVENT)
		return (sl->ev_logged >> c->ev) & 1u;
	x = c->var == AS_CV_TIME ? p->t : bottle_of(p, &sl->pf);
	switch (c->op) {
	case AS_OP_LT: return x < c->value;
	case AS_OP_GT: return x > c->value;
	case AS_OP_LE: return x <= c->value;
	default: return x >= c->value;
	}
}

/* An or of and-groups, as the engine's conditions read. */
static int
cond_holds(const as_plant *p, const plant_fslot *sl)
{
	const as_fault_when *w = &sl->pf.f.when;
	int any = 0, group = 1;

	for (int k = 0; k < w->n; k++) {
		if (k > 0 && w->atom[k].or_before) {
			any |= group;
			group = 1;
		}
		group &= atom_holds(p, sl, &w->atom[k]);
	}
	return any | group;
}

/* The engines' events logged since last looked at: the faults waiting
 * for one arm (on EVENT + DELAY: due that long after the event, on the
 * plant's clock) and the conditions remember it. */
static void
read_events(as_plant *p)
{
	plant_faults *t = tab(p);

	for (int i = 0; i < p->d->ne; i++) {
		int n = as_sim_event_count(p->sim[i]);

		for (; t->ev_seen[i] < n; t->ev_seen[i]++) {
			const as_event *e = as_sim_event_at(p->sim[i], t->ev_seen[i]);
			for (int k = 0; k < t->n; k++) {
				plant_fslot *sl = &t->slot[k];
				if (sl->pf.part == AS_PP_ENGINE)
					continue;
				sl->ev_logged |= 1u << e->kind;
				if (sl->pf.f.trigger == AS_TRIG_ON &&
				    sl->state == AS_FAULT_SCHEDULED &&
				    e->kind == sl->pf.f.on) {
					sl->state = AS_FAULT_ARMED;
					sl->t_due = p->t0[i] + e->t + sl->pf.f.at;
				}
			}
		}
	}
}

/* One fault of the plant's own at the plant's time: 1 when it changed
 * what acts; *gone when it expired for good. */
static int
step_one(as_plant *p, plant_fslot *sl, int *gone)
{
	const as_fault *f = &sl->pf.f;
	int was = sl->state == AS_FAULT_ACTIVE, now;

	*gone = 0;
	if (sl->state == AS_FAULT_ACTIVE && sl->t_clear <= p->t + T_EPS) {
		if (f->trigger == AS_TRIG_WHEN && f->when.every) {
			plant_fslot_schedule(p, sl);
			sl->cond_prev = cond_holds(p, sl);
		} else {
			*gone = 1;
		}
		return 1;
	}
	if (f->trigger == AS_TRIG_WHEN) {
		now = cond_holds(p, sl);
		if (now && !sl->cond_prev &&
		    (sl->state != AS_FAULT_ACTIVE || f->when.every) &&
		    (sl->fired == 0 || f->when.every))
			plant_fslot_activate(p, sl);
		sl->cond_prev = now;
	} else if ((sl->state == AS_FAULT_SCHEDULED ||
	            sl->state == AS_FAULT_ARMED) && isfinite(sl->t_due) &&
	           sl->t_due <= p->t + T_EPS) {
		plant_fslot_activate(p, sl);
	}
	return was != (sl->state == AS_FAULT_ACTIVE);
}

int
plant_faults_step(as_plant *p)
{
	plant_faults *t = tab(p);
	int changed = 0, gone;

	if (t->n == 0)
		return 0;
	read_events(p);
	for (int k = 0; k < t->n; k++) {
		if (t->slot[k].pf.part == AS_PP_ENGINE)
			continue;
		changed |= step_one(p, &t->slot[k], &gone);
		if (gone)
			plant_fslot_remove(t, k--);
	}
	return changed;
}

double
plant_faults_dt(const as_plant *p, double dt)
{
	const plant_faults *t = ctab(p);

	for (int k = 0; k < t->n; k++) {
		const plant_fslot *sl = &t->slot[k];
		double at = sl->state == AS_FAULT_ACTIVE ? sl->t_clear : sl->t_due;
		if (sl->pf.part != AS_PP_ENGINE && isfinite(at) &&
		    at > p->t + T_EPS && at < p->t + dt)
			dt = at - p->t;
	}
	return dt;
}
