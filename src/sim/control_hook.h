/*
 * control_hook.h - the speed controllers of Chapter 6 inside the engine:
 * a sampled speed sensor, its filter, the controller of control.mode and
 * the control allocation, feeding the delayed, rate-limited set point of
 * the pressure-control valve.
 *
 * The controller runs at control.sample_time, independent of the
 * integrator: each sample is a time event the stepper lands on exactly
 * (ctl_next_time / ctl_fire), so the numbers do not depend on the step
 * sizes.  Its state is plain data inside as_sim (no pointers), so a copied
 * simulation continues bit for bit.
 */
#ifndef AS_SIM_CONTROL_HOOK_H
#define AS_SIM_CONTROL_HOOK_H

#include <stddef.h>
#include <stdint.h>

#include "model/actuator.h"
#include "control/pid.h"
#include "control/notch.h"
#include "control/kalman.h"
#include "sim/rng.h"

typedef struct ctl_state {
	actuator pcv;        /* set point of the pressure-control valve, Pa */
	int active;          /* sampling */
	long k;              /* index of the next sample, t0 + k T */
	double t0;           /* s, first sample (the start button) */
	double t_next;       /* s, next sample */
	rng_state rng;       /* sensor noise: the library's one generator */
	notch nf;
	kalman kf;
	pid pid;
	int reached;         /* speed reference reached once (dual) */
	double w_meas;       /* rad/s, last sensor reading */
	double w_filt;       /* rad/s, last filtered speed */
	double tau_cmd;      /* N m, last desired starter torque */
	double sp_cmd;       /* Pa gauge, last set point command */
	double p_avail;      /* Pa gauge the valve could pass at that sample */
} ctl_state;

struct as_sim;

/* State at rest, before a start (from the engine's rest state). */
void ctl_reset(struct as_sim *s);
/* Start button: set up sensor, filter and controller for control.mode.
 * Returns 0, or -1 with a message when the settings cannot work. */
int ctl_start(struct as_sim *s, char *err, size_t errlen);
/* The set point (Pa gauge) the pressure-control valve holds at time t:
 * +INFINITY without the valve (onoff), control.setpoint for fixed. */
double ctl_setpoint(const struct as_sim *s, double t);
/* Next controller time event after t (a sample, or a kink of the set
 * point's motion); INFINITY when none. */
double ctl_next_time(const struct as_sim *s, double t);
/* At a landed time event t: bring set point commands into effect and take
 * the sample that is due. */
void ctl_fire(struct as_sim *s, double t);
/* Whether a controller may still raise the set point: a shaft held by
 * stiction with the release valve open is not yet given up. */
int ctl_may_rise(const struct as_sim *s, double t);

#endif
