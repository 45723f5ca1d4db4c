/*
 * campaign.h - the campaigns that measure the starting concepts: one start
 * from rest, consecutive starts from one bottle, several control modes
 * compared revolution by revolution, class-rule sizing of the bottle, and
 * parameter sweeps run in parallel.
 *
 * Everything here runs real simulations (as_sim) on copies of the caller's
 * scenario, which is never changed.  Nothing prints: results come back in
 * structs and a front end formats them.  Pressures are gauge.  Units are SI
 * unless a field's name or comment says otherwise (metrics keep the units
 * their names carry).  Every function that can fail returns -1 and writes
 * one message to err, and leaves its result empty (safe to free).
 *
 * Interrupting: a front end's flag (set by its SIGINT handler) given in the
 * options is attached to every simulation a campaign makes.  Once it is
 * set, the run in progress stops between two integrator steps, no new one
 * begins, and the function returns AS_CAMPAIGN_INTERRUPTED with what had
 * completed in its result (and a message in err saying how much that is);
 * the result is freed as usual.
 */
#ifndef AIRSTART_CAMPAIGN_H
#define AIRSTART_CAMPAIGN_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include "airstart/scenario.h"
#include "airstart/sim.h"
#include "airstart/metrics.h"

/* Returned besides 0 and -1 when the interrupt flag stopped the work. */
#define AS_CAMPAIGN_INTERRUPTED 1

/* ---- one start ------------------------------------------------------ */

typedef struct as_start_result {
	as_metrics m;          /* final: the release valve has closed */
	double p_start;        /* Pa gauge, bottle before the start button */
	double temp_start;     /* K, bottle before the start */
	double p_end;          /* Pa gauge, bottle when the run ended */
	double temp_end;       /* K, bottle when the run ended */
	double crank_angle;    /* rad, initial angle of cylinder 1 */
	long steps;            /* integrator steps */
	as_bottle left;        /* the bottle it leaves for the next start */
	double reset_loss_kg;  /* kg the reset to tank.temperature between
	                          starts takes out (0: temperature kept) */
} as_start_result;

/* Start the engine from rest with scenario sc and run to the outcome and
 * on until the release valve has closed, so the air used is complete,
 * asked of the one predicate as the start button would be
 * (as_sim_try_start, the low-air level sc's least starting pressure).
 * Returns 0 (the start may have failed, see out->m.success, or been
 * refused, out->m.started 0 and the refusal in out->m.reason) or -1 when
 * the simulation could not be made or run. */
int as_start_once(const as_scenario *sc, as_start_result *out,
                  char *err, size_t errlen);

/* ---- the least starting pressure ------------------------------------ */

/* The least bottle pressure (Pa gauge) from which the air does its part
 * of a start of sc: the starter breaks the shaft away, purges and brings
 * the engine to fuel-on (what the gas does after fuel-on is not the
 * air's, and does not move it), everything else as in sc (mode, bottle
 * volume and temperature, crank angle; not the faults a front end
 * injects into its simulations): found by bisection of starts run to
 * fuel-on, to within 0.05 bar between 0 and the larger of tank.pressure
 * and 40 bar, about 12 starts (some tens of milliseconds).  *pa is
 * INFINITY when no start reaches fuel-on even at the top.  Returns 0, or
 * -1 with a message when a simulation could not be made or run. */
#define AS_LEAST_START_TOL 5000.0   /* Pa: 0.05 bar */
int as_least_start_pressure(const as_scenario *sc, double *pa, char *err,
                            size_t errlen);

/* The same, kept in sc for its present parameters (the bottle pressure
 * aside, which the search does not depend on): computed on the first call
 * after any change, returned at once after that.  Simulations made from
 * sc, or from a copy of it with the same parameters, take it as their
 * low-air alarm level (see enum as_alarm in sim.h).  Returns as above. */
int as_scenario_least_start(as_scenario *sc, double *pa, char *err,
                            size_t errlen);

/* ---- the studies and the interlocks --------------------------------- */

/* Make sc ready for a study's starts to meet the low-air interlock as the
 * start button does: with interlock.low_air on, its least starting
 * pressure found and kept (as_scenario_least_start; simulations made
 * from sc afterwards take it as their low-air level).  0, or -1 with a
 * message.  The campaign, size, sweep and starts-remaining functions
 * call it on their own copies. */
