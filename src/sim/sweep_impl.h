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
	char spec[512];             /* as given, for a shard file's header */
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
	as_sweep_row_fn row_fn;     /* each row in run order, as done; NULL */
	void *row_ud;
	int shard_k, shard_n;       /* run rows i with i % n == k - 1; 1/1 */
	long nrows;                 /* rows of the last run (this shard's) */
	sweep_row *rows;
};

/* Shard K/N holds the rows i = K-1, K-1+N, K-1+2N, ... of the whole sweep:
 * its row j is the sweep's row sweep_global(sw, j). */
static inline long
sweep_global(const as_sweep *sw, long j)
{
	return sw->shard_k - 1 + j * sw->shard_n;
}

/* Rows of shard k of n in a sweep of total rows. */
static inline long
sweep_shard_rows(long total, int k, int n)
{
	return total > k - 1 ? (total - k) / n + 1 : 0;
}

/* The parameters of row i: fills row->value / row->pick (grid point from
 * i / repeat, the last grid parameter fastest; draws from stream i) and
 * returns the seed its campaign uses. */
uint64_t sweep_row_values(const as_sweep *sw, long i, sweep_row *row);
/* Free the results of the last run. */
void sweep_rows_free(as_sweep *sw);
/* A shard file's text for the value of parameter k in row (the display
 * unit, 17 significant digits; a word as CSV), the same when written by
 * a shard and when a merge checks a row against its own draws. */
void sweep_shard_value(const as_sweep *sw, int k, const sweep_row *row,
                       char *buf, size_t len);

/* What the shard writer (sweep_shard.c) and the merge (sweep_merge.c)
 * share: the first words of a shard file, a numeric metric's place in
 * as_metrics by name (NULL: not a numeric metric), a check that every
 * metric has a place (0, or -1 with why), the fingerprint of a scenario,
 * and the column line. */
#define SHARD_MAGIC "# airstart sweep shard"
double *shard_metric_slot(as_metrics *m, const char *name);
int shard_metrics_known(char *err, size_t errlen);
uint64_t shard_fingerprint(const as_scenario *sc);
int shard_columns(const as_sweep *sw, char *buf, size_t len);
/* Fields of a row line; a campaign row's columns after its parameters. */
int shard_ncols(const as_sweep *sw);
#define SHARD_CAMPAIGN_COLS "starts_ok,starts,air_used_kg,air_used_m3," \
	"bottle_start_bar,bottle_end_bar,start_success,start_air_used_kg," \
	"start_t_fuel_on_s"
#define SHARD_N_CAMPAIGN_COLS 9
/* Set one swept parameter on sc (si for a numeric one, word[pick] for a
 * word) without the checks between parameters: a row's values may fit
 * together only once all are set, and sweep_check_row then checks them. */
int sweep_set_param(as_scenario *sc, const sweep_param *p, double si,
                    int pick, char *err, size_t errlen);
int sweep_check_row(const as_scenario *sc, char *err, size_t errlen);

#endif
