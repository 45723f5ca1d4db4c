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
	/* an interval cut to land on a time (plant_faults_dt) lands there
	 * to within rounding: the time has come, as the engine's located
	 * crossing says */
	if (c->var == AS_CV_TIME && (c->op == AS_OP_GT || c->op == AS_OP_GE))
		return x >= c->value - T_EPS;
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
		plant_fslot_log(p, sl, 1, "expired");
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

/* Each receiver's pressure now and its rate since last looked at. */
static void
read_pressures(as_plant *p)
{
	plant_faults *t = tab(p);
	double pg, span = p->t - t->t_seen;

	if (!(span > T_EPS) && t->t_seen != 0.0)
		return;
	for (int r = 0; r < p->d->nr; r++) {
		as_plant_receiver_state(p, r, &pg, NULL, NULL);
		t->dpg[r] = span > T_EPS ? (pg - t->pg_seen[r]) / span : 0.0;
		t->pg_seen[r] = pg;
	}
	t->t_seen = p->t;
}

void
plant_faults_watch(as_plant *p)
{
	plant_faults *t = tab(p);

	for (int r = 0; r < p->d->nr; r++) {
		as_plant_receiver_state(p, r, &t->pg_seen[r], NULL, NULL);
		t->dpg[r] = 0.0;
	}
	t->t_seen = p->t;
}

int
plant_faults_step(as_plant *p)
{
	plant_faults *t = tab(p);
	int changed = 0, gone;

	if (t->n == 0)
		return 0;
	read_events(p);
	read_pressures(p);
	for (int k = 0; k < t->n; k++) {
		if (t->slot[k].pf.part == AS_PP_ENGINE)
			continue;
		changed |= step_one(p, &t->slot[k], &gone);
		if (gone)
			plant_fslot_remove(t, k--);
	}
	return changed;
}

/* The shortest interval a predicted crossing cuts: a prediction a little
 * short lands again this far on, not in ever smaller steps. */
#define DT_CROSS_MIN 1e-3    /* s */

/* s from now until receiver r's pressure, going at its last rate,
 * reaches value from the side c does not hold on; INFINITY when it is
 * not heading there. */
static double
crossing_in(const plant_faults *t, int r, const as_cond *c)
{
	double x = t->pg_seen[r], v = t->dpg[r];
	int falls = c->op == AS_OP_LT || c->op == AS_OP_LE;

	if (falls && v < 0.0 && x > c->value)
		return (x - c->value) / -v;
	if (!falls && v > 0.0 && x < c->value)
		return (c->value - x) / v;
	return INFINITY;
}

/* s from now until an atom of sl's condition comes true, as far as the
 * clock and the receivers' last rates say (an event cannot be
 * foreseen); INFINITY when none will. */
static double
cond_due_in(const as_plant *p, const plant_fslot *sl)
{
	const as_fault_when *w = &sl->pf.f.when;
	const plant_faults *t = ctab(p);
	double in = INFINITY;

	for (int k = 0; k < w->n; k++) {
		const as_cond *c = &w->atom[k];
		if (c->var == AS_CV_TIME && (c->op == AS_OP_GT ||
		                             c->op == AS_OP_GE) &&
		    c->value > p->t + T_EPS)
			in = fmin(in, c->value - p->t);
		else if (c->var == AS_CV_BOTTLE && sl->pf.part == AS_PP_RECEIVER)
			in = fmin(in, fmax(crossing_in(t, sl->pf.index, c),
			                   DT_CROSS_MIN));
		else if (c->var == AS_CV_BOTTLE)
			for (int r = 0; r < p->d->nr; r++)
				if (p->d->cmp[sl->pf.index].charges & (1u << r))
					in = fmin(in, fmax(crossing_in(t, r, c),
					                   DT_CROSS_MIN));
	}
	return in;
}

double
plant_faults_dt(const as_plant *p, double dt)
{
	const plant_faults *t = ctab(p);

	for (int k = 0; k < t->n; k++) {
		const plant_fslot *sl = &t->slot[k];
		double at = sl->state == AS_FAULT_ACTIVE ? sl->t_clear : sl->t_due;
		if (sl->pf.part == AS_PP_ENGINE)
			continue;
		if (isfinite(at) && at > p->t + T_EPS && at < p->t + dt)
			dt = at - p->t;
		/* a condition yet to come true: the interval ends where it
		 * will, as the engine locates its own conditions' crossings */
		if (sl->pf.f.trigger == AS_TRIG_WHEN &&
		    (sl->state != AS_FAULT_ACTIVE || sl->pf.f.when.every) &&
		    (sl->fired == 0 || sl->pf.f.when.every)) {
			double in = cond_due_in(p, sl);
			if (in < dt)
				dt = in;
		}
	}
	return dt;
}
