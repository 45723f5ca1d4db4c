/*
 * plant_until.c - a plant's run that stops on a condition of one engine
 * (pms.h: as_plant_seq_run_revs, as_plant_seq_run_event): the plant and
 * the sequence under way stepped as as_plant_seq_step steps them, and
 * stopped at the plant time the condition is met, not at the decision
 * interval's end after it.  Every engine and the receivers are brought
 * to that time: one clock.
 *
 * How the time is found.  The plant is stepped a decision interval at a
 * time, each on a copy; the first copy that meets the condition says it
 * comes inside that interval.  The plant is then run again from the
 * interval's start, on further copies, over shorter intervals, and the
 * shortest that meets the condition is searched for: Illinois on the
 * revolutions still missing, the event's own time for an event.  Why not
 * the engine's own stop (as_sim_run by revolutions or to an event): in
 * an interval an engine runs from the boundary its receivers make for
 * that interval (plant.c), and that boundary depends on the interval's
 * length, so a stop found inside the long interval is not quite where
 * the short one lands.  Searching the length makes the stop a plain run
 * of the plant to that time: every engine's clock lands on the plant's
 * (as_plant_run), the air is booked as for any interval, and nothing
 * depends on the engines' order or on threads.  A search costs a few
 * intervals' runs more than the interval itself.
 */
#include "sim/plant_pms_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/params.h"
#include "sim/illinois.h"