int as_study_prepare(as_scenario *sc, char *err, size_t errlen);

/* One line for a study's output saying how its count meets the low-air
 * interlock (on: where it refuses, with the level in bar when with_level
 * and sc knows it, i.e. after as_study_prepare; without it for a study
 * whose starts each have their own level, as size's volumes do; off:
 * that starts are counted to the first failure), written like snprintf,
 * with no newline. */
int as_study_interlock_note(const as_scenario *sc, int with_level,
                            char *buf, size_t len);

/* ---- starts remaining ------------------------------------------------ */

/*
 * "Starts remaining": how many more starts the air plant holds, counted
 * as the start button would give them: consecutive whole starts on
 * private simulations, each from the plant the one before left (the
 * thesis's rule between starts: the end pressure at tank.temperature),
 * the compressor off (what the receivers hold, not what they will), each
 * asked of the one predicate (as_sim_try_start), until one fails, one is
 * refused by the low-air interlock (on: below the least starting
 * pressure plus interlock.low_air_margin) or AS_MAX_STARTS_LEFT held.
 * The interlocks the operator clears by hand (turning gear, a pending
 * blow-through, a latched shutdown, the attempts count) are left clear:
 * the count is of the air.  required is air.starts_required.  A few
 * starts: some tens of milliseconds.  0, or -1 with a message (then
 * out->starts is -1).  The dashboard, the trainee's panel and `air' all
 * read this one count (as_sim_starts_remaining).
 */
#define AS_MAX_STARTS_LEFT 50
typedef struct as_starts_left {
	int starts;          /* -1: unknown */
	double left_pa;      /* Pa gauge the next start would draw on after
	                        them */
	double least_pa;     /* the least starting pressure, Pa gauge;
	                        INFINITY: no pressure starts the engine */
	double refuse_pa;    /* Pa gauge below which the low-air interlock
	                        refuses a start; NAN when it is off */
	as_start_verdict next; /* what ends the count: the next start
	                        FAILS, is REFUSED, or SUCCEEDS (the cap) */
	int required;        /* air.starts_required */
} as_starts_left;
/* From one receiver at from_pa (Pa gauge), full otherwise. */
int as_starts_remaining(as_scenario *sc, double from_pa, as_starts_left *out,
                        char *err, size_t errlen);
/* From the whole air plant as b holds it (two receivers: both, as the
 * selector and the switch-over would use them); left_pa is then the
 * pressure the next start would draw on. */
int as_starts_remaining_plant(as_scenario *sc, const as_bottle *b,
                              as_starts_left *out, char *err,
                              size_t errlen);
/* From the plant of the session's simulation s as it stands now (its
 * receivers as as_sim_bottle gives them), or, s NULL, from sc's full
 * plant: what every view of a session shows (sc is the session's
 * scenario; its least starting pressure is kept in it). */
int as_sim_starts_remaining(as_scenario *sc, const as_sim *s,
                            as_starts_left *out, char *err, size_t errlen);

/* ---- consecutive starts (Sections 6.7.1, 6.8.3) --------------------- */

typedef enum as_angle_mode {
	AS_ANGLE_FIXED = 0,    /* every start at engine.crank_angle */
	AS_ANGLE_RANDOM        /* drawn uniformly on [0, 720) deg per start */
} as_angle_mode;

/*
 * Between two starts the receiver, cooled by the expansion, is taken one
 * of three ways:
 *  - by default as the thesis's Section 6.7.1 does: the next start from
 *    the pressure the last one left, at the scenario's tank.temperature.
 *    It is a warming at constant pressure, so it loses air mass (the
 *    warmer air at that pressure is less); a live session's starts take
 *    the bottle the same way (as_sim_bottle);
 *  - held cold (keep_temperature): the next start at once, from the end
 *    pressure and temperature;
 *  - rested (rest_s > 0): the engine stopped, the plant run on at rest
 *    for rest_s as the model has it (constant mass unless the compressor
 *    charges; warming as the receiver's heat exchange with the room
 *    gives), the next start from the state it then has.
 */
