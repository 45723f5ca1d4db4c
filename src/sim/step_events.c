/*
 * step_events.c - every event the stepper lands on, in two const tables:
 * the root events (a crank angle, the purge angle, the speed thresholds
 * of the sequence, the shaft stopping or breaking away, a revolution
 * goal, the compressor's pressure switch, the receivers' switch-over, the
 * faults' conditions) and the time events (valve kinks, controller
 * samples, the sequence's timers, the end of a requested interval, the
 * faults' times).  Each row says when the event is active or due, its
 * value, and what firing it does; stepper.c only runs over the rows.
 */
#include "sim/step_events.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/friction.h"
#include "model/exhaust.h"

#define BAR 1e5
#define TIME_EPS 1e-12

/* The torque the shaft must exceed to break away.  With no friction and
 * no brake it is zero, and the root function |applied| - 0 starts at the
 * button already at or above zero (the pistons' rounding residue at rest
 * is 3e-13 N m), so it never crosses: the shaft stood still under the
 * full starter torque.  BREAKAWAY_LEAST, a torque far below any the model
 * resolves, stands in for zero. */
#define BREAKAWAY_LEAST 1e-6   /* N m */

static double
breakaway_threshold(const as_sim *s)
{
	return fmax(friction_breakaway(&s->p) + s->p.load_torque,
	            BREAKAWAY_LEAST);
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
	double cat_top = s->model->cat.pressure[s->model->cat.n_pressure - 1];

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
		         breakaway_threshold(s), cat_torque(&s->model->cat, 0.0, cat_top));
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

/* ---- root events: active, value (rising through zero), fire ---- */

static int
crank_active(const as_sim *s, const goal *g)
{
	(void)g;
	return !s->stuck && s->dir > 0;
}

static double
crank_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_PHI] - crank_next_angle(s);
}

static double
crank_angle(const as_sim *s, const goal *g)
{
	(void)g;
	return crank_next_angle(s);
}

static void
crank_root_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_crank_fire(s);
}

static int
purge_active(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	/* a start on diesel purges nothing */
	return !s->stuck && s->dir > 0 && q->pressed && !q->ended &&
	       q->on_gas && s->y[Y_PHI] < s->phi_purge;
}

static double
purge_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_PHI] - s->phi_purge;
}

static double
purge_angle(const as_sim *s, const goal *g)
{
	(void)g;
	return s->phi_purge;
}

static void
purge_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_purge_complete(s);
}

static int
fo_active(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	return q->pressed && !q->ended && !q->fuel_on &&
	       (!q->fo_speed_seen || q->purge_met);
}

static double
fo_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_OMEGA] - s->p.on_speed;
}

static void
fo_fire(as_sim *s, goal *g)
{
	const as_params *p = &s->p;

	(void)g;
	if (!s->seq.fo_speed_seen) {
		s->m.t_fuel_on_speed_s = s->t;
		sim_log(s, AS_EV_FUEL_ON_SPEED, "fuel-on speed %.1f rpm "
		        "reached", p->on_speed * AS_RPM);
	}
	sim_apply(s, seq_feed(&s->seq, p, SEQ_SPEED_FUEL_ON, s->t,
	                      s->y[Y_OMEGA], NULL));
}

static int
dis_active(const as_sim *s, const goal *g)
{
	(void)g;
	return seq_may_disengage(&s->seq);
}

static double
dis_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_OMEGA] - s->p.disengage_speed;
}

static void
dis_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_SPEED_DISENGAGE, s->t,
	                      s->y[Y_OMEGA], NULL));
}

static int
succ_active(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	return !q->engaged && q->fired && !q->ended;
}

static double
succ_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_OMEGA] - s->omega_success;
}

static void
succ_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_SPEED_SUCCESS, s->t,
	                      s->y[Y_OMEGA], NULL));
}

static int
stall_active(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	return q->pressed && !q->engaged && !q->ended;
}

static double
stall_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return s->p.on_speed - y[Y_OMEGA];
}

static void
stall_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_SPEED_STALL, s->t,
	                      s->y[Y_OMEGA], NULL));
}

static int
rest_active(const as_sim *s, const goal *g)
{
	(void)g;
	return !s->stuck;
}

static double
rest_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return -y[Y_OMEGA] * s->dir;
}

static void
rest_fire(as_sim *s, goal *g)
{
	sim_obs o;

	(void)g;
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
}

static int
brk_active(const as_sim *s, const goal *g)
{
	(void)g;
	return s->stuck && s->seq.pressed;
}

static double
brk_value(const as_sim *s, const goal *g, double t, const double *y)
{
	sim_obs o;

	(void)g;
	sim_observe(s, t, y, &o);
	return fabs(o.applied) - breakaway_threshold(s);
}

