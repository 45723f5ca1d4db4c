/*
 * engine_effects.c - the engine's side of the modules that report instead
 * of acting: the alarm panel (alarms.c), the crank-angle events (crank.c)
 * and the air plant (airplant.c, receivers.c).  Each function runs its
 * module, logs the events the module noted in their order, refreshes the
 * derivative, and carries out what the module asked for: the sequence's
 * inputs and the gas trip, the protective action of the IGC rules.  The
 * events reach the faults later, through sim_dispatch.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>


/* At the gas alarm level, with gas admitted, the gas is shut off and a
 * shutdown latched (the IGC rules' protective action), whatever the
 * engine is doing: during a start the start is aborted, and the
 * sequence's generic failure-with-a-reason input (SEQ_CANNOT_MOVE takes
 * its reason as given) closes the valve, shuts the gas and logs the
 * failure with this reason; an engine running on its gas after a success
 * has its gas shut off as an operator stop does (SEQ_STOP: the start's
 * outcome stays), and coasts to rest, the shutdown logged with the trip's
 * reason instead of the operator's. */
static void
gas_trip(as_sim *s, double pct)
{
	char why[120];
	int running = s->seq.ended && s->seq.fuel_on;

	/* only where there is gas to shut off: never a diesel, and a
	 * dual-fuel engine only from its changeover on (on diesel its alarm
	 * stands and holds the changeover back: step_events.c) */
	if (!s->p.gas_trip || !s->seq.on_gas ||
	    (!running && (!s->seq.gas || s->seq.ended)))
		return;
	/* the manifold holds gas above the alarm level: blow it through
	 * before the next start, as after a failed ignition */
	s->repurge = REPURGE_GAS_TRIP;
	/* and the protective action stands until it is reset at rest */
	s->shutdown = SHUTDOWN_GAS_TRIP;
	if (running) {
		double rpm = s->y[Y_OMEGA] * AS_RPM;

		sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_STOP, s->t,
		                      s->y[Y_OMEGA], NULL) &
		             ~(unsigned)SEQ_ACT_STOP_RUNNING);
		sim_log(s, AS_EV_SHUTDOWN, "gas trip: %.1f %%LEL in the exhaust "
		        "manifold at %.0f rpm: gas shut off, the engine coasts to "
		        "rest; shutdown latched, purge before the next start", pct,
		        rpm);
		return;
	}
	snprintf(why, sizeof why, "gas alarm: %.1f %%LEL in the exhaust "
	         "manifold: gas shut off, start aborted; purge before the next "
	         "start", pct);
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_CANNOT_MOVE, s->t,
	                      s->y[Y_OMEGA], why));
}

void
sim_gas_check(as_sim *s)
{
	double lel = s->gas / s->p.lel;
	sim_fx fx;
	int at_alarm;

	/* a diesel has no gas in its manifold, and no gas detector */
	if (s->p.engine_fuel == AS_ENGINE_DIESEL)
		return;
	if (lel * 100.0 > s->m.gas_peak_lel)
		s->m.gas_peak_lel = lel * 100.0;
	/* before the alarm's trip, which ends the gas admitted */
	if (s->gw_on && s->gw_level > 0.0 && isnan(s->gw_t) &&
	    lel >= s->gw_level) {
		s->gw_t = s->t;
		s->gw_lel = lel;
	}
	fx_init(&fx);
	at_alarm = alarms_check_gas(&s->al, &s->p, s->t, lel, &fx);
	sim_commit(s, &fx);   /* the alarm before the failure it causes */
	if (at_alarm)
		gas_trip(s, lel * 100.0);
}

void
sim_air_check(as_sim *s)
{
	sim_fx fx;

	fx_init(&fx);
	alarms_check_air(&s->al, s->t, airplant_draw_gauge(s), &fx);
	sim_commit(s, &fx);
}

void
sim_crank_fire(as_sim *s)
{
	int cyl;
	unsigned fx = crank_fire(s, &cyl);

	if (fx & CRANK_FX_GAS_CHARGE)
		sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_GAS_CHARGE, s->t,
		                      s->y[Y_OMEGA], NULL));
	if (fx & CRANK_FX_FIRED) {
		s->m.t_ignition_s = s->t;
		s->m.decel_rpm = 0.0;   /* sampled from the next valve closing */
		/* logged first: the sequence may take the starter out on it */
		sim_log(s, AS_EV_IGNITION, "first combustion, cylinder %d",
		        cyl + 1);
		sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_COMBUSTION, s->t,
		                      s->y[Y_OMEGA], NULL));
	}
	if (fx & CRANK_FX_GAS) {
		sim_gas_check(s);
		/* a held changeover: the manifold changes only here */
		if (s->seq.changeover_wait)
			sim_changeover_try(s);
	}
}

int
as_sim_alarm_ack(as_sim *s, int id, char *err, size_t errlen)
{
	int n = 0, k;
	sim_fx fx;

	/* a call acknowledges as many as its notes hold: the rest come in
	 * the next, in the same order */
	do {
		fx_init(&fx);
		k = alarms_ack(&s->al, s->t, id, &fx, err, errlen);
		if (k < 0)
			return -1;
		sim_commit(s, &fx);
		n += k;
	} while (id < 0 && k == SIM_FX_NOTES);
	return sim_drain(s, err, errlen) != 0 ? -1 : n;
}

void
sim_comp_fire(as_sim *s)
{
	sim_fx fx;

	fx_init(&fx);
	airplant_fire(s, &fx);
	sim_commit(s, &fx);
}

void
sim_switch_fire(as_sim *s)
{
	sim_fx fx;

	fx_init(&fx);
	airplant_switch_fire(s, &fx);
	sim_commit(s, &fx);
}

int
as_sim_compressor(as_sim *s, int mode, char *err, size_t errlen)
{
	sim_fx fx;

	fx_init(&fx);
	if (airplant_mode(s, mode, &fx, err, errlen) != 0)
		return -1;
	sim_commit(s, &fx);
	return sim_drain(s, err, errlen);
}

int
as_sim_select_receiver(as_sim *s, int use, char *err, size_t errlen)
{
	sim_fx fx;

	fx_init(&fx);
	if (airplant_select(s, use, &fx, err, errlen) != 0)
		return -1;
	sim_commit(s, &fx);
	return sim_drain(s, err, errlen);
}

void
as_sim_gas_watch(as_sim *s, double level)
{
	if (s->gw_level == level)
		return;
	s->gw_level = level;
	s->gw_t = s->gw_lel = NAN;
}

int
as_sim_gas_watch_hit(const as_sim *s, double *t, double *lel)
{
	if (isnan(s->gw_t))
		return 0;
	*t = s->gw_t;
	*lel = s->gw_lel;
	return 1;
}
