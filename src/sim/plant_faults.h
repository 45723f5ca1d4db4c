/*
 * plant_faults.h - the plant's fault table inside struct as_plant (plain
 * data: a copy or an image of the plant carries it) and the hooks through
 * which the plant's clock (plant.c) and its air (plant_air.c) see it.
 */
#ifndef AS_SIM_PLANT_FAULTS_H
#define AS_SIM_PLANT_FAULTS_H

#include <stdio.h>

#include "airstart/plant_faults.h"

typedef struct plant_fslot {
	int id;
	as_plant_fault pf;
	/* the plant's own (an engine's lives in its engine's table) */
	as_fault_state state;
	double t_due, t_applied, t_clear;   /* s on the plant's clock */
	double leaked;           /* kg */
	unsigned ev_logged;      /* bit k: event k logged since it was added
	                            (or last applied) */
	int cond_prev;           /* a condition as last seen */
	int fired;               /* times applied */
} plant_fslot;

/* The plant's own faults' log: the last PLANT_FEV_MAX of them kept, a
 * ring (an engine's fault events live in that engine's own log). */
#define PLANT_FEV_MAX 64

typedef struct plant_faults {
	int n, next_id;          /* next_id 0: not yet chosen */
	plant_fslot slot[AS_PLANT_MAX_FAULTS];
	/* each receiver's gauge pressure at the last time the faults were
	 * stepped, and its rate over the interval before (Pa, Pa/s): where
	 * a condition on it will come true (plant_faults_dt) */
	double t_seen;
	double pg_seen[AS_PLANT_MAX_RECEIVERS], dpg[AS_PLANT_MAX_RECEIVERS];
	int nev;                 /* events logged since the plant was made */
	as_plant_fault_event ev[PLANT_FEV_MAX];  /* event k at k % MAX */
	/* events of each engine's log already looked at */
	int ev_seen[AS_PLANT_MAX_ENGINES];
} plant_faults;

/* A fault a plant file prepares (its [faults] section: ID = WORDS),
 * added with its id to every plant made from the description
 * (as_plant_new), as a scenario's prepared faults are to every start. */
typedef struct plant_prepared {
	int id;
	as_plant_fault pf;
} plant_prepared;

struct as_plant;
struct as_plant_desc;

/* plant_fault_file.c: a fault in the words a plant file keeps it by
 * ("engine G2 misfire 3 at 2 s", "receiver R1 leak 0.01 kg/s when bottle
 * < 25 bar"), which plant_fault_read reads back as the same fault; the
 * length written (as snprintf). */
int plant_fault_words(const struct as_plant_desc *d, const as_plant_fault *pf,
                      char *buf, size_t len);
/* Those words against description d, its clock at now (s, for "after"):
 * 0, or -1 with what is wrong and what is allowed. */
int plant_fault_read(const struct as_plant_desc *d, double now,
                     const char *text, as_plant_fault *out, char *err,
                     size_t errlen);
/* The receiver's or compressor's fault ("receiver R1 isolated ...")
 * against d: as_plant_fault_parse on a description. */
int plant_fault_parse_desc(const struct as_plant_desc *d, double now,
                           const char *text, as_plant_fault *out, char *err,
                           size_t errlen);
/* The description's [faults] section (nothing when it prepares none). */
void plant_faults_write(FILE *fp, const struct as_plant_desc *d);
/* 1 when a and b prepare the same faults under the same ids. */
int plant_faults_same(const struct as_plant_desc *a,
                      const struct as_plant_desc *b);
/* The description's prepared faults added to p, a plant just made from
 * it, each under its id.  0, or -1 with why. */
int plant_faults_prepare(struct as_plant *p, char *err, size_t errlen);

/* Apply what is due at the plant's time, remove what expired, after the
 * engines' new events; 1 when what acts on the air changed. */
int plant_faults_step(struct as_plant *p);
/* The receivers' pressures taken as they stand now, no rate yet: the
 * first fault of an empty table begins watching from here. */
void plant_faults_watch(struct as_plant *p);
/* The interval dt cut short at the next time a fault applies or
 * expires. */
double plant_faults_dt(const struct as_plant *p, double dt);
/* The receivers engine i draws on now (its manifold less the isolated). */
unsigned plant_faults_draws(const struct as_plant *p, int i);
/* The receivers compressor c charges now; 0 when it has failed. */
unsigned plant_faults_charges(const struct as_plant *p, int c);
/* The leaks' kg over dt added to out[r] (and to the books' leaks). */
void plant_faults_leaks(struct as_plant *p, double dt, double *out);
/* Engine i was made afresh as s (its start button): its faults put in s
 * and its event log read from the beginning.  0, or -1 with why. */
int plant_faults_engine_made(struct as_plant *p, int i, as_sim *s,
                             char *err, size_t errlen);
/* Engine i with every receiver it draws on isolated: the manifold behind
 * the shut valves, its receivers' volume at the room's pressure (kg, K,
 * m^3). */
void plant_faults_dead_group(const struct as_plant *p, int i, double *m,
                             double *temp, double *v);
/* plant_faults.c, for plant_fault_when.c: a slot of the plant's own
 * applied now, scheduled at its trigger afresh, removed (k-th). */
void plant_fslot_activate(struct as_plant *p, plant_fslot *sl);
void plant_fslot_schedule(struct as_plant *p, plant_fslot *sl);
void plant_fslot_remove(plant_faults *t, int k);
/* A fault of the plant's own applied (cleared 0) or removed (cleared 1,
 * why "expired" or "cleared") now: logged. */
void plant_fslot_log(struct as_plant *p, const plant_fslot *sl, int cleared,
                     const char *why);
/* The faults of from put afresh into to, a plant of the same description
 * at rest (a reset): each with its id, scheduled from its trigger again,
 * as a single engine's prepared faults are at each start.  0, or -1 with
 * why. */
int plant_faults_carry(struct as_plant *to, const struct as_plant *from,
                       char *err, size_t errlen);
/* Engine i's cylinders (its scenario's engine.cylinders). */
struct as_plant_desc;
int plant_desc_cylinders(const struct as_plant_desc *d, int i);
/* The table read back from an image is sound for description d: 0, or
 * -1 with why. */
struct as_plant_desc;
int plant_faults_valid(const plant_faults *t, const struct as_plant_desc *d,
                       double now, char *why, size_t len);

#endif
