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

#include <signal.h>
#include <stdatomic.h>
#include <stddef.h>
#include "airstart/scenario.h"
#include "airstart/metrics.h"
#include "airstart/physics.h"

typedef struct as_sim as_sim;

/* An interrupt flag a front end sets (from a SIGINT handler: a lock-free
 * atomic is async-signal-safe) and the engine, campaigns and sweep
 * threads read between steps.  An atomic, not a volatile sig_atomic_t,
 * because sweep workers read it from other threads. */
typedef atomic_int as_interrupt_flag;

typedef enum as_status {
	AS_OK = 0,        /* ran the whole request */
	AS_STOPPED,       /* stopped early at the requested event or outcome */
	AS_ERR_STATE,     /* request does not fit the state (e.g. no start) */
	AS_ERR_ARG,       /* bad argument */
	AS_ERR_NUMERIC,   /* integrator failed; state is the last good step */
	AS_INTERRUPTED    /* the interrupt flag was set; state is the last
	                     completed step, and the run can go on */
} as_status;

/* Sequence state, as the control room names it. */
typedef enum as_seq_state {
	AS_SEQ_READY = 0, /* at rest, start button not pressed */
	AS_SEQ_CRANKING,  /* starter on, below the fuel-on speed */
	AS_SEQ_PURGING,   /* above fuel-on speed, purge not complete */
	AS_SEQ_FUEL_ON,   /* fuel-on given (ignition live, gas on its way or
	                     admitted), no combustion yet */
	AS_SEQ_FIRING,    /* a charge has burned, starter still engaged */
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
	AS_EV_FUEL_ON,        /* fuel-on: ignition live, gas train open */
	AS_EV_GAS_ADMITTED,   /* gas at the admission valves (rack delay) */
	AS_EV_IGNITION,       /* first combustion */
	AS_EV_DISENGAGE,      /* starter disengaged */
	AS_EV_SUCCESS,        /* start succeeded */
	AS_EV_FAILURE,        /* start failed */
	AS_EV_STOP,           /* operator stop/abort */
	AS_EV_FAULT,          /* an instructor's fault took effect */
	AS_EV_FAULT_CLEARED,  /* a fault was removed (cleared or expired) */
	AS_EV_ALARM,          /* an alarm was raised (as_sim_alarms) */
	AS_EV_ALARM_CLEARED,  /* an alarm cleared */
	AS_EV_ALARM_ACK,      /* an alarm was acknowledged (as_sim_alarm_ack) */
	AS_EV_BLOW_START,     /* blow-through began (as_sim_blow_through) */
	AS_EV_BLOW_END,       /* blow-through ended (done or timed out) */
	AS_EV_COMPRESSOR_ON,  /* the compressor started (as_sim_compressor) */
	AS_EV_COMPRESSOR_OFF, /* the compressor stopped */
	AS_EV_RECEIVER_SWITCH, /* the starter draws on another receiver */
	AS_EV_SHUTDOWN,       /* a shutdown latched or reset (as_sim_shutdown) */
	AS_EV_DIESEL_ON,      /* diesel at the injectors (engine.fuel diesel,
	                         dual-fuel: the rack delay after fuel-on) */
	AS_EV_CHANGEOVER,     /* dual-fuel: changed over from diesel to gas */
	AS_EV_COUNT
} as_event_kind;

typedef struct as_event {
	double t;            /* s since the start button */
	as_event_kind kind;
	char text[200];      /* human-readable detail with units */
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
	double setpoint;     /* Pa gauge the pressure-control valve holds;
	                        INFINITY without one (onoff) */
} as_sample;

typedef enum as_run_kind {
	AS_RUN_OUTCOME = 0,  /* until success or failure (or the time limit) */
	AS_RUN_TIME,         /* amount seconds */
	AS_RUN_REVS,         /* amount crankshaft revolutions */
	AS_RUN_EVENT,        /* until the event 'until' happens */
	AS_RUN_END           /* the start's end, for an operator (below) */
} as_run_kind;

/*
 * The starting-air bottle between starts.  Consecutive starts, live or in
 * a campaign, draw on one bottle: each begins from rest at the pressure the
 * one before left.  Its temperature goes back to the scenario's
 * tank.temperature in the pause between them (the bottle, cooled by the
 * expansion, warms back to the engine room's temperature; the air mass is
 * what the carried pressure holds at that temperature, as the thesis's
 * campaigns do), unless the temperature is kept.
 */
