/*
 * ensemble.h - uncertainty of an answer: a campaign, a bottle sizing or a
 * sweep run over an ensemble of copies of the scenario (faults included)
 * whose doubtful inputs (the starter catalogue's torque and flow, the
 * friction terms, the inertia, the pipe diameter) are drawn, seeded,
 * within stated bounds, and the spread of what each copy answers.
 *
 * Member i (0 .. members - 1) draws from the library's generator seeded
 * with (seed, i) alone, one uniform number per bound in table order, so a
 * member is the same whatever the member count, the thread count or the
 * order the members finish in.  Nothing prints; results come back in
 * structs that a front end formats.  Functions that can fail return -1
 * with one message in err, or AS_CAMPAIGN_INTERRUPTED (campaign.h) with
 * the members completed before the first unfinished one.
 */
#ifndef AIRSTART_ENSEMBLE_H
#define AIRSTART_ENSEMBLE_H

#include <stddef.h>
#include <stdint.h>

#include "airstart/campaign.h"
#include "airstart/scenario.h"

#define AS_ENS_MIN_MEMBERS 2      /* a spread needs two answers */
#define AS_ENS_MAX_MEMBERS 10000
#define AS_ENS_MAX_BOUNDS 16

/* One uncertain input: a parameter of the table (multiplied), or one of
 * the catalogue scales "starter.torque_scale" and "starter.flow_scale"
 * (the catalogue's table multiplied).  A member's factor is uniform on
 * [1 - half, 1 + half) around the scenario's own value. */
typedef struct as_ens_bound {
	const char *name;
	double half;          /* relative half-width, 0.1 for +-10 %; >= 0 */
	const char *why;      /* where the bound comes from, a few words */
} as_ens_bound;

/* The bounds an ensemble uses unless told otherwise, and how many. */
extern const as_ens_bound as_ens_bounds[];
int as_ens_bound_count(void);

typedef struct as_ens_opts {
	int members;          /* AS_ENS_MIN_MEMBERS .. AS_ENS_MAX_MEMBERS */
	uint64_t seed;
	const as_ens_bound *bounds;   /* NULL: as_ens_bounds */
	int nbounds;          /* of bounds (ignored when bounds is NULL) */
	int threads;          /* campaign, size: <= 0 one per core; a sweep
	                         runs its members one after another, each with
	                         the sweep's own threads */
	const as_interrupt_flag *interrupt;  /* NULL: never */
	as_progress_fn progress;  /* members done (a sweep: runs done); NULL */
	void *ud;
} as_ens_opts;

/* Seed 1, the default bounds, one thread per core, no interrupt. */
void as_ens_opts_default(as_ens_opts *o, int members);
/* 0, or -1 with what is allowed (members out of range, a bound with a
 * negative or >= 100 % half-width, an unknown name, too many bounds). */
int as_ens_check(const as_ens_opts *o, char *err, size_t errlen);
/* The bounds in use and their count. */
const as_ens_bound *as_ens_table(const as_ens_opts *o, int *n);

/* Member i's factors, one per bound, into f (AS_ENS_MAX_BOUNDS). */
void as_ens_draw(const as_ens_opts *o, int i, double *f);
/* A copy of sc with member i's factors applied (f may be NULL; else it
 * gets them).  NULL with why (a value out of its parameter's range). */
as_scenario *as_ens_member(const as_scenario *sc, const as_ens_opts *o,
                           int i, double *f, char *err, size_t errlen);

/* ---- statistics --------------------------------------------------- */

/* How many of n whole numbers take each value: bins sorted by value,
 * largest first; returns the bins used (at most maxbins; the counts then
 * hold the values seen first).  The counts add up to n. */
typedef struct as_ens_bin {
	int value;
	int count;
} as_ens_bin;
int as_ens_histogram(const int *v, int n, as_ens_bin *bins, int maxbins);

/* The nearest-rank p-quantile (0 < p <= 1) of v[0..n): the least value
 * that at least a fraction p of the values do not exceed, so always one
 * of the members' own answers (p 0.9: the value that covers 90 % of the
 * members).  NAN values are left out; INFINITY counts (a member with no
 * answer within the search).  NAN when nothing is left. */
double as_ens_quantile(const double *v, int n, double p);

/* ---- campaign --------------------------------------------------------- */

typedef struct as_ens_campaign {
	int n;                /* members completed */
	int nbounds;
	double *factor;       /* n * nbounds, member i's at i * nbounds */
	int *starts_ok;       /* successful starts of each member */
	int *starts;          /* starts each ran */
	double *air_kg;       /* all its starts' air, kg */
	double *air_per_start_kg; /* its successful starts' air over their
	                         count, kg; NAN with none */
	long sims;
	int interrupted;
} as_ens_campaign;

int as_ens_campaign_run(const as_scenario *sc, const as_campaign_opts *co,
                        const as_ens_opts *o, as_ens_campaign *out,
                        char *err, size_t errlen);
void as_ens_campaign_free(as_ens_campaign *c);

/* ---- size ------------------------------------------------------------- */

typedef struct as_ens_size {
	int n;                /* members completed */
	int nbounds;
	double *factor;       /* n * nbounds */
	double *volume;       /* m3 each found; INFINITY: not even v_max */
	int found;            /* members with a volume */
	long sims;
	int interrupted;
} as_ens_size;

int as_ens_size_run(const as_scenario *sc, const as_size_opts *so,
                    const as_ens_opts *o, as_ens_size *out, char *err,
                    size_t errlen);
void as_ens_size_free(as_ens_size *s);

/* ---- sweep ------------------------------------------------------------ */

/* Each member runs the whole sweep on its copy (a parameter the sweep
 * varies takes the sweep's values there, not the draw); then for each
 * grid point the figures its point summary gives: success rate, medians
 * of air used and time to fuel-on, and (campaign sweeps) of starts_ok. */
enum { AS_ENS_SW_SUCCESS = 0, AS_ENS_SW_AIR, AS_ENS_SW_FUEL_ON,
       AS_ENS_SW_STARTS_OK, AS_ENS_SW_NFIG };

typedef struct as_ens_sweep {
	int n;                /* members completed */
	int nbounds;
	double *factor;       /* n * nbounds */
	int points;           /* grid points of the sweep */
	double *fig;          /* n * points * AS_ENS_SW_NFIG: member i,
	                         point g, figure k at
	                         (i * points + g) * AS_ENS_SW_NFIG + k;
	                         NAN where nothing was measured */
	int interrupted;
} as_ens_sweep;

/* Called after member i's sweep has run, with sw holding its rows (for
 * a CSV of every run); a nonzero return stops the ensemble with -1 (the
 * callback has said why). */
typedef int (*as_ens_member_fn)(void *ud, int i, const double *f,
                                const as_sweep *sw);

/* sw is set up (specs, repeat, campaign, seed, threads) but for its base,
 * which is replaced by each member in turn and put back after.  Not with
 * a shard.  on_member may be NULL. */
int as_ens_sweep_run(as_sweep *sw, const as_ens_opts *o,
                     as_ens_member_fn on_member, void *ud,
                     as_ens_sweep *out, char *err, size_t errlen);
void as_ens_sweep_free(as_ens_sweep *s);
/* Figure k of member i at point g. */
double as_ens_sweep_fig(const as_ens_sweep *s, int i, int g, int k);

#endif
