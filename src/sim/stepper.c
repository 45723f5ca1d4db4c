/*
 * stepper.c - advancing a simulation: adaptive Dormand-Prince steps that
 * end exactly on every event.
 *
 * Time events (valve kinks, purge time, rack delay, time limits, the
 * end of a requested interval) are known in advance: a step is shortened to
 * land on them.  Events at a crank angle known in advance (valves, burns,
 * the crank purge, a number of revolutions) are landed on too, by a step
 * in the crank angle over exactly the angle left (step_span.c).  Other
 * state events (a speed threshold, the shaft stopping or breaking away)
 * are functions of the state that rise through zero: after each step their
 * sign is checked, at its ends and at the crest and trough of the speed
 * inside it, the earliest crossing is located on the step's dense output
 * (the pair's own fourth-order polynomial, which also gives the trace's
 * samples and the crest of the speed inside a step), and the step is
 * taken again from its start to that instant, so the state at an event is
 * an integrator state, never an interpolated one.  Discrete changes are
 * then made and the derivative recomputed before the next step.  The
 * events themselves are the rows of two const tables (step_events.c); the
 * loops here run over them.
 */
#include "sim/step_events.h"
#include "sim/step_span.h"
#include "sim/illinois.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define RPM AS_RPM   /* airstart/physics.h */
#define BAR 1e5
#define MAX_STEP_TIME 0.1          /* s: bounds a step when nothing moves */
#define MAX_STEPS_PER_RUN 20000000L
#define TIME_EPS 1e-12
#define BURN_STEPS 6.0             /* steps at least over one heat release */

/* The earliest time event after now: the step is shortened to land on
 * it. */
static double
next_time_event(const as_sim *s, const goal *g)
{
	double t = s->t, next = INFINITY;

	for (int k = 0; k < T_COUNT; k++) {
		double when = step_time_events[k].due(s, g);

		if (when > t + TIME_EPS && when < next)
			next = when;
	}
	return next;
}

/* Landed on a time: each time event acts if it is due now, in table
 * order. */
static void
fire_time_events(as_sim *s, goal *g)
{
	for (int k = 0; k < T_COUNT; k++)
		if (step_time_events[k].fire != NULL)
			step_time_events[k].fire(s, g);
	sim_refresh(s);
	sim_dispatch(s);
}

static void
fire_root(as_sim *s, int r, goal *g)
{
	step_root_events[r].fire(s, g);
	sim_refresh(s);
	sim_dispatch(s);
}

/* The samples due in the span's first upto seconds, read off its dense
 * output: upto < sp->h when the step ends at a root inside it.  Sinks
 * due at the same instant (the plot's record and the exercise's, both
 * every 0.01 s from the start) share one sample: its observation solves
 * the pipe loop, the dearest part of a sample. */
static void
emit_trace_until(as_sim *s, const step_span *sp, double upto)
{
	double yi[RK_MAX_DIM], ti, limit = sp->t0 + upto + TIME_EPS;
	as_sample smp;

	for (;;) {
		double due = INFINITY;

		for (int j = 0; j < AS_SIM_SINKS; j++) {
			const sim_sink *sk = &s->att.sink[j];

			if (sk->fn && sk->next <= limit && sk->next < due)
				due = sk->next;
		}
		if (!isfinite(due))
			return;
		span_state(sp, span_fraction_at(sp, due), &ti, yi);
		sim_sample_at(s, due, yi, &smp);
		for (int j = 0; j < AS_SIM_SINKS; j++) {
			sim_sink *sk = &s->att.sink[j];

			if (sk->fn && sk->next == due) {
				sk->fn(sk->ud, &smp);
				sk->next += sk->dt;
			}
		}
	}
}

/* Where the speed turns inside a step, as a fraction of it: a crest
 * (crest = 1: the speed rising at the step's start and falling at its
 * end) or a trough (crest = 0: the other way round), the root of the
 * dense output's slope by Illinois steps; -1 when the speed does not turn
 * that way in it. */