typedef struct as_bottle {
	double pressure;     /* Pa gauge */
	double temperature;  /* K */
	int starts;          /* starts it has given since it was filled */
	/* The interlock state one start hands to the next rides with the
	 * bottle (as_sim_new_bottle takes it, as_sim_bottle gives it): */
	int failed;          /* consecutive failed starts since the last
	                        success or fill (interlock.max_attempts) */
	int purges;          /* blow-throughs it has given since filled */
	int repurge;         /* a blow-through is pending: 0, or nonzero
	                        (why, the engine's own code) */
	int turning_gear;    /* the turning gear is engaged */
	int shutdown;        /* a shutdown is latched: 0, or nonzero (why,
	                        the engine's own code) */
	/* and the unburned gas a failed start left in the exhaust manifold
	 * (it stays there until blown through): */
	int gas_set;         /* 0: the scenario's exhaust.initial_lel */
	double gas_lel;      /* fraction of the LEL, when gas_set */
	/* the air plant: */
	int own;             /* time has run on it (a compressor may have
	                        charged it): its pressure is its own, not
	                        the scenario's tank.pressure */
	int compressor_running; /* the compressor runs (compressor.mode
	                        decides what it does next) */
	/* two receivers (tank.count 2): pressure and temperature above are
	 * receiver 1's; receiver 2's here, when r2_set (else tank2.pressure
	 * at the same temperature), and the one in use (1, 2, 3: both; 0:
	 * tank.selector) */
	int r2_set;
	int recv_use;        /* (before the doubles: no padding, so two
	                        bottles compare by their bytes) */
	double r2_pressure, r2_temperature;
} as_bottle;

/* Nonzero when sc's control mode supplies the starter through a
 * pressure-control valve with a set point (control.setpoint: every mode
 * but onoff); 0 for the release valve alone. */
int as_scenario_has_setpoint(const as_scenario *sc);

/* A full bottle: the scenario's tank.pressure and tank.temperature. */
void as_bottle_full(const as_scenario *sc, as_bottle *b);

/* A simulation at rest before the start button, with a full bottle. */
as_sim *as_sim_new(const as_scenario *sc, char *err, size_t errlen);
/* The same drawing on bottle b (NULL: a full one).  Fails for a bottle
 * below vacuum or at no temperature. */
as_sim *as_sim_new_bottle(const as_scenario *sc, const as_bottle *b,
                          char *err, size_t errlen);
/* as_sim_new_bottle, sharing like's model (its catalogue and engine
 * tables, built once from the scenario) when sc would build the same one
 * (like may be NULL): the same simulation, made without rebuilding the
 * tables. */
as_sim *as_sim_new_like(const as_scenario *sc, const as_bottle *b,
                        const as_sim *like, char *err, size_t errlen);
/* The bottle as s leaves it for the next start: its pressure now, its
 * temperature now when keep_temperature, else back at the scenario's
 * tank.temperature; the starts it has given, s's own included once its
 * button was pressed. */
void as_sim_bottle(const as_sim *s, int keep_temperature, as_bottle *out);
/* Fill the bottle to tank.pressure at tank.temperature, with no starts
 * given.  Refused (-1, a message) while a start draws air. */
int as_sim_refill(as_sim *s, char *err, size_t errlen);

/* A whole-state copy, the event log included; NULL when out of memory.
 * The copy is the value alone: the front end's attachments (sample sinks,
 * checkpoint, interrupt flag) stay with the original, so running the copy
 * never writes into the original's trace.  Continued alike, the copy and
 * the original give the same numbers to the bit. */
as_sim *as_sim_dup(const as_sim *s);
void as_sim_free(as_sim *s);
/* The bytes a copy of s holds of its own (the state and its event log;
 * the model it shares is not counted), for the benchmarks. */
size_t as_sim_state_bytes(const as_sim *s);

/* An image of the value as bytes (malloc'd, *len set), for a snapshot
 * file; NULL when out of memory.  An image reads back only into the same
 * build of airstart (the format is the struct itself, checked by a
 * fingerprint of its layout), and what it reads back continues bit for
 * bit. */
void *as_sim_image(const as_sim *s, size_t *len);
as_sim *as_sim_from_image(const void *img, size_t len, char *err,
                          size_t errlen);
/* The same, the image's starter catalogue left out when it is base's
 * (the file keeps base beside it); reading it back needs that base (NULL:
 * the image must carry its own).  The simulation's shared model is
 * rebuilt from the image and checked against the checksum saved. */
void *as_sim_image_on(const as_sim *s, const as_scenario *base, size_t *len);
as_sim *as_sim_from_image_on(const void *img, size_t len,
                             const as_scenario *base, char *err,
                             size_t errlen);

/* Checkpoint: fn is called with the whole simulation at the end of the
 * first integrator step at or past every multiple of dt seconds (a step
 * boundary, where a copy continues bit for bit; no step is shortened to
 * meet the mark, so a checkpoint never changes the numbers).  The
 * callback may copy s, not change it.  fn NULL: off.  An attachment, like
 * a sink. */
typedef void (*as_checkpoint_fn)(void *ud, const as_sim *s);
void as_sim_set_checkpoint(as_sim *s, as_checkpoint_fn fn, void *ud,
                           double dt);

