/*
 * names.c - the words scripts use for sequence states and events.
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

int
as_event_parse(const char *name)
{
	for (int k = 0; k < AS_EV_COUNT; k++) {
		if (strcmp(name, event_names[k]) == 0)
			return k;
	}
	return -1;
}
