/*
 * stepper.c - advancing a simulation: adaptive Dormand-Prince steps that
 * end exactly on every event.
 *
 * Time events (valve kinks, purge time, rack delay, time limits, the
 * end of a requested interval) are known in advance: a step is shortened to
 * land on them.  State events (a crank angle, a speed threshold, the shaft
 * stopping or breaking away) are functions of the state that rise through
 * zero: after each step their sign is checked, the earliest crossing is
 * located on the step's Hermite interpolant, and the step is redone from
 * its start to that instant, so the state at an event is an integrator
 * state, never an interpolated one.  Discrete changes are then made and
 * the derivative recomputed before the next step.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/friction.h"
#include "model/exhaust.h"

#define RPM (60.0 / (2.0 * M_PI))
#define BAR 1e5
#define MAX_STEP_TIME 0.1          /* s: bounds a step when nothing moves */
#define MAX_STEPS_PER_RUN 20000000L
#define TIME_EPS 1e-12

enum root_id {
	R_CRANK, R_PURGE, R_FO, R_DIS, R_SUCC, R_STALL, R_REST, R_BRK, R_REVS,
	R_COMP, R_SWITCH, R_FAULT, R_COUNT
};

typedef struct goal {
	as_run_kind kind;
	double t_stop;       /* AS_RUN_TIME */
	double phi_stop;     /* AS_RUN_REVS */
	as_event_kind until; /* AS_RUN_EVENT */
	unsigned long long until_seen; /* its count at the call's start */
	int was_ended;
	int revs_hit;
} goal;

static double
breakaway_threshold(const as_sim *s)
{
	return friction_breakaway(&s->p) + s->p.load_torque;
}

static int
root_active(const as_sim *s, int r, const goal *g)
{
	const seq *q = &s->seq;
	int moving_fwd = !s->stuck && s->dir > 0;

	switch (r) {
	case R_CRANK: return moving_fwd;
	case R_PURGE: return moving_fwd && q->pressed && !q->ended &&
		             s->y[Y_PHI] < s->phi_purge;
	case R_FO: return q->pressed && !q->ended && !q->fuel_on &&
		          (!q->fo_speed_seen || q->purge_met);
	case R_DIS: return q->engaged && !q->ended;
	case R_SUCC: return !q->engaged && q->fired && !q->ended;
	case R_STALL: return q->pressed && !q->engaged && !q->ended;
	case R_REST: return !s->stuck;
	case R_BRK: return s->stuck && s->seq.pressed;
	case R_REVS: return g->kind == AS_RUN_REVS && !g->revs_hit;
	case R_COMP: return airplant_root_active(s);
	case R_SWITCH: return airplant_switch_active(s);
	case R_FAULT: return s->faults.n > 0 && faults_root_active(s);
	}
	return 0;
}

/* Each root function rises through zero at its event. */
static double
root_value(const as_sim *s, int r, const goal *g, double t, const double *y)
{
	double w = y[Y_OMEGA];
	sim_obs o;

	switch (r) {
	case R_CRANK: return y[Y_PHI] - crank_next_angle(s);
	case R_PURGE: return y[Y_PHI] - s->phi_purge;
	case R_FO: return w - s->p.on_speed;
	case R_DIS: return w - s->p.disengage_speed;
	case R_SUCC: return w - s->omega_success;
	case R_STALL: return s->p.on_speed - w;
	case R_REST: return -w * s->dir;
	case R_BRK:
		sim_observe(s, t, y, &o);
		return fabs(o.applied) - breakaway_threshold(s);
	case R_REVS: return y[Y_PHI] - g->phi_stop;
	case R_COMP: return airplant_root_value(s, y);
	case R_SWITCH: return airplant_switch_value(s, y);
	case R_FAULT: return faults_root_value(s, t, y);
	}
	return -1.0;
}

