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
#include "airstart/campaign.h"   /* as_starts_left */
#include "airstart/plant.h"

/* Acknowledge engine i's alarm id (-1: every one), as as_sim_alarm_ack:
 * the number acknowledged (0: none to), or -1 with why. */
int as_plant_alarm_ack(as_plant *p, int i, int id, char *err, size_t errlen);
/* Engine i's operator stop (as_sim_stop: valve closed, gas off, the
 * engine coasts on the plant's clock).  0, or -1 with why. */
int as_plant_stop(as_plant *p, int i, char *err, size_t errlen);

/* Engine i's starts left from the plant's receivers as they stand now,
 * as as_sim_starts_remaining counts one engine's: consecutive whole
 * starts of engine i alone on a copy of the plant, its compressors off
 * (failed on the copy), the engine stopped and come to rest first and
 * after each, counted until one fails or is refused (out->next says
 * which) or AS_MAX_STARTS_LEFT.  left_pa is the lowest receiver it draws
 * on after them, least_pa its low-air level when that is its least
 * starting pressure (NAN otherwise).  A plant of one engine: its
 * engine's own count.  Some tenths of a second; 0, or -1 with why (then
 * out->starts is -1). */
int as_plant_starts_remaining(const as_plant *p, int i, as_starts_left *out,
                              char *err, size_t errlen);

#endif
