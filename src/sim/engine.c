/*
 * engine.c - a simulation's life: creation from a scenario and a bottle,
 * the whole-state copy, the start button, the operator stop, the
 * sequence's actions and the metrics of the start.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/param_check.h"
#include "sim/scenario_impl.h"
#include "model/friction.h"
#include "model/exhaust.h"
#include "control/allocation.h"
#include "control/modes.h"

#define BAR 1e5

static double
gauge_bar(const as_sim *s, const double *y)
{
	return (tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs) / BAR;
}

/* Least starter supply pressure (Pa gauge) whose torque at rest exceeds the
 * break-away torque plus the brake, by bisection on the catalogue. */
static double
breakaway_pressure(const as_sim *s)
{
	double need = friction_breakaway(&s->p) + s->p.load_torque;
	const as_catalogue *cat = &s->model->cat;
	double lo = 0.0, hi = cat->pressure[cat->n_pressure - 1];

	if (cat_torque(cat, 0.0, hi) < need)
		return INFINITY;
	for (int i = 0; i < 60; i++) {
		double mid = 0.5 * (lo + hi);
		if (cat_torque(cat, 0.0, mid) < need)
			lo = mid;
		else
			hi = mid;
	}
	return hi;
}

static void
set_tolerances(as_sim *s)
{
	const engine_model *em = &s->model->em;
	double e0 = s->p.p_atm_abs * pow(em->g.vc + em->g.vd, s->p.kappa);

	s->atol[Y_PHI] = 1e-8;
	s->atol[Y_OMEGA] = 1e-6;
	s->atol[Y_MASS] = 1e-8 * s->y[Y_MASS] + 1e-12;
	s->atol[Y_TEMP] = 1e-6;
	s->atol[Y_AIR] = 1e-8 * s->y[Y_MASS] + 1e-12;
	for (int i = 0; i < em->n; i++)
		s->atol[Y_E0 + i] = 1e-6 * e0;
}

/* The shaft at rest at its initial angle with the bottle as b has it and
 * every cylinder at atmospheric pressure: the state before the start
 * button. */
static void
rest_state(as_sim *s, const as_bottle *b)
{
	const as_params *p = &s->p;

	memset(s->y, 0, sizeof s->y);
	memset(s->cyl, 0, sizeof s->cyl);
	s->t = 0.0;
	s->ny = Y_E0 + s->model->em.n;
	s->y[Y_PHI] = p->crank_angle;
	/* the bottle's mass by the same law a full one's is */
	s->y[Y_MASS] = bottle_mass_at(p, b->pressure, b->temperature,
	                              p->tank_volume);
	s->y[Y_TEMP] = b->temperature;
	s->bottle_starts = b->starts;
	s->bottle_failed = b->failed;
	s->bottle_purges = b->purges;
	s->repurge = b->repurge;
	s->turning_gear = b->turning_gear;
	s->shutdown = b->shutdown;
	s->phi_blow = NAN;
	s->t_room = p->tank_temperature;
	s->stuck = 1;
	s->dir = 1;
	s->gas = (b->gas_set ? b->gas_lel : p->exhaust_gas) * p->lel;
	/* a diesel's manifold holds no gas (params_check refuses an initial
	 * one): what a bottle carried from a gas engine's session is not
	 * this engine's */
	if (p->engine_fuel == AS_ENGINE_DIESEL)
		s->gas = 0.0;
	s->phi0 = p->crank_angle;
	s->phi_purge = p->crank_angle + exhaust_purge_angle(p);
	s->phi_gas = NAN;
	s->omega_success = p->success_fraction * p->gov_speed;
	actuator_init(&s->valve, 0.0, 1.0 / p->valve_open_time,
	              1.0 / p->valve_close_time, p->valve_delay);
	seq_init(&s->seq);
	governor_init(&s->gov);
	crank_events_init(s);
	crank_events_seek(s, s->y[Y_PHI]);
	set_tolerances(s);
	s->h = 1e-4;
	s->steps = s->rejects = 0;
	s->n_events = 0;
	s->log_full = 0;
	s->air_final = 0;
	s->gw_on = 0;             /* the watch's level is kept */
	s->gw_t = s->gw_lel = NAN;
	memset(s->ev_seen, 0, sizeof s->ev_seen);
	memset(&s->pend, 0, sizeof s->pend);
	memset(&s->m, 0, sizeof s->m);
	s->m.t_fuel_on_s = s->m.t_ignition_s = s->m.t_disengage_s = NAN;
	s->m.t_end_s = s->m.t_fuel_on_speed_s = NAN;
	s->m.purge_volumes = s->m.revs_to_fuel_on = NAN;
	s->m.max_purge_rpm = s->m.overshoot_rpm = NAN;
	s->m.decel_rpm = NAN;
	s->m.recv_start_bar[0] = s->m.recv_start_bar[1] = NAN;
	s->m.recv_end_bar[0] = s->m.recv_end_bar[1] = NAN;
	s->strobe_w = NAN;
	/* a diesel has no gas detector: no peak to read */
	s->m.gas_peak_lel = p->engine_fuel == AS_ENGINE_DIESEL ? NAN :
	                    s->gas / p->lel * 100.0;
	s->m.bottle_start_bar = gauge_bar(s, s->y);
	s->m.bottle_end_bar = s->m.bottle_start_bar;
	ctl_reset(s);
	sim_refresh(s);
}

