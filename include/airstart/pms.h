/*
 * pms.h - blackout recovery: the power management system's sequence that
 * starts the plant's standby engines from the shared receivers after a
 * blackout, and the count of recoveries in a row the receivers allow.
 *
 * The sequence is a parameter set of the plant (its file's [pms]
 * section): which engines are standby and in what order the PMS asks
 * them, all at once or one at a time a delay apart, what a failed start
 * does (retry the same engine after the blow-through its interlock asks
 * for, or hand over to the next standby engine not yet asked), how many
 * presses an engine gets, how many engines must run.  The decisions are
 * taken here, at the plant's synchronisation interval, through the
 * plant's own start button (as_plant_start) and blow-through
 * (as_plant_blow_through): an engine's interlocks refuse the PMS as they
 * refuse an operator.  Nothing here prints, exits or keeps global state.
 */
#ifndef AIRSTART_PMS_H
#define AIRSTART_PMS_H

#include <stddef.h>
#include "airstart/plant.h"

typedef enum as_pms_mode {
	AS_PMS_SIMULTANEOUS = 0,   /* every engine asked is pressed at once */
	AS_PMS_STAGGERED           /* one press at a time, delay apart */
} as_pms_mode;

typedef enum as_pms_on_failure {
	AS_PMS_RETRY = 0,          /* the same engine again (after its
	                              blow-through), up to attempts presses,
	                              then the next standby engine */
	AS_PMS_NEXT                /* the next standby engine at once: one
	                              press an engine */
} as_pms_on_failure;

/* The [pms] section.  Defaults (as_pms_default): standby every generator
 * set (role genset) in the order of their names, simultaneous, delay 5 s,
 * retry, attempts 3, needed every standby engine, interval 60 s. */
typedef struct as_pms {
	int nstandby;
	int standby[AS_PLANT_MAX_ENGINES]; /* engine indices (file order),
	                                      in the order the PMS asks them */
	as_pms_mode mode;
	double delay;              /* s between two presses when staggered */
	as_pms_on_failure on_failure;
	int attempts;              /* presses an engine gets (retry), >= 1 */
	int needed;                /* engines that must run, 1..nstandby */
	double interval;           /* s from one recovery's end to the next
	                              blackout in the recoveries table: the
	                              engines stopped, the compressors (when
	                              on) charging */
} as_pms;

/* The default sequence of plant d (its generator sets by name). */
void as_pms_default(const as_plant_desc *d, as_pms *out);
/* The plant's sequence: its [pms] section over the defaults. */
const as_pms *as_plant_desc_pms(const as_plant_desc *d);
const char *as_pms_mode_name(as_pms_mode m);           /* "staggered" */
const char *as_pms_on_failure_name(as_pms_on_failure f); /* "retry" */

/* One event of the sequence: an engine's own (its log's, with its time
 * moved to the blackout's clock) or the PMS's decision. */
typedef struct as_pms_event {
	double t;                  /* s since the blackout */
	int engine;                /* file index; -1: the PMS's own */
	int attempt;               /* the engine's press it follows (1, 2,
	                              ...); 0 before its first */
	int kind;                  /* as_event_kind; -1 for the PMS's own */
	char text[200];
	/* a fault of the plant's own (engine -1, kind AS_EV_FAULT or
	 * AS_EV_FAULT_CLEARED): the receiver or compressor it acted on;
	 * "" for every other event */
	char part[AS_PLANT_NAME_MAX];
} as_pms_event;

/* What became of one engine in the blackout. */
typedef struct as_pms_engine {
	int asked;                 /* the PMS asked it (pressed or refused) */
	int attempts;              /* start presses made */
	int blow_throughs;         /* blow-throughs given between them */
	int ran;                   /* it runs on its own at the end */
	double t_run;              /* s since the blackout at its success;
	                              NaN when it did not run */
	double air_used_kg;        /* its starter's air, every press and
	                              blow-through summed */
	char why[200];             /* why it does not run ("" when it does,
	                              or was not asked) */
} as_pms_engine;