/*
 * Start interlocks (interlock.c): what refuses a start, decided here so
 * every front end shows the same decision with the same reason.  In
 * table order (the first active one is the reason a start is refused):
 *  - low-air: the bottle below the least starting pressure plus
 *    interlock.low_air_margin (only when the low-air level is the least
 *    starting pressure, as_sim_low_air_is_least_start);
 *  - turning: the shaft turns (running on its own, or coasting); always
 *    on: a start begins from rest;
 *  - turning-gear: the turning gear is engaged;
 *  - repurge: a blow-through is pending after a failed ignition;
 *  - attempts: interlock.max_attempts consecutive failed starts (a
 *    failure, not an operator stop) on this bottle since the last success
 *    or fill;
 *  - shutdown: a shutdown is latched (the gas trip's protective action,
 *    or the operator's emergency stop, as_sim_shutdown) and has not been
 *    reset at rest (as_sim_shutdown_reset).
 * Each but turning is switched by its interlock.* parameter.
 */
typedef enum as_interlock_id {
	AS_IL_LOW_AIR = 0,
	AS_IL_TURNING,
	AS_IL_TURNING_GEAR,
	AS_IL_REPURGE,
	AS_IL_ATTEMPTS,
	AS_IL_SHUTDOWN,
	AS_IL_COUNT
} as_interlock_id;

typedef struct as_interlock {
	as_interlock_id id;
	const char *name;    /* "low-air" */
	int applies;         /* the engine has what it guards: 0 for the
	                        re-purge of a diesel (engine.fuel), which
	                        has no gas to purge; then never enabled */
	int enabled;         /* its parameter is on */
	int active;          /* enabled and blocking now */
	double value, limit; /* in unit; NAN where it has none */
	const char *unit;    /* "bar", "rpm", "starts", "" */
	char reason[200];    /* active: why, and what to do */
} as_interlock;

/* The engine's fuel and the gas's rules (engine.fuel): nonzero when the
 * engine of sc burns gas at some time (gas, dual-fuel), 0 for a diesel.
 * as_scenario_gas_rule: 0 when a rule about the manifold's gas or the
 * purge (named what, "exercise limit gas") can apply to sc's engine, -1
 * with the reason when it cannot (a diesel). */
int as_scenario_has_gas(const as_scenario *sc);
/* Nonzero when a start of sc's engine purges before its fuel: a gas
 * engine; a diesel and a dual-fuel one start on diesel, with no purge. */
int as_scenario_purges(const as_scenario *sc);
int as_scenario_gas_rule(const as_scenario *sc, const char *what, char *err,
                         size_t errlen);

/* The interlocks of s in table order, at most max of them written to out;
 * returns how many are active. */
int as_sim_interlocks(const as_sim *s, as_interlock *out, int max);
const char *as_interlock_name(as_interlock_id id);

/* Turning gear in (engage nonzero) or out.  Engaging is refused (-1, the
 * reason) while the shaft turns or a start draws air. */
int as_sim_turning_gear(as_sim *s, int engage, char *err, size_t errlen);
int as_sim_turning_gear_engaged(const as_sim *s);
/* The emergency stop: ends a start or blow-through under way (gas off,
 * valve closed, as 'stop') and latches a shutdown that refuses every
 * start until reset.  0, or -1 with a message (one is already latched
 * by the same cause: nothing changes). */
int as_sim_shutdown(as_sim *s, char *err, size_t errlen);
/* Reset a latched shutdown, at rest only: 0, or -1 with why not. */
int as_sim_shutdown_reset(as_sim *s, char *err, size_t errlen);
/* What latched the shutdown ("the gas trip", "the emergency stop"), or
 * NULL when none is. */
const char *as_sim_shutdown_cause(const as_sim *s);
/* A blow-through is pending (the repurge interlock's state). */
int as_sim_repurge_pending(const as_sim *s);

/* Whether an operator's start can follow s: 0, or -1 with the reason (a
 * start under way, or the first active interlock, low-air included). */
int as_sim_can_start(const as_sim *s, char *err, size_t errlen);
/* The active interlock a refusal names first (an as_interlock_id), or -1
 * when none is active. */
int as_sim_refusing_interlock(const as_sim *s);

/*
 * The one predicate on a start, which the start button and every study
 * (campaign, size, sweep, starts remaining) share: can a start be made
 * from s as it stands, and does it succeed?
 *
 * as_sim_try_start asks as_sim_can_start (the interlocks as the button
 * does: the low-air interlock included, at s's low-air level, which is
 * the least starting pressure its scenario knew when s was made: see
 * as_study_prepare in campaign.h); refused, nothing is pressed and
 * out->verdict is AS_START_REFUSED with the button's words in out->why
 * and the interlock in out->interlock (-1: a start was under way).
 * Else it presses the button and runs to the outcome and on until the
 * release valve has closed (AS_RUN_OUTCOME), so the metrics are final:
 * AS_START_SUCCEEDS or AS_START_FAILS, the outcome's reason in out->why.
 * s's interrupt flag set: AS_START_INTERRUPTED (no outcome).
 * Returns 0 (out says which), or -1 with a message in err when the
 * simulation could not be run.  An interlock switched off (its
 * interlock.* parameter) refuses nothing, here as at the button.
 */