/* The scenario's prepared faults, each at its trigger relative to this
 * start's button (the clock is at 0), under the scenario's ids. */
static int
arm_faults(as_sim *s, const as_scenario *sc, char *err, size_t errlen)
{
	char msg[256], what[96];

	for (int i = 0; i < sc->nfaults; i++)
		if (as_sim_fault_add_id(s, sc->fault_id[i], &sc->faults[i], msg,
		                        sizeof msg) < 0) {
			as_fault_describe(&sc->faults[i], what, sizeof what);
			snprintf(err, errlen, "prepared fault #%d (%s): %s; 'clear "
			         "%d' or change the scenario", sc->fault_id[i],
			         what, msg, sc->fault_id[i]);
			return -1;
		}
	if (sc->next_fault_id > s->faults.next_id)
		s->faults.next_id = sc->next_fault_id;
	return 0;
}

void
as_bottle_full(const as_scenario *sc, as_bottle *b)
{
	b->pressure = sc->p.tank_pressure;
	b->temperature = sc->p.tank_temperature;
	b->starts = 0;
	b->failed = 0;
	b->purges = 0;
	b->repurge = 0;
	b->turning_gear = 0;
	b->shutdown = 0;
	b->gas_set = 0;
	b->gas_lel = 0.0;
	b->own = 0;
	b->compressor_running = 0;
	b->r2_set = 0;
	b->r2_pressure = sc->p.tank2_pressure;
	b->r2_temperature = sc->p.tank_temperature;
	b->recv_use = 0;
}

as_sim *
as_sim_new(const as_scenario *sc, char *err, size_t errlen)
{
	return as_sim_new_bottle(sc, NULL, err, errlen);
}

as_sim *
as_sim_new_bottle(const as_scenario *sc, const as_bottle *b, char *err,
                  size_t errlen)
{
	return as_sim_new_like(sc, b, NULL, err, errlen);
}

