/*
 * plant_pms.c - the power management system's blackout sequence on a
 * plant: which standby engine it presses when, what it does when a start
 * fails, and the record of it all (pms.h).
 *
 * The PMS decides at the plant's synchronisation interval (the plant's
 * clock moves in those steps anyway), and lands a staggered press on its
 * time exactly.  Each engine it asks goes through: waiting (its
 * interlocks decide when it may be pressed: at rest, no re-purge owed,
 * air enough), starting (pressed, until its outcome with its valve
 * shut), and on a failure back to waiting for a retry (the blow-through
 * its re-purge interlock asks for comes first) or given up, when the next
 * standby engine not yet asked is asked in its place.  The engines are
 * looked at in the PMS's order of asking, never the file's, so listing
 * the engines in another order gives the same sequence.  The record
 * (every engine's events on the blackout's clock) is plant_pms_log.c's;
 * the sequence's life in its plant, step by step with the plant's clock,
 * plant_pms_seq.c's.
 */
#include "sim/plant_pms_impl.h"
#include "airstart/plant_faults.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define T_EPS 1e-9   /* s */

/* Every standby engine that turns is stopped: what fed the switchboard
 * has tripped (the other engines, propulsion, run on as they are). */
static void
trip_standby(as_plant *p, const as_pms *m)
{
	char err[256];

	for (int k = 0; k < m->nstandby; k++) {
		int i = m->standby[k];
		as_seq_state st = as_sim_state(p->sim[i]);
		if (st == AS_SEQ_CRANKING || st == AS_SEQ_PURGING ||
		    st == AS_SEQ_FUEL_ON || st == AS_SEQ_FIRING ||
		    st == AS_SEQ_RUNNING)
			(void)as_sim_stop(p->sim[i], err, sizeof err);
	}
}

static void
give_up(pms_run *b, int i, const char *why)
{
	char *to = b->out->eng[i].why;
	size_t n = strlen(why);

	b->phase[i] = PH_GAVE_UP;
	/* the engine's words, cut to the record's length */
	if (n >= sizeof b->out->eng[i].why)
		n = sizeof b->out->eng[i].why - 1;
	memcpy(to, why, n);
	to[n] = '\0';
}

/* Ask standby engines not yet asked until as many run or are on their
 * way as are needed. */
static void
ask_more(pms_run *b)
{
	const as_pms *m = b->pms;
	int busy = 0;

	for (int i = 0; i < b->p->d->ne; i++)
		if (b->phase[i] != PH_IDLE && b->phase[i] != PH_GAVE_UP)
			busy++;
	for (int k = 0; k < m->nstandby && busy < m->needed; k++) {
		int i = m->standby[k];
		if (b->phase[i] != PH_IDLE)
			continue;
		b->phase[i] = PH_WAIT;
		b->out->eng[i].asked = 1;
		busy++;
	}
}

/* The press of a waiting engine whose interlocks allow it. */
static void
press(pms_run *b, int i)
{
	as_pms_engine *e = &b->out->eng[i];
	const as_sim *was;
	char err[400];
	double air;

	pms_before_press(b, i, &was, &air);
	pms_say(b, i, "presses %s's start button (attempt %d of %d)",
	        b->p->d->eng[i].name, e->attempts + 1,
	        b->pms->on_failure == AS_PMS_RETRY ? b->pms->attempts : 1);
	if (as_plant_start(b->p, i, err, sizeof err) != 0) {
		pms_after_press(b, i, was, air);
		give_up(b, i, err);
		pms_say(b, i, "%s refused: %s", b->p->d->eng[i].name, err);
		return;
	}
	pms_after_press(b, i, was, air);
	e->attempts++;
	b->phase[i] = PH_STARTING;
	b->last_press = b->p->t;
	b->pressed_any = 1;
}

