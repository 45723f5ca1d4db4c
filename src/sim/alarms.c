/*
 * alarms.c - the engine's alarms: unburned gas in the exhaust manifold
 * (warning and alarm levels of a fixed gas detector) and low starting air
 * (below the least pressure a start needs, least_start.c, or the
 * break-away supply when the scenario has not been asked for it).
 *
 * An alarm is a bit in the panel (sim_alarms, s->al), raised and cleared
 * with an event, so a script, the session record and the dashboard all see
 * the same thing, and a record (raised, acknowledged, cleared) as an alarm
 * panel lists it.  The functions here change only the panel: they take the
 * values they watch as plain inputs and note the events in a sim_fx; the
 * engine (engine_effects.c) logs them and carries out the gas trip.
 * Each clears only a deadband past the level that raised it (the
 * parameters alarm.gas_deadband, alarm.low_air_deadband, each a share of
 * its level): a value that hovers at a level, or ripples across it with
 * every exhaust stroke, raises its alarm once.  The gas in the manifold
 * ripples in proportion to its level (each exhaust stroke of a firing
 * cylinder dilutes it by about a tenth: README, "Alarms"), so the gas
 * deadband is a share of the level, the same for the warning and the
 * alarm.
 */
#include "sim/engine_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define BAR 1e5
#define AIR_LEVEL_TOL 1e-6   /* relative: on the level at a located root */

/* A new record for an alarm just raised.  A full table drops its oldest
 * cleared record (acknowledged first); at most AS_AK_COUNT stand, so one
 * always goes. */
static void
record_raise(sim_alarms *al, double t, as_alarm_kind k, const char *text)
{
	as_alarm_info *r;
	int drop = -1;

	if (al->n == AS_MAX_ALARMS) {
		for (int i = 0; i < al->n && drop < 0; i++)
			if (al->rec[i].state == AS_AL_CLEARED)
				drop = i;
		for (int i = 0; i < al->n && drop < 0; i++)
			if (al->rec[i].state == AS_AL_CLEARED_UNACKED)
				drop = i;
		memmove(&al->rec[drop], &al->rec[drop + 1],
		        (size_t)(al->n - drop - 1) * sizeof al->rec[0]);
		al->n--;
	}
	r = &al->rec[al->n++];
	memset(r, 0, sizeof *r);
	r->id = ++al->next_id;
	r->kind = k;
	r->state = AS_AL_ACTIVE;
	r->t_raised = t;
	r->t_acked = NAN;
	r->t_cleared = NAN;
	snprintf(r->text, sizeof r->text, "%s", text);
}

/* The standing record of kind k clears. */
static void
record_clear(sim_alarms *al, double t, as_alarm_kind k)
{
	for (int i = al->n - 1; i >= 0; i--) {
		as_alarm_info *r = &al->rec[i];

		if (r->kind != k || !isnan(r->t_cleared))
			continue;
		r->t_cleared = t;
		r->state = r->state == AS_AL_ACKED ? AS_AL_CLEARED :
		           AS_AL_CLEARED_UNACKED;
		return;
	}
}

/* Raise or clear one alarm bit on a level with hysteresis: 1 raised,
 * -1 cleared, 0 no change. */
static int
alarm_update(sim_alarms *al, as_alarm_kind k, int above, int below_clear)
{
	unsigned bit = 1u << k;
	int on = (al->bits & bit) != 0;

	if (!on && above) {
		al->bits |= bit;
		return 1;
	}
	if (on && below_clear) {
		al->bits &= ~bit;
		return -1;
	}
	return 0;
}

/* Note a raising or a clearing and keep the records in step. */
static void
alarm_note(sim_alarms *al, double t, as_alarm_kind k, int r,
           const char *text, sim_fx *fx)   /* text read only if r != 0 */
{
	if (r > 0) {
		record_raise(al, t, k, text);
		fx_note(fx, AS_EV_ALARM, "%s", text);
	} else if (r < 0) {
		record_clear(al, t, k);
		fx_note(fx, AS_EV_ALARM_CLEARED, "%s", text);
	}
}

/* After each change of the manifold's gas: the alarm level first, so a
 * jump past both levels logs the alarm and the warning in that order of
 * gravity, and a fall below both clears them alarm first.  The protective
 * action at the alarm level is the engine's (sim_gas_check). */
int
alarms_check_gas(sim_alarms *al, const as_params *p, double t, double lel,
                 sim_fx *fx)
{
	double pct = lel * 100.0;
	double clear = 1.0 - p->gas_deadband;
	char text[120];
	int r;

	r = alarm_update(al, AS_AK_GAS, lel >= p->gas_alarm,
	                 lel < clear * p->gas_alarm);
	if (r > 0)
		snprintf(text, sizeof text, "gas alarm: %.1f %%LEL in the exhaust "
		         "manifold (alarm at %.0f %%LEL)", pct,
		         p->gas_alarm * 100.0);
	else if (r < 0)
		snprintf(text, sizeof text, "gas alarm cleared: %.1f %%LEL", pct);
	alarm_note(al, t, AS_AK_GAS, r, text, fx);
	r = alarm_update(al, AS_AK_GAS_WARNING, lel >= p->gas_warning,
	                 lel < clear * p->gas_warning);
	if (r > 0)
		snprintf(text, sizeof text, "gas warning: %.1f %%LEL in the "
		         "exhaust manifold (warning at %.0f %%LEL)", pct,
		         p->gas_warning * 100.0);
	else if (r < 0)
		snprintf(text, sizeof text, "gas warning cleared: %.1f %%LEL",
		         pct);
	alarm_note(al, t, AS_AK_GAS_WARNING, r, text, fx);
	return lel >= p->gas_alarm;
}