static void
brk_fire(as_sim *s, goal *g)
{
	sim_obs o;

	(void)g;
	sim_observe(s, s->t, s->y, &o);
	s->stuck = 0;
	s->dir = o.applied > 0.0 ? 1 : -1;
	crank_events_seek(s, s->y[Y_PHI]);
	if (s->dir > 0 && s->y[Y_PHI] == s->phi0)
		sim_log(s, AS_EV_BREAKAWAY, "break-away: starter %.0f Nm at "
		        "%.2f bar", o.air.torque, o.air.p_starter_g / BAR);
}

static int
revs_active(const as_sim *s, const goal *g)
{
	(void)s;
	return g->kind == AS_RUN_REVS && !g->revs_hit;
}

static double
revs_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)s;
	(void)t;
	return y[Y_PHI] - g->phi_stop;
}

static double
revs_angle(const as_sim *s, const goal *g)
{
	(void)s;
	return g->phi_stop;
}

static void
revs_fire(as_sim *s, goal *g)
{
	(void)s;
	g->revs_hit = 1;
}

static int
comp_active(const as_sim *s, const goal *g)
{
	(void)g;
	return airplant_root_active(s);
}

static double
comp_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return airplant_root_value(s, y);
}

static void
comp_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_comp_fire(s);
}

static int
switch_active(const as_sim *s, const goal *g)
{
	(void)g;
	return airplant_switch_active(s);
}

static double
switch_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return airplant_switch_value(s, y);
}

static void
switch_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_switch_fire(s);
}

static int
fault_active(const as_sim *s, const goal *g)
{
	(void)g;
	return s->faults.n > 0 && faults_root_active(s);
}

static double
fault_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	return faults_root_value(s, t, y);
}

static void
fault_fire(as_sim *s, goal *g)
{
	(void)g;
	faults_root_fire(s);
}

static void
fault_at_root(as_sim *s, double t, const double *y)
{
	if (s->faults.n > 0 && faults_root_active(s))
		faults_root_mark(s, t, y);
}

/* A blow-through is done at its angle, the manifold clean: the angle is a
 * root, so that it ends there and not at whatever step passes it (the
 * manifold's gas changes only at exhaust-valve events, which are roots of
 * their own, and blow_check looks after every step). */
static int
blow_active(const as_sim *s, const goal *g)
{
	(void)g;
	return !s->stuck && s->dir > 0 && s->seq.blow && !s->seq.ended &&
	       s->y[Y_PHI] < s->phi_blow;
}

static double
blow_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return y[Y_PHI] - s->phi_blow;
}

static double
blow_angle(const as_sim *s, const goal *g)
{
	(void)g;
	return s->phi_blow;
}

static void
blow_fire(as_sim *s, goal *g)
{
	(void)g;
	blow_check(s);
}

/* The low-air alarm at the instant the pressure crosses its level, not at
 * the end of the step that passes it (sim_air_check also looks after
 * every step, for the jumps no root sees: a switch-over, a refill). */
static int
lowair_active(const as_sim *s, const goal *g)
{
	(void)g;
	return !isnan(alarms_air_root(&s->al, airplant_draw_gauge(s)));
}

static double
lowair_value(const as_sim *s, const goal *g, double t, const double *y)
{
	(void)g;
	(void)t;
	return alarms_air_root(&s->al, airplant_draw_gauge_at(s, y));
}

static void
lowair_fire(as_sim *s, goal *g)
{
	(void)g;
	sim_air_check(s);
}

const root_event step_root_events[R_COUNT] = {
	[R_CRANK] = { "crank-angle", crank_active, crank_value,
	              crank_root_fire, NULL, crank_angle },
	[R_PURGE] = { "purge-angle", purge_active, purge_value, purge_fire,
	              NULL, purge_angle },
	[R_FO] = { "fuel-on-speed", fo_active, fo_value, fo_fire, NULL,
	           NULL },
	[R_DIS] = { "disengage-speed", dis_active, dis_value, dis_fire, NULL,
	            NULL },
	[R_SUCC] = { "success-speed", succ_active, succ_value, succ_fire,
	             NULL, NULL },
	[R_STALL] = { "stall-speed", stall_active, stall_value, stall_fire,
	              NULL, NULL },
	[R_REST] = { "at-rest", rest_active, rest_value, rest_fire, NULL,
	             NULL },
	[R_BRK] = { "break-away", brk_active, brk_value, brk_fire, NULL,
	            NULL },
	[R_REVS] = { "run-revs", revs_active, revs_value, revs_fire, NULL,
	             revs_angle },
	[R_COMP] = { "compressor-switch", comp_active, comp_value, comp_fire,
	             NULL, NULL },
	[R_SWITCH] = { "receiver-switch", switch_active, switch_value,
	               switch_fire, NULL, NULL },
	[R_FAULT] = { "fault-condition", fault_active, fault_value, fault_fire,
	              fault_at_root, NULL },
	[R_BLOW] = { "blow-through-angle", blow_active, blow_value, blow_fire,
	             NULL, blow_angle },
	[R_LOWAIR] = { "low-air-level", lowair_active, lowair_value,
	               lowair_fire, NULL, NULL },
};

