/*
 * faults.h - the fault table inside struct as_sim and the hooks through
 * which the stepper, the event log and the right-hand side see it.
 *
 * The effects of the active faults are recomputed from scratch from the
 * scenario's own values (kept in base_*) whenever the table changes, so
 * clearing a fault restores exactly the value it replaced.
 */
#ifndef AS_SIM_FAULTS_H
#define AS_SIM_FAULTS_H

#include "airstart/sim.h"

typedef struct fault_slot {
	int id;
	as_fault f;
	as_fault_state state;
	double t_due, t_applied, t_clear;
} fault_slot;

typedef struct faults_state {
	int n, next_id;
	fault_slot slot[AS_MAX_FAULTS];
	int dirty;               /* changed since the stepper last looked */

	/* the scenario's values the faults scale or replace */
	unsigned base_misfire;
	double base_scale[5];    /* f_scale, static, coulomb, viscous, stribeck */
	double base_ignition_delay;
	double base_allocation_q;

	/* effects read on every right-hand side */
	double starter_scale;    /* multiplies the starter torque */
	double leak;             /* kg/s out of the bottle at full pressure */
	int valve_stuck;         /* the release valve ignores commands */
	double valve_want;       /* the last opening the sequence commanded */
	double sensor_noise;     /* rad/s SD on top of control.sensor_noise */
	double sensor_bias;      /* rad/s added to every reading */
	int sensor_dropout;      /* readings hold the last one */
} faults_state;

struct as_sim;

/* Take the base values from s->p; no faults. */
void faults_init(struct as_sim *s);
/* Apply what is due at s->t and remove what has expired.  Returns 1 when
 * anything changed (effects then recomputed and the derivative refreshed,
 * and faults.dirty set), else 0. */
int faults_fire(struct as_sim *s);
/* The next time a fault applies or expires, > s->t; INFINITY if none. */
double faults_next_time(const struct as_sim *s);
/* Called for every logged event: arms the faults waiting for it. */
void faults_on_event(struct as_sim *s, as_event_kind k);
/* The sequence commands the release valve: obeyed unless it is stuck. */
void faults_valve_command(struct as_sim *s, double target);
/* Bottle leak in kg/s at absolute bottle pressure p_tank: the rate fades
 * out over the last 0.2 bar so the bottle never drops below atmosphere. */
double faults_leak(const struct as_sim *s, double p_tank);

#endif
