/*
 * estimate.h - the marks the gauges need from the scenario, and the
 * model-based estimates behind the bottle gauge: the least bottle
 * pressure that still starts the engine in the current mode (the engine
 * library's, as_scenario_least_start, the level of its low-air alarm), and
 * how many starts the bottle holds from a given pressure.
 * Runs whole starts on private simulations; never touches the caller's.
 */
#ifndef AS_VIEW_ESTIMATE_H
#define AS_VIEW_ESTIMATE_H

#include "airstart/campaign.h"
#include "airstart/scenario.h"
#include "view/view.h"

/* Marks from the scenario's parameters; the estimates are set unknown. */
void view_marks_from(const as_scenario *sc, view_marks *mk);

/* The engine's count of starts left (starts_left.c; rc its return) into
 * the marks: every view of starts left fills them here.  Unknown on an
 * error or when no pressure starts the engine; starts_required kept
 * from the scenario unless the count names it. */
void view_marks_fill(int rc, const as_starts_left *sl, view_marks *mk);

/* Fill min_start_bar (searched once per change of sc, then kept in it)
 * and starts_left and left_bar counted from a bottle at from_bar (a few
 * simulated starts: some tens of milliseconds), everything else from sc:
 * its mode, bottle and the rest.  Left unknown on any error. */
void view_estimate(as_scenario *sc, double from_bar, view_marks *mk);
/* The same from the whole air plant as b holds it (both receivers). */
void view_estimate_plant(as_scenario *sc, const as_bottle *b, view_marks *mk);
/* The same from the session's simulation s as it stands (NULL: sc's full
 * plant): as_sim_starts_remaining, the count `air' prints. */
void view_estimate_sim(as_scenario *sc, const as_sim *s, view_marks *mk);

#endif
