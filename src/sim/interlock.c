/*
 * interlock.c - what refuses a start (the start interlocks) and the
 * turning gear.  Decided here, in the engine library, so the REPL, scripts
 * and the dashboard refuse the same start with the same reason.  Nothing
 * here logs or runs the sequence: the commands that do (the emergency
 * stop, its reset, the blow-through) are the engine's (engine_cmds.c).
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define BAR 1e5

static const char *const il_names[AS_IL_COUNT] = {
	"low-air", "turning", "turning-gear", "repurge", "attempts",
	"shutdown",
};

const char *
as_interlock_name(as_interlock_id id)
{
	if ((int)id < 0 || id >= AS_IL_COUNT)
		return "?";
	return il_names[id];
}

/* One interlock's state and, when it blocks, its reason. */
static void
il_eval(const as_sim *s, as_interlock_id id, as_interlock *o)
{
	const as_params *p = &s->p;
	double rpm = fabs(s->y[Y_OMEGA]) * AS_RPM;

	memset(o, 0, sizeof *o);
	o->id = id;
	o->name = il_names[id];
	o->value = o->limit = NAN;
	o->unit = "";
	o->applies = 1;
	switch (id) {
	case AS_IL_LOW_AIR:
		o->enabled = p->il_low_air != 0;
		o->unit = "bar";
		o->value = airplant_draw_gauge(s) / BAR;
		/* only against the least starting pressure: the break-away
		 * fallback is no starting pressure, and INFINITY means more air
		 * would not help (the alarm's rule) */
		if (s->al.low_air_least && isfinite(s->al.p_low_air))
			o->limit = (s->al.p_low_air + p->il_low_air_margin) / BAR;
		o->active = o->enabled && o->value < o->limit;
		if (o->active)
			snprintf(o->reason, sizeof o->reason, "bottle "
			         "%.2f bar, below the least starting pressure %.2f "
			         "bar plus the %.2f bar margin; 'refill'",
			         o->value, s->al.p_low_air / BAR,
			         p->il_low_air_margin / BAR);
		break;
	case AS_IL_TURNING:
		o->enabled = 1;
		o->unit = "rpm";
		o->value = rpm;
		o->limit = 0.0;
		o->active = !s->stuck;
		if (!o->active)
			break;
		if (s->seq.fuel_on)
			snprintf(o->reason, sizeof o->reason, "the engine is "
			         "running on its own at %.0f rpm; 'stop' it and let "
			         "it coast to rest ('run') before the next start", rpm);
		else
			snprintf(o->reason, sizeof o->reason, "the engine is turning "
			         "at %.0f rpm; wait for it to stop ('run' runs on "
			         "until it is at rest)", rpm);
		break;
	case AS_IL_TURNING_GEAR:
		o->enabled = p->il_turning_gear != 0;
		o->value = s->turning_gear;
		o->limit = 0.0;
		o->active = o->enabled && s->turning_gear;
		if (o->active)
			snprintf(o->reason, sizeof o->reason, "the turning gear is "
			         "engaged; 'turning-gear disengage' first");
		break;
	case AS_IL_REPURGE:
		/* a diesel leaves no gas to blow through (a dual-fuel engine
		 * does, once it has run on gas) */
		o->applies = p->engine_fuel != AS_ENGINE_DIESEL;
		o->enabled = o->applies && p->il_repurge != 0;
		o->value = s->repurge != 0;
		o->limit = 0.0;
		o->active = o->enabled && s->repurge;
		if (o->active)
			snprintf(o->reason, sizeof o->reason, "re-purge pending (%s "
			         "left gas in the exhaust manifold): blow it through "
			         "('purge') first", s->repurge == REPURGE_GAS_TRIP ?
			         "the gas trip" : s->repurge == REPURGE_IGNITION ?
			         "a failed ignition" : "an aborted start");
		break;
	case AS_IL_ATTEMPTS:
		o->enabled = p->il_max_attempts > 0;
		o->unit = "starts";
		o->value = s->bottle_failed;
		o->limit = p->il_max_attempts;
		o->active = o->enabled && s->bottle_failed >= p->il_max_attempts;
		if (o->active)
			snprintf(o->reason, sizeof o->reason, "%d consecutive failed "
			         "starts (interlock.max_attempts %d): find the cause; "
			         "'refill' or 'reset' to count anew", s->bottle_failed,
			         p->il_max_attempts);
		break;
	case AS_IL_SHUTDOWN:
		o->enabled = p->il_shutdown != 0;
		o->value = s->shutdown != 0;
		o->limit = 0.0;
		o->active = o->enabled && s->shutdown;
		if (o->active)
			snprintf(o->reason, sizeof o->reason, "shutdown by %s is "
			         "latched; 'shutdown reset' once the engine is at "
			         "rest", as_sim_shutdown_cause(s));
		break;
	case AS_IL_COUNT:
		break;
	}
}

