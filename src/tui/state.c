/*
 * state.c - the sequence state as the control room reads it, and the
 * interlocks that block the next start.  Pure: works on a snapshot.
 *
 * The engine's states map one to one while a start is under way.  When
 * none is, the next start is blocked by an active fault, by low air (the
 * bottle the next start gets is below the least pressure that breaks the
 * shaft away) or, after a start that failed with gas admitted, by the
 * gas-engine rule that the manifold must be purged before another try.
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void
state_block(const tui_snap *sn, const tui_marks *mk, int faults,
            tui_state *o)
{
	if (faults > 0)
		snprintf(o->block, sizeof o->block, "active fault (%d)", faults);
	else if (isfinite(mk->breakaway_bar) && mk->bottle_bar < mk->breakaway_bar)
		snprintf(o->block, sizeof o->block,
		         "low air: bottle %.1f bar, break-away needs %.1f bar",
		         mk->bottle_bar, mk->breakaway_bar);
	else if (sn->started && sn->m.ended && !sn->m.success &&
	         isfinite(sn->m.t_fuel_on_s))
		snprintf(o->block, sizeof o->block,
		         "purge needed after a failed start");
	o->blocked = o->block[0] != '\0';
}

void
tui_state_of(const tui_snap *sn, const tui_marks *mk, int faults,
             tui_state *o)
{
	as_seq_state st = sn->started ? sn->s.state : AS_SEQ_READY;

	memset(o, 0, sizeof *o);
	snprintf(o->label, sizeof o->label, "%s", as_seq_state_name(st));
	switch (st) {
	case AS_SEQ_CRANKING:
	case AS_SEQ_PURGING:
	case AS_SEQ_FUEL_ON:
	case AS_SEQ_FIRING:
		return;
	case AS_SEQ_RUNNING:
		if (sn->m.ended)
			snprintf(o->why, sizeof o->why, "%s", sn->m.reason);
		return;
	case AS_SEQ_FAILED:
		o->alarm = 1;
		snprintf(o->why, sizeof o->why, "%s", sn->m.reason);
		break;
	case AS_SEQ_STOPPED:
		snprintf(o->why, sizeof o->why, "operator stop");
		break;
	case AS_SEQ_READY:
	default:
		break;
	}
	state_block(sn, mk, faults, o);
	if (o->blocked && st != AS_SEQ_FAILED) {
		snprintf(o->label, sizeof o->label, "START BLOCKED");
		snprintf(o->why, sizeof o->why, "%s", o->block);
		o->alarm = 1;
	}
}
