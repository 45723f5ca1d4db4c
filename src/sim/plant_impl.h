/*
 * plant_impl.h - the body of the plant description (plant_file.c loads
 * it, plant_save.c writes it, plant.c simulates it).
 */
#ifndef AS_SIM_PLANT_IMPL_H
#define AS_SIM_PLANT_IMPL_H

#include <stdatomic.h>

#include "airstart/plant.h"
#include "airstart/pms.h"
#include "airstart/rules.h"
#include "model/params.h"
#include "sim/plant_faults.h"

struct as_plant_desc {
	char name[64];
	char path[AS_PATH_MAX];  /* the file it was read from (messages) */
	char dir[AS_PATH_MAX];   /* its folder: scenario names resolve here */
	double sync;             /* s */
	int ne, nr, nc;
	as_plant_engine eng[AS_PLANT_MAX_ENGINES];
	as_plant_receiver rcv[AS_PLANT_MAX_RECEIVERS];
	as_plant_compressor cmp[AS_PLANT_MAX_COMPRESSORS];
	as_scenario *sc[AS_PLANT_MAX_ENGINES]; /* owned, overrides set */
	as_rules rules;          /* [rules]: the class rules it is held to */
	as_pms pms;              /* [pms]: the blackout sequence (pms.h) */
	int nfaults;             /* [faults]: prepared (plant_faults.h) */
	plant_prepared faults[AS_PLANT_MAX_FAULTS];
};

/* plant_pms_log.c: the starts a sequence's press or blow-through made
 * afresh, kept for the session's record (a debrief lists every attempt,
 * an exercise judges every one) once a front end asks for them
 * (as_plant_keep_attempts): the oldest dropped past PLANT_KEPT.  A copy
 * of the plant keeps asking and the attempt numbers, not the starts kept
 * (a front end reads them after the command that made them); an image
 * keeps neither. */
#define PLANT_KEPT 32
typedef struct plant_attempts {
	int n;
	as_sim *sim[PLANT_KEPT];
	int engine[PLANT_KEPT], attempt[PLANT_KEPT];
	double t0[PLANT_KEPT];          /* s, the plant's time at its button */
	as_sim *pending;                /* a start copied before a press */
	double pending_t0;
	int cur[AS_PLANT_MAX_ENGINES];  /* engine i's simulation's attempt
	                                   (0: no sequence pressed it) */
	double gas_watch;               /* as_plant_gas_watch's level, set
	                                   on every engine a press makes */
} plant_attempts;
plant_attempts *plant_attempts_dup(const plant_attempts *a);
void plant_attempts_free(plant_attempts *a);

/* The synchronisation interval when the file gives none. */
#define PLANT_SYNC_DEFAULT 0.05

/* Join dir and name ("" dir or an absolute name: name alone). */
void plant_join(const char *dir, const char *name, char *out, size_t len);

/* The plant simulation (plant.c; plant_image.c lays it out as bytes).
 * Its plain part is everything after the pointers. */
typedef struct plant_recv {
	double m, temp;          /* kg, K */
} plant_recv;

/* What a plant is made from and never changes while it runs, shared by
 * every copy of it and every plant made at rest again from it
 * (plant_make.c says why): its own copy of the description, engine i's
 * scenario as the plant runs it (engines of equal scenarios sharing
 * one), and engine i at rest as the plant was made (none for a plant read
 * from an image). */
typedef struct plant_base {
	atomic_int refs;
	as_plant_desc *d;
	const as_scenario *prep[AS_PLANT_MAX_ENGINES];
	as_scenario *own[AS_PLANT_MAX_ENGINES];  /* the prep this base frees */
	as_sim *rest[AS_PLANT_MAX_ENGINES];
} plant_base;

struct as_plant {
	plant_base *base;        /* shared, a reference held */
	const as_plant_desc *d;  /* base->d */
	as_sim *sim[AS_PLANT_MAX_ENGINES];
	struct pms_run *run;     /* the sequence under way (plant_pms_seq.c),
	                            owned; NULL: none */
	plant_attempts *was;     /* owned; NULL: none kept (plant_pms_log.c) */
	int order[AS_PLANT_MAX_ENGINES]; /* engines by name */
	int coupled;             /* more than one engine */
	/* engine intervals copied from an engine in step (plant.c,
	 * sim_twin.c), and stepped: what the sharing saves, for the bench
	 * and the tests */
	long copied, stepped;
	double t;
	/* s: the plant's time at engine i's clock zero (its last start
	 * button: each press makes the engine afresh, as the REPL's start
	 * does, so its metrics count from the button) */
	double t0[AS_PLANT_MAX_ENGINES];
	plant_recv r[AS_PLANT_MAX_RECEIVERS];
	/* the last interval, for the midpoint boundary (plant.c): its length,
	 * and per engine the air of its receivers at its start and what the
	 * engine drew in it */
	double prev_dt;
	double prev_gm[AS_PLANT_MAX_ENGINES], prev_drawn[AS_PLANT_MAX_ENGINES];
	/* kg: engine i's bottle air and its starter's at the plant's time
	 * t, on the bottle it was last given; an engine's clock may run up
	 * to a step ahead of the plant's between two synchronisations
	 * (plant.c), and these are what it stood at when the plant's clock
	 * passed */
	double m_at[AS_PLANT_MAX_ENGINES], a_at[AS_PLANT_MAX_ENGINES];
	int comp_on[AS_PLANT_MAX_COMPRESSORS];
	unsigned comp_full[AS_PLANT_MAX_COMPRESSORS];
	double r_gas, kappa, p_atm, rho_atm;
	as_plant_books books;
	plant_faults faults;      /* plant_faults.c */
};

