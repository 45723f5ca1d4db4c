/*
 * bottle.c - the one starting-air bottle consecutive starts draw on (a
 * live session's, a campaign's): what a start leaves for the next, the
 * refill.  Whether the engine is ready for the next start is interlock.c's.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define BAR 1e5

void
as_sim_bottle(const as_sim *s, int keep_temperature, as_bottle *out)
{
	/* padding too: a bottle is compared and copied as bytes */
	memset(out, 0, sizeof *out);
	out->pressure = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                s->p.p_atm_abs;
	out->temperature = keep_temperature ? s->y[Y_TEMP] : s->t_room;
	out->starts = s->bottle_starts;
	out->failed = s->bottle_failed;
	out->purges = s->bottle_purges;
	out->repurge = s->repurge;
	out->turning_gear = s->turning_gear;
	out->shutdown = s->shutdown;
	out->gas_set = 1;
	out->gas_lel = s->gas / s->p.lel;
	out->own = s->bottle_own || s->t > 0.0;
	out->compressor_running = s->comp_running;
	out->r2_set = 0;
	out->recv_use = s->recv_use;
	out->r2_pressure = s->p.tank2_pressure;
	out->r2_temperature = out->temperature;
	if (s->recv_use != 0) {
		double p1, t1;

		airplant_receivers(s, &p1, &t1, &out->r2_pressure,
		                   &out->r2_temperature);
		out->pressure = p1;   /* tank.* is receiver 1 */
		out->temperature = keep_temperature ? t1 : s->t_room;
		if (!keep_temperature)
			out->r2_temperature = s->t_room;
		out->r2_set = 1;
	}
}

/* Air flows from the bottle: a start under way, or a release valve that
 * is not shut. */
static int
drawing_air(const as_sim *s)
{
	return (s->seq.pressed && !s->seq.ended) ||
	       actuator_busy(&s->valve, s->t) ||
	       actuator_value(&s->valve, s->t) > 0.0;
}

int
as_sim_refill(as_sim *s, char *err, size_t errlen)
{
	as_params full = s->p;

	if (drawing_air(s)) {
		snprintf(err, errlen, "refill: the starter is drawing air (%s); "
		         "refill between starts", as_seq_state_name(s->seq.state));
		return -1;
	}
	full.tank_temperature = s->t_room;
	s->y[Y_MASS] = tank_initial_mass(&full);
	s->y[Y_TEMP] = s->t_room;
	s->atol[Y_MASS] = 1e-8 * s->y[Y_MASS] + 1e-12;
	s->atol[Y_AIR] = s->atol[Y_MASS];
	s->bottle_starts = 0;
	s->bottle_failed = 0;   /* a fresh bottle: the attempts count anew */
	s->bottle_purges = 0;
	if (s->recv_use != 0)
		airplant_receivers_fill(s);
	if (!s->seq.pressed) {
		/* nothing started yet: the start to come begins full */
		s->m.bottle_start_bar = s->p.tank_pressure / BAR;
		s->m.bottle_end_bar = s->m.bottle_start_bar;
	}
	sim_refresh(s);
	sim_air_check(s);
	return sim_drain(s, err, errlen);
}

double
bottle_mass_at(const as_params *p, double pg, double temp, double vol)
{
	double m = (pg + p->p_atm_abs) * vol / (p->gas_constant * temp);

	/* tank_pressure's own expression, so the nudge settles what it reads */
	for (int i = 0; pg == 0.0 && i < 4; i++) {
		double r = m * p->gas_constant * temp / vol - p->p_atm_abs;

		if (r == 0.0)
			break;
		m = nextafter(m, r < 0.0 ? INFINITY : 0.0);
	}
	return m;
}
