/*
 * lamps.c - the lamps of a control room's panel: one for each start
 * interlock that blocks now (low air, turning gear engaged, a pending
 * blow-through, too many failed attempts, a latched shutdown), read from
 * the engine's own decision (as_sim_interlocks), so the panel never says
 * READY where the start button would be refused.  The turning shaft has
 * no lamp: the speed gauge and the state show it.  Pure, no curses.
 */
#include "view/view.h"

#include <stdio.h>
#include <string.h>

static const char *const lamp_words[AS_IL_COUNT] = {
	[AS_IL_LOW_AIR] = "LOW AIR",
	[AS_IL_TURNING] = "",
	[AS_IL_TURNING_GEAR] = "TURNING GEAR",
	[AS_IL_REPURGE] = "BLOW THROUGH",
	[AS_IL_ATTEMPTS] = "ATTEMPTS",
	[AS_IL_SHUTDOWN] = "SHUTDOWN",
};

unsigned
view_lamps_of(const as_sim *s)
{
	as_interlock il[AS_IL_COUNT];
	unsigned lamps = 0;

	if (as_sim_interlocks(s, il, AS_IL_COUNT) == 0)
		return 0;
	for (int i = 0; i < AS_IL_COUNT; i++)
		if (il[i].active && il[i].id != AS_IL_TURNING)
			lamps |= 1u << il[i].id;
	return lamps;
}

void
view_lamps_text(unsigned lamps, char *buf, size_t len)
{
	size_t o = 0;

	if (len == 0)
		return;
	buf[0] = '\0';
	for (int i = 0; i < AS_IL_COUNT && o < len; i++)
		if ((lamps & (1u << i)) && lamp_words[i][0] != '\0')
			o += (size_t)snprintf(buf + o, len - o, "%s%s",
			                      o > 0 ? "  " : "", lamp_words[i]);
}

int
view_lamps_alarm(unsigned lamps)
{
	return (lamps & (1u << AS_IL_SHUTDOWN)) != 0;
}
