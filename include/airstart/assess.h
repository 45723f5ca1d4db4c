/*
 * assess.h - scoring an exercise by penalties, as engine-room simulators
 * assess a trainee: points lost while a scored variable is outside its
 * limits (weighted by time), for each alarm left unacknowledged too long,
 * for each start pressed against an interlock or without the required
 * purge, and a fail on an abort condition.
 *
 * An as_assess is a plain value (no pointers): copy it with `=' for a
 * snapshot.  It knows nothing of simulations: a front end feeds it the
 * samples, events, alarm records and start attempts it sees, so the same
 * rules score a live session, a script and a unit test's hand-made data.
 *
 * Score = 100 - the sum of the penalties, not below 0; 0 when an abort
 * condition was met.  Passed: not aborted and score >= pass.
 */
#ifndef AIRSTART_ASSESS_H
#define AIRSTART_ASSESS_H

#include <stddef.h>
#include "airstart/sim.h"

/* The sample fields a limit can watch, in SI. */
typedef enum as_assess_var {
	AS_AV_SPEED = 0,  /* speed, rad/s (shown in rpm) */
	AS_AV_BOTTLE,     /* p_tank, Pa gauge (bar) */
	AS_AV_PIPE,       /* p_pipe, Pa gauge (bar) */
	AS_AV_STARTER,    /* p_starter, Pa gauge (bar) */
	AS_AV_GAS,        /* gas_lel, fraction of the LEL (%LEL) */
	/* a plant's (as_assess_plant feeds them) */
	AS_AV_RUNNING,    /* engines running, a count */
	AS_AV_RECEIVERS,  /* the least receiver's pressure, Pa gauge (bar) */
	AS_AV_COUNT
} as_assess_var;

/* Whether v is a plant's figure (fed by as_assess_plant), not an
 * engine's sample's. */
int as_assess_var_plant(as_assess_var v);

#define AS_ASSESS_LIMITS 8

typedef struct as_assess_limit {
	as_assess_var var;
	int upper;         /* 1: must stay <= value; 0: must stay >= value */
	double value;      /* SI */
	double weight;     /* points per second outside; at_end: points */
	double t_out;      /* s outside so far */
	int at_end;        /* a requirement: judged once, on the value the
	                      exercise ends with (as_assess_add_require) */
} as_assess_limit;

/* The engines of a plant the assessment tells apart (a plant's most). */
#define AS_ASSESS_ENGINES 16

typedef struct as_assess {
	/* the rules (as_assess_init sets the defaults) */
	int nlimits;
	as_assess_limit limit[AS_ASSESS_LIMITS];
	double ack_within;       /* s an alarm may stand unacknowledged: 30 */
	double ack_weight;       /* points per alarm acknowledged late: 5 */
	double interlock_weight; /* points per start refused: 10 */
	double purge_weight;     /* points per start without the purge: 20 */
	double failed_weight;    /* points per start that failed (its air
	                            spent for nothing): 0, the criterion
	                            then not listed */
	double abort_lel;        /* gas admitted with the manifold at or
	                            above this fraction fails: 0.40;
	                            INFINITY: no abort */
	double time_limit;       /* s of simulated time; INFINITY: none */
	double pass;             /* pass mark, points: 70 */

	/* what has happened since as_assess_begin */
	double elapsed;          /* s of simulated time assessed */
	int timed_out;           /* elapsed reached time_limit */
	int starts;              /* start buttons that started */
	int late_alarms;
	int refused[AS_IL_COUNT]; /* starts refused, by the first interlock */
	int failed;              /* starts that ended in failure */
	int no_purge;            /* starts made with a re-purge pending (its
	                            interlock switched off) */
	int aborted;
	double t_aborted;        /* s since that start's button */
	int abort_start;         /* which start (1, 2, ...) */
	char abort_reason[160];

	/* feed state */
	int have_prev;
	double prev_t, prev_v[AS_AV_COUNT];
	int gas_on;              /* gas admitted in this start */
	unsigned long long alarm_done; /* alarm ids 1..64 of this start
	                            already judged */
	double alarm_from;       /* s: an alarm raised earlier in this
	                            simulation (before the scoring began)
	                            counts from here; 0 in a new one */
	/* a plant: each engine's own alarm ids judged and gas watch
	 * (as_assess_engine_*), and the late alarms by engine and kind for
	 * the breakdown ("G2 low-air") */
	unsigned long long eng_alarm_done[AS_ASSESS_ENGINES];
	int eng_gas_on[AS_ASSESS_ENGINES];
	char late_who[120];
	int have_plant;          /* a plant observation was fed */
	double plant_t;          /* s, the plant's clock at the last one */
	double plant_v[2];       /* its engines running, least receiver (Pa) */
} as_assess;

/* 0 when every count, variable and text of a (read back) assessment lies
 * within its bounds (nlimits, each limit's variable, the refusal counts,
 * the abort reason terminated); else -1 with what is wrong. */
int as_assess_valid(const as_assess *a, char *err, size_t errlen);
/* The default rules, no limits, nothing happened. */
void as_assess_init(as_assess *a);
/* Add a limit; value in SI, weight > 0 points per second.  0, or -1 with
 * a message (table full, a value not finite, a weight not positive). */
int as_assess_add_limit(as_assess *a, as_assess_var var, int upper,
                        double value, double weight, char *err,
                        size_t errlen);
