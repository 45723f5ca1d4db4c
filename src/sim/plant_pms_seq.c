/*
 * plant_pms_seq.c - the sequence under way on a plant, step by step
 * (pms.h): the PMS's blackout or the operator's presses, living in the
 * plant (as_plant.run) and advanced with the plant's clock.  A decision
 * interval is the plant's synchronisation interval, or less to land on a
 * staggered press or on the time a view asks for; the decisions are
 * plant_pms.c's, the record plant_pms_log.c's.  as_plant_blackout is this
 * run to its end: one implementation, whether a view runs it at once or
 * lets its clock bring it.
 */
#include "sim/plant_pms_impl.h"
#include "airstart/plant_faults.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"

#define T_EPS 1e-9   /* s */

static void
outcome_init(as_pms_outcome *o, const as_plant *p, const as_pms *pms)
{
	memset(o, 0, sizeof *o);
	o->nengines = p->d->ne;
	o->nreceivers = p->d->nr;
	o->needed = pms->needed;
	o->nstandby = pms->nstandby;
	o->t_first = o->t_last = NAN;
	for (int i = 0; i < p->d->ne; i++)
		o->eng[i].t_run = NAN;
}

pms_run *
pms_run_of(as_plant *p)
{
	pms_run *b = p->run;

	if (b != NULL) {
		b->p = p;
		b->pms = &b->pms_v;
		b->out = &b->out_v;
	}
	return b;
}

/* A sequence begun on p now: the PMS's (pms) or the operator's (NULL). */
static pms_run *
run_new(as_plant *p, const as_pms *pms)
{
	pms_run *b = calloc(1, sizeof *b);

	if (b == NULL)
		return NULL;
	if (pms != NULL)
		b->pms_v = *pms;
	b->blackout = pms != NULL;
	b->p = p;
	b->pms = &b->pms_v;
	b->out = &b->out_v;
	outcome_init(&b->out_v, p, &b->pms_v);
	/* a blackout's clock is its own; the operator's is the plant's */
	b->tb = pms != NULL ? p->t : 0.0;
	b->t_begin = p->t;
	b->next = INFINITY;
	for (int k = 0; k < p->d->ne; k++)
		b->rank[p->order[k]] = k;
	for (int i = 0; i < p->d->ne; i++)
		b->seen[i] = as_sim_event_count(p->sim[i]);
	b->fseen = as_plant_fault_event_count(p);
	return b;
}

void
plant_pms_run_free(pms_run *b)
{
	if (b == NULL)
		return;
	free(b->out_v.ev);
	free(b->ev_seq);
	free(b);
}

pms_run *
plant_pms_run_dup(const pms_run *b)
{
	pms_run *c = malloc(sizeof *c);
	size_t cap = (size_t)b->ev_cap;

	if (c == NULL)
		return NULL;
	*c = *b;
	c->out_v.ev = NULL;
	c->ev_seq = NULL;
	if (cap > 0) {
		c->out_v.ev = malloc(cap * sizeof *c->out_v.ev);
		c->ev_seq = malloc(cap * sizeof *c->ev_seq);
		if (c->out_v.ev == NULL || c->ev_seq == NULL) {
			plant_pms_run_free(c);
			return NULL;
		}
		memcpy(c->out_v.ev, b->out_v.ev,
		       (size_t)b->out_v.nev * sizeof *c->out_v.ev);
		memcpy(c->ev_seq, b->ev_seq, (size_t)b->out_v.nev * sizeof *c->ev_seq);
	}
	return c;
}

static void
drop_run(as_plant *p)
{
	plant_pms_run_free(p->run);
	p->run = NULL;
}

/* After the decisions: summed up when nothing is on its way, else the
 * events made final as far as they can be. */
static void
settle(pms_run *b, int active)
{
	if (!active)
		pms_sum_up(b);
	else
		pms_merge_events(b);
}

int
as_plant_blackout_begin(as_plant *p, const as_pms *pms, char *err,
                        size_t errlen)
{
	pms_run *b = pms_run_of(p);

	if (pms->nstandby == 0 || pms->needed < 1) {
		snprintf(err, errlen, "blackout: plant %s has no standby engine "
		         "(no generator set); name them in [pms] standby = ...",
		         p->d->name);
		return -1;
	}
	if (b != NULL && b->blackout && !b->ended) {
		snprintf(err, errlen, "blackout: a blackout is under way (since "
		         "t = %.3f s); run carries it", b->tb);
		return -1;
	}
	drop_run(p);
	if ((b = run_new(p, pms)) == NULL) {
		snprintf(err, errlen, "blackout: out of memory");
		return -1;
	}
	p->run = b;
	pms_open(b);
	settle(b, pms_decide(b));
	return 0;
}

/* Engine i is the PMS's to start now. */
static int
pms_has(const pms_run *b, int i)
{
	int ph = b->phase[i];

	return b->blackout && !b->ended && !b->opr[i] &&
	       (ph == PH_WAIT || ph == PH_STARTING || ph == PH_BLOWING);
}

int
as_plant_seq_press(as_plant *p, int i, char *err, size_t errlen)
{
	pms_run *b = pms_run_of(p);
	as_pms_engine *e;
	const as_sim *was;
	double air;
	int made = 0;

	if (i < 0 || i >= p->d->ne) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	if (b != NULL && pms_has(b, i)) {
		snprintf(err, errlen, "%s: the power management's blackout "
		         "sequence is starting it; run carries it",
		         p->d->eng[i].name);
		return -1;
	}
	if (b != NULL && b->ended)
		drop_run(p), b = NULL;   /* its outcome was not asked for */
	if (b == NULL) {
		if ((b = run_new(p, NULL)) == NULL) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		p->run = b;
		made = 1;
	}
	pms_before_press(b, i, &was, &air);
	if (as_plant_start(p, i, err, errlen) != 0) {
		if (made)
			drop_run(p);
		return -1;
	}
	pms_after_press(b, i, was, air);
	e = &b->out->eng[i];
	b->opr[i] = 1;
	b->phase[i] = PH_STARTING;
	e->asked = 1;
	e->attempts++;
	e->ran = 0;
	e->t_run = NAN;
	e->why[0] = '\0';
	return 0;
}

