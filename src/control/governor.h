/*
 * governor.h - the engine's speed governor: after fuel-on it sets the fuel
 * rack z (Eq. 3.23) to bring the engine to its start idle speed.
 *
 * A discrete PI controller sampled at every charge (each intake-valve
 * closing), which is when the rack position matters; the integral is
 * frozen while the rack is against a stop (conditional integration), so a
 * long run-up at full rack does not overshoot.
 */
#ifndef AS_CONTROL_GOVERNOR_H
#define AS_CONTROL_GOVERNOR_H

#include "model/params.h"

typedef struct governor {
	int active;
	double integral;   /* rack units */
	double t_last;     /* s, previous sample */
	double rack;       /* last output, rack units */
} governor;

void governor_init(governor *g);
/* Switch on at time t (fuel-on); the rack starts from the integral 0. */
void governor_enable(governor *g, double t);
/* New rack position for a sample at time t with the shaft at omega. */
double governor_sample(governor *g, const as_params *p, double t,
                       double omega);

#endif