typedef struct as_campaign_opts {
	int keep_temperature;  /* 0: every start at the scenario's
	                          tank.temperature (as the thesis did);
	                          1: at the previous start's end temperature */
	double rest_s;         /* s, > 0: rest this long between starts
	                          (keep_temperature then implied); 0: none */
	as_angle_mode angle;
	uint64_t seed;         /* for AS_ANGLE_RANDOM; start k uses stream k */
	int max_starts;        /* stop after this many starts, >= 1 */
	const as_interrupt_flag *interrupt; /* NULL: never interrupted */
} as_campaign_opts;

typedef struct as_campaign {
	int n;                 /* starts run */
	int starts_ok;         /* successful starts (all before the failure) */
	int failed;            /* 1: the last start failed; 0: max_starts */
	int sims;              /* simulations made: one per start */
	long steps;            /* integrator steps of all starts */
	double air_used_kg;    /* air of all starts, kg */
	double air_used_m3;    /* the same at atmospheric density, m^3 */
	double reset_loss_kg;  /* kg lost to the resets between starts */
	as_start_result *starts; /* n entries, start k+1 at index k; owned */
	int interrupted;       /* 1: stopped by the flag; n starts completed */
	int refused;           /* 0, or the number of the start an interlock
	                          refused (as the start button would): the
	                          count ends before it */
	int refused_by;        /* then its as_interlock_id (-1: none) */
	char refused_why[256]; /* and the button's words */
} as_campaign;

/* Fixed angle, seed 1, end temperature reset, at most 100 starts, no
 * interrupt flag. */
void as_campaign_opts_default(as_campaign_opts *o);

/* From the bottle of sc, start after start until one fails, one is
 * refused by an interlock (out->refused) or max_starts have run, each
 * from rest at the previous start's end pressure (the thermal rule as
 * above).  Every start is asked of the one predicate (as_sim_try_start),
 * with the interlocks as sc sets them: with interlock.low_air on a start
 * from below the least starting pressure plus the margin is refused, as
 * at the start button.  out is overwritten; free it with
 * as_campaign_free.  Interrupted: the starts before the one in progress,
 * out->interrupted set. */
int as_campaign_run(const as_scenario *sc, const as_campaign_opts *o,
                    as_campaign *out, char *err, size_t errlen);
/* Free what a campaign holds and zero it; a zeroed struct is fine. */
void as_campaign_free(as_campaign *c);

/* ---- compare modes turn by turn ------------------------------------- */

#define AS_COMPARE_MAX 8       /* modes side by side */
#define AS_COMPARE_DIFF_MAX 32 /* differing parameters kept */

typedef struct as_compare {
	int nmodes;            /* columns: modes, or configurations */
	char mode[AS_COMPARE_MAX][32];   /* each column's label */
	char kind[16];         /* what the columns are: "mode", "design" */
	int nrevs;             /* rows 0..nrevs; row 0 is the start button */
	as_sample *rows;       /* (nrevs + 1) * nmodes samples; owned */
	unsigned char *valid;  /* same shape: 0 once a mode had ended */
	as_metrics metrics[AS_COMPARE_MAX]; /* final for each ended mode */
	int max_revs;          /* revolutions asked for */
	int interrupted;       /* 1: stopped by the flag after nrevs rows */
	/* the parameters whose values are not the same in every column, in
	 * table order, so that a table or a report says how the designs
	 * differ (modes: control.mode alone) */
	int ndiff;             /* kept: at most AS_COMPARE_DIFF_MAX */
	int ndiff_all;         /* that differ in all */
	int diff[AS_COMPARE_DIFF_MAX];   /* their index in as_param_at */
	/* design m's value of diff[k] as as_scenario_format writes it, in
	 * the display unit with the unit ("1.5 m3") */
	char diff_value[AS_COMPARE_DIFF_MAX][AS_COMPARE_MAX][48];
} as_compare;

/* Run sc once per control.mode value in modes[] (any names the parameter
 * table accepts), each as its own as_sim, advanced one crankshaft
 * revolution at a time until all have reached their outcome or max_revs
 * revolutions (1..100000).  A mode that ends inside revolution k has its
 * row k at the outcome and no rows after it.  Free with as_compare_free. */
int as_compare_run(const as_scenario *sc, int nmodes,
                   const char *const modes[], int max_revs,
                   const as_interrupt_flag *interrupt, as_compare *out,
                   char *err, size_t errlen);