static double
speed_turn(const rk_poly *poly, int crest)
{
	/* g = -(slope) for a crest, +(slope) for a trough: below zero at the
	 * step's start, at or above it at its end when the speed turns */
	double sign = crest ? -1.0 : 1.0, c = 0.5;
	double g0 = sign * rk_poly_slope(poly, Y_OMEGA, 0.0);
	double g1 = sign * rk_poly_slope(poly, Y_OMEGA, 1.0);
	illinois il;

	if (!(g0 < 0.0 && g1 > 0.0))
		return -1.0;
	illinois_init(&il, 0.0, g0, 1.0, g1);
	for (int it = 0; it < 60 && il.b - il.a > 1e-12; it++) {
		double gc;

		c = illinois_guess(&il);
		gc = sign * rk_poly_slope(poly, Y_OMEGA, c);
		if (gc == 0.0)
			break;
		illinois_keep(&il, c, gc);
	}
	return c;
}

/* A step's crest and trough, worked out when first asked for (most steps
 * need neither: no speed event near). */
typedef struct step_turns {
	const rk_poly *poly;
	double at[2];   /* at[0] crest, at[1] trough; -1: none */
	int known;
} step_turns;

static void
turns_init(step_turns *tt, const rk_poly *poly)
{
	tt->poly = poly;
	tt->known = 0;
}

static const double *
turns_get(step_turns *tt)
{
	if (!tt->known) {
		tt->at[0] = speed_turn(tt->poly, 1);
		tt->at[1] = speed_turn(tt->poly, 0);
		tt->known = 1;
	}
	return tt->at;
}

/* The fastest the shaft turned within a step, in rpm: at its end, or at a
 * crest of the speed ripple inside it.  The peak speed and the purge
 * overshoot are maxima of the motion, not of wherever the steps happen to
 * end. */
static double
step_peak_rpm(const as_sim *s, const rk_poly *poly, double crest)
{
	double end = fabs(s->y[Y_OMEGA]) * RPM;

	if (!(crest >= 0.0))
		return end;
	return fmax(end, fabs(rk_poly_at(poly, Y_OMEGA, crest)) * RPM);
}

/* The start's air and bottle figures run until the release valve has
 * shut after the outcome: a leak or a refill later is not the start's.
 * Latched at the end of the step in which it shuts, whether the valve's
 * own time event or the outcome's shut it (the events fire after the
 * figures are taken, so it is asked again then: the figures are the
 * ones just taken, of this state). */
static void
air_final_latch(as_sim *s)
{
	if (s->air_final || !s->seq.ended || actuator_busy(&s->valve, s->t) ||
	    !(actuator_value(&s->valve, s->t) <= 0.0))
		return;
	s->air_final = 1;
	sim_refresh(s);   /* the receiver exchanges heat again (rhs.c) */
}

static void
update_metrics(as_sim *s, double rpm)
{
	as_metrics *m = &s->m;

	if (!s->seq.pressed)
		return;
	/* the highest speed over the start's own window, the air figures'
	 * (below): the run-up and its overshoot past the success speed, as
	 * the panel showed them, not just the speed at the outcome */
	if (!s->air_final && !(rpm <= m->max_rpm))
		m->max_rpm = rpm;
	if (s->seq.fo_speed_seen && !s->seq.fuel_on && !s->seq.ended &&
	    !(rpm <= m->max_purge_rpm)) {
		/* overshoot of the speed reference of Eq. 6.17 while purging */
		double ref = (s->p.on_speed + s->p.ripple) * RPM;
		m->max_purge_rpm = rpm;
		m->overshoot_rpm = rpm > ref ? rpm - ref : 0.0;
	}
	if (s->air_final)
		return;
	air_final_latch(s);   /* the figures are still this state's */
	m->air_used_kg = s->y[Y_AIR];
	m->air_used_m3 = s->y[Y_AIR] / s->p.density_atm;
	/* bottle_end_bar and the drop, per receiver with two */
	airplant_figures_update(s);
}

/* Earliest root crossing in the step, as a fraction of it, or 2 for none.
 * Illinois iteration on the step's dense output.  A step in crank angle
 * ends on the next angle event: those are not looked for in it.  An event
 * short of zero at both ends may still be crossed inside, by a speed that
 * passes a threshold on the crest of its ripple and falls back (or dips
 * through one in a trough): turn[] holds the step's crest and trough (or
 * -1), and the value there is looked at too. */
