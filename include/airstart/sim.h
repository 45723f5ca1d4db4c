/*
 * sim.h - the stepping simulation engine: one start of the engine from
 * rest, advanced by time, by crankshaft revolutions or to an event.
 *
 * An as_sim holds everything a running simulation is (engine, air system,
 * sequence, controller, event log) in one struct: as_sim_dup copies it whole
 * and the copy continues bit for bit.  Nothing here prints or exits; errors
 * come back as a status and a message.
 */
#ifndef AIRSTART_SIM_H
#define AIRSTART_SIM_H

#include <stddef.h>
#include "airstart/scenario.h"
#include "airstart/metrics.h"

typedef struct as_sim as_sim;

typedef enum as_status {
	AS_OK = 0,        /* ran the whole request */
	AS_STOPPED,       /* stopped early at the requested event or outcome */
	AS_ERR_STATE,     /* request does not fit the state (e.g. no start) */
	AS_ERR_ARG,       /* bad argument */
	AS_ERR_NUMERIC    /* integrator failed; state is the last good step */
} as_status;

/* Sequence state, as the control room names it. */
typedef enum as_seq_state {
	AS_SEQ_READY = 0, /* at rest, start button not pressed */
	AS_SEQ_CRANKING,  /* starter on, below the fuel-on speed */
	AS_SEQ_PURGING,   /* above fuel-on speed, purge not complete */
	AS_SEQ_FUEL_ON,   /* gas admitted, no ignition yet */
	AS_SEQ_FIRING,    /* igniting, starter still engaged */
	AS_SEQ_RUNNING,   /* starter disengaged, running on its own */
	AS_SEQ_FAILED,    /* start ended in failure (see reason) */
	AS_SEQ_STOPPED    /* stopped by the operator; coasting or at rest */
} as_seq_state;

typedef enum as_event_kind {
	AS_EV_START = 0,      /* start button pressed */
	AS_EV_VALVE_OPEN,     /* release valve reached fully open */
	AS_EV_VALVE_CLOSED,   /* release valve reached fully closed */
	AS_EV_BREAKAWAY,      /* shaft broke away from rest */
	AS_EV_AT_REST,        /* shaft came to rest */
	AS_EV_FUEL_ON_SPEED,  /* fuel-on speed first reached */
	AS_EV_PURGE_COMPLETE, /* required purge volume pumped */
	AS_EV_FUEL_ON,        /* gas admission started */
	AS_EV_IGNITION,       /* first combustion */
	AS_EV_DISENGAGE,      /* starter disengaged */
	AS_EV_SUCCESS,        /* start succeeded */
	AS_EV_FAILURE,        /* start failed */
	AS_EV_STOP,           /* operator stop/abort */
	AS_EV_COUNT
} as_event_kind;

typedef struct as_event {
	double t;            /* s since the start button */
	as_event_kind kind;
	char text[120];      /* human-readable detail with units */
} as_event;

/* What the gauges and a trace show at one instant. SI units. */
typedef struct as_sample {
	double t;            /* s */
	double crank_angle;  /* rad, cylinder 1, unwrapped */
	double speed;        /* rad/s */
	double p_tank;       /* Pa gauge */
	double p_pipe;       /* Pa gauge, P2 at the pipe outlet */
	double p_starter;    /* Pa gauge, P3 at the starter */
	double t_tank;       /* K */
	double valve;        /* release valve opening 0..1 */
	double rack;         /* fuel rack, rack units */
	double tq_starter;   /* N m on the crankshaft */
	double tq_piston;    /* N m, gas + reciprocating mass */
	double tq_friction;  /* N m, opposing motion (>= 0 magnitude) */
	double tq_load;      /* N m, water brake */
	double air_flow;     /* kg/s */
	double air_used;     /* kg since start */
	double purge;        /* fraction of the required purge volume */
	double purge_revs;   /* revolutions since start */
	double gas_lel;      /* unburned gas in the manifold, fraction of LEL */
	as_seq_state state;
} as_sample;

typedef enum as_run_kind {
	AS_RUN_OUTCOME = 0,  /* until success or failure (or the time limit) */
	AS_RUN_TIME,         /* amount seconds */
	AS_RUN_REVS,         /* amount crankshaft revolutions */
	AS_RUN_EVENT         /* until the event 'until' happens */
} as_run_kind;

as_sim *as_sim_new(const as_scenario *sc, char *err, size_t errlen);
as_sim *as_sim_dup(const as_sim *s);
void as_sim_free(as_sim *s);

/* Press the start button.  Fails when a start is already under way. */
int as_sim_start(as_sim *s, char *err, size_t errlen);
/* Operator stop: close the release valve, cut the fuel; the shaft coasts. */
int as_sim_stop(as_sim *s, char *err, size_t errlen);

/* Advance.  AS_RUN_OUTCOME and AS_RUN_EVENT stop at that point; time and
 * revolution requests stop early only at the start's outcome.  With a start
 * ended, time still advances (the shaft coasts). */
as_status as_sim_run(as_sim *s, as_run_kind kind, double amount,
                     as_event_kind until, char *err, size_t errlen);

void as_sim_sample(const as_sim *s, as_sample *out);
const as_metrics *as_sim_metrics(const as_sim *s);
as_seq_state as_sim_state(const as_sim *s);

int as_sim_event_count(const as_sim *s);
const as_event *as_sim_event_at(const as_sim *s, int i);

/* Sample callback every dt seconds of simulated time (interpolated between
 * integrator steps, so tracing never changes the numbers).  fn NULL: off. */
typedef void (*as_trace_fn)(void *ud, const as_sample *smp);
void as_sim_set_trace(as_sim *s, as_trace_fn fn, void *ud, double dt);

const char *as_seq_state_name(as_seq_state st);   /* "PURGING" */
const char *as_event_name(as_event_kind k);       /* "fuel-on" */
/* Parse an event name ("fuel-on", "disengage", ...); -1 when unknown. */
int as_event_parse(const char *name);

/* Misfire: bit i set makes cylinder i+1 burn nothing (its gas goes to the
 * exhaust manifold unburned).  Takes effect at the next combustion. */
int as_sim_set_misfire(as_sim *s, unsigned mask);

/* Integrator work of the last run call, for `make bench'. */
long as_sim_steps(const as_sim *s);

#endif
