/*
 * bottle.c - the one starting-air bottle consecutive starts draw on (a
 * live session's, a campaign's): what a start leaves for the next, the
 * refill, and whether the engine is ready for the next start at all.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>

#define RPM (60.0 / (2.0 * M_PI))
#define BAR 1e5

void
as_sim_bottle(const as_sim *s, int keep_temperature, as_bottle *out)
{
	out->pressure = tank_pressure(&s->p, s->y[Y_MASS], s->y[Y_TEMP]) -
	                s->p.p_atm_abs;
	out->temperature = keep_temperature ? s->y[Y_TEMP] : s->t_room;
	out->starts = s->bottle_starts;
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
	if (!s->seq.pressed) {
		/* nothing started yet: the start to come begins full */
		s->m.bottle_start_bar = s->p.tank_pressure / BAR;
		s->m.bottle_end_bar = s->m.bottle_start_bar;
	}
	sim_refresh(s);
	alarms_check_air(s);
	return 0;
}

int
as_sim_can_start(const as_sim *s, char *err, size_t errlen)
{
	double rpm = fabs(s->y[Y_OMEGA]) * RPM;

	if (s->seq.pressed && !s->seq.ended) {
		snprintf(err, errlen, "a start is already under way (%s); 'stop' "
		         "it or 'run' to its outcome",
		         as_seq_state_name(s->seq.state));
		return -1;
	}
	if (s->stuck)
		return 0;
	if (s->seq.fuel_on)
		snprintf(err, errlen, "the engine is running on its own at %.0f "
		         "rpm; 'stop' it and let it coast to rest ('run') before "
		         "the next start", rpm);
	else
		snprintf(err, errlen, "the engine is turning at %.0f rpm; wait "
		         "for it to stop ('run' runs on until it is at rest)", rpm);
	return -1;
}
