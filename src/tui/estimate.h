/*
 * estimate.h - the marks the gauges need from the scenario, and the
 * model-based estimates behind the bottle gauge: the least bottle
 * pressure that still starts the engine in the current mode, and how many
 * starts the bottle holds.
 * Runs whole starts on private simulations; never touches the caller's.
 */
#ifndef AS_TUI_ESTIMATE_H
#define AS_TUI_ESTIMATE_H

#include "airstart/scenario.h"
#include "tui/tui.h"

/* Marks from the scenario's parameters; the estimates are set unknown. */
void tui_marks_from(const as_scenario *sc, tui_marks *mk);

/* Fill min_start_bar and starts_left (about 15 simulated starts: some
 * tens of milliseconds), from sc alone: its mode, bottle and the rest.
 * Left unknown on any error. */
void tui_estimate(const as_scenario *sc, tui_marks *mk);

#endif