typedef struct as_pms_outcome {
	int nengines;              /* the plant's engines (file order) */
	as_pms_engine eng[AS_PLANT_MAX_ENGINES];
	int needed;                /* the sequence's needed */
	int nstandby;
	int running;               /* engines asked that run */
	int failed;                /* engines asked that do not */
	int recovered;             /* running >= needed */
	double t_first;            /* s since the blackout: the first engine
	                              ran; NaN none did */
	double t_last;             /* the last of them; NaN none */
	double t_end;              /* s the sequence took to its end (every
	                              engine asked has its outcome) */
	double air_used_kg;        /* every engine's air_used_kg summed */
	int nreceivers;
	double receiver_bar[AS_PLANT_MAX_RECEIVERS]; /* gauge, at the end */
	double receiver_min_bar;   /* the least of them */
	/* the events, merged in time order (ties by the engines' names, the
	 * PMS's own first): malloc'd, freed by as_pms_outcome_free */
	int nev;
	as_pms_event *ev;
} as_pms_outcome;

/* The blackout on p as it stands: every standby engine that turns is
 * tripped (stopped) at once (the others run on as they are), the PMS waits for each engine it asks to be at rest
 * and presses, retries or hands over as pms says, and the plant runs on
 * until every engine asked has its outcome with its valve shut (a retry
 * waits for the shaft at rest and the blow-through its re-purge
 * interlock asks for).  p is left as the sequence leaves it.  0 with *out
 * filled (engines failing is an outcome, not an error), or -1 with why
 * (the plant could not be run; no standby engine).  *out is to be freed
 * with as_pms_outcome_free either way. */
int as_plant_blackout(as_plant *p, const as_pms *pms, as_pms_outcome *out,
                      char *err, size_t errlen);
void as_pms_outcome_free(as_pms_outcome *out);

/*
 * The sequence step by step, on the plant's own clock: what
 * as_plant_blackout is, run to its end.  The sequence under way lives in
 * its plant (as_plant_dup copies it, a plant made at rest has none), so a
 * view advances the plant and the sequence goes with it: the PMS's
 * presses, blow-throughs, retries and hand-overs come when the plant's
 * clock passes their time.  The operator's own presses are followed the
 * same way (as_plant_seq_press): their events on the plant's clock, their
 * outcome once every engine pressed has ended.
 */
typedef enum as_plant_seq_kind {
	AS_PLANT_SEQ_NONE = 0,     /* nothing under way or to collect */
	AS_PLANT_SEQ_OPERATOR,     /* the operator's presses */
	AS_PLANT_SEQ_BLACKOUT      /* the PMS's blackout sequence */
} as_plant_seq_kind;

/* Begin the blackout on p as it stands (as_plant_blackout's first
 * decisions: the standby engines tripped, the presses due at once made).
 * The operator's presses followed till now are dropped (the blackout
 * supersedes them).  0, or -1 with why (a blackout already under way, no
 * standby engine). */
int as_plant_blackout_begin(as_plant *p, const as_pms *pms, char *err,
                            size_t errlen);
/* Press engine i's start button as the operator (as_plant_start), its
 * start followed by the sequence under way, or by an operator's sequence
 * begun for it.  A standby engine the PMS is starting is refused.  0, or
 * -1 with why. */
int as_plant_seq_press(as_plant *p, int i, char *err, size_t errlen);
/* What is under way (or ended, its outcome not yet collected). */
as_plant_seq_kind as_plant_seq_kind_of(const as_plant *p);
/* The sequence has ended: every engine asked has its outcome. */
int as_plant_seq_ended(const as_plant *p);
/* One decision interval: the plant on by a synchronisation interval, or
 * less to land on a staggered press or on t_goal (plant time, s;
 * INFINITY: no bound), and the decisions taken there.  Without a
 * sequence, the plant runs to t_goal (finite).  1 the sequence has ended
 * (or there is none), 0 not yet, -1 with why. */
int as_plant_seq_step(as_plant *p, double t_goal, char *err,
                      size_t errlen);
/* Steps to the plant time t_goal, or to the sequence's end when t_goal
 * is INFINITY (at most AS_RUN_MAX_S of plant time).  With a sequence
 * under way, it stops at its end when stop_at_end.  AS_OK, or an error
 * with why. */
as_status as_plant_seq_run(as_plant *p, double t_goal, int stop_at_end,
                           char *err, size_t errlen);
