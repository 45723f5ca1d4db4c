/*
 * plant_impl.h - the body of the plant description (plant_file.c loads
 * it, plant_save.c writes it, plant.c simulates it).
 */
#ifndef AS_SIM_PLANT_IMPL_H
#define AS_SIM_PLANT_IMPL_H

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
};

/* The synchronisation interval when the file gives none. */
#define PLANT_SYNC_DEFAULT 0.05

/* Join dir and name ("" dir or an absolute name: name alone). */
void plant_join(const char *dir, const char *name, char *out, size_t len);

/* The plant simulation (plant.c; plant_image.c lays it out as bytes).
 * Its plain part is everything after the owned pointers. */
typedef struct plant_recv {
	double m, temp;          /* kg, K */
} plant_recv;

struct as_plant {
	as_plant_desc *d;        /* owned copy */
	as_sim *sim[AS_PLANT_MAX_ENGINES];
	int order[AS_PLANT_MAX_ENGINES]; /* engines by name */
	int coupled;             /* more than one engine */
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
	int comp_on[AS_PLANT_MAX_COMPRESSORS];
	unsigned comp_full[AS_PLANT_MAX_COMPRESSORS];
	double r_gas, kappa, p_atm, rho_atm;
	as_plant_books books;
	plant_faults faults;      /* plant_faults.c */
};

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
void plant_seam_boundary(as_sim *s, double mass, double temp, double vol);
double plant_seam_mass(const as_sim *s);     /* kg in its bottle */
double plant_seam_air(const as_sim *s);      /* kg its starter drew */
double plant_seam_time(const as_sim *s);     /* s on its clock */
/* The air's constants of the engine's parameters. */
void plant_seam_air_consts(const as_sim *s, double *r_gas, double *kappa,
                           double *p_atm, double *rho_atm);

#endif