as_sim *
as_sim_new_like(const as_scenario *sc, const as_bottle *b,
                const as_sim *like, char *err, size_t errlen)
{
	const as_param_info *names[PARAM_CHECK_NAMES + 1];
	as_bottle full;
	sim_fx fx;
	as_sim *s;

	/* set and load refuse these already; a scenario built another way
	 * (a program filling as_params) meets the same check */
	if (params_check(&sc->p, names, err, errlen) < 0)
		return NULL;

	if (b == NULL) {
		as_bottle_full(sc, &full);
		b = &full;
	}
	if (!(b->pressure + sc->p.p_atm_abs > 0.0) || !isfinite(b->pressure) ||
	    !(b->temperature > 0.0) || !isfinite(b->temperature) ||
	    b->starts < 0 || b->failed < 0 || b->purges < 0 ||
	    (b->gas_set && !(b->gas_lel >= 0.0 && b->gas_lel <= 1e3))) {
		snprintf(err, errlen, "bottle at %g bar and %g K after %d "
		         "starts: not a state a bottle can be in",
		         b->pressure / BAR, b->temperature, b->starts);
		return NULL;
	}
	if (sc->p.cylinders < 1 || sc->p.cylinders > AS_MAX_CYLINDERS ||
	    Y_E0 + sc->p.cylinders > RK_MAX_DIM) {
		snprintf(err, errlen, "engine.cylinders = %d; allowed 1 .. %d",
		         sc->p.cylinders, AS_MAX_CYLINDERS);
		return NULL;
	}
	s = calloc(1, sizeof *s);
	/* the model like has is the one sc would build: shared, not built
	 * again (a lesson's starts on one scenario build it once) */
	if (s != NULL && like != NULL && sim_model_is(like->model, &sc->p,
	                                              &sc->cat))
		s->model = sim_model_ref(like->model);
	else if (s != NULL)
		s->model = sim_model_new(&sc->p, &sc->cat);
	if (s == NULL || s->model == NULL) {
		free(s);
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	s->p = sc->p;
	snprintf(s->scenario, sizeof s->scenario, "%s", sc->name);
	/* control.ripple 0: A_w,max of Eq. 6.17 from the model's own piston
	 * ripple at the fuel-on speed, the lowest speed it must clear */
	if (s->p.ripple <= 0.0)
		s->p.ripple = piston_ripple(&s->model->em, s->p.on_speed);
	/* control.setpoint_low 0: u1 of Eq. 6.20 on this catalogue, the
	 * pressure whose torque at the reference speed is the friction bound
	 * rho1 = 1.2 tau_f of Eq. 6.10 (Section 6.7) */
	if (s->p.setpoint_low <= 0.0) {
		double w_ref = s->p.on_speed + s->p.ripple;
		double tau = 1.2 * friction_torque(&s->p, w_ref);
		double p_low = alloc_pressure(&s->model->cat, tau, w_ref);
		s->p.setpoint_low = isfinite(p_low) ? p_low : s->p.setpoint_high;
	}
	rest_state(s, b);
	faults_init(s);
	/* conditions are looked at once the receivers are as the bottle
	 * hands them over (a bottle pressure read before would be wrong) */
	s->faults.hold = 1;
	if (arm_faults(s, sc, err, errlen) != 0) {
		as_sim_free(s);
		return NULL;
	}
	airplant_receivers_init(s, b);
	fx_init(&fx);
	airplant_init(s, b, &fx);
	sim_commit(s, &fx);
	s->p_break = breakaway_pressure(s);
	alarms_init_air(&s->al, sc_least_start_cached(sc), s->p_break,
	                s->p.low_air_deadband);
	sim_gas_check(s);   /* a manifold or bottle that starts in alarm */
	sim_air_check(s);
	/* the ON triggers hear these events while the conditions still wait */
	sim_dispatch(s);
	s->faults.hold = 0;
	if (s->faults.n > 0)
		sim_faults_fire(s);   /* a condition true at the start applies now */
	if (sim_drain(s, err, errlen) != 0) {
		as_sim_free(s);
		return NULL;
	}
	return s;
}

as_sim *
as_sim_dup(const as_sim *s)
{
	as_sim *d = malloc(sizeof *d);

	if (d == NULL)
		return NULL;
	*d = *s;
	memset(&d->att, 0, sizeof d->att);
	d->events = NULL;
	/* the copy's log is as long as the original's, not as roomy: a copy
	 * kept (a backtrack point, a snapshot) never grows, and one that
	 * runs grows it as the original would */
	d->cap_events = s->n_events;
	if (s->n_events > 0) {
		d->events = malloc((size_t)s->n_events * sizeof d->events[0]);
		if (d->events == NULL) {
			free(d);
			return NULL;
		}
		memcpy(d->events, s->events,
		       (size_t)s->n_events * sizeof d->events[0]);
	}
	sim_model_ref(d->model);
	return d;
}

size_t
as_sim_state_bytes(const as_sim *s)
{
	return sizeof *s + (size_t)s->n_events * sizeof s->events[0];
}

void
as_sim_free(as_sim *s)
{
	if (s == NULL)
		return;
	free(s->events);
	sim_model_unref(s->model);
	free(s);
}

void
sim_refresh(as_sim *s)
{
	sim_books_refresh(s);   /* the air books keep the step's end rate */
	sim_rhs(s, s->t, s->y, s->f);
}

static void
record_end(as_sim *s)
{
	as_metrics *m = &s->m;

	m->ended = 1;
	m->success = s->seq.success;
	m->t_end_s = s->t;
	snprintf(m->reason, sizeof m->reason, "%s", s->seq.reason);
}

void
sim_apply(as_sim *s, unsigned act)
{
	const as_params *p = &s->p;

	if (act & SEQ_ACT_OPEN_VALVE)
		faults_valve_command(s, 1.0);   /* unless a fault holds it */
	if (act & SEQ_ACT_CLOSE_VALVE)
		faults_valve_command(s, 0.0);
	if (act & SEQ_ACT_FUEL_ON) {
		double revs = (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI);

		governor_enable(&s->gov, s->t);
		s->m.t_fuel_on_s = s->t;
		s->m.revs_to_fuel_on = revs;
		if (!s->seq.on_gas)   /* a diesel start purges nothing */
			sim_log(s, AS_EV_FUEL_ON, "fuel-on at %.1f rpm after %.2f "
			        "rev: diesel start, no purge; diesel due in %.2f s, "
			        "compression ignition", s->y[Y_OMEGA] * AS_RPM, revs,
			        p->rack_delay);
		else {
			s->m.purge_volumes = exhaust_pumped(p, revs) /
			                     p->exhaust_volume;
			sim_log(s, AS_EV_FUEL_ON, "fuel-on at %.1f rpm after %.2f "
			        "rev (%.2f manifold volumes purged); gas due in "
			        "%.2f s", s->y[Y_OMEGA] * AS_RPM, revs,
			        s->m.purge_volumes, p->rack_delay);
		}
	}
	if ((act & SEQ_ACT_GAS) && !s->seq.on_gas)
		sim_log(s, AS_EV_DIESEL_ON, "diesel on: fuel at the injectors, "
		        "%.1f rpm", s->y[Y_OMEGA] * AS_RPM);
	else if (act & SEQ_ACT_GAS) {
		s->phi_gas = s->y[Y_PHI];
		sim_log(s, AS_EV_GAS_ADMITTED, "gas at the admission valves, "
		        "%.1f rpm", s->y[Y_OMEGA] * AS_RPM);
	}
	if (act & SEQ_ACT_CHANGEOVER) {
		/* the slip of the first cycles with gas counts from here */
		s->phi_gas = s->y[Y_PHI];
		sim_log(s, AS_EV_CHANGEOVER, "changeover to gas at %.0f rpm, "
		        "%.3g s after the start's success: manifold %.2f %%LEL, "
		        "%.3g manifold volumes pumped since the start; pilot "
		        "diesel ignition", s->y[Y_OMEGA] * AS_RPM,
		        s->t - s->m.t_end_s, s->gas / p->lel * 100.0,
		        exhaust_pumped(p, (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI)) /
		        p->exhaust_volume);
	}
	/* the first charge that burns logs the ignition (crank.c) */
	if (act & SEQ_ACT_DISENGAGE) {
		s->m.t_disengage_s = s->t;
		sim_log(s, AS_EV_DISENGAGE, "starter disengaged at %.1f rpm",
		        s->y[Y_OMEGA] * AS_RPM);
	}
	if (act & SEQ_ACT_SUCCESS) {
		s->bottle_failed = 0;
		record_end(s);
		sim_log(s, AS_EV_SUCCESS, "%s", s->seq.reason);
	}
	if (act & SEQ_ACT_FUEL_OFF) {
		/* the gas valves shut: the rack command means nothing now */
		s->gov.active = 0;
		s->gov.rack = 0.0;
	}
	if ((act & SEQ_ACT_FAILURE) && s->seq.blow) {
		/* a blow-through is no start: no outcome, no attempt */
		if (s->seq.success)
			s->repurge = 0;
		if (s->seq.success && p->engine_fuel == AS_ENGINE_DIESEL)
			sim_log(s, AS_EV_BLOW_END, "%s after %.2f rev",
			        s->seq.reason,
			        (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI));
		else if (s->seq.success)
			sim_log(s, AS_EV_BLOW_END, "%s after %.2f rev, manifold gas "
			        "%.2f %%LEL", s->seq.reason,
			        (s->y[Y_PHI] - s->phi0) / (2.0 * M_PI),
			        s->gas / p->lel * 100.0);
		else   /* the event log keeps 119 characters */
			sim_log(s, AS_EV_BLOW_END, "%s%s",
			        strncmp(s->seq.reason, "blow-through", 12) == 0 ?
			        "" : "blow-through: ", s->seq.reason);
	} else if (act & SEQ_ACT_FAILURE) {
		if (s->seq.state == AS_SEQ_FAILED)
			s->bottle_failed++;   /* an operator stop is no attempt */
		record_end(s);
		sim_log(s, s->seq.state == AS_SEQ_STOPPED ? AS_EV_STOP :
		        AS_EV_FAILURE, "%s", s->seq.reason);
	}
	if (act & SEQ_ACT_STOP_RUNNING)
		sim_log(s, AS_EV_STOP, "stopped by the operator at %.0f rpm: "
		        "gas off, the engine coasts to rest",
		        s->y[Y_OMEGA] * AS_RPM);
	sim_refresh(s);
}

int
as_sim_start(as_sim *s, char *err, size_t errlen)
{
	char given[48];

	if (s->seq.pressed) {
		snprintf(err, errlen, "a start is already under way (%s); "
		         "stop it or reset first", as_seq_state_name(s->seq.state));
		return -1;
	}
	if (sim_start_interlocks(s, err, errlen) != 0)
		return -1;   /* the first active interlock */
	if (airplant_switch_due(s))
		sim_switch_fire(s);
	if (ctl_start(s, err, errlen))
		return -1;
	s->m.started = 1;
	s->bottle_starts++;
	/* the bottle as the button finds it (a leak may have run at rest) */
	s->m.bottle_start_bar = gauge_bar(s, s->y);
	s->m.bottle_end_bar = s->m.bottle_start_bar;
	airplant_figures_open(s);
	if (s->bottle_starts == 1)
		snprintf(given, sizeof given, " (full)");
	else
		snprintf(given, sizeof given, " (%d start%s given since filled)",
		         s->bottle_starts - 1, s->bottle_starts == 2 ? "" : "s");
	if (s->p.control_mode == AS_MODE_DUAL)
		sim_log(s, AS_EV_START, "start: bottle %.2f bar%s, %.3g m3, "
		        "pressure-control valve at %.1f bar, then %.1f bar from "
		        "%.0f rpm", s->m.bottle_start_bar, given, s->p.tank_volume,
		        s->p.setpoint_high / BAR, s->p.setpoint_low / BAR,
		        (s->p.on_speed + s->p.ripple) * AS_RPM);
	else
		sim_log(s, AS_EV_START, "start: bottle %.2f bar%s, %.3g m3, %s "
		        "valve", s->m.bottle_start_bar, given, s->p.tank_volume,
		        mode_flags(s->p.control_mode) & AS_MODEF_REGULATED ?
		        "pressure-control" : "on/off");
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_START, s->t, 0.0, NULL));
	if (s->phi_purge <= s->phi0)   /* nothing to pump: no root to cross */
		sim_purge_complete(s);
	return sim_drain(s, err, errlen);
}

