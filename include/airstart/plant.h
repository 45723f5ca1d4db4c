/*
 * plant.h - a ship's starting-air plant: several engines, each an engine
 * of its own scenario, on shared receivers charged by compressors, the
 * manifold saying which engine draws on which receivers.
 *
 * Two values: the plant description (as_plant_desc: what a plant file
 * says, loaded, saved, copied) and the plant simulation (as_plant: every
 * engine's as_sim and the shared receivers, advanced on one clock).
 * Every function that can fail returns NULL or -1 and writes one message
 * to err ("FILE:LINE: what is wrong; what is allowed"), and changes
 * nothing.  Nothing here prints, exits or keeps global state.
 */
#ifndef AIRSTART_PLANT_H
#define AIRSTART_PLANT_H

#include <stddef.h>
#include "airstart/scenario.h"
#include "airstart/sim.h"

/* What an engine is for: the class rules ask a different number of
 * consecutive starts of each (rules.h takes this enum). */
#include "airstart/plant_role.h"   /* as_plant_role */

/* "genset", "prop-reversible", "prop-clutched", "emergency"; NULL out of
 * range. */
const char *as_plant_role_name(as_plant_role r);
/* The role named (one of the names above), or -1. */
int as_plant_role_parse(const char *name);

#define AS_PLANT_MAX_ENGINES 16
#define AS_PLANT_MAX_RECEIVERS 8
#define AS_PLANT_MAX_COMPRESSORS 8
#define AS_PLANT_NAME_MAX 16

/* What a plant file says, one record per section.  SI units. */
typedef struct as_plant_receiver {
	char name[AS_PLANT_NAME_MAX];
	double volume;       /* m^3 */
	double pressure;     /* Pa gauge, as filled */
	double temperature;  /* K, as filled (and the room's) */
} as_plant_receiver;

typedef struct as_plant_compressor {
	char name[AS_PLANT_NAME_MAX];
	double rate;         /* m^3/s of free air */
	double cut_in;       /* Pa gauge: starts when a receiver it charges
	                        falls below */
	double cut_out;      /* Pa gauge: a receiver is charged to */
	unsigned charges;    /* bit r: receiver r (0-based, file order) */
} as_plant_compressor;

#define AS_PLANT_MAX_SETS 32
typedef struct as_plant_engine {
	char name[AS_PLANT_NAME_MAX];
	as_plant_role role;
	char scenario[512];  /* the file as the plant file names it */
	unsigned draws;      /* bit r: receiver r, through the manifold */
	int nsets;           /* the per-engine overrides, `set' syntax */
	char sets[AS_PLANT_MAX_SETS][160];
} as_plant_engine;

typedef struct as_plant_desc as_plant_desc;

/* Load a plant file: every engine's scenario (relative to the plant
 * file's folder) loaded and its overrides set.  NULL with "FILE:LINE:
 * what; what is allowed" in err. */
as_plant_desc *as_plant_desc_load(const char *path, char *err,
                                  size_t errlen);
/* The same from text, path naming it in messages and giving the folder
 * its scenario names resolve in (a snapshot keeps the text). */
as_plant_desc *as_plant_desc_parse(const char *text, const char *path,
                                   char *err, size_t errlen);
as_plant_desc *as_plant_desc_dup(const as_plant_desc *d);
/* The class rules the plant is held to: its file's [rules] section over
 * the default set (rules.h). */
const struct as_rules *as_plant_desc_rules(const as_plant_desc *d);
void as_plant_desc_free(as_plant_desc *d);
/* The plant as a plant file (malloc'd, NUL-terminated): its scenarios
 * named so they resolve from dir (NULL: as the file named them), which
 * loads back as the same plant. */
char *as_plant_desc_text(const as_plant_desc *d, const char *dir);
/* Write the text to path (atomically), its scenario names rewritten to
 * resolve from path's folder.  0, or -1 with a message. */
int as_plant_desc_save(const as_plant_desc *d, const char *path,
                       char *err, size_t errlen);
/* Nonzero when a and b describe the same plant: the same records and
 * every engine's scenario holding the same parameters. */
int as_plant_desc_same(const as_plant_desc *a, const as_plant_desc *b);

const char *as_plant_desc_name(const as_plant_desc *d);
const char *as_plant_desc_path(const as_plant_desc *d);
/* s: the synchronisation interval of the plant's clock (plant.sync) */
double as_plant_desc_sync(const as_plant_desc *d);
int as_plant_desc_engines(const as_plant_desc *d);
int as_plant_desc_receivers(const as_plant_desc *d);
int as_plant_desc_compressors(const as_plant_desc *d);
/* The i-th record in file order, NULL out of range. */
const as_plant_engine *as_plant_desc_engine(const as_plant_desc *d, int i);
const as_plant_receiver *as_plant_desc_receiver(const as_plant_desc *d,
                                                int i);
const as_plant_compressor *as_plant_desc_compressor(const as_plant_desc *d,
                                                    int i);
/* The engine's scenario, its overrides set (owned by d). */
const as_scenario *as_plant_desc_scenario(const as_plant_desc *d, int i);
/* Index of the engine named name (case-insensitive), or -1. */
int as_plant_desc_find(const as_plant_desc *d, const char *name);

/*
 * The plant simulation: one as_sim per engine and the receivers, on one
 * clock (plant.c says how they are coupled).
 */
typedef struct as_plant as_plant;

/* A plant at rest, receivers as filled, compressors in auto. */
as_plant *as_plant_new(const as_plant_desc *d, char *err, size_t errlen);
as_plant *as_plant_dup(const as_plant *p);
void as_plant_free(as_plant *p);
const as_plant_desc *as_plant_desc_of(const as_plant *p);

/* The running plant as bytes for a snapshot file (malloc'd, *len set;
 * NULL out of memory), and back onto its description d (the image does
 * not hold it): the same build only, every field checked; NULL with why.
 * What reads back continues bit for bit. */
void *as_plant_image(const as_plant *p, size_t *len);
as_plant *as_plant_from_image(const as_plant_desc *d, const void *img,
                              size_t len, char *err, size_t errlen);

/* Press engine i's start button (the interlocks as the button asks
 * them).  0, or -1 with why. */
int as_plant_start(as_plant *p, int i, char *err, size_t errlen);
/* Blow engine i's manifold through on air (as_sim_blow_through), made
 * afresh as the start button makes it.  0, or -1 with why. */
int as_plant_blow_through(as_plant *p, int i, char *err, size_t errlen);
/* Advance the whole plant by seconds. */
as_status as_plant_run(as_plant *p, double seconds, char *err,
                       size_t errlen);
/* Advance until every engine started has its outcome and its release
 * valve shut (at most AS_RUN_MAX_S). */
as_status as_plant_run_outcome(as_plant *p, char *err, size_t errlen);
double as_plant_time(const as_plant *p);      /* s */
/* Engine i's simulation, NULL out of range. */
const as_sim *as_plant_sim(const as_plant *p, int i);
/* Receiver r now: gauge pressure (Pa), temperature (K), mass (kg). */
void as_plant_receiver_state(const as_plant *p, int r, double *pg,
                             double *temp, double *mass);
/* Compressor c delivers now. */
int as_plant_compressor_running(const as_plant *p, int c);

/* The plant's air books since as_plant_new: kg out of the receivers,
 * kg the compressors put in, and kg drawn by each engine's starter and
 * lost to each engine's leaks, summed. */
typedef struct as_plant_books {
	double receivers_lost;
	double compressed;
	double starters;
	double leaks;
} as_plant_books;
void as_plant_books_get(const as_plant *p, as_plant_books *out);

#endif
