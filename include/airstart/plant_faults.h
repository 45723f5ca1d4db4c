/*
 * plant_faults.h - the instructor's malfunctions of a plant: a fault of
 * one engine (any fault `inject' takes, landing in that engine's own
 * fault table only), and the plant's own: a receiver isolated (its valve
 * stuck shut: no engine draws on it, no compressor charges it), a
 * receiver leaking (kg/s to the room), a compressor failed (it delivers
 * nothing).
 *
 * An engine's fault is prepared for every start of that engine and
 * follows the engine's own triggers and clock (s since its start button),
 * as a single engine's does.  A fault of the plant's air is a state of
 * the plant: its triggers read the plant's clock (as_plant_time), "now"
 * acts at once and stays until cleared (or for D), "on EVENT" waits for
 * the event in any engine's log, and a condition reads the plant's time,
 * the receiver's own pressure (bottle; for a compressor the lowest of the
 * receivers it charges) and events.  The plant ends an interval where
 * one comes true: on an "at" time and a condition's time exactly, on a
 * receiver's pressure where its rate over the last interval says it
 * crosses (to within 1 ms); an event (its condition atom, "on EVENT")
 * is seen at the end of the interval it falls in (at most plant.sync
 * late), since the engines draw on the receivers as they stood at the
 * interval's start.  Each applied or removed is logged
 * (as_plant_fault_event_at) as an engine's faults are in its log.
 *
 * Ids are the plant's (1, 2, ... in order of adding), one sequence for
 * every kind.  Every function that can fail returns -1 with one message
 * in err and changes nothing.
 */
#ifndef AIRSTART_PLANT_FAULTS_H
#define AIRSTART_PLANT_FAULTS_H

#include <stddef.h>
#include "airstart/plant.h"
#include "airstart/sim.h"

#define AS_PLANT_MAX_FAULTS 32

typedef enum as_plant_part {
	AS_PP_ENGINE = 0,
	AS_PP_RECEIVER,
	AS_PP_COMPRESSOR
} as_plant_part;

typedef enum as_plant_fault_kind {
	AS_PF_ENGINE = 0,    /* the engine's fault f */
	AS_PF_ISOLATED,      /* a receiver's valve stuck shut */
	AS_PF_LEAK,          /* a receiver leaks f.value kg/s */
	AS_PF_FAILED         /* a compressor delivers nothing */
} as_plant_fault_kind;

/* A receiver leak's allowed rate, kg/s (0.5 kg/s empties a 2 m3
 * receiver at 30 bar in some two minutes). */
#define AS_PLANT_LEAK_MIN 1e-4
#define AS_PLANT_LEAK_MAX 0.5

typedef struct as_plant_fault {
	as_plant_part part;
	int index;           /* the engine, receiver or compressor, file order */
	as_plant_fault_kind kind;
	as_fault f;          /* the engine's fault; for the plant's own, its
	                        trigger and duration (and a leak's kg/s in
	                        value) */
} as_plant_fault;

typedef struct as_plant_fault_info {
	int id;
	as_plant_fault pf;
	/* the plant's own: its state on the plant's clock (s); an engine's:
	 * its state in that engine's start, or, with in_start 0, waiting
	 * for the engine's next start */
	int in_start;
	as_fault_state state;
	double t_due;        /* SCHEDULED at / ARMED; NAN: awaits its event */
	double t_applied;    /* ACTIVE; NAN otherwise */
	double t_clear;      /* ACTIVE: removal time; INFINITY: until cleared */
	double leaked;       /* kg a leak has let out */
} as_plant_fault_info;

/* The plant's own fault applied or removed, as an engine's log has its
 * faults' (AS_EV_FAULT "#2 isolated", AS_EV_FAULT_CLEARED "#2 isolated
 * expired"), with the part it acted on. */
typedef struct as_plant_fault_event {
	double t;            /* s on the plant's clock */
	int id;
	as_plant_part part;  /* a receiver or a compressor */
	int index;           /* file order */
	int kind;            /* AS_EV_FAULT or AS_EV_FAULT_CLEARED */
	char text[112];
} as_plant_fault_event;

/* "receiver R1 isolated [WHEN] [for D]", "receiver R2 leak RATE [WHEN]",
 * "compressor C1 failed [WHEN]": the plant's own fault, names
 * case-insensitive, WHEN as `inject' takes it (speed and revs belong to
 * an engine: refused).  0, or -1 with what is wrong and what is
 * allowed (a did-you-mean for a name). */
int as_plant_fault_parse(const as_plant *p, const char *text,
                         as_plant_fault *out, char *err, size_t errlen);
/* The engine's fault in `inject' words for engine i (its cylinders, "after"
 * from its clock now). */
int as_plant_engine_fault_parse(const as_plant *p, int i, const char *text,
                                as_plant_fault *out, char *err,
                                size_t errlen);
/* Add it: an engine's goes to that engine's start (not yet pressed, or
 * under way and its time not past) and to each later start of it; the
 * plant's own are refused in a plant of one engine (it runs its engine's
 * own air plant).  Its id, or -1 with why. */
int as_plant_fault_add(as_plant *p, const as_plant_fault *pf, char *err,
                       size_t errlen);
/* Remove fault id (-1: all, with every engine's faults in its start),
 * its effect undone now.  The number removed, or -1 when no such id. */
int as_plant_fault_clear(as_plant *p, int id, char *err, size_t errlen);
int as_plant_fault_count(const as_plant *p);
/* The i-th (0-based, in id order); -1 out of range. */
int as_plant_fault_at(const as_plant *p, int i, as_plant_fault_info *out);
/* "isolated", "leak 0.05 kg/s", "failed", or the engine's fault's words. */
void as_plant_fault_describe(const as_plant_fault *pf, char *buf,
                             size_t len);
/* The plant's own faults' events logged since the plant was made (a
 * reset plant begins again); the k-th (0-based, in time order) into out,
 * 0, or -1 when out of range or no longer kept (the last 64 are). */
int as_plant_fault_event_count(const as_plant *p);
int as_plant_fault_event_at(const as_plant *p, int k,
                            as_plant_fault_event *out);
/* s on the plant's clock at engine i's clock zero (its last start
 * button): an engine's event at t was at this + t on the plant's, where
 * its faults' events merge with the plant's own. */
double as_plant_engine_clock(const as_plant *p, int i);
/* The name of the part it acts on ("G2", "R1", "C1"). */
const char *as_plant_fault_part_name(const as_plant *p,
                                     const as_plant_fault *pf);

/* The plant as a plant file whose [faults] section is p's fault table
 * now (each fault at its trigger, under its id; an "after T" kept as the
 * "at" time it became): `plant FILE' of it gives back the same faults.
 * as_plant_text: malloc'd, scenario names resolving from dir (NULL: as
 * the file named them); as_plant_save: written to path atomically, the
 * names resolving from its folder.  NULL or -1 with why. */
char *as_plant_text(const as_plant *p, const char *dir, char *err,
                    size_t errlen);
int as_plant_save(const as_plant *p, const char *path, char *err,
                  size_t errlen);

/* What acts now on the plant's air. */
int as_plant_receiver_isolated(const as_plant *p, int r);
double as_plant_receiver_leak(const as_plant *p, int r);  /* kg/s set */
int as_plant_compressor_failed(const as_plant *p, int c);

#endif
