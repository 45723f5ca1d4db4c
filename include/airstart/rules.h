/*
 * rules.h - the class rules for a ship's starting-air plant, as a value:
 * the requirement table (starts per engine role, the multi-engine
 * propulsion rule, receivers, compressors, charge time, the emergency
 * generator) with the source of every number, the arithmetic of what a
 * plant needs, and the check of simulated figures against it.
 *
 * Everything here is plain data in, plain data out: the plant is given as
 * arrays (roles, receiver volumes and pressures, compressor rates), the
 * simulated figures (consecutive starts) as numbers the plant simulation
 * measured.  Nothing prints; the front end formats the table
 * (src/cli/rules_fmt.c).  Units: SI inside (Pa gauge, m3, m3/s, s), the
 * table's lines in the unit they print in (starts, receivers, %, min).
 *
 * The default set is "DNV/IACS" (README, "The class rules"); a plant
 * file's [rules] section, or a file of its own, overrides any number and
 * its source, so a yard can enter another society's rules.
 */
#ifndef AIRSTART_RULES_H
#define AIRSTART_RULES_H

#include <stddef.h>

#include "airstart/plant_role.h"

#define AS_RULES_NAME_MAX 48
#define AS_RULES_SOURCE_MAX 96
#define AS_RULES_WHAT_MAX 64
#define AS_RULES_ENGINES_MAX 64
/* a line per engine and the plant's eight */
#define AS_RULES_LINES_MAX (AS_RULES_ENGINES_MAX + 8)

/* The numbers of a rule set; each has a key in [rules] (as_rules_key). */
typedef enum as_rule_id {
	AS_RULE_GENSET = 0,      /* starts per generator set */
	AS_RULE_REVERSIBLE,      /* starts, single reversible propulsion engine */
	AS_RULE_CLUTCHED,        /* starts, single non-reversible propulsion */
	AS_RULE_MULTI_PER_ENGINE, /* multi-engine propulsion: per engine */
	AS_RULE_MULTI_MIN,       /* ... the propulsion total at least */
	AS_RULE_MULTI_MAX,       /* ... and not more than */
	AS_RULE_EMERGENCY,       /* starts of the emergency generator */
	AS_RULE_RECEIVERS_MIN,   /* main receivers, at least */
	AS_RULE_RECEIVERS_TOL,   /* "about the same size": largest difference,
	                            fraction of the largest volume */
	AS_RULE_COMPRESSORS_MIN, /* compressors, at least */
	AS_RULE_CHARGE_TIME,     /* atmospheric to full, at most, s */
	AS_RULE_COUNT_
} as_rule_id;

/* A rule set: a plain value, copied by assignment. */
typedef struct as_rules {
	char name[AS_RULES_NAME_MAX];
	double value[AS_RULE_COUNT_];   /* SI: starts, counts, fraction, s */
	char source[AS_RULE_COUNT_][AS_RULES_SOURCE_MAX];
} as_rules;

/* The default set, "DNV/IACS". */
void as_rules_default(as_rules *r);

/* The [rules] key of a number ("starts.genset"); its source is the key
 * with ".source" after it.  NULL for an id out of range. */
const char *as_rules_key(as_rule_id id);

/* One `key = value' of [rules] (keys as in as_rules_key, KEY.source, and
 * name).  Counts take a whole number and an optional word ("3", "3
 * starts"); receivers.tolerance a fraction ("10 %", "0.1"); charge.time a
 * time ("1 h", "60 min", bare: h).  Returns 0, or -1 with a message (no
 * FILE:LINE: the caller knows the line) and r unchanged. */
int as_rules_set(as_rules *r, const char *key, const char *value,
                 char *err, size_t errlen);

/* Read the [rules] section of an INI text over r (a key not given keeps
 * r's value).  path names the text in messages, which are "PATH:LINE:
 * msg" with a "did you mean" for an unknown key.  AS_RULES_ONLY: the text
 * is a rules file, and any other section is an error; without it other
 * sections are skipped (a plant file, whose loader reads them).  A key
 * given twice is an error.  Returns 0, or -1 with the message and r
 * unchanged. */
#define AS_RULES_ONLY 1u
int as_rules_load_text(as_rules *r, const char *path, const char *text,
                       unsigned flags, char *err, size_t errlen);
/* The same from a file (read whole; at most 1 MiB). */
int as_rules_load_file(as_rules *r, const char *path, unsigned flags,
                       char *err, size_t errlen);

/* r as a [rules] section that as_rules_load_text reads back to r: every
 * number and source that differs from the default, and the name (always).
 * Returns the length it needed (as snprintf); buf may be NULL when len is
 * 0. */
size_t as_rules_write(const as_rules *r, char *buf, size_t len);

/* ---- what a plant needs ---- */

/* The starts the rules ask of a plant with these roles.  Propulsion: one
 * engine, reversible or clutched, asks its role's count; two or more ask
 * per-engine x count, clipped to [multi-min, multi-max], in all.
 * Generator sets add their count each to the same main receivers (the
 * clip is the propulsion rule's and does not take them in).  The
 * emergency generator draws on its own air and is not in the total. */
typedef struct as_rules_need {
	int n_prop, n_genset, n_emergency;
	int multi;          /* 1: the multi-engine propulsion rule applies */
	int prop_total;     /* propulsion starts, in all */
	int genset_total;   /* generator-set starts, in all */
	int main_total;     /* prop_total + genset_total: the main receivers */
} as_rules_need;

