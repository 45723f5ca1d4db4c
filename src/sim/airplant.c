/*
 * airplant.c - the starting-air plant around the receiver: the compressor
 * that recharges it while the simulation runs, and its pressure switch.
 *
 * The compressor delivers compressor.rate of free air, a mass flow of
 * rate x air.density (the density the model counts "air used in m3" at,
 * so a start's m3 of free air is the compressor's m3 back), entering at
 * the engine room's temperature (rhs.c adds the enthalpy it brings).  Its
 * pressure switch is a root function of the integrator, so a step lands
 * on the instant the receiver reaches the cut-out or falls below the
 * cut-in, never a step's resolution late.
 *
 * Here and in receivers.c the plant changes only its own fields and notes
 * in a sim_fx the events to log and the refresh it needs; the engine
 * (engine_effects.c) logs, refreshes and dispatches.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>

#define BAR 1e5

static const char *const mode_names[] = { "off", "on", "auto" };

const char *
as_compressor_mode_name(int mode)
{
	return mode >= AS_COMP_OFF && mode <= AS_COMP_AUTO ? mode_names[mode] :
	       "?";
}

static double
gauge_of(const as_sim *s, const double *y)
{
	return tank_pressure(&s->p, y[Y_MASS], y[Y_TEMP]) - s->p.p_atm_abs;
}

double
airplant_inflow(const as_sim *s)
{
	return s->comp_running ? s->p.comp_rate * s->p.density_atm : 0.0;
}

/* Receiver r's gauge pressure (1 or 2) in y, two receivers apart. */
static double
recv_gauge(const as_sim *s, const double *y, int r)
{
	if (r == s->recv_use)
		return gauge_of(s, y);
	return y[s->yb] * s->p.gas_constant * y[s->yb + 1] / s->vol_b -
	       s->p.p_atm_abs;
}

void
airplant_share(const as_sim *s, double *q_use, double *q_apart)
{
	double q = airplant_inflow(s), v_use = s->p.tank_volume, v_ap = s->vol_b;
	int use_on = !(s->comp_full & (1u << (s->recv_use - 1)));
	int apart_on = !(s->comp_full & (1u << (2 - s->recv_use)));

	if (!use_on)
		v_use = 0.0;
	if (!apart_on)
		v_ap = 0.0;
	if (v_use + v_ap <= 0.0) {
		*q_use = *q_apart = 0.0;
		return;
	}
	*q_apart = q * v_ap / (v_use + v_ap);
	*q_use = q - *q_apart;
}

/* Which receivers stand at the cut-out now (two apart): the compressor
 * that starts feeds the others. */
static unsigned
full_now(const as_sim *s)
{
	unsigned m = 0;

	for (int r = 1; r <= 2; r++)
		if (recv_gauge(s, s->y, r) >= s->p.comp_cut_out)
			m |= 1u << (r - 1);
	return m;
}

/* The pressure the compressor's switch sees: the in-use receiver's, or
 * with two apart the lower one's (the one charging longest). */
static double
switch_gauge(const as_sim *s, const double *y)
{
	double pg = gauge_of(s, y);

	if (s->yb != 0) {
		double pb = recv_gauge(s, y, 3 - s->recv_use);
		if (pb < pg)
			pg = pb;
	}
	return pg;
}

/* The plant as the bottle hands it over, under compressor.mode as the
 * scenario has it now (a carried running compressor runs on unless the
 * mode is off).  A compressor that starts here is noted in fx. */
void
airplant_init(as_sim *s, const as_bottle *b, sim_fx *fx)
{
	const as_params *p = &s->p;
	double pg = gauge_of(s, s->y);
	int was = b->own && b->compressor_running;

	s->bottle_own = b->own;
	s->comp_mode = p->comp_mode;
	s->comp_running = was;
	if (s->comp_mode == AS_COMP_OFF)
		s->comp_running = 0;
	else if (s->comp_mode == AS_COMP_AUTO && pg < p->comp_cut_in)
		s->comp_running = 1;
	else if (s->comp_mode == AS_COMP_ON && !b->own)
		s->comp_running = 1;   /* the scenario says on: it runs */
	s->comp_full = s->yb != 0 ? full_now(s) : 0;
	if (s->yb != 0) {
		pg = switch_gauge(s, s->y);
		if (s->comp_mode == AS_COMP_AUTO && pg < p->comp_cut_in)
			s->comp_running = 1;
	}
	if (pg >= p->comp_cut_out)
		s->comp_running = 0;
	if (s->comp_running && !was)
		fx_note(fx, AS_EV_COMPRESSOR_ON, "compressor %s: running at "
		        "%.2f bar, stops at %.2f bar", mode_names[s->comp_mode],
		        pg / BAR, p->comp_cut_out / BAR);
	fx->refresh = 1;   /* the derivative the first step starts from */
}