static void
blow(pms_run *b, int i)
{
	const as_sim *was;
	char err[400];
	double air;

	pms_before_press(b, i, &was, &air);
	pms_say(b, i, "blows %s through before its next attempt (re-purge "
	        "pending)", b->p->d->eng[i].name);
	if (as_plant_blow_through(b->p, i, err, sizeof err) != 0) {
		pms_after_press(b, i, was, air);
		give_up(b, i, err);
		pms_say(b, i, "%s: blow-through refused: %s",
		        b->p->d->eng[i].name, err);
		return;
	}
	pms_after_press(b, i, was, air);
	b->out->eng[i].blow_throughs++;
	b->phase[i] = PH_BLOWING;
}

/* A waiting engine: pressed, blown through, left to come to rest, or
 * given up on when an interlock refuses it for good.  Returns the plant
 * time its staggered press is due (INFINITY: not waiting for one). */
static double
wait_step(pms_run *b, int i)
{
	const as_sim *s = b->p->sim[i];
	int il = as_sim_refusing_interlock(s);
	char why[300];
	double due;

	if (il == AS_IL_TURNING)
		return INFINITY;          /* coasting to rest */
	if (il == AS_IL_REPURGE) {
		blow(b, i);
		return INFINITY;
	}
	if (il >= 0) {
		as_sim_can_start(s, why, sizeof why);
		give_up(b, i, why);
		pms_say(b, i, "%s cannot be started: %s", b->p->d->eng[i].name,
		        why);
		return INFINITY;
	}
	due = b->pms->mode == AS_PMS_STAGGERED && b->pressed_any ?
	      b->last_press + b->pms->delay : b->p->t;
	if (due > b->p->t + T_EPS)
		return due;
	press(b, i);
	return INFINITY;
}

/* Is a standby engine left that the PMS has not asked? */
static int
idle_left(const pms_run *b)
{
	for (int k = 0; k < b->pms->nstandby; k++)
		if (b->phase[b->pms->standby[k]] == PH_IDLE)
			return 1;
	return 0;
}

/* A start under way: its outcome, once its valve has shut. */
static void
starting_step(pms_run *b, int i)
{
	const as_sim *s = b->p->sim[i];
	const as_metrics *m = as_sim_metrics(s);
	as_pms_engine *e = &b->out->eng[i];
	const char *name = b->p->d->eng[i].name;
	int tries = b->pms->on_failure == AS_PMS_RETRY ? b->pms->attempts : 1;

	/* an engine whose clock ran past the plant's is judged when the
	 * plant's has caught up: what it did after the PMS's time is not
	 * known to the PMS then */
	if (!m->ended || !as_sim_air_final(s) ||
	    !plant_engine_on_clock(b->p, i))
		return;
	if (m->success) {
		b->phase[i] = PH_RAN;
		e->ran = 1;
		e->t_run = b->p->t0[i] + m->t_end_s - b->tb;
		return;
	}
	if (e->attempts < tries) {
		b->phase[i] = PH_WAIT;
		pms_say(b, i, "%s failed to start; attempt %d follows at rest",
		        name, e->attempts + 1);
		return;
	}
	give_up(b, i, m->reason);
	/* the reason is the engine's own failure event, just before */
	pms_say(b, i, "%s gave no start in %d attempt%s; %s", name,
	        e->attempts, e->attempts == 1 ? "" : "s",
	        idle_left(b) ? "hands over to the next standby engine" :
	        "no standby engine is left to hand over to");
}

/* A blow-through under way: back to waiting once it has ended. */
static void
blowing_step(pms_run *b, int i)
{
	const as_sim *s = b->p->sim[i];

	if (as_sim_state(s) != AS_SEQ_STOPPED || !plant_engine_on_clock(b->p, i))
		return;
	if (as_sim_repurge_pending(s)) {
		give_up(b, i, "the blow-through did not clear the re-purge");
		pms_say(b, i, "%s: the blow-through did not clear the re-purge",
		        b->p->d->eng[i].name);
		return;
	}
	b->phase[i] = PH_WAIT;
}

/* An engine the operator pressed: its outcome once its valve has shut
 * (the PMS neither retries nor hands over for the operator). */
