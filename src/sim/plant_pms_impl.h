/*
 * plant_pms_impl.h - the blackout sequence under way (plant_pms.c decides,
 * plant_pms_log.c keeps its record: every engine's events on the
 * blackout's clock and the PMS's own, merged at the end).
 */
#ifndef AS_SIM_PLANT_PMS_IMPL_H
#define AS_SIM_PLANT_PMS_IMPL_H

#include "sim/plant_impl.h"

enum pms_phase { PH_IDLE = 0, PH_WAIT, PH_STARTING, PH_BLOWING, PH_RAN,
             PH_GAVE_UP };

/* One sequence under way: the PMS's blackout, or the operator's own
 * presses (no PMS: its standby list empty), which it follows the same
 * way (their events on the plant's clock, their outcome when every
 * engine pressed has ended).  It lives in its plant (as_plant.run), so
 * it is copied with it and a reset drops it; p, pms and out point into
 * the plant and into the run itself, and are set again at each entry
 * (pms_run_of), as a copy moves them. */
typedef struct pms_run {
	as_plant *p;
	const as_pms *pms;         /* &pms_v */
	as_pms_outcome *out;       /* &out_v */
	as_pms pms_v;
	as_pms_outcome out_v;      /* out_v.ev owned */
	int blackout;              /* the PMS's; 0: the operator's presses */
	int ended;                 /* summed up: the outcome final */
	int nfinal;                /* out_v.ev[0..nfinal) in their final
	                              order: nothing to come sorts before */
	double next;               /* plant time of the next staggered press
	                              due (INFINITY: none) */
	int opr[AS_PLANT_MAX_ENGINES];   /* pressed by the operator */
	int whole;                 /* a plant of one run to its outcome at
	                              once (plant_pms_seq.c) */
	double tb;                 /* plant time at the blackout (0 for the
	                              operator's: the plant's clock) */
	double t_begin;            /* plant time the sequence began */
	double last_press;         /* plant time of the PMS's last press */
	int pressed_any;
	int phase[AS_PLANT_MAX_ENGINES];
	int seen[AS_PLANT_MAX_ENGINES];  /* events of its sim copied out */
	int own[AS_PLANT_MAX_ENGINES];   /* its sim is the blackout's */
	int fseen;                 /* the plant's fault events copied out */
	int rank[AS_PLANT_MAX_ENGINES];  /* its place by name */
	long seq;                  /* events appended, for a stable merge */
	long *ev_seq;
	int ev_cap;
	int oom;
} pms_run;

/* Room for one more event (NULL: out of memory, b->oom set). */
as_pms_event *pms_ev_new(pms_run *b);
/* The PMS's own event, now, about engine (-1: the plant). */
void pms_say(pms_run *b, int engine, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* Engine i's events not yet copied, on the blackout's clock. */
void pms_harvest(pms_run *b, int i);
/* The plant's own faults' events not yet copied (plant_faults.h). */
void pms_harvest_faults(pms_run *b);
/* Around a press or blow-through of engine i, which may make its
 * simulation afresh: its events and air copied out before, its count
 * begun again after. */
void pms_before_press(pms_run *b, int i, const as_sim **was, double *air);
void pms_after_press(pms_run *b, int i, const as_sim *was, double air);
/* The events from the first not final on in time order, ties by name
 * (the PMS's first); those before the plant's time are then final. */
void pms_merge_events(pms_run *b);

/* The plant's run, its pointers set to where it lies now (NULL: none). */
pms_run *pms_run_of(as_plant *p);
/* The decisions at the plant's time (plant_pms.c): 1 while an engine
 * asked is on its way. */
int pms_decide(pms_run *b);
/* A blackout's figures once it has ended (plant_pms.c). */
void pms_sum_up(pms_run *b);
/* A blackout's first words and trip (plant_pms.c). */
void pms_open(pms_run *b);

#endif