as_plant_seq_kind
as_plant_seq_kind_of(const as_plant *p)
{
	if (p->run == NULL)
		return AS_PLANT_SEQ_NONE;
	return p->run->blackout ? AS_PLANT_SEQ_BLACKOUT : AS_PLANT_SEQ_OPERATOR;
}

int
as_plant_seq_ended(const as_plant *p)
{
	return p->run == NULL || p->run->ended;
}

int
as_plant_seq_step(as_plant *p, double t_goal, char *err, size_t errlen)
{
	pms_run *b = pms_run_of(p);
	double dt, grid;

	if (b == NULL || b->ended) {
		if (isfinite(t_goal) && t_goal - p->t > T_EPS &&
		    as_plant_run(p, t_goal - p->t, err, errlen) != AS_OK)
			return -1;
		return 1;
	}
	if (p->t - b->t_begin >= AS_RUN_MAX_S) {
		snprintf(err, errlen, "%s within %g s", b->blackout ?
		         "blackout: no end of the sequence" : "no outcome",
		         AS_RUN_MAX_S);
		return -1;
	}
	if (!p->coupled && !b->blackout && !isfinite(t_goal) && !b->whole) {
		/* a plant of one engine runs its start as the single engine
		 * does, in one run to its outcome: cut at each interval, its
		 * integrator's steps would move its figures in the last
		 * digits, and a plant of one is today's start byte for byte */
		b->whole = 1;
		if (as_plant_run_outcome(p, err, errlen) != AS_OK)
			return -1;
		pms_harvest(b, 0);
		pms_harvest_faults(b);
		settle(b, pms_decide(b));
		return b->ended;
	}
	/* the PMS decides on its own grid, every synchronisation from the
	 * sequence's beginning, and at its staggered presses: a view that
	 * stops the clock between (a frame) moves no decision */
	grid = b->t_begin + p->d->sync *
	       (floor((p->t - b->t_begin) / p->d->sync + 1e-6) + 1.0);
	dt = grid - p->t;
	if (b->next - p->t > T_EPS && b->next - p->t < dt)
		dt = b->next - p->t;
	if (t_goal - p->t < dt)
		dt = t_goal - p->t;
	if (!(dt > T_EPS))
		return 0;
	/* the engines run up to a step past the PMS's time, never past the
	 * goal (a stop: there every clock is the plant's); the PMS judges an
	 * engine only at the plant's clock (plant_pms.c) */
	if (plant_advance(p, dt, t_goal, err, errlen) != AS_OK)
		return -1;
	/* the engines' events to the plant's time copied out, then the
	 * decisions there */
	for (int i = 0; i < p->d->ne; i++)
		pms_harvest(b, i);
	pms_harvest_faults(b);
	if (fabs(p->t - grid) > T_EPS && fabs(p->t - b->next) > T_EPS) {
		/* a view's stop between two decisions: the events to here
		 * are final, nothing is decided */
		pms_merge_events(b);
		return 0;
	}
	settle(b, pms_decide(b));
	/* the sequence's end is a stop: an engine it does not judge (the
	 * operator's, still starting) may have run past it */
	if (b->ended && plant_catch_up(p, err, errlen) != AS_OK)
		return -1;
	return b->ended;
}

as_status
as_plant_seq_run(as_plant *p, double t_goal, int stop_at_end, char *err,
                 size_t errlen)
{
	if (p->run == NULL && !isfinite(t_goal)) {
		snprintf(err, errlen, "no start under way; use start first");
		return AS_ERR_STATE;
	}
	for (;;) {
		int r = as_plant_seq_step(p, t_goal, err, errlen);
		if (r < 0)
			return AS_ERR_STATE;
		if (r == 1 && (stop_at_end || !isfinite(t_goal) ||
		               !(t_goal - p->t > T_EPS)))
			return AS_OK;
		if (r == 0 && !(t_goal - p->t > T_EPS))
			return AS_OK;
	}
}

int
as_plant_seq_events(const as_plant *p, const as_pms_event **ev)
{
	if (p->run == NULL) {
		*ev = NULL;
		return 0;
	}
	*ev = p->run->out_v.ev;
	return p->run->nfinal;
}

int
as_plant_seq_end(as_plant *p, as_pms_outcome *out)
{
	pms_run *b = pms_run_of(p);

	if (b == NULL) {
		memset(out, 0, sizeof *out);
		return -1;
	}
	if (!b->ended) {
		for (int i = 0; i < p->d->ne; i++)
			pms_harvest(b, i);
		pms_sum_up(b);
	}
	*out = b->out_v;
	b->out_v.ev = NULL;
	drop_run(p);
	return 0;
}

int
as_plant_blackout(as_plant *p, const as_pms *pms, as_pms_outcome *out,
                  char *err, size_t errlen)
{
	int rc = 0;

	if (as_plant_blackout_begin(p, pms, err, errlen) != 0) {
		outcome_init(out, p, pms);
		return -1;
	}
	while (!p->run->ended)
		if (as_plant_seq_step(p, INFINITY, err, errlen) < 0) {
			rc = -1;
			break;
		}
	if (rc == 0 && p->run->oom) {
		snprintf(err, errlen, "blackout: out of memory");
		rc = -1;
	}
	as_plant_seq_end(p, out);
	return rc;
}