static double
next_time_event(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;
	double t = s->t, next = actuator_next_time(&s->valve, t);

	next = fmin(next, ctl_next_time(s, t));   /* controller samples */

#define CONSIDER(cond, when) \
	do { if ((cond) && (when) > t + TIME_EPS && (when) < next) next = (when); } while (0)
	CONSIDER(p->fuel_logic == AS_FUEL_TIME && q->fo_speed_seen &&
	         !q->purge_met && !q->ended, q->t_fo_speed + p->purge_time);
	CONSIDER(q->fuel_on && !q->gas && !q->ended,
	         q->t_fuel_on + p->rack_delay);
	CONSIDER(q->pressed && !q->ended && !q->fuel_on && !q->blow,
	         p->fuel_on_timeout);
	CONSIDER(1, seq_ignition_deadline(q, p));
	CONSIDER(q->pressed && !q->ended, p->time_limit);
	CONSIDER(g->kind == AS_RUN_TIME, g->t_stop);
	CONSIDER(s->faults.n > 0, faults_next_time(s));
#undef CONSIDER
	return next;
}

static void
emit_trace(as_sim *s, double t0, const double *y0, const double *f0,
           double h, const double *y1, const double *f1)
{
	double yi[RK_MAX_DIM];
	as_sample smp;

	for (int k = 0; k < AS_SIM_SINKS; k++) {
		sim_sink *sk = &s->att.sink[k];

		while (sk->fn && sk->next <= t0 + h + TIME_EPS) {
			double th = h > 0.0 ? (sk->next - t0) / h : 1.0;

			if (th < 0.0)
				th = 0.0;
			rk_hermite(s->ny, h, th, y0, f0, y1, f1, yi);
			sim_sample_at(s, sk->next, yi, &smp);
			sk->fn(sk->ud, &smp);
			sk->next += sk->dt;
		}
	}
}

static void
update_metrics(as_sim *s)
{
	as_metrics *m = &s->m;
	double rpm = fabs(s->y[Y_OMEGA]) * RPM;

	if (!s->seq.pressed)
		return;
	if (!s->seq.ended && !(rpm <= m->max_rpm))
		m->max_rpm = rpm;
	if (s->seq.fo_speed_seen && !s->seq.fuel_on && !s->seq.ended &&
	    !(rpm <= m->max_purge_rpm)) {
		/* overshoot of the speed reference of Eq. 6.17 while purging */
		double ref = (s->p.on_speed + s->p.ripple) * RPM;
		m->max_purge_rpm = rpm;
		m->overshoot_rpm = rpm > ref ? rpm - ref : 0.0;
	}
	/* the start's air and bottle figures run until the release valve has
	 * shut after the outcome: a leak or a refill later is not the start's */
	if (s->seq.ended && !actuator_busy(&s->valve, s->t) &&
	    actuator_value(&s->valve, s->t) <= 0.0 && !s->air_final)
		s->air_final = 1;
	else if (s->air_final)
		return;
	m->air_used_kg = s->y[Y_AIR];
	m->air_used_m3 = s->y[Y_AIR] / s->p.density_atm;
	m->bottle_end_bar = (tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                     s->p.p_atm_abs) / BAR;
	m->bottle_drop_bar = m->bottle_start_bar - m->bottle_end_bar;
}

/* At rest with the valve fully open and the torque below break-away the
 * shaft will never move again: the starter's torque only falls as the
 * bottle empties.  Ends the start with the reason. */
