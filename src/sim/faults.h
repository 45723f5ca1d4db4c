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
#include "model/params.h"

typedef struct fault_slot {
	int id;
	as_fault f;
	as_fault_state state;
	double t_due, t_applied, t_clear;
	int fired;               /* applications in this start */
	int recv;                /* a leak: the receiver that leaks (1, 2),
	                            the one in use when it was applied; it
	                            stays on that receiver (rhs.c) */

	/* a condition trigger (fault_when.c) */
	int cond_prev;           /* the condition as last seen */
	int refire;              /* 'every', active: a new edge to apply */
	/* A continuous atom whose crossing the stepper landed on holds its
	 * new truth at that instant (pin, pin_val: bit i for atom i), though
	 * the state the redone step reaches may lie a rounding short of the
	 * threshold; from the next instant on the state decides.  flip and
	 * flip_val are the crossings found in the step, applied on landing. */
	unsigned pin, pin_val, flip, flip_val;
	double t_pin;
} fault_slot;

typedef struct faults_state {
	int n, next_id;
	fault_slot slot[AS_MAX_FAULTS];
	int dirty;               /* changed since the stepper last looked */
	int hold;                /* conditions not looked at yet: the
	                            simulation is still being built */

	/* the scenario's values the faults scale or replace */
	unsigned base_misfire;
	double base_scale[5];    /* f_scale, static, coulomb, viscous, stribeck */
	double base_ignition_delay;
	double base_allocation_q;

	/* effects read on every right-hand side */
	double starter_scale;    /* multiplies the starter torque */
	double leak;             /* kg/s out of the bottle at full pressure */
	double leak_r[2];        /* the same from receiver 1 and 2 (two
	                            receivers: leak is their sum) */
	int valve_stuck;         /* the release valve ignores commands */
	double valve_want;       /* the last opening the sequence commanded */
	double sensor_noise;     /* rad/s SD on top of control.sensor_noise */
	double sensor_bias;      /* rad/s added to every reading */
	int sensor_dropout;      /* readings hold the last one */
	/* s after the gas reached the valves (seq.t_gas) that each
	 * cylinder's own gas comes (fuel-delay; 0: with the others) */
	double fuel_delay[AS_MAX_CYLINDERS];
} faults_state;

struct as_sim;

/* The events a change of the table wants logged, in order, for the engine
 * to log once the table is through (engine_faults.c). */
#define FAULT_REPORT_MAX (2 * AS_MAX_FAULTS)

typedef struct fault_note {
	as_event_kind kind;      /* AS_EV_FAULT or AS_EV_FAULT_CLEARED */
	char text[128];
} fault_note;

typedef struct fault_report {
	int n;
	int changed;             /* the effects changed: refresh the derivative */
	fault_note note[FAULT_REPORT_MAX];
} fault_report;

/* Take the base values from s->p; no faults. */
void faults_init(struct as_sim *s);
/* Apply what is due at s->t and remove what has expired, noting each in
 * rep (rep->n counted on).  Returns 1 when anything changed (effects then
 * recomputed and faults.dirty set; the caller refreshes the derivative),
 * else 0. */
int faults_fire(struct as_sim *s, fault_report *rep);
/* Check f and put it in the table under id, scheduled; nothing applied
 * yet.  id, or -1 and why. */
int faults_insert(struct as_sim *s, int id, const as_fault *f, char *err,
                  size_t errlen);
/* Take fault id (-1: all) out, noting each, effects recomputed
 * (rep->changed).  The number removed, or -1 and why. */
int faults_remove(struct as_sim *s, int id, fault_report *rep, char *err,
                  size_t errlen);
/* The next time a fault applies or expires, > s->t; INFINITY if none. */
double faults_next_time(const struct as_sim *s);
/* The engine's dispatch (dispatch.c) hands it every logged event (counted
 * in ev_seen already), after the module that logged it has returned:
 * arms the faults waiting for it and looks at the conditions again. */
void faults_on_event(struct as_sim *s, as_event_kind k);

/* fault_parse.c: the trigger words alone ("at 2 s", "on fuel-on + 1 s for
 * 3 s", "when bottle < 20 bar every"; "" is now) into out's trigger, at,
 * on, when and duration (the rest zero), checked as a fault's trigger
 * is, "after T" counted from now.  0, or -1 with why. */
int fault_parse_trigger(const char *text, double now, as_fault *out,
                        char *err, size_t errlen);

/* fault_when.c: condition triggers.  faults_watch looks at every fault
 * waiting on a condition and arms (or, 'every' and active, marks to apply
 * again) the ones whose condition has just turned true; faults_fire
 * applies them. */
void faults_watch(struct as_sim *s);
/* Does a condition hold at the simulation's state now? */
int faults_when_holds(const struct as_sim *s, const fault_slot *sl);
/* A condition's atoms and event names are valid: 0, or -1 and why. */
int faults_when_check(const as_fault_when *w, char *err, size_t errlen);
/* The continuous atoms as one root function of the integrator: active
 * while some atom could turn a waiting condition; its value (at t, y in
 * the step that starts at s->t, s->y) rises through zero at the first
 * atom to change.  mark records, at any root the stepper lands on (t, y
 * on the step's interpolant, the state still at the step's start), which
 * atoms change there; the next faults_watch, with the state at the root,
 * gives them their new truth for that instant.  fire looks at the
 * conditions. */
int faults_root_active(const struct as_sim *s);
double faults_root_value(const struct as_sim *s, double t, const double *y);
void faults_root_mark(struct as_sim *s, double t, const double *y);
void faults_root_fire(struct as_sim *s);
/* Cylinder i (0-based) gets no gas yet at a charge closing now: a
 * fuel-delay holds its gas back until fuel_delay[i] s after the gas
 * reached the valves (Test 2, Section 7.2.2). */
int faults_fuel_held(const struct as_sim *s, int i);
/* The sequence commands the release valve: obeyed unless it is stuck. */
void faults_valve_command(struct as_sim *s, double target);
/* Bottle leak in kg/s at absolute bottle pressure p_tank (Pa) and
 * temperature t_tank (K): the rate fades out over the last 0.2 bar (more
 * for a leak that would empty a small bottle's last air faster than a
 * step: faults.c) so the bottle never drops below atmosphere. */
double faults_leak(const struct as_sim *s, double p_tank, double t_tank);
/* The same for a leak of rate kg/s from a receiver of vol m^3. */
double faults_leak_at(const struct as_sim *s, double rate, double p_tank,
                      double t_tank, double vol);

#endif
