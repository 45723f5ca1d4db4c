/*
 * receivers.c - the class rules' two starting-air receivers (tank.count
 * 2): which one the starter draws on, the selector and the automatic
 * switch-over.
 *
 * The receiver in use sits where the one bottle always has (Y_MASS,
 * Y_TEMP, its volume in p.tank_volume), so everything that reads the
 * bottle reads the receiver the starter draws on; the other, apart, sits
 * after the cylinders.  Both in parallel are one receiver of both
 * volumes: selecting both mixes them (mass and internal energy
 * conserved, T = (m1 T1 + m2 T2) / (m1 + m2)), leaving both splits them
 * at the one pressure and temperature in proportion to the volumes.
 * With one receiver nothing here runs and the state is the thesis's, bit
 * for bit.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>

#define BAR 1e5
/* Pa: how far above the switch-over the other receiver must stand to be
 * taken.  The switch happens at a located root, which leaves the receiver
 * handed over within the integrator's tolerance of the switch-over, on
 * either side; without the margin two receivers both at the switch-over
 * could hand over to each other at every step, time standing still. */
#define SWITCH_MARGIN_PA 100.0

static double
mass_at(const as_sim *s, double pg, double temp, double vol)
{
	return bottle_mass_at(&s->p, pg, temp, vol);
}

static double
gauge_b(const as_sim *s, const double *y)
{
	return y[s->yb] * s->p.gas_constant * y[s->yb + 1] / s->vol_b -
	       s->p.p_atm_abs;
}

void
airplant_receivers(const as_sim *s, double *p1, double *t1, double *p2,
                   double *t2)
{
	double pa = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	            s->p.p_atm_abs, ta = s->y[Y_TEMP];
	double pb = s->yb ? gauge_b(s, s->y) : pa;
	double tb = s->yb ? s->y[s->yb + 1] : ta;

	*p1 = s->recv_use == 2 ? pb : pa;
	*t1 = s->recv_use == 2 ? tb : ta;
	*p2 = s->recv_use == 1 ? pb : pa;
	*t2 = s->recv_use == 1 ? tb : ta;
}

/* Receivers 1 and 2 at these states, use (1, 2, 3: both) in use. */
static void
setup(as_sim *s, double p1, double t1, double p2, double t2, int use)
{
	double m1 = mass_at(s, p1, t1, s->vol[0]);
	double m2 = mass_at(s, p2, t2, s->vol[1]);

	s->recv_use = use;
	if (use == 3) {
		s->yb = 0;
		s->y[Y_MASS] = m1 + m2;
		s->y[Y_TEMP] = (m1 * t1 + m2 * t2) / (m1 + m2);
		s->p.tank_volume = s->vol[0] + s->vol[1];
		s->vol_b = 0.0;
	} else {
		int a = use - 1, b = 2 - use;

		s->yb = Y_E0 + s->model->em.n;
		s->y[Y_MASS] = a == 0 ? m1 : m2;
		s->y[Y_TEMP] = a == 0 ? t1 : t2;
		s->y[s->yb] = b == 0 ? m1 : m2;
		s->y[s->yb + 1] = b == 0 ? t1 : t2;
		s->p.tank_volume = s->vol[a];
		s->vol_b = s->vol[b];
		s->atol[s->yb] = 1e-8 * s->y[s->yb] + 1e-12;
		s->atol[s->yb + 1] = 1e-6;
	}
	s->ny = Y_E0 + s->model->em.n + (s->yb ? 2 : 0);
	s->atol[Y_MASS] = 1e-8 * s->y[Y_MASS] + 1e-12;
	/* the caller's engine refreshes the derivative (the state moved) */
}