int
as_sim_stop(as_sim *s, char *err, size_t errlen)
{
	if (!s->seq.pressed) {
		snprintf(err, errlen, "no start under way");
		return -1;
	}
	if (s->seq.ended && !s->seq.fuel_on) {
		snprintf(err, errlen, "nothing to stop: the start has ended "
		         "(%s) and the gas is off; the engine %s",
		         s->seq.success ? "success" : "failure",
		         s->stuck ? "is at rest" : "coasts to rest ('run')");
		return -1;
	}
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_STOP, s->t, s->y[Y_OMEGA],
	                      NULL));
	return sim_drain(s, err, errlen);
}

void
sim_sample_at(const as_sim *s, double t, const double *y, as_sample *out)
{
	sim_obs o;
	double revs = (y[Y_PHI] - s->phi0) / (2.0 * M_PI);

	sim_observe(s, t, y, &o);
	out->t = t;
	out->crank_angle = y[Y_PHI];
	out->speed = y[Y_OMEGA];
	out->p_tank = tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs;
	out->p_pipe = o.air.p_pipe - s->p.p_atm_abs;
	out->p_starter = o.air.p_starter_g;
	out->t_tank = y[Y_TEMP];
	out->valve = o.valve;
	out->rack = s->gov.rack;
	out->tq_starter = o.air.torque;
	out->tq_piston = o.tq_piston;
	out->tq_friction = o.tq_friction;
	out->tq_load = o.tq_load;
	out->air_flow = o.air.mdot;
	out->air_used = y[Y_AIR];
	/* the purge is over at fuel-on: what the shaft pumps after that is no
	 * purge, and the required volume is the whole of it (at most 100 %) */
	out->purge = exhaust_purge_fraction(&s->p,
	                                    isfinite(s->m.revs_to_fuel_on) ?
	                                    s->m.revs_to_fuel_on : revs);
	if (out->purge > 1.0)
		out->purge = 1.0;
	out->purge_revs = revs;
	out->gas_lel = s->gas / s->p.lel;
	out->state = s->seq.state;
	out->setpoint = ctl_setpoint(s, t);
}