static double
locate_root(const as_sim *s, const goal *g, const step_span *sp,
            const double *y1, step_turns *tt, int *which)
{
	double best = 2.0, yi[RK_MAX_DIM], ti;

	for (int r = 0; r < R_COUNT; r++) {
		const root_event *ev = &step_root_events[r];
		double b = 1.0, ga, gb, gc;
		illinois il;

		if ((sp->in_angle && ev->angle != NULL) || !ev->active(s, g))
			continue;
		ga = ev->value(s, g, s->t, s->y);
		if (!(ga < 0.0))
			continue;
		gb = ev->value(s, g, s->t + sp->h, y1);
		for (int k = 0; k < 2 && !(gb >= 0.0); k++) {
			const double *turn = turns_get(tt);

			if (!(turn[k] > 0.0 && turn[k] < b))
				continue;
			span_state(sp, turn[k], &ti, yi);
			gc = ev->value(s, g, ti, yi);
			if (gc >= 0.0) {
				b = turn[k];
				gb = gc;
			}
		}
		if (!(gb >= 0.0))
			continue;
		illinois_init(&il, 0.0, ga, b, gb);
		for (int it = 0; it < 60 && il.b - il.a > 1e-13; it++) {
			double c = illinois_guess(&il);

			span_state(sp, c, &ti, yi);
			illinois_keep(&il, c, ev->value(s, g, ti, yi));
		}
		b = il.b;
		if (b < best) {
			best = b;
			*which = r;
		}
	}
	return best;
}

/* The nearest angle event ahead while the shaft turns forward, in rad,
 * or INFINITY. */
static double
next_angle_event(const as_sim *s, const goal *g)
{
	double next = INFINITY;

	if (s->stuck || s->dir <= 0 || !(s->y[Y_OMEGA] > 0.0))
		return next;
	for (int r = 0; r < R_COUNT; r++) {
		const root_event *ev = &step_root_events[r];

		if (ev->angle != NULL && ev->active(s, g)) {
			double a = ev->angle(s, g);

			if (a > s->y[Y_PHI] && a < next)
				next = a;
		}
	}
	return next;
}

/* Whether a time step of h would carry the shaft to the angle target, by
 * the speed and acceleration at its start (a guess either way is safe: a
 * step that passes the angle after all finds it as a root, one in angle
 * that cannot reach it fails and a time step is taken). */
static int
reaches_angle(const as_sim *s, double h, double target)
{
	double w = s->y[Y_OMEGA], a = s->f[Y_OMEGA];

	return isfinite(target) && w + a * h > 0.0 &&
	       s->y[Y_PHI] + h * (w + 0.5 * a * h) >= target;
}

/* The angle events a step in angle to target ends on, marked in due[]
 * while the state is the step's start (some are active only short of
 * their angle). */
static void
angle_events_due(const as_sim *s, const goal *g, double target, int *due)
{
	for (int r = 0; r < R_COUNT; r++) {
		const root_event *ev = &step_root_events[r];

		due[r] = ev->angle != NULL && ev->active(s, g) &&
		         ev->angle(s, g) <= target;
	}
}

/* Landed on an angle: each angle event due there fires, in table order,
 * and any that come due at the same angle after it (crank events of two
 * cylinders sharing an angle). */
static void
fire_angle_events(as_sim *s, goal *g, const int *due)
{
	for (int r = 0; r < R_COUNT; r++) {
		const root_event *ev = &step_root_events[r];

		if (!due[r])
			continue;
		fire_root(s, r, g);
		for (int n = 0; n < AS_MAX_CYLINDERS * 4 && ev->active(s, g) &&
		     ev->angle(s, g) <= s->y[Y_PHI]; n++)
			fire_root(s, r, g);
	}
}

/* Faults due now take effect between steps.  One that changes friction
 * or the starter's torque can move the break-away threshold past the
 * applied torque in a jump, which no sign change would find. */
static void
settle_faults(as_sim *s, goal *g)
{
	if (s->faults.n > 0)
		sim_faults_fire(s);
	sim_dispatch(s);
	if (!s->faults.dirty)
		return;
	s->faults.dirty = 0;
	if (step_root_events[R_BRK].active(s, g) &&
	    step_root_events[R_BRK].value(s, g, s->t, s->y) >= 0.0)
		fire_root(s, R_BRK, g);
}