/* When the simulation is made: the low-air level from the scenario's
 * least starting pressure when it knows one, else the break-away supply
 * p_break, and its deadband (a share of the level). */
void
alarms_init_air(sim_alarms *al, double least_pa, double p_break,
                double deadband)
{
	al->low_air_least = !isnan(least_pa);
	al->p_low_air = al->low_air_least ? least_pa : p_break;
	al->air_clear = 1.0 + deadband;
}

/* The low-air level's crossing as a root function of the gauge pressure
 * the next start draws on (step_events.c locates it, so the alarm comes
 * at the crossing, not at the end of the step that passes it).  A located
 * crossing puts the state on the level to within the integrator's
 * tolerance (a few Pa either side, AIR_LEVEL_TOL): that counts as
 * reaching it. */
double
alarms_air_root(const sim_alarms *al, double bar)
{
	if (!isfinite(al->p_low_air))
		return NAN;
	return (al->bits & 1u << AS_AK_LOW_AIR) ?
	       bar - al->air_clear * al->p_low_air * (1.0 - AIR_LEVEL_TOL) :
	       al->p_low_air * (1.0 + AIR_LEVEL_TOL) - bar;
}

/* After each step, at that root, and when the simulation is made: the
 * pressure the next start draws on (two receivers: the other, when the
 * switch-over would hand over to it) against the low-air level; the
 * after-step look catches the jumps no root sees (a switch-over). */
void
alarms_check_air(sim_alarms *al, double t, double bar, sim_fx *fx)
{
	char text[120];
	int r, crossed;

	if (!isfinite(al->p_low_air))
		return;
	/* the level crossed (alarm off) or the clearing level reached (on):
	 * the same test as the root the stepper locates it by, so that the
	 * state at that root changes the alarm */
	crossed = alarms_air_root(al, bar) >= 0.0;
	r = alarm_update(al, AS_AK_LOW_AIR, crossed, crossed);
	if (r == 0)
		return;   /* checked after every step: no text to make */
	/* raised as the bottle falls through the level, the two would print
	 * alike: "bottle 14.44 bar, below the 14.44 bar"; then the level is
	 * said once */
	if (r > 0 && fabs(bar - al->p_low_air) < 0.005 * BAR)
		snprintf(text, sizeof text, "low air: bottle down to %.2f bar, "
		         "the least %s", al->p_low_air / BAR, al->low_air_least ?
		         "a start needs" : "that breaks the shaft away");
	else if (r > 0 && al->low_air_least)
		snprintf(text, sizeof text, "low air: bottle %.2f bar, below the "
		         "%.2f bar a start needs", bar / BAR, al->p_low_air / BAR);
	else if (r > 0)
		snprintf(text, sizeof text, "low air: bottle %.2f bar, below the "
		         "%.2f bar the starter needs to break away", bar / BAR,
		         al->p_low_air / BAR);
	else
		snprintf(text, sizeof text, "low air cleared: bottle %.2f bar",
		         bar / BAR);
	alarm_note(al, t, AS_AK_LOW_AIR, r, text, fx);
}

unsigned
as_sim_alarms(const as_sim *s)
{
	return s->al.bits;
}

double
as_sim_low_air_pressure(const as_sim *s)
{
	return s->al.p_low_air;
}

int
as_sim_low_air_is_least_start(const as_sim *s)
{
	return s->al.low_air_least;
}

int
as_sim_alarm_count(const as_sim *s)
{
	return s->al.n;
}

int
as_sim_alarm_at(const as_sim *s, int i, as_alarm_info *out)
{
	if (i < 0 || i >= s->al.n)
		return -1;
	*out = s->al.rec[i];
	return 0;
}

static void
ack_one(as_alarm_info *r, double t, sim_fx *fx)
{
	r->t_acked = t;
	r->state = r->state == AS_AL_ACTIVE ? AS_AL_ACKED : AS_AL_CLEARED;
	fx_note(fx, AS_EV_ALARM_ACK, "alarm %d acknowledged: %s, %s",
	        r->id, as_alarm_kind_name(r->kind),
	        r->state == AS_AL_ACKED ? "standing" : "cleared");
}

int
alarms_ack(sim_alarms *al, double t, int id, sim_fx *fx, char *err,
           size_t errlen)
{
	int n = 0;

	for (int i = 0; i < al->n && n < SIM_FX_NOTES; i++) {
		as_alarm_info *r = &al->rec[i];

		if (id >= 0 && r->id != id)
			continue;
		if (!isnan(r->t_acked)) {
			if (id < 0)
				continue;
			snprintf(err, errlen, "alarm %d is already acknowledged "
			         "(at %.3f s)", id, r->t_acked);
			return -1;
		}
		ack_one(r, t, fx);
		n++;
		if (id >= 0)
			return n;
	}
	if (id >= 0) {
		if (al->n == 0)
			snprintf(err, errlen, "no alarm %d: there are no alarms", id);
		else
			snprintf(err, errlen, "no alarm %d: the alarms listed are "
			         "%d .. %d", id, al->rec[0].id, al->rec[al->n - 1].id);
		return -1;
	}
	return n;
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