/* need from roles[0..n); per_engine (n entries, or NULL) gets the
 * consecutive starts each engine must make alone from the receivers as
 * filled: its role's count, for a multi-engine propulsion engine its
 * share of the clipped total rounded up.  Returns 0, or -1 (n out of
 * 0..AS_RULES_ENGINES_MAX, a role out of range). */
int as_rules_starts_needed(const as_rules *r, const as_plant_role *roles,
                           int n, int *per_engine, as_rules_need *need);

/* The free air, m3 at p_atm_abs and t_free_k, that fills a receiver of
 * volume_m3 from atmospheric to p_full_gauge Pa, the air in it at
 * t_recv_k when full (isothermal: t_recv_k == t_free_k gives
 * V p_full_gauge / p_atm_abs). */
double as_rules_free_air(double volume_m3, double p_full_gauge,
                         double p_atm_abs, double t_recv_k,
                         double t_free_k);

/* The largest difference between volumes v[0..n), as a fraction of the
 * largest (0 for n < 2, or for volumes not > 0: -1). */
double as_rules_size_spread(const double *v, int n);

/* ---- the plant and the check ---- */

typedef struct as_rules_receiver {
	double volume;       /* m3 */
	double p_full;       /* Pa gauge: the pressure it is charged to */
	double temp;         /* K, the air in it when full (0: t_free) */
	int emergency;       /* 1: the emergency generator's own */
} as_rules_receiver;

typedef struct as_rules_compressor {
	double rate;         /* m3/s of free air (at p_atm, t_free) */
	int emergency;       /* 1: charges only the emergency receivers */
} as_rules_compressor;

typedef struct as_rules_plant {
	int n_engines;
	const as_plant_role *roles;
	const char *const *names;   /* NULL: "engine N" */
	int n_receivers;
	const as_rules_receiver *receivers;
	int n_compressors;
	const as_rules_compressor *compressors;
	double p_atm;        /* Pa absolute (0: 101325) */
	double t_free;       /* K, free-air reference (0: 293.15) */
} as_rules_plant;

/* The seconds the non-emergency compressors take to charge the main
 * receivers from atmospheric to full: the free air of every main
 * receiver over the sum of the rates.  -1 when no compressor charges
 * them (or their rates add to 0). */
double as_rules_charge_time(const as_rules_plant *p);

/* The simulated figures: what the plant simulation measured. */
#define AS_RULES_NOT_SIMULATED (-1)
typedef struct as_rules_figures {
	/* per engine (n_engines entries, or NULL): consecutive starts of the
	 * engine alone from the receivers as filled (an emergency generator:
	 * from its own receivers); AS_RULES_NOT_SIMULATED when not measured */
	const int *starts;
	/* consecutive starts of the plant from the main receivers as filled,
	 * the engines in the order that makes the fewest */
	int plant_starts;
} as_rules_figures;

typedef enum as_rule_cmp { AS_RULE_AT_LEAST, AS_RULE_AT_MOST } as_rule_cmp;
typedef enum as_rule_verdict {
	AS_RULE_PASS, AS_RULE_FAIL, AS_RULE_UNKNOWN  /* no figure */
} as_rule_verdict;

/* "pass", "fail", "n/a" (NULL out of range): the one word every view
 * (the table, --csv, expect) prints for a verdict. */
const char *as_rule_verdict_name(as_rule_verdict v);

/* One line of the table, its numbers in `unit'; margin > 0 is to spare
 * (figure - required for AT_LEAST, required - figure for AT_MOST). */
typedef struct as_rule_line {
	char what[AS_RULES_WHAT_MAX];
	char source[AS_RULES_SOURCE_MAX];
	as_rule_id rule;     /* the number that decides it */
	int engine;          /* index into the plant, -1: the plant's */
	as_rule_cmp cmp;
	double required, figure, margin;
	const char *unit;    /* static: "starts", "receivers", "%", "min" */
	int decimals;        /* to print the numbers with */
	as_rule_verdict verdict;
} as_rule_line;

typedef struct as_rules_table {
	char rules_name[AS_RULES_NAME_MAX];
	as_rules_need need;
	int n;
	as_rule_line line[AS_RULES_LINES_MAX];
	int passed, failed, unknown;
} as_rules_table;

/* The table of plant p under rules r with figures f: a line per engine
 * (its consecutive starts), the plant total, the receivers' count and
 * sizes, the compressors' count and charge time, and, with an emergency
 * generator, its air apart.  Returns 0, or -1 with a message (a plant the
 * rules cannot read: too many engines, a role out of range, a receiver
 * not > 0 m3). */
int as_rules_check(const as_rules *r, const as_rules_plant *p,
                   const as_rules_figures *f, as_rules_table *t,
                   char *err, size_t errlen);

/* ---- the seam to the plant simulation ---- */

/* One start of a simulated sequence. */
typedef struct as_rules_start {
	int engine;          /* index into the plant */
	int ok;              /* 1: the engine ran up */
	double p_after;      /* Pa gauge in its receivers after the start */
} as_rules_start;

/* The consecutive starts of seq[0..n) before the first that fails: a
 * start fails when it did not run the engine up, or when its receivers
 * held less than p_least Pa gauge before it (p0 before the first, the
 * previous start's p_after after).  per_engine (n_engines entries, or
 * NULL) gets each engine's count among them.  Returns the count, or -1
 * for an engine index out of range. */
int as_rules_consecutive(const as_rules_start *seq, int n, double p0,
                         double p_least, int n_engines, int *per_engine);

#endif