/* Runs that stop on one engine's condition (plant_until.c), stepping as
 * as_plant_seq_step does and stopping at the plant time the condition
 * is met (not at the decision interval's end after it), every engine and
 * the receivers brought to that time.
 * as_plant_seq_run_revs: until engine i (file index) has turned revs
 * more revolutions forward (its crank angle to 1e-9 rev past them), or
 * it has stood at rest for a minute; *turned (may be NULL) the
 * revolutions it turned.  0 turned, 1 stood still first, 2 nothing run:
 * it stands still with nothing to turn it (err: "G1 stands still"), -1
 * with why (no revs within AS_RUN_MAX_S, the plant could not run).
 * as_plant_seq_run_event: until the sequence's record holds a new event
 * of kind (as_event_kind, any engine's or the plant's), stopping as soon
 * as it does (within microseconds of the event: the record holds an
 * event once the clock is past it); 1 it came, 0 the sequence ended (or
 * AS_RUN_MAX_S passed) without it, -1 with why (no sequence under way).
 * p is left where the run got to. */
int as_plant_seq_run_revs(as_plant *p, int i, double revs, double *turned,
                          char *err, size_t errlen);
int as_plant_seq_run_event(as_plant *p, int kind, char *err, size_t errlen);
/* The events of the sequence so far that are final, in the order the
 * outcome will list them (a growing prefix of it): their count, *ev set
 * (valid until the plant next changes). */
int as_plant_seq_events(const as_plant *p, const as_pms_event **ev);
/* The outcome of the sequence (summed up now if it has not ended: the
 * engines not yet at their outcome count as not running), and the
 * sequence dropped from p.  *out to be freed with as_pms_outcome_free.
 * 0, or -1 when there is no sequence (out zeroed). */
int as_plant_seq_end(as_plant *p, as_pms_outcome *out);

/* Every attempt of a sequence, for the session's record: a sequence's
 * press or blow-through makes an engine afresh, and the start it
 * replaces (a failed one a retry follows) would be gone.  Once asked
 * (as_plant_keep_attempts; 0, or -1 out of memory), p keeps each such
 * start as it ended, at most 32, the oldest dropped, until p is freed (a
 * copy of p keeps asking, not the starts: a front end reads them after
 * the command that made them).  as_plant_attempt_at: the k-th kept
 * (0 the oldest), its engine (file index), its attempt (its press in its
 * sequence, 1, 2, ...) and its button (s, the plant's clock); NULL past
 * the last.  as_plant_engine_attempt: engine i's current simulation's
 * attempt in the sequence that pressed it, 0 none did (or p does not
 * keep them). */
int as_plant_keep_attempts(as_plant *p);
const as_sim *as_plant_attempt_at(const as_plant *p, int k, int *engine,
                                  int *attempt, double *t0);
int as_plant_engine_attempt(const as_plant *p, int i);
/* Every engine's gas watch (as_sim_gas_watch) at level, those the
 * plant's sequences make afresh later too: an exercise's abort judged by
 * each engine's own gas.  0, or -1 out of memory. */
int as_plant_gas_watch(as_plant *p, double level);

/* Blackout recoveries in a row from the plant d as filled: a blackout,
 * then the engines stopped and the plant run on for pms->interval, then
 * the next, each from the receivers the one before left, until one
 * recovers fewer than needed engines or max have been run.  The
 * compressors charge when charging is nonzero, else they stay off. */
typedef struct as_pms_row {
	int running;               /* engines that ran */
	double t_first;            /* s, NaN none */
	double air_used_kg;
	double receiver_min_bar;   /* after the recovery */
	double receiver_bar[AS_PLANT_MAX_RECEIVERS];
} as_pms_row;

#define AS_PMS_TABLE_MAX 64
typedef struct as_pms_table {
	int charging;
	int nrows;                 /* blackouts run (the last may be short) */
	int recoveries;            /* of them in a row that recovered */
	int capped;                /* stopped at max, every one recovered */
	as_pms_row row[AS_PMS_TABLE_MAX];
} as_pms_table;

/* max in 1..AS_PMS_TABLE_MAX.  0, or -1 with why. */
int as_plant_recoveries(const as_plant_desc *d, const as_pms *pms,
                        int charging, int max, as_pms_table *out,
                        char *err, size_t errlen);

#endif
