/*
 * snap.c - one frame's snapshot of a simulation: its sample and metrics,
 * alarms, the interlocks' lamps, the events marked on the trends' time
 * axis and the newest events, copied out so that a view draws a frame
 * without holding the engine.  Pure: no curses.
 */
#include "view/view.h"

#include <string.h>

#include "view/trend.h"

void
view_snap_of(const as_sim *s, int started, view_snap *sn)
{
	int i, n = as_sim_event_count(s), first;

	memset(sn, 0, sizeof *sn);
	as_sim_sample(s, &sn->s);
	sn->m = *as_sim_metrics(s);
	sn->started = started;
	sn->blow = as_sim_is_blow_through(s);
	sn->alarms = as_sim_alarms(s);
	sn->lamps = view_lamps_of(s);
	for (i = 0; i < as_sim_alarm_count(s); i++) {
		as_alarm_info a;

		as_sim_alarm_at(s, i, &a);
		sn->unacked += a.state == AS_AL_ACTIVE ||
		               a.state == AS_AL_CLEARED_UNACKED;
	}
	sn->ev_total = n;
	for (i = 0; i < n && sn->nmark < VIEW_MARKS; i++) {
		const as_event *e = as_sim_event_at(s, i);
		char tag = view_trend_event_tag((int)e->kind);

		if (tag != 0) {
			sn->mark_t[sn->nmark] = e->t;
			sn->mark_tag[sn->nmark++] = tag;
		}
	}
	first = n > VIEW_EVENTS ? n - VIEW_EVENTS : 0;
	for (i = first; i < n; i++)
		sn->ev[sn->nev++] = *as_sim_event_at(s, i);
}