static void
check_cannot_move(as_sim *s)
{
	sim_obs o;
	char why[200];
	double revs = (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI);
	double cat_top = s->cat.pressure[s->cat.n_pressure - 1];

	if (!s->stuck || !s->seq.pressed || s->seq.ended ||
	    actuator_busy(&s->valve, s->t) || actuator_value(&s->valve, s->t) < 1.0 ||
	    ctl_may_rise(s, s->t))
		return;
	sim_observe(s, s->t, s->y, &o);
	if (fabs(o.applied) > breakaway_threshold(s))
		return;
	if (!isfinite(s->p_break)) {
		char what[40] = "no break-away";
		if (revs >= 1e-9)
			snprintf(what, sizeof what, "stall after %.2f rev", revs);
		/* the event log keeps 119 characters: say it short */
		snprintf(why, sizeof why, "%s: needs %.0f Nm, no supply pressure "
		         "gives it (starter at most %.0f Nm at rest)", what,
		         breakaway_threshold(s), cat_torque(&s->cat, 0.0, cat_top));
	} else if (revs < 1e-9)
		snprintf(why, sizeof why, "no break-away: starter %.0f Nm at %.2f "
		         "bar, break-away needs %.0f Nm (%.2f bar at the starter)",
		         o.air.torque, o.air.p_starter_g / BAR,
		         breakaway_threshold(s), s->p_break / BAR);
	else if (o.air.p_pipe - s->p.p_atm_abs < s->p_break)
		snprintf(why, sizeof why, "stall after %.2f rev: the bottle is down "
		         "to %.2f bar, below the %.2f bar the starter needs to move "
		         "the engine", revs, (o.air.p_pipe - s->p.p_atm_abs) / BAR,
		         s->p_break / BAR);
	else
		snprintf(why, sizeof why, "stall after %.2f rev: starter %.0f Nm "
		         "at %.2f bar cannot turn the engine past compression",
		         revs, o.air.torque, o.air.p_starter_g / BAR);
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_CANNOT_MOVE, s->t, 0.0, why));
}

void
sim_purge_complete(as_sim *s)
{
	const as_params *p = &s->p;

	/* the crank logic's condition; the time logic does not count the
	 * volume (the root stays, so both logics step alike) */
	if (p->fuel_logic != AS_FUEL_CRANK || s->seq.blow)
		return;
	if (p->purge_factor > 0.0)
		sim_log(s, AS_EV_PURGE_COMPLETE, "%.3g manifold volumes pumped "
		        "in %.2f rev", p->purge_factor,
		        (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI));
	else
		sim_log(s, AS_EV_PURGE_COMPLETE, "no purge asked for "
		        "(fuel.purge_factor 0)");
	if (p->fuel_logic == AS_FUEL_CRANK)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_PURGE_MET, s->t,
		                      s->y[Y_OMEGA], NULL));
}

static void
fire_root(as_sim *s, int r, goal *g)
{
	const as_params *p = &s->p;
	sim_obs o;

	switch (r) {
	case R_CRANK:
		crank_fire(s);
		break;
	case R_PURGE:
		sim_purge_complete(s);
		break;
	case R_FO:
		if (!s->seq.fo_speed_seen) {
			s->m.t_fuel_on_speed_s = s->t;
			sim_log(s, AS_EV_FUEL_ON_SPEED, "fuel-on speed %.1f rpm "
			        "reached", p->on_speed * RPM);
		}
		sim_apply(s, seq_feed(&s->seq, p, SEQ_SPEED_FUEL_ON, s->t,
		                      s->y[Y_OMEGA], NULL));
		break;
	case R_DIS:
		sim_apply(s, seq_feed(&s->seq, p, SEQ_SPEED_DISENGAGE, s->t,
		                      s->y[Y_OMEGA], NULL));
		break;
	case R_SUCC:
		sim_apply(s, seq_feed(&s->seq, p, SEQ_SPEED_SUCCESS, s->t,
		                      s->y[Y_OMEGA], NULL));
		break;
	case R_STALL:
		sim_apply(s, seq_feed(&s->seq, p, SEQ_SPEED_STALL, s->t,
		                      s->y[Y_OMEGA], NULL));
		break;
	case R_REST:
		s->y[Y_OMEGA] = 0.0;
		s->stuck = 1;
		crank_events_seek(s, s->y[Y_PHI]);
		sim_refresh(s);
		sim_observe(s, s->t, s->y, &o);
		if (fabs(o.applied) > breakaway_threshold(s)) {
			s->stuck = 0;   /* rocked back: moves off again at once */
			s->dir = o.applied > 0.0 ? 1 : -1;
		} else if (s->seq.ended) {
			sim_log(s, AS_EV_AT_REST, "shaft at rest");
		} else {
			check_cannot_move(s);
		}
		break;
	case R_BRK:
		sim_observe(s, s->t, s->y, &o);
		s->stuck = 0;
		s->dir = o.applied > 0.0 ? 1 : -1;
		crank_events_seek(s, s->y[Y_PHI]);
		if (s->dir > 0 && s->y[Y_PHI] == s->phi0)
			sim_log(s, AS_EV_BREAKAWAY, "break-away: starter %.0f Nm at "
			        "%.2f bar", o.air.torque, o.air.p_starter_g / BAR);
		break;
	case R_REVS:
		g->revs_hit = 1;
		break;
	case R_COMP:
		airplant_fire(s);
		break;
	case R_SWITCH:
		airplant_switch_fire(s);
		break;
	case R_FAULT:
		faults_root_fire(s);
		break;
	}
	sim_refresh(s);
}

