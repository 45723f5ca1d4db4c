/*
 * plant_engine.c - an operator's acts on one engine of a running plant
 * (plant_engine.h): the engine's own calls on the plant's as_sim, so the
 * plant's clock carries what they do.
 */
#include "airstart/plant_engine.h"

#include <stdio.h>

#include "sim/plant_impl.h"

static int
engine_ok(const as_plant *p, int i, char *err, size_t errlen)
{
	if (i >= 0 && i < p->d->ne)
		return 0;
	snprintf(err, errlen, "no engine %d in plant %s", i + 1, p->d->name);
	return -1;
}

int
as_plant_alarm_ack(as_plant *p, int i, int id, char *err, size_t errlen)
{
	if (engine_ok(p, i, err, errlen) != 0)
		return -1;
	return as_sim_alarm_ack(p->sim[i], id, err, errlen);
}

int
as_plant_stop(as_plant *p, int i, char *err, size_t errlen)
{
	if (engine_ok(p, i, err, errlen) != 0)
		return -1;
	return as_sim_stop(p->sim[i], err, errlen);
}