/* At rest with nothing left to move it: no start under way (or it has
 * ended) and the release valve still. */
static int
at_rest_for_good(const as_sim *s)
{
	return s->stuck && (!s->seq.pressed || s->seq.ended) &&
	       !actuator_busy(&s->valve, s->t);
}

/* The end of a start: its outcome, the release valve still (the air it
 * passed counted) and, unless the engine runs on its own gas, the shaft at
 * rest (a failed or stopped start leaves the engine ready for the next). */
static int
start_settled(const as_sim *s)
{
	return s->seq.ended && !actuator_busy(&s->valve, s->t) &&
	       (s->stuck || s->seq.fuel_on);
}

static int
goal_met(const as_sim *s, const goal *g)
{
	/* an outcome in this request, and the valve shut behind it */
	int ended_now = s->seq.ended && !g->was_ended &&
	                !actuator_busy(&s->valve, s->t);

	switch (g->kind) {
	case AS_RUN_OUTCOME:
		return s->seq.ended && !actuator_busy(&s->valve, s->t);
	case AS_RUN_END:
		return start_settled(s);
	case AS_RUN_TIME:
		return ended_now || s->t >= g->t_stop - TIME_EPS;
	case AS_RUN_REVS:
		return ended_now || g->revs_hit || at_rest_for_good(s);
	case AS_RUN_EVENT:
		return s->ev_seen[g->until] > g->until_seen ||
		       (s->seq.ended && !g->was_ended) ||
		       (g->t_stop > 0.0 && s->t >= g->t_stop - TIME_EPS);
	}
	return 1;
}

static double
max_step(const as_sim *s)
{
	double h = MAX_STEP_TIME, w = fabs(s->y[Y_OMEGA]);
	double most = s->p.max_step_angle;

	/* while a charge burns, a sixth of the heat release at most: the
	 * Wiebe release rises from nothing to its peak in the first third,
	 * and a step of the full length met it with seventy times the
	 * tolerance, to be rejected and shortened at every firing */
	for (int i = 0; i < s->model->em.n; i++)
		if (s->cyl[i].burning) {
			most = fmin(most, s->model->em.comb_dur / BURN_STEPS);
			break;
		}
	if (!s->stuck && w * h > most)
		h = most / w;
	return h;
}

/* One accepted step (possibly cut at an event).  Returns 0, or -1 when
 * the step size collapsed. */
