/*
 * plant_pms_log.c - the blackout sequence's record (pms.h): the names of
 * its choices, its defaults, and its events.  Every engine's events live
 * in its own simulation, which the plant makes afresh at every press;
 * they are copied out before each press, with their times moved to the
 * blackout's clock, and merged in time order at the end (ties by the
 * engines' names, so that the file's order of the engines changes
 * nothing).  A start a press makes afresh is kept whole for the
 * session's record when the plant is asked to (as_plant_keep_attempts),
 * with its attempt number.
 */
#include "sim/plant_pms_impl.h"

#include "airstart/plant_faults.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const mode_names[] = { "simultaneous", "staggered" };
static const char *const failure_names[] = { "retry", "next" };

const char *
as_pms_mode_name(as_pms_mode m)
{
	return (unsigned)m < 2 ? mode_names[m] : NULL;
}

const char *
as_pms_on_failure_name(as_pms_on_failure f)
{
	return (unsigned)f < 2 ? failure_names[f] : NULL;
}

void
as_pms_default(const as_plant_desc *d, as_pms *out)
{
	memset(out, 0, sizeof *out);
	out->mode = AS_PMS_SIMULTANEOUS;
	out->delay = 5.0;
	out->on_failure = AS_PMS_RETRY;
	out->attempts = 3;
	out->interval = 60.0;
	/* every generator set, by name: the file's order decides nothing */
	for (int i = 0; i < d->ne; i++) {
		int k;
		if (d->eng[i].role != AS_ROLE_GENSET)
			continue;
		for (k = out->nstandby; k > 0 &&
		     strcmp(d->eng[out->standby[k - 1]].name, d->eng[i].name) > 0;
		     k--)
			out->standby[k] = out->standby[k - 1];
		out->standby[k] = i;
		out->nstandby++;
	}
	out->needed = out->nstandby;
}

const as_pms *
as_plant_desc_pms(const as_plant_desc *d)
{
	return &d->pms;
}

void
as_pms_outcome_free(as_pms_outcome *out)
{
	if (out == NULL)
		return;
	free(out->ev);
	out->ev = NULL;
	out->nev = 0;
}

/* Room for one more event. */
as_pms_event *
pms_ev_new(pms_run *b)
{
	as_pms_outcome *o = b->out;

	if (o->nev == b->ev_cap) {
		int cap = b->ev_cap ? 2 * b->ev_cap : 64;
		as_pms_event *e = realloc(o->ev, sizeof *e * (size_t)cap);
		long *s = realloc(b->ev_seq, sizeof *s * (size_t)cap);
		if (e != NULL)
			o->ev = e;
		if (s != NULL)
			b->ev_seq = s;
		if (e == NULL || s == NULL) {
			b->oom = 1;
			return NULL;
		}
		b->ev_cap = cap;
	}
	b->ev_seq[o->nev] = b->seq++;
	/* every field zeroed: a PMS's own event names no part */
	memset(&o->ev[o->nev], 0, sizeof o->ev[0]);
	return &o->ev[o->nev++];
}

/* The PMS's own event, now, about engine (-1: the plant). */
void
pms_say(pms_run *b, int engine, const char *fmt, ...)
{
	as_pms_event *e = pms_ev_new(b);
	va_list ap;

	if (e == NULL)
		return;
	e->t = b->p->t - b->tb;
	e->engine = -1;
	e->attempt = engine >= 0 ? b->out->eng[engine].attempts : 0;
	e->kind = -1;
	va_start(ap, fmt);
	vsnprintf(e->text, sizeof e->text, fmt, ap);
	va_end(ap);
}

/* Engine i's events not yet copied, on the blackout's clock. */
void
pms_harvest(pms_run *b, int i)
{
	const as_sim *s = b->p->sim[i];
	int n = as_sim_event_count(s);

	for (; b->seen[i] < n; b->seen[i]++) {
		const as_event *ev = as_sim_event_at(s, b->seen[i]);
		as_pms_event *e = pms_ev_new(b);
		if (e == NULL)
			return;
		e->t = b->p->t0[i] + ev->t - b->tb;
		e->engine = i;
		e->attempt = b->out->eng[i].attempts;
		e->kind = (int)ev->kind;
		snprintf(e->text, sizeof e->text, "%s", ev->text);
		e->part[0] = '\0';
	}
}

void
pms_harvest_faults(pms_run *b)
{
	as_plant_fault_event fe;

	for (; b->fseen < as_plant_fault_event_count(b->p); b->fseen++) {
		as_pms_event *e;
		as_plant_fault pf = { 0 };
		if (as_plant_fault_event_at(b->p, b->fseen, &fe) != 0)
			continue;
		if ((e = pms_ev_new(b)) == NULL)
			return;
		memset(e, 0, sizeof *e);
		e->t = fe.t - b->tb;
		e->engine = -1;
		e->kind = fe.kind;
		snprintf(e->text, sizeof e->text, "%s", fe.text);
		pf.part = fe.part;
		pf.index = fe.index;
		snprintf(e->part, sizeof e->part, "%s",
		         as_plant_fault_part_name(b->p, &pf));
	}
}

/* Before the plant makes engine i afresh (a press, a blow-through): its
 * events and air copied out; after: a new simulation starts its count. */
