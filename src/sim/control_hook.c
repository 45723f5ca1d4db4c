/*
 * control_hook.c - sensor, filter, controller and allocation at each
 * controller sample (see control_hook.h).
 *
 * One sample: read the speed (plus seeded Gaussian noise, and the noise,
 * bias or dropout of an instructor's sensor fault), filter it
 * (control.filter), compare with the reference w_ref = w_fo + A_w,max of
 * Eq. 6.17 (kept after fuel-on, Section 6.6.1), and command the
 * pressure-control valve's set point, which reaches the valve after
 * valve.delay and moves at most control.setpoint_rate (Section 6.7.1: a
 * 0.2 s delay on the control input).
 *   dual:     setpoint_high until the filtered speed first reaches w_ref,
 *             then setpoint_low (the idea of Section 6.10);
 *   pid:      Eq. 6.31 on e = w_ref - w, output starter torque;
 *   pid-aw:   the same with conditional integration (control/pid.c);
 *   smc:      Eq. 6.35 on e = w - w_ref, output starter torque;
 * a torque goes through the allocation of Section 6.3 and Eq. 7.1.
 *
 * The PID's units (NOTES item 6).  The gains are printed without units;
 * Eq. 6.23 and the plant of Eq. 6.29 make the output a torque in N m; the
 * error is read in rpm (control.pid_error_unit; rad/s stays selectable).
 * Both readings were run on this model:
 *   - e in rad/s (Kp = 105 N m per rad/s): the linear loop of Eq. 6.32
 *     has large margins (about 25 dB and 108 deg, near the printed
 *     38.4 dB and 110 deg), but the start asks for 105 x 8.9 = 935 N m,
 *     under the 1400 N m break-away: the valve never saturates, the
 *     integral creeps the set point up to break away at 3.5 s, the engine
 *     then rocks below 1 rpm at the first compression and fuel-on is not
 *     reached in 20 s, at 15.5, 24.9 or 30 bar.
 *   - e in rpm (105 N m per rpm = 1003 N m per rad/s): the start asks for
 *     8900 N m, the valve is saturated at first and the speed is then held
 *     at the reference, with overshoot growing at low bottle pressure: the
 *     behaviour of Section 6.8.3 and Chapter 7.  The linear margins are
 *     smaller (about 5 dB, 80 deg), and the full model with the 0.2 s
 *     valve delay and the notch is stable.
 * What the thesis simulated started the engine, so the error is in rpm.
 */
#include "sim/control_hook.h"
#include "sim/engine_impl.h"
#include "sim/rng.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/friction.h"
#include "control/allocation.h"
#include "control/modes.h"
#include "control/smc.h"

#define BAR 1e5
#define TIME_EPS 1e-12

/* A controller samples the speed (the modes table, control/modes.c). */
static int
controlled(const as_sim *s)
{
	return (mode_flags(s->p.control_mode) & AS_MODEF_FEEDBACK) != 0;
}

static double
reference(const as_params *p)
{
	return p->on_speed + p->ripple;     /* Eq. 6.17 */
}

void
ctl_reset(as_sim *s)
{
	const as_params *p = &s->p;
	ctl_state *c = &s->ctl;

	memset(c, 0, sizeof *c);
	actuator_init(&c->pcv, 0.0, p->setpoint_rate, p->setpoint_rate,
	              p->valve_delay);
	c->t_next = INFINITY;
	s->m.effort_bar_s = NAN;
	s->m.setpoint_travel_bar = NAN;
}

int
ctl_start(as_sim *s, char *err, size_t errlen)
{
	const as_params *p = &s->p;
	ctl_state *c = &s->ctl;
	double w_ref = reference(p);

	ctl_reset(s);
	if (!controlled(s))
		return 0;
	/* valve.delay against control.sample_time (the valve's command
	 * queue) was checked at as_sim_new, as at set: params_check */
	(void)err;
	(void)errlen;
	/* samples at t0 + k T, k >= 1: the first one sample after the button */
	c->active = 1;
	c->t0 = s->t;
	c->k = 1;
	c->t_next = s->t + p->sample_time;
	rng_seed(&c->rng, (uint64_t)p->seed, RNG_STREAM_SENSOR);
	{
		const notch_damping dmp = { p->notch_zn, p->notch_zd_mid,
		                            p->notch_zd_outer };
		notch_design(&c->nf, p->cylinders, w_ref, p->ripple,
		             p->sample_time, &dmp);
	}
	/* the ripple at the reference is the Kalman filter's measurement
	 * noise: zero-mean piston-torque oscillation of amplitude A_w,max */
	kalman_init(&c->kf, p->sample_time, p->ripple, p->sensor_noise,
	            p->kalman_bandwidth);
	pid_init(&c->pid, p->pid_kp, p->pid_kd, p->pid_ki, p->pid_alpha,
	         p->sample_time, p->control_mode == AS_MODE_PID_AW);
	s->m.effort_bar_s = 0.0;
	s->m.setpoint_travel_bar = 0.0;
	return 0;
}

double
ctl_setpoint(const as_sim *s, double t)
{
	unsigned f = mode_flags(s->p.control_mode);

	if (!(f & AS_MODEF_REGULATED))
		return INFINITY;       /* no valve: the pipe's pressure on */
	if (!(f & AS_MODEF_FEEDBACK))
		return s->p.setpoint;  /* a spring valve's fixed set point */
	return actuator_value(&s->ctl.pcv, t);
}