/* A requirement: weight points lost unless var, as the exercise ends
 * (the last value fed), is at or above (upper 0) or at or below value.
 * 0, or -1 with a message as as_assess_add_limit. */
int as_assess_add_require(as_assess *a, as_assess_var var, int upper,
                          double value, double weight, char *err,
                          size_t errlen);
/* Start scoring: what has happened is zeroed, the rules kept. */
void as_assess_begin(as_assess *a);
/* A new simulation follows (a start, a blow-through): its clock begins at
 * its own 0, so nothing is interpolated across, and its alarms are new. */
void as_assess_new_sim(as_assess *a);

/* A sample: the time since the previous sample of this simulation counts
 * towards elapsed, and each limit's time outside grows by the part of it
 * that the straight line between the two samples spends outside (exact
 * for a variable that changes linearly between them).  Samples beyond
 * the time limit are not counted.  With the gas admitted, a manifold at
 * or above abort_lel aborts. */
void as_assess_sample(as_assess *a, const as_sample *smp);
/* A plant's observation at t (s, the plant's one clock): engines running
 * and the least receiver's gauge pressure (Pa; NAN: as before).  The
 * time since the last observation counts towards elapsed (the time
 * limit cuts it), and each timed limit on a plant figure grows by it
 * while the last observation's value was outside: the figures are held
 * between observations, so a front end feeds one at each change of the
 * running count (an engine's success, stop or trip) and one after every
 * command.  A clock that went back (a new plant) restarts the feed. */
void as_assess_plant(as_assess *a, double t, int running,
                     double least_receiver);
/* An event of the simulation, in order and before the samples after it:
 * gas-admitted (or a dual-fuel engine's changeover) starts the abort
 * watch, success, failure and stop end it;
 * start counts a start, failure a failed one. */
void as_assess_event(as_assess *a, const as_event *ev);
/* An alarm record of this simulation at time now (s): one acknowledged
 * more than ack_within after it was raised (or after alarm_from, if
 * later), or still not acknowledged that long after, costs ack_weight,
 * once. */
void as_assess_alarm(as_assess *a, const as_alarm_info *al, double now);
/* A plant's engine i (name), each judged as one engine is, by its own
 * records: its event (as as_assess_event, with a gas watch of its own);
 * its alarm record at now (s on its own clock: as as_assess_alarm, by
 * its own ids; one acknowledged late is named in the breakdown, "G2
 * low-air"); its manifold found at lel (fraction of the LEL: its gas
 * watch's note, as_sim_gas_watch) while its gas is admitted, which aborts when
 * lel >= abort_lel, the reason naming it; and its simulation made afresh
 * (a press: its alarm ids begin again).  i out of 0..AS_ASSESS_ENGINES-1:
 * nothing. */
void as_assess_engine_event(as_assess *a, int i, const as_event *ev);
void as_assess_engine_alarm(as_assess *a, int i, const char *name,
                            const as_alarm_info *al, double now);
void as_assess_engine_gas(as_assess *a, int i, const char *name, double lel,
                          double t);
void as_assess_engine_new(as_assess *a, int i);
/* The start button was pressed with these interlocks (as_sim_interlocks)
 * and repurge_pending (as_sim_repurge_pending).  Returns 1 when the start
 * is refused (an interlock active: counted under the first), else 0 (a
 * pending re-purge that no interlock held counts as no_purge). */
int as_assess_start(as_assess *a, const as_interlock *il, int n,
                    int repurge_pending);

double as_assess_penalty(const as_assess *a);  /* points */
double as_assess_score(const as_assess *a);    /* 0..100 points */
int as_assess_passed(const as_assess *a);

/* One penalty criterion as the breakdown and an assessment record show
 * it: what is judged, how much of it happened, the weight and the points
 * it cost (amount x weight). */
typedef struct as_assess_item {
	char what[96];      /* "bottle >= 10 bar", "alarms not acknowledged
	                       within 30 s" */
	int timed;          /* 1: amount is seconds outside a limit, weight
	                       points per second; 0: a count, points each */
	double amount;      /* s, or a count */
	double weight;      /* points per second, or points each */
	double points;      /* the penalty */
	char note[160];     /* "low-air 1", "0 refused, 1 made"; "" none */
} as_assess_item;

/* Criterion i: the limits in order, then the late alarms, the starts
 * refused by an interlock, the starts without the required purge and,
 * when failed_weight is above 0, the starts that failed.
 * 0, or -1 past the last.  The points of all of them sum to
 * as_assess_penalty. */
int as_assess_item_at(const as_assess *a, int i, as_assess_item *it);
/* How many criteria as_assess_item_at gives. */
int as_assess_item_count(const as_assess *a);

/* The i-th line of the breakdown ("bottle >= 10 bar: 2.000 s outside x
 * 2 points/s = 4.0 points"): the criteria, then the abort; 0, or -1 past
 * the last. */
int as_assess_line(const as_assess *a, int i, char *buf, size_t len);

const char *as_assess_var_name(as_assess_var v);  /* "bottle" */
int as_assess_var_parse(const char *name);         /* -1 when unknown */
/* The display unit of v ("rpm", "bar", "%LEL") and the factor from SI. */
const char *as_assess_var_unit(as_assess_var v, double *per_si);

#endif