void
pms_before_press(pms_run *b, int i, const as_sim **was, double *air)
{
	plant_attempts *a = b->p->was;

	pms_harvest(b, i);
	*was = b->p->sim[i];
	*air = b->own[i] ? as_sim_metrics(b->p->sim[i])->air_used_kg : 0.0;
	/* a start the press may make afresh: copied now, kept after it if
	 * it was (pms_after_press); a copy fails only out of memory, and
	 * then the record misses it, not the sequence */
	if (a != NULL && as_sim_metrics(*was)->started) {
		as_sim_free(a->pending);
		a->pending = as_sim_dup(*was);
		a->pending_t0 = b->p->t0[i];
	}
}

/* Start s of engine i, attempt n, its button at t0, kept; the oldest
 * dropped when full. */
static void
attempts_keep(plant_attempts *a, as_sim *s, int i, int n, double t0)
{
	if (a->n == PLANT_KEPT) {
		as_sim_free(a->sim[0]);
		memmove(a->sim, a->sim + 1, sizeof a->sim[0] * (PLANT_KEPT - 1));
		memmove(a->engine, a->engine + 1, sizeof a->engine[0] * (PLANT_KEPT - 1));
		memmove(a->attempt, a->attempt + 1, sizeof a->attempt[0] * (PLANT_KEPT - 1));
		memmove(a->t0, a->t0 + 1, sizeof a->t0[0] * (PLANT_KEPT - 1));
		a->n--;
	}
	a->sim[a->n] = s;
	a->engine[a->n] = i;
	a->attempt[a->n] = n;
	a->t0[a->n] = t0;
	a->n++;
}

void
pms_after_press(pms_run *b, int i, const as_sim *was, double air)
{
	plant_attempts *a = b->p->was;
	int made = b->p->sim[i] != was;

	if (made) {
		b->out->eng[i].air_used_kg += air;
		b->seen[i] = 0;
	}
	b->own[i] = 1;
	if (a == NULL)
		return;
	if (made && a->pending != NULL) {
		attempts_keep(a, a->pending, i, a->cur[i], a->pending_t0);
		a->pending = NULL;
	}
	/* a press that started: its attempt is the one the sequence counts
	 * next (its callers count it after this); a blow-through starts
	 * nothing and keeps the number of the start it follows */
	if (as_sim_metrics(b->p->sim[i])->started &&
	    (made || a->pending == NULL))
		a->cur[i] = b->out->eng[i].attempts + 1;
	as_sim_gas_watch(b->p->sim[i], a->gas_watch);
	as_sim_free(a->pending);
	a->pending = NULL;
}

plant_attempts *
plant_attempts_dup(const plant_attempts *a)
{
	plant_attempts *c = calloc(1, sizeof *c);

	if (c != NULL) {
		memcpy(c->cur, a->cur, sizeof c->cur);
		c->gas_watch = a->gas_watch;
	}
	return c;
}

void
plant_attempts_free(plant_attempts *a)
{
	if (a == NULL)
		return;
	for (int k = 0; k < a->n; k++)
		as_sim_free(a->sim[k]);
	as_sim_free(a->pending);
	free(a);
}

int
as_plant_keep_attempts(as_plant *p)
{
	if (p->was == NULL)
		p->was = calloc(1, sizeof *p->was);
	return p->was != NULL ? 0 : -1;
}

const as_sim *
as_plant_attempt_at(const as_plant *p, int k, int *engine, int *attempt,
                    double *t0)
{
	const plant_attempts *a = p->was;

	if (a == NULL || k < 0 || k >= a->n)
		return NULL;
	*engine = a->engine[k];
	*attempt = a->attempt[k];
	*t0 = a->t0[k];
	return a->sim[k];
}

int
as_plant_gas_watch(as_plant *p, double level)
{
	if (as_plant_keep_attempts(p) != 0)
		return -1;
	p->was->gas_watch = level;
	for (int i = 0; i < p->d->ne; i++)
		as_sim_gas_watch(p->sim[i], level);
	return 0;
}

int
as_plant_engine_attempt(const as_plant *p, int i)
{
	if (p->was == NULL || i < 0 || i >= p->d->ne)
		return 0;
	return p->was->cur[i];
}

static int
pms_ev_cmp(const as_pms_event *x, long sx, const as_pms_event *y, long sy,
       const int *rank)
{
	int rx = x->engine < 0 ? -1 : rank[x->engine];
	int ry = y->engine < 0 ? -1 : rank[y->engine];

	if (x->t != y->t)
		return x->t < y->t ? -1 : 1;
	if (rx != ry)
		return rx < ry ? -1 : 1;
	return sx < sy ? -1 : sx > sy;
}

/* The events not yet final in time order, ties by name (the PMS's
 * first), each engine's own in their order: an insertion sort, the list
 * being nearly in order already (an engine's events come in runs).
 * Those before the plant's time (less a microsecond, so that what comes
 * at the very time of the last synchronisation waits for the next) are
 * then final: every engine has run to the plant's time and its events
 * are copied out, and what the PMS says comes at the plant's time or
 * later.  Sorting the tail only is the whole sort: every event of it
 * sorts after every final one. */
void
pms_merge_events(pms_run *b)
{
	as_pms_event *ev = b->out->ev;
	long *sq = b->ev_seq;
	double cut = b->p->t - b->tb - 1e-6;

	for (int j = b->nfinal + 1; j < b->out->nev; j++) {
		as_pms_event e = ev[j];
		long s = sq[j];
		int k = j;
		for (; k > b->nfinal &&
		     pms_ev_cmp(&e, s, &ev[k - 1], sq[k - 1], b->rank) < 0; k--) {
			ev[k] = ev[k - 1];
			sq[k] = sq[k - 1];
		}
		ev[k] = e;
		sq[k] = s;
	}
	while (b->nfinal < b->out->nev && ev[b->nfinal].t < cut)
		b->nfinal++;
}