double
ctl_next_time(const as_sim *s, double t)
{
	double next = actuator_next_time(&s->ctl.pcv, t);

	if (s->ctl.active && s->ctl.t_next > t + TIME_EPS && s->ctl.t_next < next)
		next = s->ctl.t_next;
	return next;
}

static double
measure(as_sim *s)
{
	const as_params *p = &s->p;
	const faults_state *fs = &s->faults;
	ctl_state *c = &s->ctl;
	double w = s->y[Y_OMEGA], sd = p->sensor_noise;

	/* an instructor's sensor fault: a dropped-out sensor gives no new
	 * reading, so the filter sees the last one again (0 before any) */
	if (fs->sensor_noise > 0.0)
		sd = hypot(sd, fs->sensor_noise);
	if (fs->sensor_dropout) {
		w = c->w_meas;
	} else {
		if (sd > 0.0)
			w += sd * rng_normal(&c->rng);
		w += fs->sensor_bias;
	}
	c->w_meas = w;
	switch (p->speed_filter) {
	case AS_FILTER_NOTCH: return notch_step(&c->nf, w);
	case AS_FILTER_KALMAN: return kalman_step(&c->kf, w);
	}
	return w;
}

/* Desired starter torque of the PID or SMC, N m, at the filtered speed
 * w, with p_avail the pressure (Pa gauge) the valve can pass now. */
static double
torque_demand(as_sim *s, double w, double p_avail)
{
	const as_params *p = &s->p;
	ctl_state *c = &s->ctl;
	double w_ref = reference(p), wa = w > 0.0 ? w : 0.0;

	if (p->control_mode == AS_MODE_SMC) {
		smc_gains g = { p->smc_k, p->smc_l, p->smc_eps1, p->smc_eps2,
		                p->smc_inertia, p->smc_piston_amp, p->smc_comb_amp };
		double rho1 = 1.2 * friction_torque(p, wa);           /* Eq. 6.10 */
		double rho2 = smc_rho2(&g, s->y[Y_PHI] - s->phi0,
		                       s->phi_purge - s->phi0);
		return smc_torque(&g, w - w_ref, rho1, rho2);
	} else {
		double unit = p->pid_error_unit == AS_PID_RPM ? AS_RPM : 1.0;
		/* the most torque the valve can deliver through the allocation's
		 * error q: its saturation limit, for the anti-windup */
		double hi = cat_torque(&s->model->cat, wa, p_avail / p->allocation_q);
		return pid_sample(&c->pid, (w_ref - w) * unit, 0.0, hi);
	}
}

static void
sample(as_sim *s, double t)
{
	const as_params *p = &s->p;
	ctl_state *c = &s->ctl;
	double w = measure(s), sp, p_avail;
	sim_obs o;

	c->w_filt = w;
	sim_observe(s, t, s->y, &o);
	/* Eq. 6.7 limits the command at the pipe pressure P2 */
	p_avail = o.air.p_pipe - p->p_atm_abs;
	if (p_avail < 0.0)
		p_avail = 0.0;
	c->p_avail = p_avail;
	if (p->control_mode == AS_MODE_DUAL) {
		if (w >= reference(p))
			c->reached = 1;
		sp = c->reached ? p->setpoint_low : p->setpoint_high;
	} else {
		c->tau_cmd = torque_demand(s, w, p_avail);
		sp = alloc_setpoint(&s->model->cat, c->tau_cmd, w > 0.0 ? w : 0.0,
		                    p->allocation_q, p_avail);
	}
	if (!s->seq.engaged)
		sp = 0.0;
	s->m.effort_bar_s += p->sample_time * sp / BAR;
	if (c->k > 1)
		s->m.setpoint_travel_bar += fabs(sp - c->sp_cmd) / BAR;
	c->sp_cmd = sp;
	actuator_command(&c->pcv, t, sp);
}

void
ctl_fire(as_sim *s, double t)
{
	ctl_state *c = &s->ctl;

	actuator_update(&c->pcv, t);
	if (!c->active || t < c->t_next - TIME_EPS)
		return;
	/* after disengagement the starter has no say; stop sampling */
	if (s->seq.ended || (s->seq.pressed && !s->seq.engaged)) {
		c->active = 0;
		c->t_next = INFINITY;
		return;
	}
	sample(s, t);
	/* the stepper lands on every sample; the loop only guards rounding */
	do {
		c->k++;
		c->t_next = c->t0 + (double)c->k * s->p.sample_time;
	} while (c->t_next <= t + TIME_EPS);
}

int
ctl_may_rise(const as_sim *s, double t)
{
	const ctl_state *c = &s->ctl;
	int integrating = (mode_flags(s->p.control_mode) &
	                   AS_MODEF_INTEGRATING) != 0;

	if (!c->active)
		return 0;
	/* still moving up to its command, or a PID whose integral keeps
	 * raising a command the valve can still follow */
	return actuator_value(&c->pcv, t) < c->sp_cmd - 1.0 ||
	       (integrating && c->sp_cmd < 0.999 * c->p_avail);
}
