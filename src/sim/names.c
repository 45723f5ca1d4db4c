/*
 * names.c - the words scripts use for sequence states and events, and
 * what each event means: `help events', completion and the manual's
 * check read them from here.
 */
#include "airstart/sim.h"

#include <string.h>

static const char *const state_names[] = {
	"READY", "CRANKING", "PURGING", "FUEL ON", "FIRING", "RUNNING",
	"FAILED", "STOPPED",
};

static const char *const event_names[AS_EV_COUNT] = {
	"start", "valve-open", "valve-closed", "breakaway", "at-rest",
	"fuel-on-speed", "purge-complete", "fuel-on", "gas-admitted",
	"ignition", "disengage",
	"success", "failure", "stop", "fault", "fault-cleared",
	"alarm", "alarm-cleared", "alarm-ack", "blow-start", "blow-end",
	"compressor-on", "compressor-off", "switch-over", "shutdown",
	"diesel-on", "changeover",
};

static const char *const event_help[AS_EV_COUNT] = {
	"the start button was pressed",
	"the release valve reached fully open",
	"the release valve reached fully closed",
	"the shaft broke away from rest",
	"the shaft came to rest after the start's end",
	"the fuel-on speed was first reached",
	"the required purge volume was pumped (crank fuel logic)",
	"fuel-on: the ignition is live and the gas train opens",
	"the gas reached the admission valves, fuel.rack_delay after fuel-on",
	"first combustion",
	"the starter disengaged",
	"the start succeeded",
	"the start failed",
	"operator stop",
	"a fault took effect",
	"a fault was cleared, cancelled or expired",
	"the engine raised an alarm (gas warning, gas alarm, low air)",
	"an alarm cleared",
	"an alarm was acknowledged (ack)",
	"a blow-through (purge) began",
	"the blow-through ended, done or not",
	"the compressor started",
	"the compressor stopped",
	"the starter draws on another receiver",
	"a shutdown latched or was reset",
	"diesel at the injectors, fuel.rack_delay after fuel-on (no gas)",
	"dual-fuel: changed over from diesel to gas (engine.changeover_delay)",
};

const char *
as_seq_state_name(as_seq_state st)
{
	if ((int)st < 0 || st > AS_SEQ_STOPPED)
		return "?";
	return state_names[st];
}

const char *
as_event_name(as_event_kind k)
{
	if ((int)k < 0 || k >= AS_EV_COUNT)
		return "?";
	return event_names[k];
}

const char *
as_event_help(as_event_kind k)
{
	if ((int)k < 0 || k >= AS_EV_COUNT)
		return "?";
	return event_help[k];
}

/* Causes are what the instructor did to the plant (a fault acting, or
 * taken out); a control room's panel shows their symptoms only, through
 * its instruments, alarms and the sequence's events. */
int
as_event_is_cause(as_event_kind k)
{
	return k == AS_EV_FAULT || k == AS_EV_FAULT_CLEARED;
}

int
as_event_parse(const char *name)
{
	for (int k = 0; k < AS_EV_COUNT; k++) {
		if (strcmp(name, event_names[k]) == 0)
			return k;
	}
	return -1;
}
