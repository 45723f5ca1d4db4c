/*
 * fault_when.c - condition triggers: a fault that applies when "speed >
 * 100 rpm and time > 3 s or event ignition" turns true, once or on every
 * later false -> true edge.
 *
 * The condition is an or of and-groups of atoms.  An event atom is true
 * once its event has been logged in this start (ev_seen counts them).  A
 * continuous atom (time, revolutions, speed, bottle pressure) changes its
 * truth inside a step, so every continuous atom that could still turn a
 * condition is a root function of the integrator: the stepper lands on the
 * first change and the fault applies at that instant, not at the end of
 * the step.  The expression is monotone (atoms appear only plain), so it
 * can only turn true when an atom does; falling atoms matter only to
 * 'every', which must see the condition false before it fires again.
 */
#include "sim/engine_impl.h"

#include <float.h>
#include <math.h>
#include <stdio.h>

#include "airstart/physics.h"

/* The quantity an atom compares, at time t and state y. */
static double
quantity(const as_sim *s, as_cond_var var, double t, const double *y)
{
	switch (var) {
	case AS_CV_TIME:
		return t;
	case AS_CV_REVS:
		return (y[Y_PHI] - s->phi0) / (2.0 * AS_PI);
	case AS_CV_SPEED:
		return y[Y_OMEGA];
	case AS_CV_BOTTLE:
		/* the receiver in use sits at Y_MASS, Y_TEMP */
		return tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs;
	default:
		return NAN;
	}
}

/* >= 0 exactly when the atom holds at x, and crossing zero at the
 * threshold.  A strict comparison does not hold on the threshold itself:
 * there it is pushed just below zero, so that the sign and the truth never
 * disagree, even exactly at the threshold. */
static double
atom_g(const as_cond *c, double x)
{
	int above = c->op == AS_OP_GT || c->op == AS_OP_GE;
	double d = above ? x - c->value : c->value - x;

	if (c->op == AS_OP_GT || c->op == AS_OP_LT)
		return d > 0.0 ? d : fmin(d, -DBL_MIN);
	return d;
}

/* A root function that rises through zero when the atom leaves the truth
 * 'was': its own g while false, the mirror of it (again exact on the
 * threshold) while true. */
static double
directed(const as_cond *c, int was, double x)
{
	double g = atom_g(c, x);

	if (!was)
		return g;
	return g < 0.0 ? -g : -g - DBL_MIN;
}

static int
pinned(const as_sim *s, const fault_slot *sl, int i)
{
	return (sl->pin >> i & 1u) && s->t <= sl->t_pin;
}

/* Atom i's truth at the simulation's state now. */
static int
atom_holds(const as_sim *s, const fault_slot *sl, int i)
{
	const as_cond *c = &sl->f.when.atom[i];

	if (c->var == AS_CV_EVENT)
		return s->ev_seen[c->ev] > 0;
	if (pinned(s, sl, i))
		return (int)(sl->pin_val >> i & 1u);
	return atom_g(c, quantity(s, c->var, s->t, s->y)) >= 0.0;
}

int
faults_when_holds(const as_sim *s, const fault_slot *sl)
{
	const as_fault_when *w = &sl->f.when;
	int any = 0, group = 1;

	for (int i = 0; i < w->n; i++) {
		if (i > 0 && w->atom[i].or_before) {
			any |= group;
			group = 1;
		}
		group &= atom_holds(s, sl, i);
	}
	return any | group;
}

/* Waiting for its condition: scheduled, or with 'every' applied and
 * ready for the next edge. */
static int
watching(const fault_slot *sl)
{
	if (sl->f.trigger != AS_TRIG_WHEN)
		return 0;
	return sl->state == AS_FAULT_SCHEDULED ||
	       (sl->f.when.every && sl->state == AS_FAULT_ACTIVE &&
	        !sl->refire);
}

/* Is atom i of sl a root of the step starting at s->t, s->y?  A
 * continuous atom of a waiting condition, false (or, for 'every', either
 * way), whose root function is below zero at the start: a pinned atom the
 * redone step left a rounding short of its threshold waits for the next
 * step, and would otherwise hide the others' crossings.  *was: its truth
 * at the start. */
static int
candidate(const as_sim *s, const fault_slot *sl, int i, int *was)
{
	const as_cond *c = &sl->f.when.atom[i];

	if (c->var == AS_CV_EVENT)
		return 0;
	*was = atom_holds(s, sl, i);
	if (*was && !sl->f.when.every)
		return 0;
	return directed(c, *was, quantity(s, c->var, s->t, s->y)) < 0.0;
}