static int
advance_once(as_sim *s, goal *g)
{
	rk_tol tol = { s->p.rtol, s->atol };
	rk_stages k;
	step_span sp;
	double y1[RK_MAX_DIM], f1[RK_MAX_DIM], f0[RK_MAX_DIM];
	double t_ev = next_time_event(s, g), h, err, th;
	double target = next_angle_event(s, g);
	step_turns tt;
	int landed, on_angle = 0, which = -1, due[R_COUNT], rejected = 0;

	for (;;) {
		h = fmin(s->h, max_step(s));
		landed = s->t + h >= t_ev - TIME_EPS;
		if (landed)
			h = t_ev - s->t;
		if (reaches_angle(s, h, target)) {
			err = angle_step(s, target, y1, f1, &sp);
			if (err >= 0.0 && err <= 1.0 &&
			    s->t + sp.h <= t_ev + TIME_EPS) {
				on_angle = 1;
				landed = s->t + sp.h >= t_ev - TIME_EPS;
				break;
			}
			/* too long a step for the tolerance, or one past a time
			 * event: a time step, shorter or to that event */
			if (err > 1.0) {
				s->rejects++;
				rejected = 1;
				s->h = rk_next_h((target - s->y[Y_PHI]) /
				                 s->y[Y_OMEGA], err);
			}
			target = INFINITY;
			continue;
		}
		err = rk_step(sim_rhs, s, s->ny, s->t, s->y, s->f, h, &tol, y1, f1,
		              &k);
		if (err >= 0.0 && err <= 1.0)
			break;
		s->rejects++;
		rejected = 1;
		s->h = err < 0.0 ? 0.25 * h : rk_next_h(h, err);
		if (s->h < 1e-14)
			return -1;
	}
	if (!landed && !on_angle)
		s->h = rejected ? fmin(h, rk_next_h(h, err)) : rk_next_h(h, err);
	if (!on_angle)
		span_of_time_step(&sp, s, h, y1, f1, &k);
	turns_init(&tt, &sp.poly);
	th = locate_root(s, g, &sp, y1, &tt, &which);
	if (th <= 1.0) {
		double tr, yr[RK_MAX_DIM];

		/* the root on the dense output it was found on, to those that
		 * would know it, while the state is the step's start */
		span_state(&sp, th, &tr, yr);
		for (int r = 0; r < R_COUNT; r++)
			if (step_root_events[r].at_root != NULL)
				step_root_events[r].at_root(s, tr, yr);

		/* then a time step is taken again, to the root: the state at an
		 * event is an integrator state of fifth order (the dense output
		 * is one order short, and its error would gather at every valve
		 * event) */
		landed = 0;
		on_angle = 0;
		h = span_elapsed(&sp, th);
		if (h > 0.0) {
			rk_step(sim_rhs, s, s->ny, s->t, s->y, s->f, h, &tol, y1, f1,
			        &k);
		} else {
			/* the root at the step's start: no step, and a trace
			 * polynomial that stands still there */
			h = 0.0;
			memset(&k, 0, sizeof k);
			memcpy(y1, s->y, s->ny * sizeof y1[0]);
			memcpy(f1, s->f, s->ny * sizeof f1[0]);
		}
		span_of_time_step(&sp, s, h, y1, f1, &k);
	} else if (on_angle) {
		/* the angle events are landed on as roots are */
		angle_events_due(s, g, target, due);
		for (int r = 0; r < R_COUNT; r++)
			if (step_root_events[r].at_root != NULL)
				step_root_events[r].at_root(s, s->t + sp.h, y1);
	}
	h = sp.h;
	emit_trace_until(s, &sp, h);
	span_keep(&sp, &s->kept);
	memcpy(f0, s->f, s->ny * sizeof f0[0]);
	s->t = landed ? t_ev : s->t + h;
	memcpy(s->y, y1, s->ny * sizeof s->y[0]);
	memcpy(s->f, f1, s->ny * sizeof s->f[0]);
	s->steps++;
	if (th <= 1.0)   /* the step taken again: another polynomial */
		turns_init(&tt, &sp.poly);
	update_metrics(s, step_peak_rpm(s, &sp.poly, turns_get(&tt)[0]));
	sim_air_check(s);
	sim_dispatch(s);
	if (which >= 0)
		fire_root(s, which, g);
	if (on_angle)
		fire_angle_events(s, g, due);
	if (landed)
		fire_time_events(s, g);
	settle_faults(s, g);
	blow_check(s);
	air_final_latch(s);
	sim_dispatch(s);
	if (s->att.cp.fn != NULL && s->t >= s->att.cp.next) {
		s->att.cp.next = cp_next_mark(s->t, s->att.cp.dt);
		s->att.cp.fn(s->att.cp.ud, s);
	}
	return 0;
}

/* What a request that waits was waiting for, for its bound's message. */
static const char *goal_word(const goal *g)
{
	switch (g->kind) {
	case AS_RUN_OUTCOME:
		return "outcome";
	case AS_RUN_END:
		return "end of the start (the shaft at rest)";
	case AS_RUN_REVS:
		return "end of the revolutions asked";
	case AS_RUN_EVENT:
		return as_event_name(g->until);
	case AS_RUN_TIME:
		break;
	}
	return "end";
}

/* as_sim_run, a run by time landing at land seconds from now (>= the
 * amount; the same for `run T') */