static void
fire_time_events(as_sim *s, const goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;
	double t = s->t;

	(void)g;
	if (actuator_update(&s->valve, t)) {
		double x = actuator_value(&s->valve, t);
		sim_log(s, x > 0.5 ? AS_EV_VALVE_OPEN : AS_EV_VALVE_CLOSED,
		        "release valve %s", x > 0.5 ? "fully open" : "closed");
		check_cannot_move(s);
	}
	ctl_fire(s, t);   /* set point motion and controller samples */
	if (p->fuel_logic == AS_FUEL_TIME && q->fo_speed_seen && !q->purge_met &&
	    !q->ended && t >= q->t_fo_speed + p->purge_time - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_PURGE_MET, t, s->y[Y_OMEGA],
		                      NULL));
	if (q->fuel_on && !q->gas && !q->ended &&
	    t >= q->t_fuel_on + p->rack_delay - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_GAS_DUE, t,
		                      s->y[Y_OMEGA], NULL));
	if (q->pressed && !q->ended && !q->fuel_on &&
	    t >= p->fuel_on_timeout - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_FUEL_TIMEOUT, t,
		                      s->y[Y_OMEGA], NULL));
	/* the failed-ignition rule: the gas is shut off and the manifold
	 * must be blown through before the next start */
	if (t >= seq_ignition_deadline(q, p) - TIME_EPS) {
		unsigned act = seq_feed(&s->seq, p, SEQ_IGNITION_TIMEOUT, t,
		                        s->y[Y_OMEGA], NULL);
		if (act & SEQ_ACT_FAILURE)
			s->repurge = REPURGE_IGNITION;
		sim_apply(s, act);
	}
	if (q->pressed && !q->ended && t >= p->time_limit - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_TIME_LIMIT, t,
		                      s->y[Y_OMEGA], NULL));
	sim_refresh(s);
}

/* Earliest root crossing in the step, as a fraction of it, or 2 for none.
 * Illinois iteration on the Hermite interpolant. */
static double
locate_root(const as_sim *s, const goal *g, double h, const double *y1,
            const double *f1, int *which)
{
	double best = 2.0, yi[RK_MAX_DIM];

	for (int r = 0; r < R_COUNT; r++) {
		double a = 0.0, b = 1.0, ga, gb;
		int side = 0;

		if (!root_active(s, r, g))
			continue;
		ga = root_value(s, r, g, s->t, s->y);
		gb = root_value(s, r, g, s->t + h, y1);
		if (!(ga < 0.0 && gb >= 0.0))
			continue;
		for (int it = 0; it < 60 && b - a > 1e-13; it++) {
			double c = (a * gb - b * ga) / (gb - ga), gc;

			if (!(c > a && c < b))
				c = 0.5 * (a + b);
			rk_hermite(s->ny, h, c, s->y, s->f, y1, f1, yi);
			gc = root_value(s, r, g, s->t + c * h, yi);
			if (gc >= 0.0) {
				b = c;
				gb = gc;
				if (side == 1)
					ga *= 0.5;
				side = 1;
			} else {
				a = c;
				ga = gc;
				if (side == -1)
					gb *= 0.5;
				side = -1;
			}
		}
		if (b < best) {
			best = b;
			*which = r;
		}
	}
	return best;
}