/* ---- time events: due (> s->t, or INFINITY), fire when due ---- */

static double
valve_due(const as_sim *s, const goal *g)
{
	(void)g;
	return actuator_next_time(&s->valve, s->t);
}

static void
valve_fire(as_sim *s, goal *g)
{
	(void)g;
	if (actuator_update(&s->valve, s->t)) {
		double x = actuator_value(&s->valve, s->t);
		sim_log(s, x > 0.5 ? AS_EV_VALVE_OPEN : AS_EV_VALVE_CLOSED,
		        "release valve %s", x > 0.5 ? "fully open" : "closed");
		check_cannot_move(s);
	}
}

static double
control_due(const as_sim *s, const goal *g)
{
	(void)g;
	return ctl_next_time(s, s->t);
}

static void
control_fire(as_sim *s, goal *g)
{
	(void)g;
	ctl_fire(s, s->t);   /* set point motion and controller samples */
}

static double
purge_time_due(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;

	(void)g;
	return p->fuel_logic == AS_FUEL_TIME && q->fo_speed_seen &&
	       !q->purge_met && !q->ended ? q->t_fo_speed + p->purge_time :
	       INFINITY;
}

static void
purge_time_fire(as_sim *s, goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;
	double t = s->t;

	(void)g;
	if (p->fuel_logic == AS_FUEL_TIME && q->fo_speed_seen && !q->purge_met &&
	    !q->ended && t >= q->t_fo_speed + p->purge_time - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_PURGE_MET, t, s->y[Y_OMEGA],
		                      NULL));
}

static double
rack_due(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	return q->fuel_on && !q->gas && !q->ended ?
	       q->t_fuel_on + s->p.rack_delay : INFINITY;
}

static void
rack_fire(as_sim *s, goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;
	double t = s->t;

	(void)g;
	if (q->fuel_on && !q->gas && !q->ended &&
	    t >= q->t_fuel_on + p->rack_delay - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_GAS_DUE, t,
		                      s->y[Y_OMEGA], NULL));
}

static double
fuel_timeout_due(const as_sim *s, const goal *g)
{
	const seq *q = &s->seq;

	(void)g;
	return q->pressed && !q->ended && !q->fuel_on && !q->blow ?
	       s->p.fuel_on_timeout : INFINITY;
}

static void
fuel_timeout_fire(as_sim *s, goal *g)
{
	const seq *q = &s->seq;
	const as_params *p = &s->p;
	double t = s->t;

	(void)g;
	if (q->pressed && !q->ended && !q->fuel_on &&
	    t >= p->fuel_on_timeout - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, p, SEQ_FUEL_TIMEOUT, t,
		                      s->y[Y_OMEGA], NULL));
}

static double
ignition_due(const as_sim *s, const goal *g)
{
	(void)g;
	return seq_ignition_deadline(&s->seq, &s->p);
}

/* the failed-ignition rule: the gas is shut off and the manifold must be
 * blown through before the next start */
static void
ignition_fire(as_sim *s, goal *g)
{
	const as_params *p = &s->p;
	double t = s->t;

	(void)g;
	if (t >= seq_ignition_deadline(&s->seq, p) - TIME_EPS) {
		unsigned act = seq_feed(&s->seq, p, SEQ_IGNITION_TIMEOUT, t,
		                        s->y[Y_OMEGA], NULL);
		/* unburned diesel is no explosive gas in the manifold: no
		 * blow-through is owed after a diesel start */
		if ((act & SEQ_ACT_FAILURE) && s->seq.on_gas)
			s->repurge = REPURGE_IGNITION;
		sim_apply(s, act);
	}
}

static double
time_limit_due(const as_sim *s, const goal *g)
{
	(void)g;
	return s->seq.pressed && !s->seq.ended ? s->p.time_limit : INFINITY;
}

static void
time_limit_fire(as_sim *s, goal *g)
{
	const seq *q = &s->seq;
	double t = s->t;

	(void)g;
	if (q->pressed && !q->ended && t >= s->p.time_limit - TIME_EPS)
		sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_TIME_LIMIT, t,
		                      s->y[Y_OMEGA], NULL));
}

/* the end of `run T' (or the bound of a run past a time, sim_run_past):
 * goal_met sees it */
