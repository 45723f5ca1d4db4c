/*
 * plant_engine.h - what an operator does to one engine of a running
 * plant, as the single engine's commands do to its start: acknowledge
 * its alarms, stop it.  The engine is the plant's (its as_sim advances on
 * the plant's clock); these act on it in place.  Every function that can
 * fail returns -1 with one message in err and changes nothing.
 */
#ifndef AIRSTART_PLANT_ENGINE_H
#define AIRSTART_PLANT_ENGINE_H

#include <stddef.h>
#include "airstart/plant.h"

/* Acknowledge engine i's alarm id (-1: every one), as as_sim_alarm_ack:
 * the number acknowledged (0: none to), or -1 with why. */
int as_plant_alarm_ack(as_plant *p, int i, int id, char *err, size_t errlen);
/* Engine i's operator stop (as_sim_stop: valve closed, gas off, the
 * engine coasts on the plant's clock).  0, or -1 with why. */
int as_plant_stop(as_plant *p, int i, char *err, size_t errlen);

#endif