/* Faults due now take effect between steps.  One that changes friction
 * or the starter's torque can move the break-away threshold past the
 * applied torque in a jump, which no sign change would find. */
static void
settle_faults(as_sim *s, goal *g)
{
	if (s->faults.n > 0)
		faults_fire(s);
	if (!s->faults.dirty)
		return;
	s->faults.dirty = 0;
	if (root_active(s, R_BRK, g) && root_value(s, R_BRK, g, s->t, s->y) >= 0.0)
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

	if (!s->stuck && w * h > s->p.max_step_angle)
		h = s->p.max_step_angle / w;
	return h;
}

/* One accepted step (possibly cut at an event).  Returns 0, or -1 when
 * the step size collapsed. */
static int
advance_once(as_sim *s, goal *g)
{
	rk_tol tol = { s->p.rtol, s->atol };
	double y1[RK_MAX_DIM], f1[RK_MAX_DIM];
	double t_ev = next_time_event(s, g), h, err, th;
	int landed, which = -1;

	for (;;) {
		h = fmin(s->h, max_step(s));
		landed = s->t + h >= t_ev - TIME_EPS;
		if (landed)
			h = t_ev - s->t;
		err = rk_step(sim_rhs, s, s->ny, s->t, s->y, s->f, h, &tol, y1, f1);
		if (err >= 0.0 && err <= 1.0)
			break;
		s->rejects++;
		s->h = err < 0.0 ? 0.25 * h : rk_next_h(h, err);
		if (s->h < 1e-14)
			return -1;
	}
	if (!landed)
		s->h = rk_next_h(h, err);
	th = locate_root(s, g, h, y1, f1, &which);
	if (th <= 1.0) {
		double hr = th * h;

		if (root_active(s, R_FAULT, g)) {
			/* which condition atoms change at this root (theirs, or
			 * another root at the same instant), on the interpolant the
			 * root was found on, while the state is the step's start */
			double yr[RK_MAX_DIM];

			rk_hermite(s->ny, h, th, s->y, s->f, y1, f1, yr);
			faults_root_mark(s, s->t + hr, yr);
		}

		landed = 0;
		if (hr > 0.0)
			rk_step(sim_rhs, s, s->ny, s->t, s->y, s->f, hr, &tol, y1, f1);
		else {
			memcpy(y1, s->y, s->ny * sizeof y1[0]);
			memcpy(f1, s->f, s->ny * sizeof f1[0]);
		}
		h = hr;
	}
	emit_trace(s, s->t, s->y, s->f, h, y1, f1);
	s->t = landed ? t_ev : s->t + h;
	memcpy(s->y, y1, s->ny * sizeof s->y[0]);
	memcpy(s->f, f1, s->ny * sizeof s->f[0]);
	s->steps++;
	update_metrics(s);
	alarms_check_air(s);
	if (which >= 0)
		fire_root(s, which, g);
	if (landed)
		fire_time_events(s, g);
	settle_faults(s, g);
	blow_check(s);
	if (s->att.cp.fn != NULL && s->t >= s->att.cp.next) {
		s->att.cp.next = cp_next_mark(s->t, s->att.cp.dt);
		s->att.cp.fn(s->att.cp.ud, s);
	}
	return 0;
}

as_status
as_sim_run(as_sim *s, as_run_kind kind, double amount, as_event_kind until,
           char *err, size_t errlen)
{
	goal g;
	long n0 = s->steps;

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
	if (kind == AS_RUN_EVENT)   /* amount > 0: at most that long */
		g.t_stop = amount > 0.0 && isfinite(amount) ? s->t + amount : 0.0;
	g.phi_stop = s->y[Y_PHI] + 2.0 * M_PI * amount;
	settle_faults(s, &g);
	while (!goal_met(s, &g)) {
		if (s->att.interrupt != NULL && *s->att.interrupt) {
			snprintf(err, errlen, "interrupted at t = %.3f s", s->t);
			return AS_INTERRUPTED;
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
