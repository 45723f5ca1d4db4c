/*
 * state.c - the sequence state as the control room reads it and the
 * engine's standing alarms.  Pure: works on a snapshot.
 *
 * The label is the engine's sequence state, one to one (FIRING when the
 * engine says so); the panel adds no judgment of its own.  In particular
 * it never blocks a start: the start key starts whenever the engine
 * accepts one, and interlocks, when the engine gets them, come back with
 * the engine's reason.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The engine's alarms of the start shown, or of the next one before any. */
static void
state_alarms(const view_snap *sn, tui_state *o)
{
	unsigned a = sn->started ? sn->alarms : sn->next_alarms;
	const char *gas = a & AS_ALARM_GAS ? "GAS ALARM" :
	                  a & AS_ALARM_GAS_WARNING ? "GAS WARNING" : "";
	const char *air = a & AS_ALARM_LOW_AIR ? "LOW AIR" : "";
	char unack[24] = "";
	int n;

	/* the alarms awaiting acknowledgement, cleared ones too (k acks) */
	if (sn->started && sn->unacked > 0)
		snprintf(unack, sizeof unack, "UNACK %d", sn->unacked);
	n = snprintf(o->alarms, sizeof o->alarms, "%s%s%s", gas,
	             gas[0] != '\0' && air[0] != '\0' ? "  " : "", air);
	if (unack[0] != '\0' && n >= 0 && (size_t)n < sizeof o->alarms)
		snprintf(o->alarms + n, sizeof o->alarms - (size_t)n, "%s%s",
		         n > 0 ? "  " : "", unack);
	o->alarm = a != 0 || unack[0] != '\0';
	o->blink = unack[0] != '\0';
}

/* A blow-through's end in the engine's own words ("blow-through done
 * after 6.02 rev, ..."): it is no operator stop. */
static void
state_blow_end(const view_snap *sn, tui_state *o)
{
	int i;

	for (i = sn->nev - 1; i >= 0; i--)
		if (sn->ev[i].kind == AS_EV_BLOW_END) {
			snprintf(o->why, sizeof o->why, "%s", sn->ev[i].text);
			return;
		}
	snprintf(o->why, sizeof o->why, "blow-through ended");
}

void
tui_state_of(const view_snap *sn, tui_state *o)
{
	as_seq_state st = sn->started ? sn->s.state : AS_SEQ_READY;

	memset(o, 0, sizeof *o);
	snprintf(o->label, sizeof o->label, "%s", as_seq_state_name(st));
	state_alarms(sn, o);
	switch (st) {
	case AS_SEQ_RUNNING:
		if (sn->m.ended)
			snprintf(o->why, sizeof o->why, "%s", sn->m.reason);
		break;
	case AS_SEQ_FAILED:
		o->alarm = 1;
		snprintf(o->why, sizeof o->why, "%s", sn->m.reason);
		break;
	case AS_SEQ_STOPPED:
		if (sn->blow)
			state_blow_end(sn, o);
		else
			snprintf(o->why, sizeof o->why, "operator stop");
		break;
	default:
		if (sn->blow && sn->started)   /* cranking on air, no gas */
			snprintf(o->why, sizeof o->why, "blow-through");
		break;
	}
}
