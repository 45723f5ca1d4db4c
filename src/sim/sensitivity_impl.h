/*
 * sensitivity_impl.h - what the sensitivity files share: one start's
 * measure (or the starts held) of a scenario, and the check of a
 * metric's name, so the one-at-a-time table and the Sobol indices
 * measure alike.
 */
#ifndef AS_SIM_SENSITIVITY_IMPL_H
#define AS_SIM_SENSITIVITY_IMPL_H

#include <stddef.h>

#include "airstart/scenario.h"

/* The measure of sc into *v (NAN: the start does not reach it), *sims
 * counting the starts simulated.  0, or -1 with why. */
int sens_measure(as_scenario *sc, const char *metric, double *v, int *sims,
                 char *err, size_t errlen);

/* metric is a measure (a number of a start's report, or "starts"): 0
 * with its unit in unit, or -1 with what is allowed. */
int sens_metric_unit(const char *metric, char *unit, size_t ulen,
                     char *err, size_t errlen);

#endif
