/*
 * engine_cmds.c - the engine's commands that run the sequence outside a
 * start: the emergency stop and its reset, and the blow-through that
 * clears a pending re-purge.  They log, feed the sequence and drain the
 * events before they return; what may refuse them is decided in
 * interlock.c.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define BAR 1e5

int
as_sim_shutdown(as_sim *s, char *err, size_t errlen)
{
	if (s->shutdown == SHUTDOWN_EMERGENCY) {
		snprintf(err, errlen, "shutdown: already latched by the emergency "
		         "stop; 'shutdown reset' at rest clears it");
		return -1;
	}
	/* what a start under way needs is what 'stop' does: gas off, valve
	 * closed; the sequence logs it */
	if (s->seq.pressed && !(s->seq.ended && !s->seq.fuel_on))
		sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_STOP, s->t,
		                      s->y[Y_OMEGA], NULL));
	s->shutdown = SHUTDOWN_EMERGENCY;
	sim_log(s, AS_EV_SHUTDOWN, "emergency stop: shutdown latched, no "
	        "start until 'shutdown reset' at rest");
	return sim_drain(s, err, errlen);
}

int
as_sim_shutdown_reset(as_sim *s, char *err, size_t errlen)
{
	if (!s->shutdown) {
		snprintf(err, errlen, "shutdown reset: no shutdown is latched");
		return -1;
	}
	if (!s->stuck) {
		snprintf(err, errlen, "shutdown reset: the engine is turning at "
		         "%.0f rpm; a shutdown is reset at rest ('run' runs on "
		         "until it stops)", fabs(s->y[Y_OMEGA]) * AS_RPM);
		return -1;
	}
	sim_log(s, AS_EV_SHUTDOWN, "shutdown by %s reset",
	        as_sim_shutdown_cause(s));
	s->shutdown = SHUTDOWN_NONE;
	return sim_drain(s, err, errlen);
}

int
as_sim_blow_through(as_sim *s, char *err, size_t errlen)
{
	char msg[200];

	if (s->seq.pressed) {
		snprintf(err, errlen, "purge: this simulation has had its %s; "
		         "a blow-through begins from rest on a fresh one",
		         s->seq.blow ? "blow-through" : "start");
		return -1;
	}
	if (sim_interlocks_in(s, (1u << AS_IL_TURNING) |
	                      (1u << AS_IL_TURNING_GEAR), msg, sizeof msg) != 0) {
		snprintf(err, errlen, "purge refused%s", msg + strlen("start "
		         "refused"));
		return -1;
	}
	if (airplant_switch_due(s))
		sim_switch_fire(s);
	if (ctl_start(s, err, errlen))
		return -1;
	s->bottle_purges++;
	s->m.bottle_start_bar = (tank_pressure(&s->p, s->y[Y_MASS],
	                                       s->y[Y_TEMP]) - s->p.p_atm_abs) / BAR;
	s->m.bottle_end_bar = s->m.bottle_start_bar;
	airplant_figures_open(s);
	s->phi_blow = s->phi0 + s->p.purge_revs;
	/* a diesel has no gas in its manifold: its blow-through turns the
	 * engine on air to clear the cylinders, for the revolutions alone */
	if (s->p.engine_fuel == AS_ENGINE_DIESEL)
		sim_log(s, AS_EV_BLOW_START, "blow-through: on air, no fuel, "
		        "%.3g rev; bottle %.2f bar",
		        s->p.purge_revs / (2.0 * M_PI), s->m.bottle_start_bar);
	else
		sim_log(s, AS_EV_BLOW_START, "blow-through: on air, no gas, at "
		        "least %.3g rev and until below %.3g %%LEL; bottle %.2f "
		        "bar, manifold %.2f %%LEL",
		        s->p.purge_revs / (2.0 * M_PI),
		        s->p.purge_until_lel * 100.0, s->m.bottle_start_bar,
		        s->gas / s->p.lel * 100.0);
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_START, s->t, 0.0, NULL));
	s->seq.blow = 1;
	blow_check(s);   /* nothing asked for: done at once */
	return sim_drain(s, err, errlen);
}

void
blow_check(as_sim *s)
{
	if (!s->seq.blow || s->seq.ended || !(s->y[Y_PHI] >= s->phi_blow) ||
	    !(s->gas < s->p.purge_until_lel * s->p.lel))
		return;
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_BLOW_DONE, s->t,
	                      s->y[Y_OMEGA], NULL));
}