static as_status
run_to(as_sim *s, as_run_kind kind, double amount, double land,
       as_event_kind until, char *err, size_t errlen)
{
	goal g;
	long n0 = s->steps;
	double t0 = s->t;

	memset(&g, 0, sizeof g);
	if (kind == AS_RUN_EVENT && (until < 0 || until >= AS_EV_COUNT)) {
		snprintf(err, errlen, "run: no such event");
		return AS_ERR_ARG;
	}
	if ((kind == AS_RUN_TIME || kind == AS_RUN_REVS) &&
	    !(amount > 0.0 && isfinite(amount))) {
		snprintf(err, errlen, "run: the amount must be a positive number");
		return AS_ERR_ARG;
	}
	if ((kind == AS_RUN_OUTCOME || kind == AS_RUN_END ||
	     kind == AS_RUN_EVENT) && !s->seq.pressed) {
		snprintf(err, errlen, "no start under way; use start first");
		return AS_ERR_STATE;
	}
	if (kind == AS_RUN_EVENT &&
	    as_sim_event_possible(s, until, err, errlen) != 0)
		return AS_ERR_STATE;
	if (kind == AS_RUN_OUTCOME && s->seq.ended &&
	    !actuator_busy(&s->valve, s->t)) {
		snprintf(err, errlen, "the start has ended (%s); start again",
		         s->seq.success ? "success" : "failure");
		return AS_ERR_STATE;
	}
	if (kind == AS_RUN_END && start_settled(s)) {
		/* the start is over: run on in time */
		kind = AS_RUN_TIME;
		if (!(amount > 0.0 && isfinite(amount)))
			amount = AS_RUN_ON_S;
	}
	g.kind = kind;
	g.until = until;
	g.until_seen = kind == AS_RUN_EVENT ? s->ev_seen[until] : 0;
	g.was_ended = s->seq.ended;
	g.t_stop = s->t + amount;
	g.t_land = s->t + (land > amount ? land : amount);
	if (kind == AS_RUN_EVENT)   /* amount > 0: at most that long */
		g.t_stop = amount > 0.0 && isfinite(amount) ? s->t + amount : 0.0;
	g.phi_stop = s->y[Y_PHI] + 2.0 * M_PI * amount;
	settle_faults(s, &g);
	if (sim_drain(s, err, errlen) != 0)
		return AS_ERR_STATE;
	while (!goal_met(s, &g)) {
		if (s->att.interrupt != NULL && *s->att.interrupt) {
			snprintf(err, errlen, "interrupted at t = %.3f s", s->t);
			return AS_INTERRUPTED;
		}
		if (g.kind != AS_RUN_TIME && s->t - t0 >= AS_RUN_MAX_S) {
			snprintf(err, errlen, "no %s within %g s, the most one "
			         "request covers (t = %.3f s)", goal_word(&g),
			         AS_RUN_MAX_S, s->t);
			return AS_ERR_STATE;
		}
		if (s->steps - n0 > MAX_STEPS_PER_RUN) {
			snprintf(err, errlen, "integrator step limit reached at "
			         "t = %.6f s", s->t);
			return AS_ERR_NUMERIC;
		}
		if (advance_once(s, &g)) {
			snprintf(err, errlen, "integrator failed at t = %.6f s "
			         "(step size collapsed)", s->t);
			return AS_ERR_NUMERIC;
		}
		if (s->log_full) {
			snprintf(err, errlen, "out of memory: the event log cannot "
			         "grow (t = %.3f s)", s->t);
			return AS_ERR_STATE;
		}
		if (sim_drain(s, err, errlen) != 0)
			return AS_ERR_STATE;
		if (sim_invariants(s, s->steps - n0, err, errlen) != 0)
			return AS_ERR_NUMERIC;
	}
	if (kind == AS_RUN_EVENT) {
		if (s->ev_seen[until] > g.until_seen)
			return AS_STOPPED;
		if (s->seq.ended && !g.was_ended) {
			snprintf(err, errlen, "the start ended (%s) before %s",
			         s->seq.success ? "success" : "failure",
			         as_event_name(until));
			return AS_STOPPED;
		}
		snprintf(err, errlen, "%s did not come within %g s",
		         as_event_name(until), amount);
		return AS_OK;
	}
	return (s->seq.ended && !g.was_ended) ? AS_STOPPED : AS_OK;
}

as_status
as_sim_run(as_sim *s, as_run_kind kind, double amount, as_event_kind until,
           char *err, size_t errlen)
{
	return run_to(s, kind, amount, amount, until, err, errlen);
}

as_status
sim_run_past(as_sim *s, double t_stop, double t_land, char *err,
             size_t errlen)
{
	if (!(t_land >= t_stop)) {
		snprintf(err, errlen, "run: its bound comes before its end");
		return AS_ERR_ARG;
	}
	return run_to(s, AS_RUN_TIME, t_stop - s->t, t_land - s->t,
	              AS_EV_START, err, errlen);
}
