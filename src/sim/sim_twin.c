/*
 * sim_twin.c - two simulations that are one value.
 *
 * The simulation is a deterministic function of its value: the members
 * of struct as_sim before its attachments, its event log and its model.
 * Two simulations equal in all of them and given the same request end in
 * the same bits, so a plant whose engines stand in step (generator sets
 * of one scenario pressed together on the same receivers) runs one and
 * copies it to the others; the result is what running each would give,
 * only cheaper.  The members are compared as image_check.c lists them, in
 * the struct's order, so padding between them is never read and a member
 * added to the struct (which that list's test makes it name) is compared
 * too.
 */
#include "sim/sim_twin.h"

#include <stdlib.h>
#include <string.h>

#include "sim/engine_impl.h"
#include "sim/image_check.h"

/* Members that are not the value or that differ without acting. */
static int
not_compared(size_t off)
{
	return off == offsetof(as_sim, model) ||
	       off == offsetof(as_sim, cap_events) ||
	       off == offsetof(as_sim, events) ||
	       off == offsetof(as_sim, att);
}

static int
attached(const as_sim *s)
{
	for (int k = 0; k < AS_SIM_SINKS; k++)
		if (s->att.sink[k].fn != NULL)
			return 1;
	return s->att.cp.fn != NULL;
}

int
sim_twin_same(const as_sim *a, const as_sim *b)
{
	const unsigned char *x = (const unsigned char *)a;
	const unsigned char *y = (const unsigned char *)b;
	const img_member *mb;
	int n;

	/* the continuous state first: engines out of step differ there */
	if (a->model != b->model || a->n_events != b->n_events ||
	    memcmp(a->y, b->y, sizeof a->y) != 0 || attached(a) || attached(b) ||
	    a->att.interrupt != b->att.interrupt)
		return 0;
	mb = img_sim_members(&n);
	for (int k = 0; k < n; k++)
		if (!not_compared(mb[k].offset) &&
		    memcmp(x + mb[k].offset, y + mb[k].offset, mb[k].size) != 0)
			return 0;
	return a->n_events == 0 ||
	       memcmp(a->events, b->events,
	              (size_t)a->n_events * sizeof a->events[0]) == 0;
}

int
sim_twin_copy(as_sim *dst, const as_sim *src)
{
	as_event *ev = dst->events;
	int cap = dst->cap_events;
	sim_attach att = dst->att;

	if (dst->model != src->model)
		return -1;
	if (src->n_events > cap) {
		ev = realloc(ev, (size_t)src->n_events * sizeof ev[0]);
		if (ev == NULL)
			return -1;
		cap = src->n_events;
	}
	if (src->n_events > 0)
		memcpy(ev, src->events, (size_t)src->n_events * sizeof ev[0]);
	memcpy(dst, src, offsetof(as_sim, att));
	dst->events = ev;
	dst->cap_events = cap;
	dst->att = att;
	return 0;
}
