/*
 * sweep_impl.h - the body of as_sweep, shared by the spec parser
 * (sweep_spec.c), the parallel runner (sweep.c) and the CSV and summary
 * writer (sweep_out.c).
 */
#ifndef AS_SIM_SWEEP_IMPL_H
#define AS_SIM_SWEEP_IMPL_H

#include "airstart/campaign.h"
#include "airstart/params.h"

#define SWEEP_MAX_PARAMS 8
#define SWEEP_MAX_VALUES 10000      /* points of one grid or list */
#define SWEEP_MAX_ROWS 1000000L
#define SWEEP_WORD 64               /* a word value (control.mode) */

typedef enum sweep_kind {
	SWEEP_LIST = 0,   /* values given one by one */
	SWEEP_GRID,       /* A..B/N */
	SWEEP_UNIFORM,    /* uniform(A,B) */
	SWEEP_NORMAL      /* normal(MU,SD) */
} sweep_kind;

typedef struct sweep_param {
	const as_param_info *info;  /* canonical parameter */
	sweep_kind kind;
	int numeric;                /* values in SI; else words */
	int n;                      /* values of a list or grid */
	double *si;                 /* n SI values (numeric lists, grids) */
	char (*word)[SWEEP_WORD];   /* n words (other lists) */
	double a, b;                /* uniform [a, b) or normal mu, sd; SI */
	char column[96];            /* CSV header: NAME_UNIT or NAME */
} sweep_param;

typedef struct sweep_row {
	int done;                   /* finished (ran, or failed to) */
	int failed;                 /* could not run: err says why */
	char err[256];
	double value[SWEEP_MAX_PARAMS]; /* SI value used, numeric params */
	int pick[SWEEP_MAX_PARAMS];     /* index into word[], word params */
	as_metrics m;               /* single-start sweeps */
	as_campaign c;              /* campaign sweeps; owned */
} sweep_row;

struct as_sweep {
	as_scenario *base;
	int nparams;
	sweep_param par[SWEEP_MAX_PARAMS];
	int repeat;
	int campaign;               /* rows are campaigns with co */
	as_campaign_opts co;
	uint64_t seed;
	int threads, threads_used;
	const as_interrupt_flag *interrupt; /* front end's; or NULL */
	long nrows;                 /* rows of the last run */
	sweep_row *rows;
};

/* The parameters of row i: fills row->value / row->pick (grid point from
 * i / repeat, the last grid parameter fastest; draws from stream i) and
 * returns the seed its campaign uses. */
uint64_t sweep_row_values(const as_sweep *sw, long i, sweep_row *row);
/* Free the results of the last run. */
void sweep_rows_free(as_sweep *sw);
/* Set one swept parameter on sc (si for a numeric one, word[pick] for a
 * word) without the checks between parameters: a row's values may fit
 * together only once all are set, and sweep_check_row then checks them. */
int sweep_set_param(as_scenario *sc, const sweep_param *p, double si,
                    int pick, char *err, size_t errlen);
int sweep_check_row(const as_scenario *sc, char *err, size_t errlen);

#endif