#define PU_T_TOL 1e-9          /* s: the plant's clock resolves no finer
                                  (plant.c's T_EPS) */
#define PU_REV_TOL (2.0 * M_PI * 1e-9)   /* rad past the goal at most */
#define PU_PROBES 60           /* runs of one search at most */
#define PU_STILL_S 60.0        /* s at rest that end a run by revolutions */
/* s after an event at which the sequence's record holds it (its events
 * are final once the plant's clock is past them: plant_pms_log.c); the
 * search looks there first and finds the true instant if it is later */
#define PU_FINAL_S 2e-6

typedef struct pu_cond pu_cond;
/* The condition at plant q: *v its value, met from 0 up (revolutions:
 * rad past the goal), and *hint (s, plant time) where a met one says the
 * earliest stop lies (NAN: none). */
typedef void (*pu_eval_fn)(const as_plant *q, const pu_cond *c, double *v,
                           double *hint);

struct pu_cond {
	pu_eval_fn eval;
	int engine;                /* revolutions: whose */
	double goal;               /* rad: its crank angle to reach */
	int kind;                  /* event: its as_event_kind */
	int before;                /* final events of kind before the run */
};

/* p takes q's state; q freed. */
static void
take(as_plant *p, as_plant *q)
{
	as_plant t = *p;

	*p = *q;
	*q = t;
	as_plant_free(q);
}

static double
crank_of(const as_plant *p, int i)
{
	as_sample smp;

	as_sim_sample(p->sim[i], &smp);
	return smp.crank_angle;
}

static void
revs_eval(const as_plant *q, const pu_cond *c, double *v, double *hint)
{
	*v = crank_of(q, c->engine) - c->goal;
	*hint = NAN;
}

/* The final events of kind on q, and the plant time of the n-th of them
 * (0-based; NAN when there are not so many). */
static int
kind_count(const as_plant *q, int kind, int n, double *t_n)
{
	const as_pms_event *ev;
	int ne = as_plant_seq_events(q, &ev), k = 0;

	*t_n = NAN;
	for (int j = 0; j < ne; j++)
		if (ev[j].kind == kind) {
			if (k == n)
				*t_n = ev[j].t + q->run->tb;
			k++;
		}
	return k;
}

static void
event_eval(const as_plant *q, const pu_cond *c, double *v, double *hint)
{
	double t_ev;

	if (kind_count(q, c->kind, c->before, &t_ev) > c->before) {
		*v = 0.0;
		*hint = t_ev + PU_FINAL_S;
	} else {
		*v = -1.0;
		*hint = NAN;
	}
}

/* A copy of p0 run on by tau (s) with its sequence: inside the step p0
 * was stepped over, one decision interval of that length (more only
 * where that step ran a plant of one to its outcome at once).  NULL with
 * why. */
static as_plant *
probe(const as_plant *p0, double tau, char *err, size_t errlen)
{
	as_plant *q = as_plant_dup(p0);

	if (q == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (as_plant_seq_run(q, p0->t + tau, 0, err, errlen) != AS_OK) {
		as_plant_free(q);
		return NULL;
	}
	return q;
}

/* Done searching: the bracket [a, b] (s after p0) as narrow as the clock
 * allows, or the stop b (its value vb, its hint) as early as the
 * condition allows. */
static int
found(const as_plant *p0, double a, double b, double vb, double hint)
{
	if (b - a <= PU_T_TOL)
		return 1;
	if (isnan(hint))
		return vb <= PU_REV_TOL;
	return p0->t + b - hint <= PU_T_TOL;
}

/* The next length to try inside (a, b): where the stop's hint says, else
 * the Illinois guess on the values. */
static double
next_tau(const as_plant *p0, const illinois *il, double hint)
{
	double c = hint - p0->t;

	if (!isnan(hint) && c > il->a && c < il->b)
		return c;
	if (isnan(hint))
		return illinois_guess(il);
	return 0.5 * (il->a + il->b);
}

/* p0 at an interval's start, q the plant dt later, the condition met
 * there: the earliest length at which it is (to the clock's resolution
 * or the condition's tolerance), its plant returned (q itself or a
 * copy run from p0; q freed either way).  NULL with why. */
static as_plant *
search(const as_plant *p0, as_plant *q, double dt, const pu_cond *c,
       char *err, size_t errlen)
{
	double v0, vb, hint, h0;
	illinois il;

	c->eval(p0, c, &v0, &h0);
	c->eval(q, c, &vb, &hint);
	illinois_init(&il, 0.0, v0, dt, vb);
	for (int k = 0; k < PU_PROBES && !found(p0, il.a, il.b, vb, hint); k++) {
		double tau = next_tau(p0, &il, hint), v, h;
		as_plant *r = probe(p0, tau, err, errlen);

		if (r == NULL) {
			as_plant_free(q);
			return NULL;
		}
		c->eval(r, c, &v, &h);
		illinois_keep(&il, tau, v);
		if (v >= 0.0) {
			as_plant_free(q);
			q = r;
			vb = v;
			hint = h;
		} else {
			as_plant_free(r);
		}
	}
	return q;
}

/* One step of the run on a copy of p: a decision interval (at most the
 * plant's synchronisation interval; goal INFINITY: as the sequence under
 * way decides).  When the condition is met in it, p takes the earliest
 * stop inside it and 1 is returned; else p takes the whole step and 0 is
 * returned (*r the step's as_plant_seq_step answer).  -1 with why. */
static int
step_until(as_plant *p, double goal, const pu_cond *c, int *r, char *err,
           size_t errlen)
{
	as_plant *q = as_plant_dup(p);
	double v, hint;

	if (q == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if ((*r = as_plant_seq_step(q, goal, err, errlen)) < 0) {
		as_plant_free(q);
		return -1;
	}
	c->eval(q, c, &v, &hint);
	if (!(v >= 0.0)) {
		take(p, q);
		return 0;
	}
	if ((q = search(p, q, q->t - p->t, c, err, errlen)) == NULL)
		return -1;
	take(p, q);
	return 1;
}

/* Engine i stands still with nothing to move it: not turning, no start
 * of its own under way, and no blackout sequence about to press it. */
static int
stands_still(const as_plant *p, int i)
{
	const pms_run *b = p->run;
	as_sample smp;

	as_sim_sample(p->sim[i], &smp);
	if (b != NULL && b->blackout && !b->ended && !b->opr[i] &&
	    (b->phase[i] == PH_WAIT || b->phase[i] == PH_STARTING ||
	     b->phase[i] == PH_BLOWING))
		return 0;
	return !(smp.speed > 0.0) && (smp.state == AS_SEQ_READY ||
	       smp.state == AS_SEQ_FAILED || smp.state == AS_SEQ_STOPPED);
}

int
as_plant_seq_run_revs(as_plant *p, int i, double revs, double *turned,
                      char *err, size_t errlen)
{
	pu_cond c = { .eval = revs_eval, .engine = i };
	double still, t0 = p->t;
	int r;

	if (i < 0 || i >= p->d->ne) {
		snprintf(err, errlen, "no engine %d in the plant", i + 1);
		return -1;
	}
	if (!(revs > 0.0 && isfinite(revs))) {
		snprintf(err, errlen, "the revolutions must be a positive number");
		return -1;
	}
	if (stands_still(p, i)) {
		snprintf(err, errlen, "%s stands still", p->d->eng[i].name);
		return 2;
	}
	c.goal = crank_of(p, i) + 2.0 * M_PI * revs;
	still = p->t;
	for (;;) {
		double phi_b = crank_of(p, i), t0_b = p->t0[i];
		as_sample smp;
		int met = step_until(p, p->t + p->d->sync, &c, &r, err, errlen);
		if (met < 0)
			return -1;
		/* a press (the PMS's, at a step's end) made the engine afresh,
		 * its crank angle as its scenario begins: the revolutions still
		 * to turn go on from there (it was pressed at rest: none were
		 * turned in that step) */
		if (!met && p->t0[i] != t0_b)
			c.goal = crank_of(p, i) + (c.goal - phi_b);
		if (turned)
			*turned = revs - (c.goal - crank_of(p, i)) / (2.0 * M_PI);
		if (met)
			return 0;
		as_sim_sample(p->sim[i], &smp);
		if (smp.speed > 0.0)
			still = p->t;
		else if (p->t - still >= PU_STILL_S)
			return 1;
		if (p->t - t0 >= AS_RUN_MAX_S) {
			snprintf(err, errlen, "%s: no %g rev within %g s, the most "
			         "one request covers", p->d->eng[i].name, revs,
			         AS_RUN_MAX_S);
			return -1;
		}
	}
}

int
as_plant_seq_run_event(as_plant *p, int kind, char *err, size_t errlen)
{
	pu_cond c = { .eval = event_eval, .kind = kind };
	double t0 = p->t, t_n;
	int r;

	if (p->run == NULL) {
		snprintf(err, errlen, "no start under way; use start first");
		return -1;
	}
	c.before = kind_count(p, kind, 0, &t_n);
	for (;;) {
		/* each step a stop (its goal its end): the search then starts
		 * from every engine on the plant's clock (plant.c) */
		int met = step_until(p, p->t + p->d->sync, &c, &r, err, errlen);
		if (met != 0)
			return met;
		if (r == 1 || p->t - t0 >= AS_RUN_MAX_S)
			return 0;
	}
}