void
airplant_receivers_init(as_sim *s, const as_bottle *b)
{
	const as_params *p = &s->p;
	int use;

	s->recv_use = 0;
	s->yb = 0;
	if (p->tank_count < 2)
		return;
	s->vol[0] = p->tank_volume;
	s->vol[1] = p->tank2_volume;
	use = b->own && b->recv_use >= 1 && b->recv_use <= 3 ? b->recv_use :
	      p->tank_selector + 1;
	setup(s, b->pressure, b->temperature,
	      b->r2_set ? b->r2_pressure : p->tank2_pressure,
	      b->r2_set ? b->r2_temperature : b->temperature, use);
	s->m.bottle_start_bar = (tank_pressure(p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                         p->p_atm_abs) / BAR;
	s->m.bottle_end_bar = s->m.bottle_start_bar;
}

static void
figures_none(as_metrics *m)
{
	m->recv_start_bar[0] = m->recv_start_bar[1] = NAN;
	m->recv_end_bar[0] = m->recv_end_bar[1] = NAN;
}

void
airplant_figures_open(as_sim *s)
{
	as_metrics *m = &s->m;
	double t1, t2;

	figures_none(m);
	s->recv_drawn = 0;
	if (s->yb == 0)
		return;   /* one receiver, or both as one */
	airplant_receivers(s, &m->recv_start_bar[0], &t1, &m->recv_start_bar[1],
	                   &t2);
	m->recv_start_bar[0] /= BAR;
	m->recv_start_bar[1] /= BAR;
	m->recv_end_bar[0] = m->recv_start_bar[0];
	m->recv_end_bar[1] = m->recv_start_bar[1];
	s->recv_drawn = 1u << (s->recv_use - 1);
}

void
airplant_figures_update(as_sim *s)
{
	as_metrics *m = &s->m;
	double t1, t2, drop = 0.0;

	m->bottle_end_bar = (tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                     s->p.p_atm_abs) / BAR;
	if (s->yb == 0 || isnan(m->recv_start_bar[0])) {
		m->bottle_drop_bar = m->bottle_start_bar - m->bottle_end_bar;
		return;
	}
	airplant_receivers(s, &m->recv_end_bar[0], &t1, &m->recv_end_bar[1],
	                   &t2);
	for (int r = 0; r < 2; r++) {
		m->recv_end_bar[r] /= BAR;
		if (s->recv_drawn & (1u << r))
			drop += m->recv_start_bar[r] - m->recv_end_bar[r];
	}
	m->bottle_drop_bar = drop;
}

void
airplant_heat_taus(const as_sim *s, double *use, double *apart)
{
	const as_params *p = &s->p;

	*apart = s->yb != 0 ? tank_heat_tau(p, s->vol_b) : 0.0;
	if (p->tank_count >= 2 && s->recv_use == 3) {
		/* both as one: the walls' conductances m c_v / tau add, and
		 * each receiver's mass is in proportion to its volume at the
		 * one state */
		double t1 = tank_heat_tau(p, s->vol[0]);
		double t2 = tank_heat_tau(p, s->vol[1]);

		*use = t1 > 0.0 && t2 > 0.0 ? (s->vol[0] + s->vol[1]) /
		       (s->vol[0] / t1 + s->vol[1] / t2) : 0.0;
		return;
	}
	*use = tank_heat_tau(p, p->tank_volume);
}

void
airplant_receivers_fill(as_sim *s)
{
	setup(s, s->p.tank_pressure, s->t_room, s->p.tank2_pressure, s->t_room,
	      s->recv_use);
}

/* The one in use hands over only to another that stands above the
 * switch-over pressure (by the margin above): from two low receivers the
 * starter keeps the one it has. */
int
airplant_switch_active(const as_sim *s)
{
	return s->yb != 0 &&
	       gauge_b(s, s->y) > s->p.tank_switch_over + SWITCH_MARGIN_PA;
}

/* The one in use below the switch-over and the other above it: the
 * switch-over is due as the start button finds the plant (a receiver
 * drained at rest, or the other charged apart). */
int
airplant_switch_due(const as_sim *s)
{
	return airplant_switch_active(s) && airplant_switch_value(s, s->y) > 0.0;
}

double
airplant_draw_gauge_at(const as_sim *s, const double *y)
{
	int due = airplant_switch_active(s) &&
	          airplant_switch_value(s, y) > 0.0;

	return due ? gauge_b(s, y) :
	       tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs;
}

double
airplant_draw_gauge(const as_sim *s)
{
	return airplant_draw_gauge_at(s, s->y);
}

double
airplant_switch_value(const as_sim *s, const double *y)
{
	return s->p.tank_switch_over -
	       (tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs);
}

void
airplant_switch_fire(as_sim *s, sim_fx *fx)
{
	double m = s->y[Y_MASS], t = s->y[Y_TEMP], v = s->p.tank_volume;
	double a = s->atol[Y_MASS];
	int was = s->recv_use;

	s->y[Y_MASS] = s->y[s->yb];
	s->y[Y_TEMP] = s->y[s->yb + 1];
	s->p.tank_volume = s->vol_b;
	s->atol[Y_MASS] = s->atol[s->yb];
	s->y[s->yb] = m;
	s->y[s->yb + 1] = t;
	s->vol_b = v;
	s->atol[s->yb] = a;
	s->recv_use = 3 - was;
	s->recv_drawn |= 1u << (s->recv_use - 1);
	fx_note(fx, AS_EV_RECEIVER_SWITCH, "receiver %d at %.2f bar, below the "
	        "%.2f bar switch-over: receiver %d (%.2f bar) in use", was,
	        gauge_b(s, s->y) / BAR, s->p.tank_switch_over / BAR,
	        s->recv_use, (tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                      s->p.p_atm_abs) / BAR);
	fx->refresh = 1;
}

void
as_sim_receivers(const as_sim *s, as_receivers *out)
{
	out->count = s->recv_use ? 2 : 1;
	out->use = s->recv_use ? s->recv_use : 1;
	if (s->recv_use) {
		airplant_receivers(s, &out->p[0], &out->temp[0], &out->p[1],
		                   &out->temp[1]);
		out->volume[0] = s->vol[0];
		out->volume[1] = s->vol[1];
	} else {
		out->p[0] = out->p[1] = tank_pressure(&s->p, s->y[Y_MASS],
		                        s->y[Y_TEMP]) - s->p.p_atm_abs;
		out->temp[0] = out->temp[1] = s->y[Y_TEMP];
		out->volume[0] = s->p.tank_volume;
		out->volume[1] = 0.0;
	}
}

int
airplant_select(as_sim *s, int use, sim_fx *fx, char *err, size_t errlen)
{
	double p1, t1, p2, t2;

	if (use < 1 || use > 3) {
		snprintf(err, errlen, "receiver %d; allowed 1, 2, both", use);
		return -1;
	}
	if (s->recv_use == 0) {
		snprintf(err, errlen, "one receiver (tank.count 1): 'set "
		         "tank.count 2' for two");
		return -1;
	}
	if ((s->seq.pressed && !s->seq.ended) ||
	    actuator_busy(&s->valve, s->t) ||
	    actuator_value(&s->valve, s->t) > 0.0) {
		snprintf(err, errlen, "receiver: the starter is drawing air "
		         "(%s); select between starts",
		         as_seq_state_name(s->seq.state));
		return -1;
	}
	if (use == s->recv_use)
		return 0;
	airplant_receivers(s, &p1, &t1, &p2, &t2);
	setup(s, p1, t1, p2, t2, use);
	fx->refresh = 1;
	if (use == 3)
		fx_note(fx, AS_EV_RECEIVER_SWITCH, "both receivers in parallel: "
		        "%.2f bar", (tank_pressure(&s->p, s->y[Y_MASS],
		        s->y[Y_TEMP]) - s->p.p_atm_abs) / BAR);
	else
		fx_note(fx, AS_EV_RECEIVER_SWITCH, "receiver %d in use: %.2f bar",
		        use, (use == 1 ? p1 : p2) / BAR);
	return 0;
}