int
as_sim_interlocks(const as_sim *s, as_interlock *out, int max)
{
	int active = 0;

	for (int i = 0; i < AS_IL_COUNT; i++) {
		as_interlock o;

		il_eval(s, (as_interlock_id)i, &o);
		active += o.active;
		if (i < max)
			out[i] = o;
	}
	return active;
}

/* The order a refusal names them in: the engine's safety first (it turns,
 * it is geared, gas is left in the manifold), then the operational ones. */
static const as_interlock_id il_priority[AS_IL_COUNT] = {
	AS_IL_TURNING, AS_IL_TURNING_GEAR, AS_IL_SHUTDOWN, AS_IL_REPURGE,
	AS_IL_ATTEMPTS, AS_IL_LOW_AIR,
};

/* The active interlocks of those in mask (bits of as_interlock_id): 0, or
 * -1 with the first one's reason and the names of the others, so a trainee
 * who clears one learns at once what else stands in the way. */
int
sim_interlocks_in(const as_sim *s, unsigned mask, char *err, size_t errlen)
{
	char others[96] = "";
	int first = -1;

	for (int k = 0; k < AS_IL_COUNT; k++) {
		int i = il_priority[k];
		as_interlock o;

		if (!(mask & (1u << i)))
			continue;
		il_eval(s, (as_interlock_id)i, &o);
		if (!o.active)
			continue;
		if (first < 0) {
			first = i;
			snprintf(err, errlen, "start refused by the %s interlock: %s",
			         o.name, o.reason);
		} else {
			size_t n = strlen(others);
			snprintf(others + n, sizeof others - n, "%s%s",
			         n ? ", " : "", o.name);
		}
	}
	if (first >= 0 && others[0]) {
		size_t n = strlen(err);
		snprintf(err + n, errlen - n, " (also blocking: %s)", others);
	}
	return first < 0 ? 0 : -1;
}

int
as_sim_refusing_interlock(const as_sim *s)
{
	for (int k = 0; k < AS_IL_COUNT; k++) {
		as_interlock o;

		il_eval(s, il_priority[k], &o);
		if (o.active)
			return (int)il_priority[k];
	}
	return -1;
}

static int
under_way(const as_sim *s, const char *what, char *err, size_t errlen)
{
	if (!s->seq.pressed || s->seq.ended)
		return 0;
	snprintf(err, errlen, "%s: a %s is under way (%s); 'stop' it or 'run' "
	         "to its end", what, s->seq.blow ? "blow-through" : "start",
	         as_seq_state_name(s->seq.state));
	return -1;
}

int
as_sim_can_start(const as_sim *s, char *err, size_t errlen)
{
	if (s->seq.pressed && !s->seq.ended) {
		snprintf(err, errlen, "a %s is already under way (%s); 'stop' "
		         "it or 'run' to its outcome",
		         s->seq.blow ? "blow-through" : "start",
		         as_seq_state_name(s->seq.state));
		return -1;
	}
	return sim_interlocks_in(s, (1u << AS_IL_COUNT) - 1, err, errlen);
}

int
sim_start_interlocks(const as_sim *s, char *err, size_t errlen)
{
	return sim_interlocks_in(s, ((1u << AS_IL_COUNT) - 1) &
	                         ~(1u << AS_IL_LOW_AIR), err, errlen);
}

int
as_sim_turning_gear(as_sim *s, int engage, char *err, size_t errlen)
{
	if (engage && under_way(s, "turning-gear engage", err, errlen) != 0)
		return -1;
	if (engage && !s->stuck) {
		snprintf(err, errlen, "turning-gear engage: the engine is turning "
		         "at %.0f rpm; wait until it is at rest",
		         fabs(s->y[Y_OMEGA]) * AS_RPM);
		return -1;
	}
	s->turning_gear = engage != 0;
	return 0;
}

int
as_sim_turning_gear_engaged(const as_sim *s)
{
	return s->turning_gear;
}

const char *
as_sim_shutdown_cause(const as_sim *s)
{
	switch (s->shutdown) {
	case SHUTDOWN_GAS_TRIP: return "the gas trip";
	case SHUTDOWN_EMERGENCY: return "the emergency stop";
	default: return NULL;
	}
}

int
as_sim_repurge_pending(const as_sim *s)
{
	return s->repurge;
}

int
as_sim_is_blow_through(const as_sim *s)
{
	return s->seq.blow;
}