typedef enum as_start_verdict {
	AS_START_SUCCEEDS = 0,
	AS_START_FAILS,
	AS_START_REFUSED,
	AS_START_INTERRUPTED
} as_start_verdict;
typedef struct as_start_check {
	as_start_verdict verdict;
	int interlock;       /* AS_START_REFUSED: the as_interlock_id */
	char why[256];       /* the refusal, or the outcome's reason */
} as_start_check;
int as_sim_try_start(as_sim *s, as_start_check *out, char *err,
                     size_t errlen);
/*
 * Blow-through: the starter turns the engine on air, with no fuel-on, for
 * at least purge.revolutions and until the manifold gas is below
 * purge.until_lel (both), checked after every integrator step; then the
 * release valve closes and the shaft coasts (AS_EV_BLOW_END, "done").
 * Not done within sequence.time_limit, it ends the same way but "not
 * done", and a pending re-purge stays.  A done one clears it.  Refused by
 * the turning and turning-gear interlocks, and while a start is under way.
 * as_sim_run runs it (AS_RUN_END: to the end and the shaft at rest).
 */
int as_sim_blow_through(as_sim *s, char *err, size_t errlen);
/* The gas watch an exercise's abort reads where no sample is fed (a
 * plant's engines): level, a fraction of the LEL (not above 0: none).
 * The engine notes the first exhaust stroke of the start that finds its
 * manifold at or above the level while its gas is admitted (from its
 * gas-admitted or changeover event to its success, failure or stop, as
 * as_assess_event reads them), before a gas alarm it raises there acts.
 * A new level forgets what was noted; the same one keeps it.
 * as_sim_gas_watch_hit: 1 with t (s, on its clock) and lel (the
 * fraction then) once noted, else 0. */
void as_sim_gas_watch(as_sim *s, double level);
int as_sim_gas_watch_hit(const as_sim *s, double *t, double *lel);
/* Nonzero while s is a blow-through, not a start. */
int as_sim_is_blow_through(const as_sim *s);
/* Press the start button.  Fails when a start is already under way or an
 * interlock is active (the reason of the first), the low-air interlock
 * aside: that one is asked by as_sim_can_start, which the REPL's start
 * (the dashboard's through it) and every study (as_sim_try_start:
 * campaigns, size, sweeps, starts remaining) ask before they press; only
 * the search for the least starting pressure, which defines its level,
 * starts below it. */
int as_sim_start(as_sim *s, char *err, size_t errlen);
/* Operator stop: close the release valve, cut the gas; the shaft coasts
 * to rest.  During a start that ends it (outcome: failure); after a
 * successful one it stops the engine running on its own (the outcome
 * stays).  Fails when there is nothing to stop. */
int as_sim_stop(as_sim *s, char *err, size_t errlen);

/* Seconds AS_RUN_END runs on when the start has already ended (the
 * engine running on its own, or at rest). */
#define AS_RUN_ON_S 10.0

/* The most simulated time one request covers: a request that waits for
 * something (an outcome, rest, an event, revolutions) that has not come
 * by then ends with AS_ERR_STATE and says so, so that an engine that
 * never comes to rest (no friction) cannot run on for days of CPU. */
#define AS_RUN_MAX_S 3600.0

/* Advance.
 *  - AS_RUN_OUTCOME: to the outcome, then on until the release valve has
 *    closed, so the start's air figures are whole; AS_ERR_STATE when the
 *    start is already there.
 *  - AS_RUN_END: as AS_RUN_OUTCOME and, unless the engine runs on its
 *    own, on until the shaft is at rest (a failed or stopped start leaves
 *    the engine ready for the next).  When the start has already ended
 *    so: on in time, amount seconds (0: AS_RUN_ON_S).
 *  - AS_RUN_TIME, AS_RUN_REVS: amount s or rev; when the outcome comes in
 *    the request, it stops early once the release valve has closed.
 *  - AS_RUN_EVENT: until the next event 'until'; refused (AS_ERR_STATE,
 *    the reason) when it cannot come in this start (already happened and
 *    comes once, the start has ended, not under this fuel logic, ...);
 *    AS_STOPPED with a message in err when the start ended without it;
 *    amount > 0 bounds the wait to that many seconds (AS_OK with a
 *    message in err when it ran out). */
as_status as_sim_run(as_sim *s, as_run_kind kind, double amount,
                     as_event_kind until, char *err, size_t errlen);

void as_sim_sample(const as_sim *s, as_sample *out);
const as_metrics *as_sim_metrics(const as_sim *s);
/* Nonzero once the start's air and bottle figures are final: its outcome
 * has come and the release valve has shut behind it (the metrics stand
 * from then on).  A record of the start taken before then is of a valve
 * still passing air. */
int as_sim_air_final(const as_sim *s);
as_seq_state as_sim_state(const as_sim *s);