int
airplant_root_active(const as_sim *s)
{
	return s->comp_running || s->comp_mode == AS_COMP_AUTO;
}

/* Two receivers apart, running: the receiver whose valve is to switch
 * next (a charging one reaching the cut-out, a shut-off one falling below
 * the cut-in) and the value that rises through zero when it does. */
static double
valve_root(const as_sim *s, const double *y, int *which)
{
	double v = -HUGE_VAL;

	for (int r = 1; r <= 2; r++) {
		double pr = recv_gauge(s, y, r), vr;

		vr = s->comp_full & (1u << (r - 1)) ? s->p.comp_cut_in - pr :
		     pr - s->p.comp_cut_out;
		if (vr > v) {
			v = vr;
			*which = r;
		}
	}
	return v;
}

/* Rises through zero at the cut-out while running, at the cut-in while
 * stopped under auto. */
double
airplant_root_value(const as_sim *s, const double *y)
{
	double pg = switch_gauge(s, y);
	int r;

	if (s->comp_running && s->yb != 0)
		return valve_root(s, y, &r);
	return s->comp_running ? pg - s->p.comp_cut_out : s->p.comp_cut_in - pg;
}

void
airplant_fire(as_sim *s, sim_fx *fx)
{
	double pg = gauge_of(s, s->y);

	if (s->comp_running && s->yb != 0) {
		int r = 1;

		(void)valve_root(s, s->y, &r);
		s->comp_full ^= 1u << (r - 1);
		if (s->comp_full != 3u) {
			fx->refresh = 1;   /* the other receiver takes the air */
			return;
		}
		pg = switch_gauge(s, s->y);
	}
	if (s->comp_running) {
		s->comp_running = 0;
		fx_note(fx, AS_EV_COMPRESSOR_OFF, "compressor cut out at %.2f bar",
		        pg / BAR);
	} else {
		pg = switch_gauge(s, s->y);
		s->comp_running = 1;
		s->comp_full = s->yb != 0 ? full_now(s) : 0;
		fx_note(fx, AS_EV_COMPRESSOR_ON, "compressor cut in at %.2f bar, "
		        "stops at %.2f bar", pg / BAR, s->p.comp_cut_out / BAR);
	}
	fx->refresh = 1;
}

int
airplant_busy(const as_sim *s)
{
	return airplant_root_active(s);
}

int
airplant_mode(as_sim *s, int mode, sim_fx *fx, char *err, size_t errlen)
{
	double pg = switch_gauge(s, s->y);

	if (mode < AS_COMP_OFF || mode > AS_COMP_AUTO) {
		snprintf(err, errlen, "compressor: mode %d; allowed off, on, "
		         "auto", mode);
		return -1;
	}
	s->comp_mode = mode;
	s->p.comp_mode = mode;
	if (mode == AS_COMP_OFF && s->comp_running) {
		s->comp_running = 0;
		fx_note(fx, AS_EV_COMPRESSOR_OFF, "compressor switched off at "
		        "%.2f bar", pg / BAR);
	} else if (!s->comp_running && pg < s->p.comp_cut_out &&
	           (mode == AS_COMP_ON || pg < s->p.comp_cut_in)) {
		s->comp_running = 1;
		s->comp_full = s->yb != 0 ? full_now(s) : 0;
		fx_note(fx, AS_EV_COMPRESSOR_ON, "compressor %s: running at "
		        "%.2f bar, stops at %.2f bar", mode_names[mode], pg / BAR,
		        s->p.comp_cut_out / BAR);
	}
	fx->refresh = 1;   /* the derivative the next step starts from */
	return 0;
}

void
as_sim_compressor_info(const as_sim *s, as_compressor_info *out)
{
	out->mode = s->comp_mode;
	out->running = s->comp_running;
	out->mdot = s->p.comp_rate * s->p.density_atm;
	out->cut_in = s->p.comp_cut_in;
	out->cut_out = s->p.comp_cut_out;
}
