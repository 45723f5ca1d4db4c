/*
 * plant_fault_check.c - the plant's fault table as read back from an
 * image (plant_image.c), checked field by field before the plant uses
 * it: a file is input like any other.
 */
#include "sim/plant_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sim/faults.h"

static int
bad(char *why, size_t len, int k, const char *what)
{
	snprintf(why, len, "fault %d: %s", k + 1, what);
	return -1;
}

/* The part and kind name something the plant has. */
static int
part_valid(const as_plant_fault *pf, const as_plant_desc *d)
{
	switch (pf->part) {
	case AS_PP_ENGINE:
		return pf->kind == AS_PF_ENGINE && pf->index >= 0 &&
		       pf->index < d->ne;
	case AS_PP_RECEIVER:
		return (pf->kind == AS_PF_ISOLATED || pf->kind == AS_PF_LEAK) &&
		       pf->index >= 0 && pf->index < d->nr;
	case AS_PP_COMPRESSOR:
		return pf->kind == AS_PF_FAILED && pf->index >= 0 &&
		       pf->index < d->nc;
	default:
		return 0;
	}
}

/* The trigger's own fields (an engine checks its faults' on its own). */
static int
trigger_valid(const as_fault *f)
{
	if (!(f->duration >= 0.0 && f->duration <= 1e6))
		return 0;
	switch (f->trigger) {
	case AS_TRIG_NOW:
		return 1;
	case AS_TRIG_AT:
		return f->at >= 0.0 && f->at <= 1e6;
	case AS_TRIG_ON:
		return (int)f->on >= 0 && f->on < AS_EV_COUNT &&
		       f->on != AS_EV_FAULT && f->on != AS_EV_FAULT_CLEARED &&
		       f->at >= 0.0 && f->at <= 1e6;
	case AS_TRIG_WHEN:
		return faults_when_check(&f->when, NULL, 0) == 0;
	default:
		return 0;
	}
}

/* The state of one of the plant's own on the plant's clock at now. */
static int
state_valid(const plant_fslot *sl, double now)
{
	switch (sl->state) {
	case AS_FAULT_SCHEDULED:
		return isnan(sl->t_due) || (sl->t_due >= 0.0 && sl->t_due <= 2e6);
	case AS_FAULT_ARMED:
		return isfinite(sl->t_due) && sl->t_due >= 0.0 && sl->t_due <= 2e6;
	case AS_FAULT_ACTIVE:
		return isfinite(sl->t_applied) && sl->t_applied >= 0.0 &&
		       sl->t_applied <= now && !isnan(sl->t_clear) &&
		       sl->t_clear >= sl->t_applied;
	default:
		return 0;
	}
}

/* The log's kept events: parts of this plant, times not past now. */
static int
log_valid(const plant_faults *t, const as_plant_desc *d, double now)
{
	if (t->nev < 0)
		return 0;
	for (int k = t->nev > PLANT_FEV_MAX ? t->nev - PLANT_FEV_MAX : 0;
	     k < t->nev; k++) {
		const as_plant_fault_event *e = &t->ev[k % PLANT_FEV_MAX];
		int n = e->part == AS_PP_RECEIVER ? d->nr :
		        e->part == AS_PP_COMPRESSOR ? d->nc : -1;
		if (e->index < 0 || e->index >= n || e->id < 1 ||
		    (e->kind != AS_EV_FAULT && e->kind != AS_EV_FAULT_CLEARED) ||
		    !(isfinite(e->t) && e->t >= 0.0 && e->t <= now) ||
		    memchr(e->text, '\0', sizeof e->text) == NULL)
			return 0;
	}
	return 1;
}

int
plant_faults_valid(const plant_faults *t, const as_plant_desc *d,
                   double now, char *why, size_t len)
{
	if (t->n < 0 || t->n > AS_PLANT_MAX_FAULTS) {
		snprintf(why, len, "%d faults; allowed 0 .. %d", t->n,
		         AS_PLANT_MAX_FAULTS);
		return -1;
	}
	if (t->next_id < 0 || t->next_id > 1000000 || (t->n > 0 &&
	    t->next_id <= t->slot[t->n - 1].id)) {
		snprintf(why, len, "the faults' next id %d", t->next_id);
		return -1;
	}
	for (int i = 0; i < AS_PLANT_MAX_ENGINES; i++)
		if (t->ev_seen[i] < 0 || (i >= d->ne && t->ev_seen[i] != 0)) {
			snprintf(why, len, "the faults' count of engine events");
			return -1;
		}
	if (!(isfinite(t->t_seen) && t->t_seen >= 0.0 && t->t_seen <= now))
		return bad(why, len, -1, "the time its pressures were read");
	for (int r = 0; r < AS_PLANT_MAX_RECEIVERS; r++)
		if (!isfinite(t->pg_seen[r]) || !isfinite(t->dpg[r]))
			return bad(why, len, -1, "a receiver's pressure as read");
	if (!log_valid(t, d, now)) {
		snprintf(why, len, "the faults' log");
		return -1;
	}
	for (int k = 0; k < t->n; k++) {
		const plant_fslot *sl = &t->slot[k];
		const as_plant_fault *pf = &sl->pf;

		if (sl->id < 1 || (k > 0 && sl->id <= t->slot[k - 1].id))
			return bad(why, len, k, "ids not rising");
		if (!part_valid(pf, d))
			return bad(why, len, k, "names no part of this plant");
		if (pf->part == AS_PP_ENGINE) {
			if (as_fault_check(&pf->f, plant_desc_cylinders(d, pf->index),
			                   why, len) != 0)
				return -1;
			if (!trigger_valid(&pf->f))
				return bad(why, len, k, "its trigger");
			continue;
		}
		if (pf->kind == AS_PF_LEAK && !(pf->f.value >= AS_PLANT_LEAK_MIN &&
		                                 pf->f.value <= AS_PLANT_LEAK_MAX))
			return bad(why, len, k, "a leak rate out of range");
		if (!trigger_valid(&pf->f))
			return bad(why, len, k, "its trigger");
		if (!state_valid(sl, now))
			return bad(why, len, k, "its state and times");
		if (!(isfinite(sl->leaked) && sl->leaked >= 0.0) ||
		    (sl->cond_prev != 0 && sl->cond_prev != 1) || sl->fired < 0)
			return bad(why, len, k, "what it has done");
	}
	return 0;
}