/* The event log of the start, unbounded (a few events a second). */
int as_sim_event_count(const as_sim *s);
const as_event *as_sim_event_at(const as_sim *s, int i);
/* 0 when event k can still come in this start, else -1 with the reason
 * ("purge-complete belongs to the crank fuel logic; ..."). */
int as_sim_event_possible(const as_sim *s, as_event_kind k, char *why,
                          size_t len);

/* Sample callback every dt seconds of simulated time (interpolated between
 * integrator steps, so tracing never changes the numbers).  fn NULL: off.
 * A callback that cannot go on (its file is full) sets the interrupt flag
 * (as_sim_set_interrupt): the run stops after the step in progress. */
typedef void (*as_trace_fn)(void *ud, const as_sample *smp);
void as_sim_set_trace(as_sim *s, as_trace_fn fn, void *ud, double dt);

/* Sample sinks: a simulation feeds up to AS_SIM_SINKS callbacks, each in
 * its own slot at its own interval, independently (a trace file and a live
 * display both see every sample of theirs).  as_sim_set_trace is slot
 * AS_SINK_TRACE.  The first sample is at the current time; fn NULL turns
 * the slot off; dt <= 0 means 10 ms.  Like the trace, a sink is an
 * attachment of the front end: whoever sets it removes it before its ud
 * goes away.  Returns 0, or -1 for a slot out of range. */
#define AS_SIM_SINKS 4          /* 3: a shared session's trend */
#define AS_SINK_TRACE 0
int as_sim_set_sink(as_sim *s, int slot, as_trace_fn fn, void *ud,
                    double dt);

const char *as_seq_state_name(as_seq_state st);   /* "PURGING" */
const char *as_event_name(as_event_kind k);       /* "fuel-on" */
/* What the event means, one line, lower case, no full stop. */
const char *as_event_help(as_event_kind k);
/* Nonzero for an event that names a cause the instructor put in (a
 * fault acting or removed), which a trainee's panel never shows; 0 for
 * what the plant's instruments, alarms and sequence show. */
int as_event_is_cause(as_event_kind k);
/* Parse an event name ("fuel-on", "disengage", ...); -1 when unknown. */
int as_event_parse(const char *name);

/* Misfire: bit i set makes cylinder i+1 burn nothing (its gas goes to the
 * exhaust manifold unburned).  Takes effect at the next combustion. */
int as_sim_set_misfire(as_sim *s, unsigned mask);

/*
 * Alarms: the engine's own, raised and cleared as AS_EV_ALARM and
 * AS_EV_ALARM_CLEARED events and held in the simulation (so as_sim_dup
 * copies them).  One acts: the gas alarm while the gas is admitted to a
 * start shuts the gas off and ends the start as a failure (the IGC rules'
 * protective action) unless exhaust.gas_trip is off.  None blocks a start.
 *  - gas warning / gas alarm: the unburned gas in the exhaust manifold at
 *    or above exhaust.gas_warning / exhaust.gas_alarm (fractions of the
 *    LEL), checked where the gas changes (each exhaust stroke); each clears
 *    below 80 % of its level, so a value near a level does not chatter;
 *  - low air: the bottle below the least pressure from which a start of
 *    this scenario succeeds (as_least_start_pressure in campaign.h), when
 *    the scenario knows it: a front end asks once per change of the
 *    scenario (as_scenario_least_start), and every simulation made from it
 *    (or from a copy with the same parameters, the bottle pressure aside)
 *    uses it.  A simulation made from a scenario that has not been asked
 *    (a sweep's grid points, a campaign run before any start) falls back
 *    to the least starter supply that breaks the shaft away from rest
 *    (catalogue torque at standstill against the break-away friction and
 *    the brake): with less, no start can even turn the engine.  Checked
 *    when the simulation is made and after every step; clears 5 % above
 *    the level.
 */
enum as_alarm {
	AS_ALARM_GAS_WARNING = 1u << 0,
	AS_ALARM_GAS = 1u << 1,
	AS_ALARM_LOW_AIR = 1u << 2
};

/* The active alarms: a mask of enum as_alarm. */
unsigned as_sim_alarms(const as_sim *s);
/* Pa gauge: the bottle pressure below which the low-air alarm stands;
 * INFINITY when no pressure starts the engine (then there is no low-air
 * alarm: more air would not help). */
double as_sim_low_air_pressure(const as_sim *s);
/* Nonzero when that level is the least starting pressure, zero when it
 * is the break-away fallback. */
int as_sim_low_air_is_least_start(const as_sim *s);

/*
 * Alarm records, as an alarm panel lists them: each raising of an alarm is
 * a new record (a gas alarm that clears and comes back is two), with the
 * simulated time (s since the start button) it was raised, acknowledged
 * and cleared.  A cleared alarm stays listed, "cleared, unacknowledged",
 * until it is acknowledged.  Held in a fixed table inside the simulation
 * (as_sim_dup copies it); when the table is full the oldest cleared record
 * makes room.
 */
