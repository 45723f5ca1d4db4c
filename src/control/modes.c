/*
 * modes.c - the one table of the control modes (Chapter 6) and their
 * properties; see modes.h and airstart/params.h.
 *   onoff   the release valve feeds the pipe's pressure straight on
 *   fixed   a spring pressure-control valve at control.setpoint (6.7)
 *   dual    an electric one, switched once at the reference (6.10)
 *   pid     Eq. 6.31, a starter torque through the allocation (6.8)
 *   pid-aw  the same, integrating only off saturation
 *   smc     Eq. 6.35, a torque through the allocation (6.9)
 */
#include "control/modes.h"

#include <stdio.h>
#include <string.h>

const char *const mode_names[AS_MODE_COUNT + 1] = {
	[AS_MODE_ONOFF] = "onoff",
	[AS_MODE_FIXED] = "fixed",
	[AS_MODE_DUAL] = "dual",
	[AS_MODE_PID] = "pid",
	[AS_MODE_PID_AW] = "pid-aw",
	[AS_MODE_SMC] = "smc",
	[AS_MODE_COUNT] = NULL,
};

#define REG AS_MODEF_REGULATED
#define FB AS_MODEF_FEEDBACK
#define TQ AS_MODEF_TORQUE
#define INT AS_MODEF_INTEGRATING

static const unsigned flags[AS_MODE_COUNT] = {
	[AS_MODE_ONOFF] = 0,
	[AS_MODE_FIXED] = REG,
	[AS_MODE_DUAL] = REG | FB,
	[AS_MODE_PID] = REG | FB | TQ | INT,
	[AS_MODE_PID_AW] = REG | FB | TQ | INT,
	[AS_MODE_SMC] = REG | FB | TQ,
};

unsigned
mode_flags(int mode)
{
	return mode >= 0 && mode < AS_MODE_COUNT ? flags[mode] : 0u;
}

int
as_mode_flags(const char *name)
{
	for (int m = 0; m < AS_MODE_COUNT; m++)
		if (name != NULL && strcmp(name, mode_names[m]) == 0)
			return (int)flags[m];
	return -1;
}

int
as_mode_list(unsigned want, char *buf, size_t len)
{
	int n = 0, k = 0, m;
	size_t used = 0;

	for (m = 0; m < AS_MODE_COUNT; m++)
		n += (flags[m] & want) == want;
	if (len > 0)
		buf[0] = '\0';
	for (m = 0; m < AS_MODE_COUNT; m++) {
		if ((flags[m] & want) != want)
			continue;
		k++;
		used += (size_t)snprintf(buf + (used < len ? used : len),
		                         used < len ? len - used : 0, "%s%s",
		                         k == 1 ? "" : k == n ? " and " : ", ",
		                         mode_names[m]);
	}
	return n;
}
