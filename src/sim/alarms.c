/*
 * alarms.c - the engine's alarms: unburned gas in the exhaust manifold
 * (warning and alarm levels of a fixed gas detector) and low starting air
 * (below the least pressure a start needs, least_start.c, or the
 * break-away supply when the scenario has not been asked for it).
 *
 * An alarm is a bit in s->alarms, raised and cleared with an event, so a
 * script, the session record and the dashboard all see the same thing,
 * and a record (raised, acknowledged, cleared) as an alarm panel lists it.
 * Each clears a little below the level that raised it (a detector's
 * hysteresis): a value that hovers at a level does not fill the log.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define BAR 1e5
#define GAS_CLEAR 0.8        /* a gas level clears below 80 % of itself */
#define AIR_CLEAR 1.05       /* low air clears 5 % above its level */

/* A new record for an alarm just raised.  A full table drops its oldest
 * cleared record (acknowledged first); at most AS_AK_COUNT stand, so one
 * always goes. */
static void
record_raise(as_sim *s, as_alarm_kind k, const char *text)
{
	as_alarm_info *r;
	int drop = -1;

	if (s->n_alarms == AS_MAX_ALARMS) {
		for (int i = 0; i < s->n_alarms && drop < 0; i++)
			if (s->alarm_rec[i].state == AS_AL_CLEARED)
				drop = i;
		for (int i = 0; i < s->n_alarms && drop < 0; i++)
			if (s->alarm_rec[i].state == AS_AL_CLEARED_UNACKED)
				drop = i;
		memmove(&s->alarm_rec[drop], &s->alarm_rec[drop + 1],
		        (size_t)(s->n_alarms - drop - 1) * sizeof s->alarm_rec[0]);
		s->n_alarms--;
	}
	r = &s->alarm_rec[s->n_alarms++];
	memset(r, 0, sizeof *r);
	r->id = ++s->next_alarm_id;
	r->kind = k;
	r->state = AS_AL_ACTIVE;
	r->t_raised = s->t;
	r->t_acked = NAN;
	r->t_cleared = NAN;
	snprintf(r->text, sizeof r->text, "%s", text);
}

/* The standing record of kind k clears. */
static void
record_clear(as_sim *s, as_alarm_kind k)
{
	for (int i = s->n_alarms - 1; i >= 0; i--) {
		as_alarm_info *r = &s->alarm_rec[i];

		if (r->kind != k || !isnan(r->t_cleared))
			continue;
		r->t_cleared = s->t;
		r->state = r->state == AS_AL_ACKED ? AS_AL_CLEARED :
		           AS_AL_CLEARED_UNACKED;
		return;
	}
}

/* Raise or clear one alarm bit on a level with hysteresis: 1 raised,
 * -1 cleared, 0 no change. */
static int
alarm_update(as_sim *s, as_alarm_kind k, int above, int below_clear)
{
	unsigned bit = 1u << k;
	int on = (s->alarms & bit) != 0;

	if (!on && above) {
		s->alarms |= bit;
		return 1;
	}
	if (on && below_clear) {
		s->alarms &= ~bit;
		return -1;
	}
	return 0;
}

/* Log a raising or a clearing and keep the records in step. */
static void
alarm_note(as_sim *s, as_alarm_kind k, int r, const char *text)
{
	if (r > 0) {
		record_raise(s, k, text);
		sim_log(s, AS_EV_ALARM, "%s", text);
	} else if (r < 0) {
		record_clear(s, k);
		sim_log(s, AS_EV_ALARM_CLEARED, "%s", text);
	}
}

/* The protective action of the IGC rules: at the gas alarm level, with
 * gas admitted to a start, the gas is shut off and the start aborted.
 * The sequence's generic failure-with-a-reason input (SEQ_CANNOT_MOVE
 * takes its reason as given) carries it, so the sequence needs no new
 * input: its failure path closes the valve, shuts the gas and logs the
 * failure with this reason. */
static void
gas_trip(as_sim *s, double pct)
{
	char why[120];

	if (!s->p.gas_trip || !s->seq.gas || s->seq.ended)
		return;
	snprintf(why, sizeof why, "gas alarm: %.1f %%LEL in the exhaust "
	         "manifold: gas shut off, start aborted; purge before the next "
	         "start", pct);
	/* the manifold holds gas above the alarm level: blow it through
	 * before the next start, as after a failed ignition */
	s->repurge = REPURGE_GAS_TRIP;
	/* and the protective action stands until it is reset at rest */
	s->shutdown = SHUTDOWN_GAS_TRIP;
	sim_apply(s, seq_feed(&s->seq, &s->p, SEQ_CANNOT_MOVE, s->t,
	                      s->y[Y_OMEGA], why));
}

/* After each change of the manifold's gas: the alarm level first, so a
 * jump past both levels logs the alarm and the warning in that order of
 * gravity, and a fall below both clears them alarm first. */
void
alarms_check_gas(as_sim *s)
{
	const as_params *p = &s->p;
	double lel = s->gas / p->lel, pct = lel * 100.0;
	char text[120];
	int r;

	r = alarm_update(s, AS_AK_GAS, lel >= p->gas_alarm,
	                 lel < GAS_CLEAR * p->gas_alarm);
	if (r > 0)
		snprintf(text, sizeof text, "gas alarm: %.1f %%LEL in the exhaust "
		         "manifold (alarm at %.0f %%LEL)", pct,
		         p->gas_alarm * 100.0);
	else
		snprintf(text, sizeof text, "gas alarm cleared: %.1f %%LEL", pct);
	alarm_note(s, AS_AK_GAS, r, text);
	r = alarm_update(s, AS_AK_GAS_WARNING, lel >= p->gas_warning,
	                 lel < GAS_CLEAR * p->gas_warning);
	if (r > 0)
		snprintf(text, sizeof text, "gas warning: %.1f %%LEL in the "
		         "exhaust manifold (warning at %.0f %%LEL)", pct,
		         p->gas_warning * 100.0);
	else
		snprintf(text, sizeof text, "gas warning cleared: %.1f %%LEL",
		         pct);
	alarm_note(s, AS_AK_GAS_WARNING, r, text);
	if (lel >= p->gas_alarm)
		gas_trip(s, pct);
}