/* plant_make.c: a base for d, its engines at rest made when at_rest
 * (NULL with why); a reference more, one less (the last frees it).
 * plant_base_sim: engine i on bottle bt (NULL: full) from its prepared
 * scenario, sharing like's model (NULL: an earlier engine's of the same
 * scenario file) when it is the one the scenario builds.
 * plant_from_base: a plant at rest, its receivers as filled, its engines
 * copies of b's at rest (NULL out of memory). */
plant_base *plant_base_new(const as_plant_desc *d, int at_rest, char *err,
                           size_t errlen);
plant_base *plant_base_ref(plant_base *b);
void plant_base_unref(plant_base *b);
as_sim *plant_base_sim(const plant_base *b, int i, const as_bottle *bt,
                       const as_sim *like, char *err, size_t errlen);
as_plant *plant_from_base(plant_base *b);

/* plant_pms_seq.c: the sequence under way, copied with its plant and
 * freed with it. */
struct pms_run *plant_pms_run_dup(const struct pms_run *b);
void plant_pms_run_free(struct pms_run *b);
/* plant_pms_image.c: the sequence as bytes in its plant's image (NULL
 * out of memory), and back onto plant p, whose engines are read (NULL
 * with why). */
void *plant_pms_run_image(const struct pms_run *b, size_t *len);
struct pms_run *plant_pms_run_from_image(const as_plant *p, const void *img,
                                         size_t len, char *err,
                                         size_t errlen);

/* plant_air.c: the compressors' switches and their air into each
 * receiver over dt (kg, in[r]); the receivers after the interval, out[r]
 * kg drawn from each, in[r] put in. */
void plant_compressors(as_plant *p, double dt, double *in);
void plant_receivers_step(as_plant *p, const double *out, const double *in,
                          double dt);

/* plant_seam.c: the one place the plant reaches into an engine's state.
 * The engine's bottle (Y_MASS, Y_TEMP, p.tank_volume) is set to the
 * receivers it draws on, as one, before each synchronisation interval;
 * what it holds after says what the engine drew. */
void plant_seam_boundary(as_sim *s, double mass, double temp, double vol,
                         double rate);
double plant_seam_mass(const as_sim *s);     /* kg in its bottle */
double plant_seam_air(const as_sim *s);      /* kg its starter drew */
double plant_seam_time(const as_sim *s);     /* s on its clock */
/* The bottle's and the starter's air (kg) at time t of its clock, inside
 * its last step: 0, or -1 outside it (sim_probe). */
/* plant.c: the plant run on by seconds as as_plant_run, its engines free
 * to run a step past each synchronisation but none past bound (>= the
 * end; the end itself when the end is a stop: then every engine's clock
 * is the plant's there). */
as_status plant_advance(as_plant *p, double seconds, double bound,
                        char *err, size_t errlen);
/* plant.c: whether engine i's clock is the plant's (it may run up to a
 * step ahead between synchronisations). */
int plant_engine_on_clock(const as_plant *p, int i);
/* plant.c: every engine brought to the clock of the one furthest ahead,
 * the plant's with them (the end of a sequence that left one ahead). */
as_status plant_catch_up(as_plant *p, char *err, size_t errlen);
/* plant.c: engine i, its clock at the plant's, marked there (m_at,
 * a_at), as made, pressed or given a blow-through. */
void plant_engine_at_clock(as_plant *p, int i);
int plant_seam_probe(const as_sim *s, double t, double *mass, double *air);
/* Run on to the first step's end past t (its clock), landing on nothing
 * the run asks before land. */
as_status plant_seam_run_past(as_sim *s, double t, double land, char *err,
                              size_t errlen);
/* Whether the engine may run past a synchronisation: in a start, up to
 * its outcome (the PMS judges an outcome at the plant's time), not in a
 * blow-through (nor, so, as one ends), nor at rest (a press or a command
 * finds it at the plant's time). */
int plant_seam_free_running(const as_sim *s);
/* kg/s: the others' flow its bottle follows (plant_seam_boundary) */
double plant_seam_rate(const as_sim *s);
/* The air's constants of the engine's parameters. */
void plant_seam_air_consts(const as_sim *s, double *r_gas, double *kappa,
                           double *p_atm, double *rho_atm);

#endif