#define AS_MAX_ALARMS 32

typedef enum as_alarm_kind {
	AS_AK_GAS_WARNING = 0,
	AS_AK_GAS,
	AS_AK_LOW_AIR,
	AS_AK_COUNT
} as_alarm_kind;

typedef enum as_alarm_state {
	AS_AL_ACTIVE = 0,    /* standing, not acknowledged */
	AS_AL_ACKED,         /* standing, acknowledged */
	AS_AL_CLEARED_UNACKED, /* gone, never acknowledged */
	AS_AL_CLEARED        /* gone and acknowledged */
} as_alarm_state;

typedef struct as_alarm_info {
	int id;              /* 1, 2, ... in order of raising */
	as_alarm_kind kind;
	as_alarm_state state;
	double t_raised;     /* s */
	double t_acked;      /* s; NAN: not acknowledged */
	double t_cleared;    /* s; NAN: standing */
	char text[120];      /* the raising event's text, with units */
} as_alarm_info;

int as_sim_alarm_count(const as_sim *s);
/* The i-th record (0-based, oldest first); -1 when out of range. */
int as_sim_alarm_at(const as_sim *s, int i, as_alarm_info *out);
/* Acknowledge alarm id (-1: every unacknowledged one) now, logging an
 * AS_EV_ALARM_ACK event for each.  Returns how many were acknowledged (0
 * for -1 with nothing to acknowledge), or -1 with a message: no such id,
 * or that one is already acknowledged. */
int as_sim_alarm_ack(as_sim *s, int id, char *err, size_t errlen);
const char *as_alarm_kind_name(as_alarm_kind k);   /* "gas-alarm" */
const char *as_alarm_state_name(as_alarm_state st); /* "cleared, unacknowledged" */

/* Interrupt: while *flag is nonzero, as_sim_run returns AS_INTERRUPTED
 * between two steps.  The flag belongs to the front end (a SIGINT handler
 * sets it, the front end clears it); NULL: never interrupted. */
void as_sim_set_interrupt(as_sim *s, const as_interrupt_flag *flag);

/*
 * Faults: the instructor's malfunctions, held in a fixed table inside the
 * simulation (so as_sim_dup copies them).  A fault applies now, at a time
 * since the start button, or when an event is logged (plus a delay), and
 * stays until cleared or for a duration.  Every application and removal is
 * an AS_EV_FAULT / AS_EV_FAULT_CLEARED event.
 */
#define AS_MAX_FAULTS 16

typedef enum as_fault_kind {
	AS_FAULT_MISFIRE = 0,    /* cylinders burn nothing */
	AS_FAULT_FRICTION,       /* a friction term multiplied by value */
	AS_FAULT_STARTER_WEAR,   /* starter torque multiplied by value, 0..1 */
	AS_FAULT_VALVE_STUCK,    /* release valve held at value, 0..1 */
	AS_FAULT_LEAK,           /* value kg/s escapes from the bottle */
	AS_FAULT_IGNITION_DELAY, /* ignition live only value s after fuel-on */
	AS_FAULT_SENSOR,         /* the speed sensor: term is as_sensor_fault */
	AS_FAULT_ALLOCATION,     /* allocation error q (Eq. 7.1) is value */
	AS_FAULT_FUEL_DELAY,     /* the gas reaches cylinders value s after
	                            the others (Test 2, Section 7.2.2) */
	AS_FAULT_KIND_COUNT
} as_fault_kind;

/* What a sensor fault does to the speed the controller reads.  Only the
 * modes whose controller reads it (AS_MODEF_FEEDBACK, airstart/params.h)
 * feel it; the allocation fault only those that ask a torque
 * (AS_MODEF_TORQUE). */
typedef enum as_sensor_fault {
	AS_SENSOR_NOISE = 0, /* Gaussian noise of SD value rad/s, added in
	                        quadrature to control.sensor_noise */
	AS_SENSOR_DROPOUT,   /* no new reading: the last one is held */
	AS_SENSOR_BIAS       /* value rad/s added to every reading */
} as_sensor_fault;

typedef enum as_friction_term {
	AS_FT_ALL = 0,   /* friction.scale: the whole torque */
	AS_FT_STATIC,    /* tau_s */
	AS_FT_COULOMB,   /* tau_c */
	AS_FT_VISCOUS,   /* f_v */
	AS_FT_STRIBECK   /* omega_s */
} as_friction_term;

typedef enum as_fault_trigger {
	AS_TRIG_NOW = 0, /* when added */
	AS_TRIG_AT,      /* at time 'at' (s since the start button) */
	AS_TRIG_ON,      /* 'at' s after the next event 'on' is logged */
	AS_TRIG_WHEN     /* when the condition 'when' turns true */
} as_fault_trigger;

