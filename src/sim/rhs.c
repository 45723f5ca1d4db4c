/*
 * rhs.c - the model assembled: shaft (Eqs. 3.3, 5.1), pistons, friction,
 * air system, as one right-hand side dy/dt = f(t, y) for the integrator.
 */
#include "sim/engine_impl.h"

#include <math.h>

#include "model/friction.h"

/* The pressure-control valve's set point (control_hook.c). */
static double
setpoint_of(const as_sim *s, double t)
{
	return ctl_setpoint(s, t);
}

void
sim_observe(const as_sim *s, double t, const double *y, sim_obs *o)
{
	const as_params *p = &s->p;
	double omega = y[Y_OMEGA];
	air_in in;

	o->valve = actuator_value(&s->valve, t);
	in.p_tank = tank_pressure(p, y[Y_MASS], y[Y_TEMP]);
	in.t_tank = y[Y_TEMP];
	in.valve = o->valve;
	in.setpoint_g = setpoint_of(s, t);
	in.omega = omega;
	in.engaged = s->seq.engaged;
	air_solve(p, &s->model->cat, &s->model->air_k, &in, &o->air);
	o->air.torque *= s->faults.starter_scale;  /* starter-wear fault */
	piston_eval(&s->model->em, y[Y_PHI], omega, s->cyl, y + Y_E0, NULL,
	            &o->tq_piston, &o->inertia);
	o->applied = o->air.torque + o->tq_piston;
	if (s->stuck) {
		o->tq_friction = 0.0;
		o->tq_load = 0.0;
	} else {
		o->tq_friction = friction_torque(p, omega);
		o->tq_load = p->load_torque;
	}
}

void
sim_leaks(const as_sim *s, const double *y, double *use, double *apart)
{
	const as_params *p = &s->p;
	const faults_state *fs = &s->faults;
	double p1 = tank_pressure(p, y[Y_MASS], y[Y_TEMP]);

	*use = *apart = 0.0;
	if (!(fs->leak > 0.0))
		return;
	if (s->yb == 0) {
		/* one receiver, or both in parallel as one: every leak */
		*use = faults_leak(s, p1, y[Y_TEMP]);
		return;
	}
	/* apart: each leak stays on the receiver that leaks */
	*use = faults_leak_at(s, fs->leak_r[s->recv_use - 1], p1, y[Y_TEMP],
	                      p->tank_volume);
	*apart = faults_leak_at(s, fs->leak_r[2 - s->recv_use],
	                        y[s->yb] * p->gas_constant * y[s->yb + 1] /
	                        s->vol_b, y[s->yb + 1], s->vol_b);
}

int
sim_rhs(void *ctx, double t, const double *y, double *f)
{
	as_sim *s = ctx;
	const as_params *p = &s->p;
	double omega = y[Y_OMEGA], tq_p, inertia, p1, leak, leak_b;
	double tau_use = 0.0, tau_b = 0.0;
	int warms = !(s->seq.pressed && !s->air_final);
	air_in in;
	air_out air;

	if (!(y[Y_MASS] > 0.0) || !(y[Y_TEMP] > 0.0) || !isfinite(omega))
		return -1;
	p1 = tank_pressure(p, y[Y_MASS], y[Y_TEMP]);
	in.p_tank = p1;
	in.t_tank = y[Y_TEMP];
	in.valve = actuator_value(&s->valve, t);
	in.setpoint_g = setpoint_of(s, t);
	in.omega = omega;
	in.engaged = s->seq.engaged;
	/* from where the last solve ended: a step's stages, and its next
	 * step's, lie close together (air.h) */
	air_solve_from(p, &s->model->cat, &s->model->air_k, &in, &s->air_last,
	               &air);
	air.torque *= s->faults.starter_scale;  /* starter-wear fault */
	piston_eval(&s->model->em, y[Y_PHI], omega, s->cyl, y + Y_E0, f + Y_E0,
	            &tq_p, &inertia);
	if (s->stuck) {
		f[Y_PHI] = 0.0;
		f[Y_OMEGA] = 0.0;
	} else {
		/* friction and brake oppose the direction the shaft slides in;
		 * speed crossing zero is an event (the shaft stops), so within a
		 * step the direction is fixed and the right-hand side smooth */
		double resist = friction_sliding(p, omega, s->dir) +
		                s->dir * p->load_torque;

		f[Y_PHI] = omega;
		f[Y_OMEGA] = (tq_p + air.torque - resist) / inertia;
	}
	/* a leak fault empties its receiver besides the starter's flow */
	sim_leaks(s, y, &leak, &leak_b);
	/* in a plant, the others on the same receivers (ext_rate: their
	 * draws less the compressors') expand the bottle's air as its own
	 * draw does */
	f[Y_MASS] = -air.mdot - leak + s->ext_rate;
	f[Y_TEMP] = tank_dtemp(p, y[Y_MASS], y[Y_TEMP],
	                       air.mdot + leak - s->ext_rate);
	/* the room warms the receiver back, except while a start draws on it:
	 * from the button until the release valve has shut after the outcome
	 * the discharge is the thesis's adiabatic one (Eq. 4.3; README, "The
	 * receiver and the room", says why the few seconds of exchange are
	 * left out) */
	/* the time constants (a cube root each: a twentieth of the step's
	 * cost) only where they act */
	if (warms || s->yb != 0)
		airplant_heat_taus(s, &tau_use, &tau_b);
	if (warms)
		f[Y_TEMP] += tank_dtemp_heat_tau(tau_use, y[Y_TEMP], s->t_room);
	f[Y_AIR] = air.mdot;
	if (s->yb != 0) {
		/* the receiver apart gives nothing; it takes its share of the
		 * compressor's air (airplant.c: by volume among those still
		 * charging) */
		double qa, qb;

		airplant_share(s, &qa, &qb);

		if (!(y[s->yb] > 0.0) || !(y[s->yb + 1] > 0.0))
			return -1;
		f[s->yb] = qb - leak_b;
		f[s->yb + 1] = (s->comp_running ?
		                tank_dtemp_charge(p, y[s->yb], y[s->yb + 1], qb,
		                                  s->t_room) : 0.0) +
		               tank_dtemp(p, y[s->yb], y[s->yb + 1], leak_b) +
		               tank_dtemp_heat_tau(tau_b, y[s->yb + 1],
		                                   s->t_room);
		if (s->comp_running) {
			f[Y_MASS] += qa;
			f[Y_TEMP] += tank_dtemp_charge(p, y[Y_MASS], y[Y_TEMP],
			                               qa, s->t_room);
		}
	} else if (s->comp_running) {
		/* the compressor's air enters at the engine room's temperature */
		double q = airplant_inflow(s);

		f[Y_MASS] += q;
		f[Y_TEMP] += tank_dtemp_charge(p, y[Y_MASS], y[Y_TEMP], q,
		                               s->t_room);
	}
	return 0;
}