/* The same for n configurations of the engine and its plant (designs
 * that differ in parameters, or scenario files), labelled labels[] (at
 * most 31 characters shown), each as its scenario has it, mode
 * included; kind names the columns in messages ("design"). */
int as_compare_run_scenarios(int n, const as_scenario *const scs[],
                             const char *const labels[], const char *kind,
                             int max_revs,
                             const as_interrupt_flag *interrupt,
                             as_compare *out, char *err, size_t errlen);
/* Sample of mode m after rev revolutions, NULL when that mode had ended. */
const as_sample *as_compare_at(const as_compare *c, int rev, int m);
void as_compare_free(as_compare *c);

/* ---- class-rule sizing ---------------------------------------------- */

/* The narrowest bisection asked for: 1 ml.  Far finer than any bottle is
 * sized, and far above a double's resolution at the volumes tried (a
 * tolerance of 1e-15 m3 never narrowed and ran without end). */
#define AS_SIZE_TOL_MIN 1e-6   /* m3 */

typedef struct as_size_opts {
	int starts;            /* N consecutive successful starts, >= 1 */
	double p_from;         /* Pa gauge initial bottle; NAN: sc's */
	double tol;            /* m3, bisection stops at this width,
	                          >= AS_SIZE_TOL_MIN */
	double v_max;          /* m3, bracket limit (100, the table's max) */
	as_campaign_opts campaign; /* max_starts is set to starts */
} as_size_opts;

/* A volume the search tried and what it gave: the successful starts in
 * a row, at most the N asked (the campaign stops there). */
typedef struct as_size_probe {
	double volume;         /* m3 */
	int starts;
} as_size_probe;

#define AS_SIZE_PROBES 64

typedef struct as_size_result {
	int found;             /* 0: even v_max gives fewer than N starts */
	double volume;         /* m3, smallest volume found giving N starts */
	double volume_fail;    /* m3, largest tried that does not; 0 if none
	                          (volume - volume_fail <= tol when found) */
	int starts_at_max;     /* when !found: starts that v_max gives */
	int campaigns;         /* campaigns run (bracketing and bisection) */
	long sims;             /* simulations run in all */
	int interrupted;       /* 1: stopped by the flag (campaign.interrupt);
	                          found is 0, the counts are what completed */
	int nprobes;           /* the campaigns tried, in the order run (the
	                          first AS_SIZE_PROBES), for a plot */
	as_size_probe probe[AS_SIZE_PROBES];
} as_size_result;

/* N = 1, scenario pressure, 1 litre, 100 m3, default campaign. */
void as_size_opts_default(as_size_opts *o, int starts);

/* Bisection on the real campaign for the smallest tank.volume that gives
 * o->starts successful consecutive starts: bracket from the scenario's
 * volume (halving down to 1 litre, or doubling up to v_max), then halve
 * the bracket until it is at most tol wide.  Assumes more volume never
 * gives fewer starts. */
int as_size_run(const as_scenario *sc, const as_size_opts *o,
                as_size_result *out, char *err, size_t errlen);

/* ---- sweeps ----------------------------------------------------------- */

typedef struct as_sweep as_sweep;

/* Progress of a sweep: done of total runs finished.  Called in the thread
 * that called as_sweep_run, never from a worker. */
typedef void (*as_progress_fn)(void *ud, int done, int total);

typedef struct as_sweep_summary {
	int runs;              /* rows */
	int starts;            /* starts run (runs, or all campaign starts) */
	int ok;                /* successful starts */
	double success_rate;   /* ok / starts */
	double air_kg[3];      /* quantiles 5, 50, 95 % of air used per start
	                          made (a refused one drew none); NAN: none */
	int n_fuel_on;         /* starts that reached fuel-on */
	double t_fuel_on_s[3]; /* quantiles over those; NAN when none */
	double starts_ok[3];   /* campaign sweeps: quantiles of starts_ok */
} as_sweep_summary;

/* A sweep over copies of sc (copied now). NULL only when out of memory. */
as_sweep *as_sweep_new(const as_scenario *sc);
void as_sweep_free(as_sweep *sw);