/*
 * A condition trigger: "when speed > 100 rpm and time > 3 s or event
 * ignition every".  Atoms joined by and/or, and binding tighter than or:
 * the expression is an or of and-groups, atom i opening a new group when
 * its or_before is set.  Plain data inside the fault, so a copy of the
 * simulation carries it.  The quantities are read at the state itself
 * (the crossing of a continuous one is a root of the integrator, so a
 * fault acts at the crossing, not at the next step's end).
 */
#define AS_COND_MAX 8

typedef enum as_cond_var {
	AS_CV_TIME = 0,  /* s since the start button */
	AS_CV_REVS,      /* crank revolutions since the start button */
	AS_CV_SPEED,     /* rad/s */
	AS_CV_BOTTLE,    /* Pa gauge: the receiver in use */
	AS_CV_EVENT,     /* the event has been logged in this start */
	AS_CV_COUNT
} as_cond_var;

typedef enum as_cond_op {
	AS_OP_LT = 0, AS_OP_GT, AS_OP_LE, AS_OP_GE, AS_OP_COUNT
} as_cond_op;

typedef struct as_cond {
	as_cond_var var;
	as_cond_op op;       /* not for AS_CV_EVENT */
	double value;        /* SI: s, rev, rad/s or Pa gauge */
	as_event_kind ev;    /* AS_CV_EVENT: the event (not a fault event) */
	int or_before;       /* an 'or' (not 'and') joins it to the atom
	                        before; ignored for the first */
} as_cond;

typedef struct as_fault_when {
	int n;               /* atoms, 1 .. AS_COND_MAX */
	int every;           /* 0: fires once, on the first false -> true;
	                        1: again on every later false -> true */
	as_cond atom[AS_COND_MAX];
} as_fault_when;

struct as_fault {
	as_fault_kind kind;
	unsigned cylinders;  /* misfire, fuel-delay: bit i is cylinder i+1 */
	int term;            /* leak: the receiver that leaks (1, 2; 0: the
	                        one in use when it begins);
	                        friction: enum as_friction_term;
	                        sensor: enum as_sensor_fault */
	double value;        /* scale, opening, kg/s, s, rad/s or q, by kind */
	as_fault_trigger trigger;
	double at;           /* AS_TRIG_AT: time, s; AS_TRIG_ON: delay, s */
	as_event_kind on;    /* AS_TRIG_ON: the event (not a fault event) */
	double duration;     /* s it lasts; 0: until cleared */
	as_fault_when when;  /* AS_TRIG_WHEN: the condition */
};

typedef enum as_fault_state {
	AS_FAULT_SCHEDULED = 0, /* waiting for its time, event or condition */
	AS_FAULT_ARMED,         /* its event happened; applies at t_due */
	AS_FAULT_ACTIVE         /* in effect */
} as_fault_state;

typedef struct as_fault_info {
	int id;              /* 1, 2, ... in order of adding */
	as_fault f;
	as_fault_state state;
	double t_due;        /* SCHEDULED at / ARMED: s; NAN: awaits event */
	double t_applied;    /* ACTIVE: s; NAN otherwise */
	double t_clear;      /* ACTIVE: removal time; INFINITY: until cleared */
	int cond_true;       /* AS_TRIG_WHEN: the condition holds now */
	int fired;           /* times it has been applied in this start */
} as_fault_info;

/* Add a fault to this simulation only (not to a scenario: the next start
 * will not have it).  Returns its id (>= 1), or -1 with a message (a value
 * out of range, a cylinder this engine does not have, a time in the past,
 * a full table) and nothing changed. */
int as_sim_fault_add(as_sim *s, const as_fault *f, char *err, size_t errlen);
/* The same with the id a scenario gave the fault (as_scenario_fault_add),
 * so the live start and the lesson name it alike; -1 also when the id is
 * taken. */
int as_sim_fault_add_id(as_sim *s, int id, const as_fault *f, char *err,
                        size_t errlen);
/* Remove fault id (-1: all), reverting its effect now.  Returns the number
 * removed, or -1 with a message when there is no such id. */
int as_sim_fault_clear(as_sim *s, int id, char *err, size_t errlen);
int as_sim_fault_count(const as_sim *s);
/* The i-th fault (0-based, in id order); -1 when out of range. */
int as_sim_fault_at(const as_sim *s, int i, as_fault_info *out);
/* The fault with this id; -1 when the simulation has none (expired,
 * cleared, or never in it). */
int as_sim_fault_find(const as_sim *s, int id, as_fault_info *out);
/* Check a fault's values against an engine of that many cylinders (not its
 * trigger time): 0, or -1 with a message. */
int as_fault_check(const as_fault *f, int cylinders, char *err,
                   size_t errlen);
