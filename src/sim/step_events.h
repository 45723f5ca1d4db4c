/*
 * step_events.h - the events the stepper lands on, as two const tables
 * (step_events.c), in the manner of CVODE's root functions: the stepper's
 * loops run over the tables and know no event by name.
 *
 * A root event is a function of the state that rises through zero at the
 * event while it is active; the stepper locates the earliest crossing in a
 * step and fires that one (a tie goes to the one earlier in the table).  A
 * time event is known in advance: its due time (INFINITY: none) shortens
 * the step to land on it, and on every landing each time event's fire
 * looks whether it is due and acts if so.
 */
#ifndef AS_SIM_STEP_EVENTS_H
#define AS_SIM_STEP_EVENTS_H

#include "sim/engine_impl.h"

/* What one as_sim_run call runs for. */
typedef struct goal {
	as_run_kind kind;
	double t_stop;       /* AS_RUN_TIME: the first step's end from here */
	double t_land;       /* AS_RUN_TIME: the time landed on, >= t_stop */
	double phi_stop;     /* AS_RUN_REVS */
	as_event_kind until; /* AS_RUN_EVENT */
	unsigned long long until_seen; /* its count at the call's start */
	int was_ended;
	int revs_hit;
} goal;

/* The root events, in table order (the order breaks ties). */
enum root_id {
	R_CRANK, R_PURGE, R_FO, R_DIS, R_SUCC, R_STALL, R_REST, R_BRK, R_REVS,
	R_COMP, R_SWITCH, R_FAULT, R_BLOW, R_LOWAIR, R_COUNT
};

typedef struct root_event {
	const char *name;
	int (*active)(const as_sim *s, const goal *g);
	/* at time t and state y in a step that starts at s->t, s->y */
	double (*value)(const as_sim *s, const goal *g, double t,
	                const double *y);
	/* with the state at the root; the stepper refreshes the derivative
	 * after */
	void (*fire)(as_sim *s, goal *g);
	/* NULL, or told of every root the stepper lands on (this one's or
	 * another's), at its time and state on the step's interpolant, while
	 * the state is still the step's start */
	void (*at_root)(as_sim *s, double t, const double *y);
	/* NULL, or for an event at a crank angle known in advance (value is
	 * y[Y_PHI] minus it): that angle, in rad.  The stepper reaches such
	 * an event with a step in the crank angle that ends on it, instead of
	 * locating a crossing and taking the step again. */
	double (*angle)(const as_sim *s, const goal *g);
} root_event;

enum time_id {
	T_VALVE, T_CONTROL, T_PURGE, T_RACK, T_FUEL_TIMEOUT, T_IGNITION,
	T_TIME_LIMIT, T_GOAL, T_FAULTS, T_CHANGEOVER, T_COUNT
};

typedef struct time_event {
	const char *name;
	/* the next time it is due, > s->t; INFINITY when not */
	double (*due)(const as_sim *s, const goal *g);
	/* NULL (another part acts on it), or called on every landing: acts
	 * when the event is due at s->t */
	void (*fire)(as_sim *s, goal *g);
} time_event;

extern const root_event step_root_events[R_COUNT];
extern const time_event step_time_events[T_COUNT];

#endif