/* Add one varied parameter, "NAME=SPEC" with SPEC one of
 *   A..B/N           N points from A to B inclusive (N >= 1)
 *   A,B,C            a list (any values `set' takes, words included)
 *   uniform(A,B)     drawn per run, uniform on [A, B)
 *   normal(MU,SD)    drawn per run, clipped to the parameter's range
 * Numbers may carry a unit ("15bar"); a unit after the spec, separated by
 * a blank ("15..30/6 bar"), applies to bare numbers, which are otherwise
 * in the parameter's display unit.  Whole-number parameters are rounded.
 * Every grid and list value is checked against the parameter's range. */
int as_sweep_add(as_sweep *sw, const char *spec, char *err, size_t errlen);
/* N starts (or campaigns) per grid point, >= 1; default 1. */
int as_sweep_set_repeat(as_sweep *sw, int n);
/* Each run a consecutive-start campaign with o instead of one start. */
void as_sweep_set_campaign(as_sweep *sw, const as_campaign_opts *o);
/* Run r draws from a generator seeded with (seed, r); default seed 1. */
void as_sweep_set_seed(as_sweep *sw, uint64_t seed);
/* Worker threads; <= 0: one per online core.  Results do not depend on
 * it. */
void as_sweep_set_threads(as_sweep *sw, int threads);
/* The front end's interrupt flag (NULL: none): once set, workers take no
 * new row and the rows running stop. */
void as_sweep_set_interrupt(as_sweep *sw, const as_interrupt_flag *flag);

/* Row j of the run (0 .. as_sweep_rows - 1, this shard's numbering) is
 * finished, and so is every row before it: the front end may write it
 * now (as_sweep_csv_row), so a long sweep's rows stream out in run order
 * while the later ones run.  Called in the thread that called
 * as_sweep_run, never from a worker, once per row, in order; a row that
 * failed to run and the rows after it are never given.  A nonzero return
 * (the rows could not be written) stops the sweep as an interrupt does. */
typedef int (*as_sweep_row_fn)(void *ud, long j);
void as_sweep_set_row_fn(as_sweep *sw, as_sweep_row_fn fn, void *ud);

/* Rows the sweep will have: grid points times repeat; -1 when too many. */
long as_sweep_count(const as_sweep *sw);
/* Run every row.  progress may be NULL.  Returns 0, or -1 with the error
 * of the lowest-numbered row that failed to run.  Interrupted: the rows
 * are cut to the longest run of completed ones from row 0 (as_sweep_rows
 * tells how many), so what follows reads as a shorter sweep. */
int as_sweep_run(as_sweep *sw, as_progress_fn progress, void *ud,
                 char *err, size_t errlen);

/* CSV of the results (after as_sweep_run): the header, then row i (0..),
 * each with its newline, written like snprintf (returns the length the
 * whole line needs).  Columns: each varied parameter as NAME_UNIT in its
 * display unit (NAME for words and dimensionless ones), then the metrics
 * (single starts) or starts_ok, starts, air_used_kg, air_used_m3,
 * bottle_start_bar, bottle_end_bar (campaigns). */
int as_sweep_csv_header(const as_sweep *sw, char *buf, size_t len);
int as_sweep_csv_row(const as_sweep *sw, long i, char *buf, size_t len);
/* Metrics of single-start row i (NULL for campaigns or out of range). */
const as_metrics *as_sweep_metrics(const as_sweep *sw, long i);
void as_sweep_summarize(const as_sweep *sw, as_sweep_summary *out);
/* Grid points of the last run (every combination of the list and grid
 * values, each run `repeat' times; drawn parameters vary inside a point),
 * the summary of point g (0 ..) alone, and its values as
 * "control.mode=pid tank.pressure=20 bar" (display units; empty when no
 * parameter is on a list or grid), written like snprintf. */
int as_sweep_points(const as_sweep *sw);
void as_sweep_summarize_point(const as_sweep *sw, int g, as_sweep_summary *out);
int as_sweep_point_label(const as_sweep *sw, int g, char *buf, size_t len);
/* Worker threads the last run used. */
int as_sweep_threads_used(const as_sweep *sw);
/* The figures a summary states with their uncertainty: every numeric
 * metric per start (a campaign sweep's starts_ok per run first, then the
 * metrics over every start of every campaign); their count, figure c's
 * name (the CSV column, unit in it: air_used_kg, gas_peak_lel_pct) like
 * snprintf, and its unit as units.c spells it ("" a count). */
