/*
 * step_span.h - what one integrator step covered and its dense output,
 * read as (time, state) whichever variable the step advanced.
 *
 * Most steps advance time.  A step that would carry the shaft past a
 * crank-angle event known in advance (a valve, a burn's start or end, the
 * purge angle, a requested number of revolutions) is taken instead in the
 * crank angle, with time as a state, dt/dphi = 1/omega and dy/dphi =
 * f/omega, over exactly the angle left: it ends on the event, so the event
 * costs no located crossing and no second step to it.
 */
#ifndef AS_SIM_STEP_SPAN_H
#define AS_SIM_STEP_SPAN_H

#include "sim/engine_impl.h"

typedef struct step_span {
	int in_angle;        /* 0: a step in time; 1: in crank angle */
	double t0, h;        /* time at the start, and the time covered, s */
	double phi0, dphi;   /* in_angle: the angle at the start and covered */
	rk_poly poly;        /* in_angle: time in the angle's slot */
} step_span;

/* The span of a time step of h from (s->t, s->y, s->f) to (y1, f1). */
void span_of_time_step(step_span *sp, const as_sim *s, double h,
                       const double *y1, const double *f1,
                       const rk_stages *k);

/* One Dormand-Prince step in crank angle from s's state to the angle
 * target (> the shaft's angle; the shaft turning forward).  Returns the
 * error measure as rk_step does (accept when <= 1; -1: the right-hand
 * side failed, e.g. the shaft stopped inside); on acceptance y1 and f1
 * receive the state and its time derivative at the end (y1[Y_PHI] is
 * target exactly) and sp the span. */
double angle_step(as_sim *s, double target, double *y1, double *f1,
                  step_span *sp);

/* Time and state at fraction th (0..1) of the span. */
void span_state(const step_span *sp, double th, double *t, double *y);

/* The time from the span's start to fraction th of it, s: th h exactly
 * in a time step, so that a root inside the step, however near its start,
 * is a step of its own. */
double span_elapsed(const step_span *sp, double th);

/* The fraction of the span at time t, t0 <= t <= t0 + h. */
double span_fraction_at(const step_span *sp, double t);

/* What of the span the simulation keeps after the step (engine_impl.h's
 * step_keep): its time and the bottle's and the starter's air. */
void span_keep(const step_span *sp, step_keep *k);

#endif
