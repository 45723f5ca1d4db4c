/*
 * sim_twin.h - two simulations that are one value: the test, and the copy
 * that makes one the other (a plant steps engines in step once:
 * plant.c).
 */
#ifndef AS_SIM_SIM_TWIN_H
#define AS_SIM_SIM_TWIN_H

#include "airstart/sim.h"

/* 1 when a and b are the same value, so that the same request makes the
 * same bits of both: every member of the state equal byte for byte (the
 * model the same object, the logs the same events) and nothing attached
 * to either (a trace or a checkpoint would see only the one that runs).
 * What differs and does not act (the log's capacity) is not looked at. */
int sim_twin_same(const as_sim *a, const as_sim *b);
/* dst made the value src is, keeping its own log buffer (grown when it
 * must) and attachments; the two must share a model.  0, or -1 (out of
 * memory, or models not shared) with dst unchanged. */
int sim_twin_copy(as_sim *dst, const as_sim *src);

#endif
