/*
 * sensitivity.h - which parameter matters: one-at-a-time changes of each
 * parameter by a fraction up and down, and the change of one measure of
 * the start (any metric of a start, or the starts the receivers hold),
 * sorted by the larger swing, as an engineer's tornado table.
 */
#ifndef AIRSTART_SENSITIVITY_H
#define AIRSTART_SENSITIVITY_H

#include <stddef.h>

#include "airstart/campaign.h"
#include "airstart/scenario.h"
#include "airstart/sobol.h"

#define AS_SENS_MAX 32
/* Points across each parameter's range, 1 - by .. 1 + by evenly, the two
 * ends and the value as set among them: enough to see whether the metric
 * is smooth there, a start costing milliseconds. */
#define AS_SENS_PTS 9
#define AS_SENS_MID (AS_SENS_PTS / 2)   /* the point that is the base */
#define AS_SENS_JUMPS 3

/* A parameter of the table, or one of the two catalogue scales: the
 * starter's torque and its air flow, the largest uncertainty of the model
 * (thesis 5.2), varied by scaling the catalogue's table. */
#define AS_SENS_TORQUE "starter.torque_scale"
#define AS_SENS_FLOW "starter.flow_scale"

typedef struct as_sens_row {
	char param[48];
	char base[48];       /* its value as 'show' prints it, with unit */
	char low[48], high[48];  /* the values tried, with unit */
	double m_low, m_high;    /* the measure there; NAN: not reached */
	double swing;        /* max |m - base measure| of the two; NAN */
	char note[96];       /* why a side was not tried (out of range,
	                        zero), or "" */
	/* -- the points across the range (issue 20) -- */
	char unit[16];       /* the parameter's display unit; "" a scale */
	double v_base;       /* its value as set in that unit (a scale: 1) */
	double f[AS_SENS_PTS];   /* the factors tried, 1 - by .. 1 + by */
	double v[AS_SENS_PTS];   /* the parameter there, in unit */
	double m[AS_SENS_PTS];   /* the measure there; NAN not reached or not
	                            tried; m[AS_SENS_MID] the base's */
	int dir_low, dir_high;   /* -1 lower, +1 higher than the base, 0 the
	                            same to the 6 digits the table prints
	                            (no change); the ends' */
	int smooth;          /* 1: close to a line or a parabola over the
	                        range, no jump; 0 not (shape says how) */
	int monotone;        /* 1: never turns back over the range */
	int jump;            /* 1: a step far larger than the others */
	int njump;           /* such steps, the largest AS_SENS_JUMPS kept */
	double jump_v_lo[AS_SENS_JUMPS], jump_v_hi[AS_SENS_JUMPS];
	                     /* each lies between these values of the
	                        parameter (in unit, narrowed by bisection) */
	double jump_size[AS_SENS_JUMPS]; /* the measure's change across it */
	char shape[320];     /* the shape in words when not smooth, else "" */
} as_sens_row;

typedef struct as_sensitivity {
	char metric[48];
	char unit[16];
	double by;           /* the fraction, 0.1 for 10 % */
	double m_base;       /* the measure at the scenario as it is */
	int n;
	as_sens_row row[AS_SENS_MAX];   /* largest swing first */
	int sims;            /* simulated starts */
} as_sensitivity;

/* 1 when a and b print the same in the %.6g the table uses (both NAN
 * too): a change too small to be shown is no change. */
int as_sens_same_printed(double a, double b);

/* The shape of measures m[0..n) at evenly spaced points (NAN: not
 * reached), into r's smooth, monotone, jump, njump and shape (a few
 * words, which the caller completes): a jump is a step more than 4 times
 * the median step (and beyond the printed digits); not smooth is a jump,
 * a measure not reached at some points, or a parabola's least-squares fit
 * missing a point by more than a quarter of the range.  The jumps' steps
 * (step j: between points j and j + 1; the largest, in order along the
 * range) go to
 * at[0..AS_SENS_JUMPS); returns their count. */
int as_sens_shape(const double *m, int n, as_sens_row *r, int *at);

/* The parameters varied when none are named. */
extern const char *const as_sens_default_params[];

/* Vary each of params[0..n) (n 0: the defaults) by +-by (0 < by < 1) in
 * copies of sc, with sc's prepared faults, and measure metric: a metric
 * name of as_metric_get ("air_used_kg", "t_fuel_on_s", "overshoot_rpm")
 * from one start at the scenario's bottle, or "starts" (the starts the
 * receivers hold from full, as_starts_remaining).  0, or -1 with a
 * message (an unknown metric or parameter, a word metric, a base start
 * that does not reach the measure). */
int as_sensitivity_run(const as_scenario *sc, const char *metric,
                       const char *const *params, int n, double by,
                       as_sensitivity *out, char *err, size_t errlen);

/* ---- variance-based indices over the ensemble's bounds ---------------- */

typedef struct as_sens_sobol_opts {
	int n;                /* Saltelli's rows: n (k + 2) starts */
	uint64_t seed;        /* of the sample and the bootstrap */
	int threads;          /* <= 0: one per core; the answers are the same */
	const as_interrupt_flag *interrupt;  /* NULL: never */
	as_progress_fn progress;  /* starts done of all, from this thread */
	void *ud;
} as_sens_sobol_opts;

typedef struct as_sens_sobol {
	char metric[48];
	char unit[16];
	int k;                /* inputs: the parameters with a stated bound */
	char param[AS_SOBOL_MAX_K][48];
	double half[AS_SOBOL_MAX_K];     /* the bound, +-half of the value */
	int rank[AS_SOBOL_MAX_K];        /* rank[0]: the input of largest ST */
	char unbounded[256];  /* parameters asked with no stated bound, ", "
	                         between, not in the indices; "" none */
	as_sobol s;           /* the indices, in param order */
	int sims;             /* starts simulated */
	int no_value;         /* rows left out: a start of theirs did not
	                         reach the measure */
} as_sens_sobol;

/* The first-order and total indices of metric (as for
 * as_sensitivity_run) over the bounds the ensemble states
 * (as_ens_bounds): each of params[0..n) that has one, uniform on its
 * +-half (n 0: every bound of the table); a parameter without a bound is
 * named in unbounded.  The starts run on the ensemble's pool; each is
 * the same whatever the threads, so the indices are.  0, -1 with a
 * message (none of params has a bound, a bad metric or N, a model that
 * does not vary), or AS_CAMPAIGN_INTERRUPTED (nothing is estimated). */
int as_sens_sobol_run(const as_scenario *sc, const char *metric,
                      const char *const *params, int n,
                      const as_sens_sobol_opts *o, as_sens_sobol *out,
                      char *err, size_t errlen);

#endif