int
faults_root_active(const as_sim *s)
{
	const faults_state *fs = &s->faults;
	int was;

	for (int k = 0; k < fs->n; k++) {
		const fault_slot *sl = &fs->slot[k];

		if (!watching(sl))
			continue;
		for (int i = 0; i < sl->f.when.n; i++)
			if (candidate(s, sl, i, &was))
				return 1;
	}
	return 0;
}

double
faults_root_value(const as_sim *s, double t, const double *y)
{
	const faults_state *fs = &s->faults;
	double best = -1.0, v;
	int was, seen = 0;

	/* the first atom to change is where the largest reaches zero */
	for (int k = 0; k < fs->n; k++) {
		const fault_slot *sl = &fs->slot[k];

		if (!watching(sl))
			continue;
		for (int i = 0; i < sl->f.when.n; i++) {
			const as_cond *c = &sl->f.when.atom[i];

			if (!candidate(s, sl, i, &was))
				continue;
			v = directed(c, was, quantity(s, c->var, t, y));
			if (!seen || v > best)
				best = v;
			seen = 1;
		}
	}
	return best;
}

void
faults_root_mark(as_sim *s, double t, const double *y)
{
	faults_state *fs = &s->faults;
	int was;

	for (int k = 0; k < fs->n; k++) {
		fault_slot *sl = &fs->slot[k];

		sl->flip = sl->flip_val = 0;
		if (!watching(sl))
			continue;
		for (int i = 0; i < sl->f.when.n; i++) {
			const as_cond *c = &sl->f.when.atom[i];

			if (!candidate(s, sl, i, &was) ||
			    directed(c, was, quantity(s, c->var, t, y)) < 0.0)
				continue;
			sl->flip |= 1u << i;
			if (!was)
				sl->flip_val |= 1u << i;
		}
	}
}

void
faults_root_fire(as_sim *s)
{
	faults_watch(s);
}

void
faults_watch(as_sim *s)
{
	faults_state *fs = &s->faults;

	if (fs->hold)
		return;
	for (int k = 0; k < fs->n; k++) {
		fault_slot *sl = &fs->slot[k];
		int now;

		if (sl->f.trigger != AS_TRIG_WHEN)
			continue;
		if (sl->flip != 0) {
			/* the first look since the stepper landed on a root at which
			 * these atoms change */
			sl->pin = sl->flip;
			sl->pin_val = sl->flip_val;
			sl->t_pin = s->t;
			sl->flip = sl->flip_val = 0;
		} else if (sl->pin != 0 && s->t > sl->t_pin) {
			sl->pin = 0;   /* the state has moved on: it decides */
		}
		now = faults_when_holds(s, sl);
		/* an edge: a condition true already when the fault is added
		 * counts as one (it was false before there was a fault) */
		if (now && !sl->cond_prev && watching(sl)) {
			if (sl->state == AS_FAULT_SCHEDULED) {
				sl->state = AS_FAULT_ARMED;
				sl->t_due = s->t;
			} else {
				sl->refire = 1;
			}
			fs->dirty = 1;
		}
		sl->cond_prev = now;
	}
}

int
faults_when_check(const as_fault_when *w, char *err, size_t errlen)
{
	if (w->n < 1 || w->n > AS_COND_MAX) {
		snprintf(err, errlen, "fault trigger: %d conditions; allowed 1 .. "
		         "%d", w->n, AS_COND_MAX);
		return -1;
	}
	for (int i = 0; i < w->n; i++) {
		const as_cond *c = &w->atom[i];

		if ((int)c->var < 0 || c->var >= AS_CV_COUNT) {
			snprintf(err, errlen, "fault trigger: unknown condition; use "
			         "time, revs, speed, bottle or event NAME");
			return -1;
		}
		if (c->var == AS_CV_EVENT) {
			if ((int)c->ev < 0 || c->ev >= AS_EV_COUNT ||
			    c->ev == AS_EV_FAULT || c->ev == AS_EV_FAULT_CLEARED) {
				snprintf(err, errlen, "fault trigger: a fault cannot wait "
				         "for that event");
				return -1;
			}
			continue;
		}
		if ((int)c->op < 0 || c->op >= AS_OP_COUNT) {
			snprintf(err, errlen, "fault trigger: unknown comparison; use "
			         "<, >, <= or >=");
			return -1;
		}
		if (!isfinite(c->value)) {
			snprintf(err, errlen, "fault trigger: the value of condition "
			         "%d is not a finite number", i + 1);
			return -1;
		}
	}
	return 0;
}
