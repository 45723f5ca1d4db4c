/*
 * events.c - the event log of a start: unbounded, on the heap, with a
 * count of every kind ever logged (what `run until EVENT' waits on), and
 * which events can still come in a start.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* Room for one more event; 0, or -1 when the log cannot grow. */
static int
log_reserve(as_sim *s)
{
	as_event *ne;
	int cap;

	if (s->n_events < s->cap_events)
		return 0;
	if (s->cap_events > (1 << 28))
		return -1;   /* no start logs this much; a count near INT_MAX */
	cap = s->cap_events > 0 ? 2 * s->cap_events : 64;
	ne = realloc(s->events, (size_t)cap * sizeof ne[0]);
	if (ne == NULL)
		return -1;
	s->events = ne;
	s->cap_events = cap;
	return 0;
}

void
sim_log(as_sim *s, as_event_kind k, const char *fmt, ...)
{
	as_event *e;
	va_list ap;

	/* counted first: a condition on this event sees it logged; the
	 * modules that react hear of it from the engine (sim_dispatch), not
	 * from here, so no module is re-entered while it loops */
	s->ev_seen[k]++;
	/* the gas watch's gas admitted, as an assessment's (assess.c) */
	if (k == AS_EV_GAS_ADMITTED || k == AS_EV_CHANGEOVER)
		s->gw_on = 1;
	else if (k == AS_EV_SUCCESS || k == AS_EV_FAILURE || k == AS_EV_STOP)
		s->gw_on = 0;
	if (s->pend.n < SIM_PENDING_MAX)
		s->pend.kind[s->pend.n++] = k;
	else
		s->pend.lost++;
	if (log_reserve(s) != 0) {
		s->log_full = 1;   /* as_sim_run reports it and stops */
		return;
	}
	e = &s->events[s->n_events++];
	/* every byte set: an event is the same bytes wherever it was logged
	 * (copies and snapshot images compare and checksum them) */
	memset(e, 0, sizeof *e);
	e->t = s->t;
	e->kind = k;
	va_start(ap, fmt);
	vsnprintf(e->text, sizeof e->text, fmt, ap);
	va_end(ap);
}

int
as_sim_event_count(const as_sim *s)
{
	return s->n_events;
}

const as_event *
as_sim_event_at(const as_sim *s, int i)
{
	return i >= 0 && i < s->n_events ? &s->events[i] : NULL;
}

static double
last_time(const as_sim *s, as_event_kind k)
{
	for (int i = s->n_events - 1; i >= 0; i--)
		if (s->events[i].kind == k)
			return s->events[i].t;
	return NAN;
}

/* A fault still to apply (for `fault'), or one that will be removed (for
 * `fault-cleared'). */
static int
fault_pending(const as_sim *s, int clearing)
{
	for (int i = 0; i < s->faults.n; i++) {
		const fault_slot *sl = &s->faults.slot[i];

		if (!clearing && sl->state != AS_FAULT_ACTIVE)
			return 1;
		if (clearing && (sl->state == AS_FAULT_ACTIVE ?
		                 isfinite(sl->t_clear) : sl->f.duration > 0))
			return 1;
	}
	return 0;
}

/* Events the sequence logs at most once in a start. */
static int
once_per_start(as_event_kind k)
{
	switch (k) {
	case AS_EV_BREAKAWAY:
	case AS_EV_FUEL_ON_SPEED: case AS_EV_PURGE_COMPLETE: case AS_EV_FUEL_ON:
	case AS_EV_GAS_ADMITTED: case AS_EV_IGNITION: case AS_EV_DISENGAGE: case AS_EV_SUCCESS:
	case AS_EV_FAILURE: case AS_EV_DIESEL_ON: case AS_EV_CHANGEOVER:
		return 1;
	default:
		return 0;
	}
}

/* The events the engine's fuel rules out (engine.fuel): 1 and why. */
static int
fuel_event_impossible(const as_sim *s, as_event_kind k, char *why,
                      size_t len)
{
	int fuel = s->p.engine_fuel;
	const char *name = as_event_name(k);

	if ((k == AS_EV_GAS_ADMITTED || k == AS_EV_PURGE_COMPLETE ||
	     k == AS_EV_CHANGEOVER) && fuel == AS_ENGINE_DIESEL)
		snprintf(why, len, "%s cannot come: a diesel engine (engine.fuel "
		         "diesel) has no gas and no purge", name);
	else if ((k == AS_EV_GAS_ADMITTED || k == AS_EV_PURGE_COMPLETE) &&
	         fuel == AS_ENGINE_DUAL)
		snprintf(why, len, "%s cannot come: a dual-fuel engine starts on "
		         "diesel (no purge) and takes gas at its changeover: wait "
		         "for changeover", name);
	else if ((k == AS_EV_DIESEL_ON || k == AS_EV_CHANGEOVER) &&
	         fuel == AS_ENGINE_GAS)
		snprintf(why, len, "%s cannot come: a gas engine (engine.fuel "
		         "gas) takes no diesel", name);
	else
		return 0;
	return 1;
}