static double
goal_due(const as_sim *s, const goal *g)
{
	(void)s;
	return g->kind == AS_RUN_TIME ? g->t_land : INFINITY;
}

/* the faults' own times: applied and removed between steps */
static double
faults_due(const as_sim *s, const goal *g)
{
	(void)g;
	return s->faults.n > 0 ? faults_next_time(s) : INFINITY;
}

/*
 * The dual-fuel changeover.  A dual-fuel engine starts on diesel and
 * takes gas only once it runs, and only where a gas engine could admit
 * it: what the engine's control checks before it opens the gas valve unit
 * (the gas train's own tightness test and supply pressure are the fuel
 * plant's, outside this model), each as this model has it:
 *   - the engine runs on its own: the start succeeded and its fuel is on
 *     (the pilot diesel keeps the ignition live through the changeover),
 *     engine.changeover_delay after the success at the least (warm-up and
 *     load, which this model does not carry, are the operator's delay);
 *   - no shutdown latched;
 *   - the exhaust manifold swept by fuel.purge_factor manifold volumes
 *     since the button (Eq. 6.2's a, the purge a gas start asks before
 *     its fuel-on; an engine running on diesel pumps it within seconds);
 *   - the gas detector reads below purge.until_lel (the level a
 *     blow-through must reach) and no gas alarm stands: gas left by an
 *     earlier run on gas must have been carried out first.
 * At the delay a manifold not yet fit holds the changeover back; it comes
 * at the first exhaust stroke that leaves the manifold fit (crank events
 * are the only ones that change it).  The gas valve unit stands
 * pressurised before a changeover, so the gas is at the admission valves
 * at the changeover's instant (no rack delay), and the gas's rules (the
 * manifold's unburned gas, the trip, the re-purge) apply from then on.
 */
const char *
sim_changeover_block(const as_sim *s, char *buf, size_t len)
{
	const as_params *p = &s->p;
	double revs = (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI);
	double swept = exhaust_pumped(p, revs) / p->exhaust_volume;
	double lel = s->gas / p->lel;

	if (!seq_changeover_pending(&s->seq, p))
		snprintf(buf, len, "the engine is not running on its diesel");
	else if (s->shutdown)
		snprintf(buf, len, "a shutdown is latched");
	else if (swept < p->purge_factor)
		snprintf(buf, len, "the manifold swept by %.3g of the %.3g "
		         "manifold volumes fuel.purge_factor asks", swept,
		         p->purge_factor);
	else if ((s->al.bits & (1u << AS_AK_GAS)) ||
	         !(lel < p->purge_until_lel))
		snprintf(buf, len, "the manifold holds %.2f %%LEL, not below "
		         "purge.until_lel %.3g %%LEL", lel * 100.0,
		         p->purge_until_lel * 100.0);
	else
		return NULL;
	return buf;
}

void
sim_changeover_try(as_sim *s)
{
	char why[160];

	if (sim_changeover_block(s, why, sizeof why) != NULL) {
		s->seq.changeover_wait = seq_changeover_pending(&s->seq, &s->p);
		return;
	}
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_CHANGEOVER, s->t,
	                      s->y[Y_OMEGA], NULL));
}

static double
changeover_due(const as_sim *s, const goal *g)
{
	(void)g;
	return seq_changeover_pending(&s->seq, &s->p) &&
	       !s->seq.changeover_wait ?
	       s->m.t_end_s + s->p.changeover_delay : INFINITY;
}

static void
changeover_fire(as_sim *s, goal *g)
{
	(void)g;
	if (seq_changeover_pending(&s->seq, &s->p) &&
	    !s->seq.changeover_wait &&
	    s->t >= s->m.t_end_s + s->p.changeover_delay - TIME_EPS)
		sim_changeover_try(s);
}

const time_event step_time_events[T_COUNT] = {
	[T_VALVE] = { "release-valve", valve_due, valve_fire },
	[T_CONTROL] = { "controller", control_due, control_fire },
	[T_PURGE] = { "purge-time", purge_time_due, purge_time_fire },
	[T_RACK] = { "rack-delay", rack_due, rack_fire },
	[T_FUEL_TIMEOUT] = { "fuel-on-timeout", fuel_timeout_due,
	                     fuel_timeout_fire },
	[T_IGNITION] = { "ignition-timeout", ignition_due, ignition_fire },
	[T_TIME_LIMIT] = { "time-limit", time_limit_due, time_limit_fire },
	[T_GOAL] = { "run-time", goal_due, NULL },
	[T_FAULTS] = { "faults", faults_due, NULL },
	[T_CHANGEOVER] = { "changeover", changeover_due, changeover_fire },
};