static void
operator_step(pms_run *b, int i)
{
	const as_sim *s = b->p->sim[i];
	const as_metrics *m = as_sim_metrics(s);
	as_pms_engine *e = &b->out->eng[i];

	if (!m->ended || !as_sim_air_final(s) ||
	    !plant_engine_on_clock(b->p, i))
		return;
	if (m->success) {
		b->phase[i] = PH_RAN;
		e->ran = 1;
		e->t_run = b->p->t0[i] + m->t_end_s - b->tb;
	} else {
		give_up(b, i, m->reason);
	}
}

/* One round of decisions, in the PMS's order (the operator's engines
 * are only followed).  Sets b->next, the plant time of the next
 * staggered press due (INFINITY: none), and returns whether any engine
 * asked is still on its way. */
int
pms_decide(pms_run *b)
{
	const as_pms *m = b->pms;
	double next = INFINITY;
	int active = 0;

	for (int pass = 0; pass < 2; pass++) {
		for (int k = 0; k < m->nstandby; k++) {
			int i = m->standby[k];
			if (b->opr[i])
				continue;
			if (b->phase[i] == PH_STARTING)
				starting_step(b, i);
			else if (b->phase[i] == PH_BLOWING)
				blowing_step(b, i);
		}
		/* a hand-over asks the next engine in the same round */
		if (b->blackout)
			ask_more(b);
		next = INFINITY;
		for (int k = 0; k < m->nstandby; k++) {
			int i = m->standby[k];
			if (b->phase[i] == PH_WAIT && !b->opr[i])
				next = fmin(next, wait_step(b, i));
		}
	}
	for (int i = 0; i < b->p->d->ne; i++) {
		int ph;
		if (b->opr[i] && b->phase[i] == PH_STARTING)
			operator_step(b, i);
		ph = b->phase[i];
		if (ph == PH_WAIT || ph == PH_STARTING || ph == PH_BLOWING)
			active = 1;
	}
	b->next = next;
	return active;
}


/* The outcome's figures once the sequence has ended. */
void
pms_sum_up(pms_run *b)
{
	as_pms_outcome *o = b->out;
	as_plant *p = b->p;

	o->t_end = p->t - b->tb;
	o->receiver_min_bar = INFINITY;
	for (int r = 0; r < p->d->nr; r++) {
		double pg;
		as_plant_receiver_state(p, r, &pg, NULL, NULL);
		o->receiver_bar[r] = pg / 1e5;
		o->receiver_min_bar = fmin(o->receiver_min_bar, pg / 1e5);
	}
	if (p->d->nr == 0)
		o->receiver_min_bar = NAN;
	for (int i = 0; i < p->d->ne; i++) {
		as_pms_engine *e = &o->eng[i];
		pms_harvest(b, i);
		if (b->own[i])
			e->air_used_kg += as_sim_metrics(p->sim[i])->air_used_kg;
		o->air_used_kg += e->air_used_kg;
		if (!e->asked)
			continue;
		if (!e->ran) {
			o->failed++;
			continue;
		}
		o->running++;
		if (isnan(o->t_first) || e->t_run < o->t_first)
			o->t_first = e->t_run;
		if (isnan(o->t_last) || e->t_run > o->t_last)
			o->t_last = e->t_run;
	}
	o->recovered = o->running >= o->needed;
	pms_harvest_faults(b);
	pms_merge_events(b);
	b->nfinal = o->nev;
	b->ended = 1;
}

/* The blackout's first words, and the switchboard tripped. */
void
pms_open(pms_run *b)
{
	const as_pms *pms = b->pms;

	pms_say(b, -1, "blackout: %d of %d standby engine%s needed, %s%s, "
	        "on failure %s", pms->needed, pms->nstandby,
	        pms->nstandby == 1 ? "" : "s", as_pms_mode_name(pms->mode),
	        pms->mode == AS_PMS_STAGGERED ? " by the delay" : "",
	        as_pms_on_failure_name(pms->on_failure));
	trip_standby(b->p, pms);
}
