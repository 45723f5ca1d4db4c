/*
 * state.c - the sequence state as the control room reads it, the engine's
 * standing alarms, and the panel's reasons to block the next start.  Pure:
 * works on a snapshot.
 *
 * The engine's states map one to one while a start is under way.  The
 * engine has no start interlocks; the panel refuses its start key (`:start'
 * still starts) when none is under way and, in this order:
 *  - a fault is active;
 *  - the engine's low-air alarm stands for a fresh start (the bottle the
 *    next start gets is below the least pressure that breaks the shaft
 *    away);
 *  - the engine's gas alarm or warning still stands in the manifold of the
 *    start that ended;
 *  - that start failed with gas admitted: the gas-engine rule that the
 *    manifold is purged before another try (the panel's own judgment until
 *    the engine has a re-purge rule).
 */
#include "tui/tui.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The engine's alarms of the start shown, or of the next one before any. */
static void
state_alarms(const tui_snap *sn, tui_state *o)
{
	unsigned a = sn->started ? sn->alarms : sn->next_alarms;
	const char *gas = a & AS_ALARM_GAS ? "GAS ALARM" :
	                  a & AS_ALARM_GAS_WARNING ? "GAS WARNING" : "";
	const char *air = a & AS_ALARM_LOW_AIR ? "LOW AIR" : "";

	snprintf(o->alarms, sizeof o->alarms, "%s%s%s", gas,
	         gas[0] != '\0' && air[0] != '\0' ? "  " : "", air);
	o->alarm = a != 0;
}

static void
state_block(const tui_snap *sn, const tui_marks *mk, int faults,
            tui_state *o)
{
	if (faults > 0)
		snprintf(o->block, sizeof o->block, "active fault (%d)", faults);
	else if (sn->next_alarms & AS_ALARM_LOW_AIR)
		snprintf(o->block, sizeof o->block,
		         "low air: bottle %.1f bar, break-away needs %.1f bar",
		         mk->bottle_bar, sn->low_air_bar);
	else if (sn->started && (sn->alarms & (AS_ALARM_GAS |
	         AS_ALARM_GAS_WARNING)))
		snprintf(o->block, sizeof o->block, "gas %s: %.0f %%LEL in the "
		         "manifold, purge first", sn->alarms & AS_ALARM_GAS ?
		         "alarm" : "warning", sn->s.gas_lel * 100.0);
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
	state_alarms(sn, o);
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
