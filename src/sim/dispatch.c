/*
 * dispatch.c - the hub of the star: events go from the log to the modules
 * that react to them only through here, and the modules' effects come
 * back through sim_commit.
 *
 * sim_log appends to the log and to a small queue inside the value; the
 * engine drains the queue after each firing of the stepper and before
 * each command returns.  The reactions run in a fixed order per event and
 * the events in the order they were logged, so the outcome does not hang
 * on which module logged first or on whether a module was in the middle
 * of a loop over its own table when its event came.
 */
#include "sim/engine_impl.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* A module that reacts to a logged event (its count in ev_seen already
 * holds it).  A reaction may change its own state and log further events,
 * which join the queue behind the one being handled. */
typedef struct reactor {
	const char *name;
	void (*react)(as_sim *s, as_event_kind k);
} reactor;

/* In the order they hear each event.  The assessment scores from the
 * state and the log after a run, not from here. */
static const reactor reactors[] = {
	{ "faults", faults_on_event },   /* ON triggers, condition atoms */
};

#define N_REACTORS ((int)(sizeof reactors / sizeof reactors[0]))

void
sim_dispatch(as_sim *s)
{
	sim_pending *q = &s->pend;

	/* q->n can grow while this runs: a reaction's events come after */
	for (int i = 0; i < q->n; i++)
		for (int r = 0; r < N_REACTORS; r++)
			reactors[r].react(s, q->kind[i]);
	/* emptied to zeros, so two sessions that reached the same state hold
	 * the same bytes (images compare and checksum them) */
	memset(q->kind, 0, (size_t)q->n * sizeof q->kind[0]);
	q->n = 0;
}

int
sim_drain(as_sim *s, char *err, size_t errlen)
{
	int lost;

	sim_dispatch(s);
	lost = s->pend.lost;
	if (lost == 0)
		return 0;
	s->pend.lost = 0;
	snprintf(err, errlen, "event cascade at t = %.3f s: %d event%s logged "
	         "but not handed to the faults (at most %d wait at one "
	         "instant); the log has them, triggers on them did not arm",
	         s->t, lost, lost == 1 ? "" : "s", SIM_PENDING_MAX);
	return -1;
}

void
fx_init(sim_fx *fx)
{
	fx->n = 0;
	fx->lost = 0;
	fx->refresh = 0;
}

void
fx_note(sim_fx *fx, as_event_kind k, const char *fmt, ...)
{
	sim_note *n;
	va_list ap;

	if (fx->n == SIM_FX_NOTES) {
		fx->lost++;
		return;
	}
	n = &fx->note[fx->n++];
	n->kind = k;
	va_start(ap, fmt);
	vsnprintf(n->text, sizeof n->text, fmt, ap);
	va_end(ap);
}

void
sim_commit(as_sim *s, sim_fx *fx)
{
	for (int i = 0; i < fx->n; i++)
		sim_log(s, fx->note[i].kind, "%s", fx->note[i].text);
	/* a module that had more to say than its notes hold is reported as
	 * an overflowing queue is: loudly, at the next drain */
	s->pend.lost += fx->lost;
	if (fx->refresh)
		sim_refresh(s);
	fx_init(fx);
}