void
as_sim_sample(const as_sim *s, as_sample *out)
{
	sim_sample_at(s, s->t, s->y, out);
}

const as_metrics *
as_sim_metrics(const as_sim *s)
{
	return &s->m;
}

int
as_sim_air_final(const as_sim *s)
{
	return s->air_final;
}

as_seq_state
as_sim_state(const as_sim *s)
{
	return s->seq.state;
}

int
as_sim_set_sink(as_sim *s, int slot, as_trace_fn fn, void *ud, double dt)
{
	sim_sink *sk;

	if (slot < 0 || slot >= AS_SIM_SINKS)
		return -1;
	sk = &s->att.sink[slot];
	sk->fn = fn;
	sk->ud = ud;
	sk->dt = dt > 0.0 ? dt : 0.01;
	sk->next = s->t;
	return 0;
}

void
as_sim_set_checkpoint(as_sim *s, as_checkpoint_fn fn, void *ud, double dt)
{
	s->att.cp.fn = fn;
	s->att.cp.ud = ud;
	s->att.cp.dt = dt > 0.0 ? dt : 10.0;
	s->att.cp.next = cp_next_mark(s->t, s->att.cp.dt);
}

void
as_sim_set_trace(as_sim *s, as_trace_fn fn, void *ud, double dt)
{
	as_sim_set_sink(s, AS_SINK_TRACE, fn, ud, dt);
}

long
as_sim_steps(const as_sim *s)
{
	return s->steps;
}

int
as_sim_set_misfire(as_sim *s, unsigned mask)
{
	s->faults.base_misfire = mask;
	s->misfire = mask;
	for (int i = 0; i < s->faults.n; i++)
		if (s->faults.slot[i].state == AS_FAULT_ACTIVE &&
		    s->faults.slot[i].f.kind == AS_FAULT_MISFIRE)
			s->misfire |= s->faults.slot[i].f.cylinders;
	return 0;
}

void
as_sim_set_interrupt(as_sim *s, const as_interrupt_flag *flag)
{
	s->att.interrupt = flag;
}
