/*
 * plant_rules.h - the class rules checked on a plant by simulation: the
 * figures rules.h's table asks for (each engine's consecutive starts
 * alone from the receivers as filled, the plant's consecutive starts in
 * the worst order of its engines, the emergency generator's from its own
 * receivers), measured by starting the plant's engines one after another
 * with the compressors off; and the least main receiver volume that makes
 * every line of the table pass (`size --plant').
 *
 * Every figure is a real start on a private copy of the plant: nothing
 * here touches a caller's simulation.  Deterministic: the same plant
 * gives the same figures to the bit.  Nothing prints.
 */
#ifndef AIRSTART_PLANT_RULES_H
#define AIRSTART_PLANT_RULES_H

#include <stddef.h>

#include "airstart/campaign.h"
#include "airstart/ensemble.h"
#include "airstart/plant.h"
#include "airstart/rules.h"

/* The most starts one sequence runs before it counts as enough (a huge
 * receiver would otherwise run for minutes): a figure at the cap reads
 * "at least" this many. */
#define AS_PLANT_RULES_MAX_STARTS 200

typedef struct as_plant_figures {
	int n_engines;
	/* per engine: consecutive starts alone (rules.h's figure) */
	int starts[AS_PLANT_MAX_ENGINES];
	/* per engine: Pa gauge, its least starting pressure on the receivers
	 * it draws on (campaign.h's search, on their volume as one); a start
	 * from below it is not made (it counts as the first that fails) */
	double p_least[AS_PLANT_MAX_ENGINES];
	/* per engine: kg its first start alone took from the receivers */
	double air_first[AS_PLANT_MAX_ENGINES];
	/* the plant's consecutive starts from the main receivers, the
	 * engines in the order that gives the fewest, and that order: each
	 * engine its own count of starts (as_rules_starts_needed) in turn,
	 * the whole pattern repeated until a start fails */
	int plant_starts;
	int worst_order[AS_PLANT_MAX_ENGINES];  /* engine indices, pattern */
	int n_order;                            /* engines in the pattern */
	int orders_tried;
	long sims;                              /* starts simulated, in all */
} as_plant_figures;

/* Measure f for plant d under its rules (as_plant_desc_rules).  decide
 * != 0 stops each sequence once it has the starts its line needs (enough
 * to decide pass or fail: size --plant's bisection; a figure then reads
 * at most the need); 0: to the first failure, at most
 * AS_PLANT_RULES_MAX_STARTS.  interrupt (NULL:
 * never) is read before each start.  Returns 0, -1 with a message, or
 * AS_CAMPAIGN_INTERRUPTED (f then incomplete). */
int as_plant_figures_sim(const as_plant_desc *d, int decide,
                         const as_interrupt_flag *interrupt,
                         as_plant_figures *f, char *err, size_t errlen);

/* The table of d's rules against figures f (rules.h), the receivers,
 * compressors and charge time read from d: a receiver only emergency
 * generators draw on is theirs, a compressor that charges only those is
 * theirs. */
int as_plant_rules_table(const as_plant_desc *d, const as_plant_figures *f,
                         as_rules_table *t, char *err, size_t errlen);

/* ---- size --plant ---- */

typedef struct as_plant_size {
	int found;           /* 1: volume meets every line */
	double volume;       /* m3 per main receiver, the least found (the
	                        bisection's upper end) */
	double v_lo;         /* m3: the bisection's lower end (fails) */
	/* the line that fails just below the volume (its `what'), or, when
	 * nothing was found, the line no volume meets */
	char deciding[AS_RULES_WHAT_MAX];
	/* the largest volume the charge-time line allows, m3 per receiver
	 * (INFINITY: no charge-time line can fail) */
	double v_charge_max;
	/* why nothing was found (found 0), one sentence */
	char why[200];
	int evaluations;     /* volumes simulated */
	int interrupted;
	long sims;
} as_plant_size;

#define AS_PLANT_SIZE_TOL 0.002   /* relative width of the bisection */
#define AS_PLANT_SIZE_V_MAX 100.0 /* m3 per receiver: searched up to */

/* 1 when receiver r is a main one (an engine other than an emergency
 * generator draws on it): size --plant sizes those. */
int as_plant_main_receiver(const as_plant_desc *d, int r);

/* d with every main receiver's volume set to v (m3): a copy (NULL out of
 * memory). */
as_plant_desc *as_plant_desc_with_volume(const as_plant_desc *d, double v);

/* The least volume, every main receiver equal, that makes every line of
 * the table pass.  Returns 0 (s says whether one was found and why
 * not), -1 with a message, or AS_CAMPAIGN_INTERRUPTED (interrupt, NULL:
 * never, read before each start). */
int as_plant_size_run(const as_plant_desc *d,
                      const as_interrupt_flag *interrupt, as_plant_size *s,
                      char *err, size_t errlen);

/* The same for each member of an ensemble (ensemble.h): member i's draw
 * applied to every engine's scenario (one catalogue for the whole
 * plant).  volume[i] the member's volume, INFINITY when none was found;
 * o->interrupt stops it as as_ens_size_run.
 * out->volume is malloc'd (as_ens_size_free frees it). */
int as_plant_size_ensemble(const as_plant_desc *d, const as_ens_opts *o,
                           as_ens_size *out, char *err, size_t errlen);

#endif
