/*
 * sensitivity.h - which parameter matters: one-at-a-time changes of each
 * parameter by a fraction up and down, and the change of one measure of
 * the start (any metric of a start, or the starts the receivers hold),
 * sorted by the larger swing, as an engineer's tornado table.
 */
#ifndef AIRSTART_SENSITIVITY_H
#define AIRSTART_SENSITIVITY_H

#include <stddef.h>

#include "airstart/scenario.h"

#define AS_SENS_MAX 32

/* A parameter of the table, or one of the two catalogue scales: the
 * starter's torque and its air flow, the largest uncertainty of the model
 * (thesis 5.2), varied by scaling the catalogue's table. */
#define AS_SENS_TORQUE "starter.torque_scale"
#define AS_SENS_FLOW "starter.flow_scale"

typedef struct as_sens_row {
	char param[48];
	char base[48];       /* its value as 'show' prints it, with unit */
	char low[48], high[48];  /* the values tried, with unit */
	double m_low, m_high;    /* the measure there; NAN: not reached */
	double swing;        /* max |m - base measure| of the two; NAN */
	char note[96];       /* why a side was not tried (out of range,
	                        zero), or "" */
} as_sens_row;

typedef struct as_sensitivity {
	char metric[48];
	char unit[16];
	double by;           /* the fraction, 0.1 for 10 % */
	double m_base;       /* the measure at the scenario as it is */
	int n;
	as_sens_row row[AS_SENS_MAX];   /* largest swing first */
	int sims;            /* simulated starts */
} as_sensitivity;

/* The parameters varied when none are named. */
extern const char *const as_sens_default_params[];

/* Vary each of params[0..n) (n 0: the defaults) by +-by (0 < by < 1) in
 * copies of sc, with sc's prepared faults, and measure metric: a metric
 * name of as_metric_get ("air_used_kg", "t_fuel_on_s", "overshoot_rpm")
 * from one start at the scenario's bottle, or "starts" (the starts the
 * receivers hold from full, as_starts_remaining).  0, or -1 with a
 * message (an unknown metric or parameter, a word metric, a base start
 * that does not reach the measure). */
int as_sensitivity_run(const as_scenario *sc, const char *metric,
                       const char *const *params, int n, double by,
                       as_sensitivity *out, char *err, size_t errlen);

#endif