/* When the simulation is made: the low-air level from the scenario's
 * least starting pressure when it knows one, else the break-away supply
 * (s->p_break must be set). */
void
alarms_init_air(as_sim *s, double least_pa)
{
	s->low_air_least = !isnan(least_pa);
	s->p_low_air = s->low_air_least ? least_pa : s->p_break;
}

/* After each step (and when the simulation is made): the bottle against
 * the low-air level.  The bottle falls smoothly and slowly, so the step
 * end (a few degrees of crank travel at most) places the event closely
 * enough without a root function. */
void
alarms_check_air(as_sim *s)
{
	/* the receiver the next start draws on (two receivers: the other,
	 * when the switch-over would hand over to it) */
	double bar = airplant_draw_gauge(s);
	char text[120];
	int r;

	if (!isfinite(s->p_low_air))
		return;
	r = alarm_update(s, AS_AK_LOW_AIR, bar < s->p_low_air,
	                 bar >= AIR_CLEAR * s->p_low_air);
	/* raised as the bottle falls through the level, the two would print
	 * alike: "bottle 14.44 bar, below the 14.44 bar"; then the level is
	 * said once */
	if (r > 0 && fabs(bar - s->p_low_air) < 0.005 * BAR)
		snprintf(text, sizeof text, "low air: bottle down to %.2f bar, "
		         "the least %s", s->p_low_air / BAR, s->low_air_least ?
		         "a start needs" : "that breaks the shaft away");
	else if (r > 0 && s->low_air_least)
		snprintf(text, sizeof text, "low air: bottle %.2f bar, below the "
		         "%.2f bar a start needs", bar / BAR, s->p_low_air / BAR);
	else if (r > 0)
		snprintf(text, sizeof text, "low air: bottle %.2f bar, below the "
		         "%.2f bar the starter needs to break away", bar / BAR,
		         s->p_low_air / BAR);
	else
		snprintf(text, sizeof text, "low air cleared: bottle %.2f bar",
		         bar / BAR);
	alarm_note(s, AS_AK_LOW_AIR, r, text);
}

unsigned
as_sim_alarms(const as_sim *s)
{
	return s->alarms;
}

double
as_sim_low_air_pressure(const as_sim *s)
{
	return s->p_low_air;
}

int
as_sim_low_air_is_least_start(const as_sim *s)
{
	return s->low_air_least;
}

int
as_sim_alarm_count(const as_sim *s)
{
	return s->n_alarms;
}

int
as_sim_alarm_at(const as_sim *s, int i, as_alarm_info *out)
{
	if (i < 0 || i >= s->n_alarms)
		return -1;
	*out = s->alarm_rec[i];
	return 0;
}

static void
ack_one(as_sim *s, as_alarm_info *r)
{
	r->t_acked = s->t;
	r->state = r->state == AS_AL_ACTIVE ? AS_AL_ACKED : AS_AL_CLEARED;
	sim_log(s, AS_EV_ALARM_ACK, "alarm %d acknowledged: %s, %s",
	        r->id, as_alarm_kind_name(r->kind),
	        r->state == AS_AL_ACKED ? "standing" : "cleared");
}

int
as_sim_alarm_ack(as_sim *s, int id, char *err, size_t errlen)
{
	int n = 0;

	/* each record is marked before its event is logged: the log may set
	 * off a fault, and the record must not be read again after that */
	for (int i = 0; i < s->n_alarms; i++) {
		as_alarm_info *r = &s->alarm_rec[i];

		if (id >= 0 && r->id != id)
			continue;
		if (!isnan(r->t_acked)) {
			if (id < 0)
				continue;
			snprintf(err, errlen, "alarm %d is already acknowledged "
			         "(at %.3f s)", id, r->t_acked);
			return -1;
		}
		ack_one(s, r);
		n++;
		if (id >= 0)
			return sim_drain(s, err, errlen) != 0 ? -1 : n;
	}
	if (id >= 0) {
		if (s->n_alarms == 0)
			snprintf(err, errlen, "no alarm %d: there are no alarms", id);
		else
			snprintf(err, errlen, "no alarm %d: the alarms listed are "
			         "%d .. %d", id, s->alarm_rec[0].id,
			         s->alarm_rec[s->n_alarms - 1].id);
		return -1;
	}
	return sim_drain(s, err, errlen) != 0 ? -1 : n;
}

const char *
as_alarm_kind_name(as_alarm_kind k)
{
	static const char *const names[AS_AK_COUNT] = {
		"gas-warning", "gas-alarm", "low-air"
	};

	return (int)k >= 0 && k < AS_AK_COUNT ? names[k] : "?";
}

const char *
as_alarm_state_name(as_alarm_state st)
{
	static const char *const names[] = {
		"active", "acknowledged", "cleared, unacknowledged", "cleared"
	};

	return (int)st >= 0 && st <= AS_AL_CLEARED ? names[st] : "?";
}