int as_sweep_stat_count(const as_sweep *sw);
int as_sweep_stat_name(const as_sweep *sw, int c, char *buf, size_t len);
const char *as_sweep_stat_unit(const as_sweep *sw, int c);
/* Figure c over point g's runs (g < 0: every run), sorted ascending, the
 * unreached (NAN) and the starts the interlocks refused left out: *n of
 * them, in an array the caller frees (NULL: out of memory). */
double *as_sweep_stat_sorted(const as_sweep *sw, int g, int c, long *n);
/* The p-quantile of sorted[0..n) by linear interpolation between order
 * statistics (Hyndman and Fan type 7, R's and NumPy's default); NAN for
 * n 0.  The point the summary states; as_quantile_interval its bounds. */
double as_sweep_quantile(const double *sorted, long n, double p);
/* Figure c's p-quantile over point g and its 95 % interval (stats.h;
 * both NAN when too few values).  Returns the values it rests on, or -1
 * out of memory. */
int as_sweep_stat_quantile(const as_sweep *sw, int g, int c, double p,
                           double *q, double *lo, double *hi);

/*
 * Shards: one sweep split over processes or machines.  Shard K of N runs
 * the rows i with i % N == K - 1 (interleaved, so every shard gets its
 * share of each grid region and of the slow starts), each with exactly the
 * inputs it has in the whole sweep: row i's draws come from (seed, i)
 * alone, so the same seed gives the same rows whatever N is.
 */
typedef struct as_sweep_about {
	uint64_t seed;
	int repeat;            /* runs per grid point */
	int campaign;          /* rows are campaigns */
	int max_starts;        /* of each campaign */
	int shard_k, shard_n;  /* 1/1: the whole sweep */
	long total;            /* rows of the whole sweep; -1: too many */
} as_sweep_about;
void as_sweep_info(const as_sweep *sw, as_sweep_about *out);
/* Run only shard k of n (1 <= k <= n); 0, or -1 with why. */
int as_sweep_set_shard(as_sweep *sw, long k, long n, char *err,
                       size_t errlen);
/* A shard file, for as_sweep_merge (after as_sweep_run), like snprintf:
 * the header ("# airstart sweep shard K/N", then "# seed", "# starts",
 * "# rows", "# scenario" (a fingerprint of every parameter and fault),
 * "# faults" (the text given), "# campaign max M" for a campaign sweep
 * and a "# spec" line per varied parameter, then the column line), and
 * row j (0 .. as_sweep_rows - 1) of this shard: its row number in the
 * whole sweep, each varied parameter in its display unit, then every
 * metric (campaigns: the campaign CSV's columns, then start_success,
 * start_air_used_kg and start_t_fuel_on_s, each a ';'-separated list with
 * an entry per start), numbers at 17 significant digits so that they read
 * back exactly.  The header returns -1 (and err says why) for a metric
 * this writer does not know. */
int as_sweep_shard_header(const as_sweep *sw, const char *faults, char *buf,
                          size_t len, char *err, size_t errlen);
int as_sweep_shard_row(const as_sweep *sw, long j, char *buf, size_t len);
/* (After a shard's run the CSV, summary and points functions above see its
 * own rows only, numbered from 0: what a shard means is its merge's.) */
/* Read the shard files of one sweep (any order; every shard 1..N once)
 * into a sweep over copies of sc built from their header, whose rows are
 * then the whole sweep's in order, as if it had run unsharded: the CSV,
 * summary and points functions above give what the unsharded run gives.
 * faults gets the header's faults text.  Refuses, naming FILE:LINE, a file
 * that is not a shard, shards of different sweeps, a missing or repeated
 * shard, a row out of place or not drawn as the header's sweep draws it,
 * and a truncated file.  NULL with why in err. */
as_sweep *as_sweep_merge(const as_scenario *sc, int nfiles,
                         const char *const files[], char *faults,
                         size_t flen, char *err, size_t errlen);
/* Rows of the last run's results: as_sweep_count, or fewer when it was
 * interrupted. */
long as_sweep_rows(const as_sweep *sw);

#endif