/*
 * A fault in the words `inject' takes, e.g. "misfire 1,3,5 on fuel-on for
 * 6 s", "friction static 1.5 at 2 s", "sensor bias 5 rpm after 1 s",
 * "leak 0.05 when speed > 100 rpm and time > 3 s or event ignition":
 *   KIND ARGS [at T | after T | on EVENT [+ DELAY] | when COND] [for D]
 *   COND: ATOM [and|or ATOM]... [once|every]
 *   ATOM: time|revs|speed|bottle < > <= >= VALUE[unit] | event NAME
 * (see man airstart, inject).  cylinders resolves "misfire all"; now (s)
 * is the time "after T" counts from.  Returns 0, or -1 with a message that
 * says what was wrong and what is allowed.  Values are checked.
 */
int as_fault_parse(const char *text, int cylinders, double now,
                   as_fault *out, char *err, size_t errlen);
/* The fault in those words again, every number in text that parses back
 * to the same double ("after" is written as the "at" it became).  Returns
 * the length, like snprintf. */
int as_fault_format(const as_fault *f, char *buf, size_t len);
/* The trigger alone in those words: "at 2 s", "on fuel-on + 1 s", "when
 * speed > 100 rpm and event ignition every"; "" for AS_TRIG_NOW. */
int as_fault_trigger_format(const as_fault *f, char *buf, size_t len);
/* "misfire 3,5", "friction static x1.5", "valve stuck open", ... */
void as_fault_describe(const as_fault *f, char *buf, size_t len);
/* The words a fault begins with, in `inject' and a scenario's [faults]
 * (fault_words.c): each with the arguments it takes and what it does, in
 * the order `help inject' lists them; crank-angle, a setting of the next
 * start rather than a fault the engine keeps, has kind -1.  `example' is
 * a typical instance's arguments, CYL standing for the cylinders chosen:
 * what the dashboard's fault menu injects. */
typedef struct as_fault_word {
	const char *name;   /* "starter-wear" */
	int kind;           /* an as_fault_kind, or -1 */
	const char *args;   /* "SCALE", "[TERM] SCALE" */
	const char *help;   /* one line, lower case, no full stop */
	const char *example;   /* "CYL 6 s", "all 1.5"; NULL: none */
} as_fault_word;
int as_fault_word_count(void);
const as_fault_word *as_fault_word_at(int i);   /* NULL out of range */
const char *as_fault_kind_name(as_fault_kind k);   /* "starter-wear" */
int as_fault_kind_parse(const char *name);         /* -1 when unknown */
const char *as_friction_term_name(int term);       /* "static", "all" */
const char *as_sensor_fault_name(int what);       /* "noise", "bias" */
const char *as_cond_var_name(int v);       /* as_cond_var: "speed" */
const char *as_cond_op_name(int op);       /* as_cond_op: "<=" */

/*
 * The air plant's compressor (airplant.c): it delivers compressor.rate of
 * free air (mass flow rate x air.density) into the receiver at
 * tank.temperature while it runs, whether a start is under way or the
 * engine stands at rest (as_sim_run by time runs the plant with no
 * start).  Modes, compressor.mode's choices: off (0); on (1): runs now
 * and stops at compressor.cut_out; auto (2): as on, and starts again
 * whenever the receiver falls below compressor.cut_in.  Starting and
 * stopping are AS_EV_COMPRESSOR_ON / _OFF events, landed on exactly (root
 * events of the integrator).  The running state rides with the bottle.
 */
typedef struct as_compressor_info {
	int mode;            /* 0 off, 1 on, 2 auto */
	int running;
	double mdot;         /* kg/s delivered while running */
	double cut_in, cut_out; /* Pa gauge */
} as_compressor_info;

/* Switch the compressor to mode now (logging its start or stop).  -1 and
 * a message for a mode out of range. */
int as_sim_compressor(as_sim *s, int mode, char *err, size_t errlen);
void as_sim_compressor_info(const as_sim *s, as_compressor_info *out);
const char *as_compressor_mode_name(int mode);   /* "auto" */

/*
 * Two receivers (tank.count 2; receiver 1 is tank.*, receiver 2 tank2.*):
 * the starter draws on the one tank.selector picks, or on both in
 * parallel (one pressure: selecting both mixes them, mass and energy
 * conserved).  When the one in use falls below tank.switch_over and the
 * other stands above it, the other takes over (AS_EV_RECEIVER_SWITCH, a
 * root event).  The compressor charges both, its delivery shared in
 * proportion to the volumes; it cuts out when either reaches the cut-out
 * and cuts in when the one in use falls below the cut-in.  The sample's
 * p_tank is the receiver in use.
 */
typedef struct as_receivers {
	int count;           /* 1 or 2 */
	int use;             /* 1, 2, 3: both */
	double p[2], temp[2]; /* Pa gauge, K: receivers 1 and 2 */
	double volume[2];    /* m^3 */
} as_receivers;
void as_sim_receivers(const as_sim *s, as_receivers *out);
/* Select receiver 1, 2 or 3 (both).  Refused (-1, the reason) with one
 * receiver or while the starter draws air. */
int as_sim_select_receiver(as_sim *s, int use, char *err, size_t errlen);

/* Integrator work of the last run call, for `make bench'. */
long as_sim_steps(const as_sim *s);

#endif