int
as_sim_event_possible(const as_sim *s, as_event_kind k, char *why,
                      size_t len)
{
	const seq *q = &s->seq;
	const char *name = as_event_name(k);
	const char *outcome = q->success ? "success" : "failure";

	if (k == AS_EV_START || k == AS_EV_STOP) {
		snprintf(why, len, "%s comes only from the %s command, never "
		         "while the simulation runs", name, name);
		return -1;
	}
	if (q->ended && s->stuck && !actuator_busy(&s->valve, s->t) &&
	    !fault_pending(s, 0) && !fault_pending(s, 1) &&
	    !(s->faults.leak > 0.0) && !airplant_busy(s)) {
		/* nothing moves any more, so nothing can be logged */
		snprintf(why, len, "%s cannot come: the start has ended (%s) "
		         "and the engine is at rest", name, outcome);
		return -1;
	}
	if (k == AS_EV_PURGE_COMPLETE && s->p.fuel_logic == AS_FUEL_TIME) {
		snprintf(why, len, "purge-complete belongs to the crank fuel "
		         "logic; under fuel.logic time the purge ends after "
		         "fuel.purge_time (%.3g s): wait for fuel-on",
		         s->p.purge_time);
		return -1;
	}
	if (once_per_start(k) && s->ev_seen[k] > 0) {
		snprintf(why, len, "%s came at %.3f s and comes once in a start",
		         name, last_time(s, k));
		return -1;
	}
	if (fuel_event_impossible(s, k, why, len))
		return -1;
	switch (k) {
	case AS_EV_CHANGEOVER:
		if (seq_changeover_pending(q, &s->p))
			return 0;
		if (q->ended)
			break;
		return 0;
	case AS_EV_FAULT:
	case AS_EV_FAULT_CLEARED:
		if (fault_pending(s, k == AS_EV_FAULT_CLEARED))
			return 0;
		snprintf(why, len, "%s cannot come: no fault is %s", name,
		         k == AS_EV_FAULT ? "scheduled" : "due to be removed");
		return -1;
	case AS_EV_ALARM:
	case AS_EV_ALARM_CLEARED:
		return 0;
	case AS_EV_COMPRESSOR_ON:
	case AS_EV_COMPRESSOR_OFF:
		if (airplant_busy(s) && (k == AS_EV_COMPRESSOR_OFF) ==
		    (s->comp_running != 0))
			return 0;
		if (k == AS_EV_COMPRESSOR_ON && s->comp_mode == AS_COMP_AUTO)
			return 0;   /* after it stops it cuts in again */
		snprintf(why, len, "%s cannot come: the compressor is %s (mode "
		         "%s); 'compressor on' or 'compressor auto'", name,
		         s->comp_running ? "running" : "stopped",
		         as_compressor_mode_name(s->comp_mode));
		return -1;
	case AS_EV_ALARM_ACK:
		/* the operator acknowledges between runs, never during one */
		snprintf(why, len, "alarm-ack comes only from 'ack', not while "
		         "the engine runs");
		return -1;
	case AS_EV_AT_REST:
		if (q->ended && s->stuck) {
			snprintf(why, len, "at-rest cannot come: the shaft is at "
			         "rest");
			return -1;
		}
		if (q->ended && q->fuel_on) {
			snprintf(why, len, "at-rest cannot come: the engine runs on "
			         "its own at %.0f rpm; 'stop' it first",
			         s->y[Y_OMEGA] * AS_RPM);
			return -1;
		}
		return 0;
	case AS_EV_VALVE_OPEN:
	case AS_EV_VALVE_CLOSED:
		/* after the end only a valve fault (or its removal) moves it */
		if (!q->ended || actuator_busy(&s->valve, s->t) ||
		    fault_pending(s, 0) || fault_pending(s, 1))
			return 0;
		snprintf(why, len, "%s cannot come: the start has ended (%s) "
		         "and the release valve stands %s", name, outcome,
		         actuator_value(&s->valve, s->t) > 0.5 ? "open" :
		         "closed");
		return -1;
	case AS_EV_IGNITION:
		/* a start that ended unfired has its gas and ignition off (one
		 * that fired has logged it, above) */
		if (q->ended && !q->fired)
			break;
		return 0;
	default:
		if (q->ended)
			break;
		return 0;
	}
	snprintf(why, len, "%s cannot come: the start has ended (%s)", name,
	         outcome);
	return -1;
}
