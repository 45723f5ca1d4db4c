/*
 * cmd-sweep.c - `sweep PARAM=SPEC ...': parameters on a grid or drawn from
 * distributions, a start (or a campaign) per run in parallel, the rows as
 * CSV to a file and a summary here.  Progress shows on a terminal only.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/campaign.h"
#include "cli/cmd-opt.h"
#include "cli/plot-store.h"

static int swp_sweep(cmd_ctx *, int, char **);

const cmd_entry cmd_sweep_entry = {
	"sweep", NULL, "campaigns", 1, -1, "PARAM=SPEC... [OPTION...]",
	"vary parameters on a grid or at random, runs in parallel",
	swp_sweep
};

#define SWP_OPTIONS "--starts N, --campaign, --max N, --seed S, " \
	"--threads T, --csv FILE, --no-faults"

typedef struct swp_args {
	char spec[8][512];      /* PARAM=SPEC, words after it joined */
	int nspec;
	long starts, threads, seed, max;
	int campaign;
	int no_faults;          /* --no-faults: run without the prepared */
	const char *csv;        /* NULL, "-" (here) or a file */
} swp_args;

typedef struct swp_progress {
	cmd_ctx *ctx;
	int last_pct;
} swp_progress;

/* On a terminal only, and over itself: \r, never a new line per run. */
static void
swp_show_progress(void *ud, int done, int total)
{
	swp_progress *p = ud;
	int pct = total > 0 ? (int)(100L * done / total) : 100;

	if (pct == p->last_pct && done != total)
		return;
	p->last_pct = pct;
	fprintf(p->ctx->err, "\rsweep: %d of %d runs (%d %%)%s", done, total,
	        pct, done == total ? "\n" : "");
	fflush(p->ctx->err);
}

/* A word that is not an option or a new PARAM=SPEC continues the last
 * spec: a unit ("15..30/6 bar") or a split "uniform(15, 30)". */
static int
swp_spec_word(cmd_ctx *ctx, swp_args *a, const char *w)
{
	if (strchr(w, '=') != NULL) {
		if (a->nspec == 8)
			return ctx_error(ctx, "sweep: at most 8 parameters");
		snprintf(a->spec[a->nspec++], sizeof a->spec[0], "%s", w);
		return CMD_OK;
	}
	if (a->nspec == 0)
		return ctx_error(ctx, "sweep: '%s': give PARAM=SPEC, for example "
		                 "tank.pressure=15..30/6", w);
	if (strlen(a->spec[a->nspec - 1]) + strlen(w) + 2 >
	    sizeof a->spec[0])
		return ctx_error(ctx, "sweep: spec too long");
	strcat(a->spec[a->nspec - 1], " ");
	strcat(a->spec[a->nspec - 1], w);
	return CMD_OK;
}

static int
swp_parse(cmd_ctx *ctx, int argc, char **argv, swp_args *a)
{
	int i, st;

	memset(a, 0, sizeof *a);
	a->starts = 1;
	a->seed = 1;
	a->max = 100;
	for (i = 1; i < argc; i++) {
		const char *w = argv[i];

		if (strcmp(w, "--starts") == 0)
			st = cmd_opt_long(ctx, "sweep", argc, argv, &i, 1, 1000000,
			                  &a->starts);
		else if (strcmp(w, "--threads") == 0)
			st = cmd_opt_long(ctx, "sweep", argc, argv, &i, 1, 256,
			                  &a->threads);
		else if (strcmp(w, "--seed") == 0)
			st = cmd_opt_long(ctx, "sweep", argc, argv, &i, 0,
			                  2147483647L, &a->seed);
		else if (strcmp(w, "--max") == 0)
			st = cmd_opt_long(ctx, "sweep", argc, argv, &i, 1, 10000,
			                  &a->max);
		else if (strcmp(w, "--campaign") == 0)
			a->campaign = 1, st = CMD_OK;
		else if (strcmp(w, "--no-faults") == 0)
			a->no_faults = 1, st = CMD_OK;
		else if (strcmp(w, "--csv") == 0 && i + 1 < argc)
			a->csv = argv[++i], st = CMD_OK;
		else if (strncmp(w, "--", 2) == 0)
			st = ctx_error(ctx, "sweep: unknown option '%s' (or a "
			               "missing value); use " SWP_OPTIONS, w);
		else
			st = swp_spec_word(ctx, a, w);
		if (st != CMD_OK)
			return st;
	}
	if (a->nspec == 0)
		return cmd_usage(ctx, &cmd_sweep_entry);
	return CMD_OK;
}

static as_sweep *
swp_build(cmd_ctx *ctx, const swp_args *a)
{
	as_scenario *own;
	const as_scenario *sc = cmd_fault_scenario(ctx, "sweep", a->no_faults,
	                                           &own);
	as_sweep *sw = sc != NULL ? as_sweep_new(sc) : NULL;
	as_campaign_opts o;
	char err[256];

	if (sc == NULL)
		return NULL;
	as_scenario_free(own);   /* the sweep took its own copy */
	if (sw == NULL) {
		ctx_error(ctx, "sweep: out of memory");
		return NULL;
	}
	for (int i = 0; i < a->nspec; i++) {
		if (as_sweep_add(sw, a->spec[i], err, sizeof err) != 0) {
			ctx_error(ctx, "%s", err);
			as_sweep_free(sw);
			return NULL;
		}
	}
	as_sweep_set_repeat(sw, (int)a->starts);
	as_sweep_set_seed(sw, (uint64_t)a->seed);
	as_sweep_set_threads(sw, (int)a->threads);
	if (a->campaign) {
		as_campaign_opts_default(&o);
		o.max_starts = (int)a->max;
		as_sweep_set_campaign(sw, &o);
	}
	if (as_sweep_count(sw) < 0) {
		ctx_error(ctx, "sweep: too many runs (at most 1000000)");
		as_sweep_free(sw);
		return NULL;
	}
	return sw;
}

/* Every row, to fp or (fp NULL) to the command output.  0 or -1. */
static int
swp_write_csv(cmd_ctx *ctx, const as_sweep *sw, FILE *fp)
{
	char line[8192];
	long n = as_sweep_rows(sw);

	for (long i = -1; i < n; i++) {
		if (i < 0)
			as_sweep_csv_header(sw, line, sizeof line);
		else
			as_sweep_csv_row(sw, i, line, sizeof line);
		if (fp == NULL)
			ctx_printf(ctx, "%s", line);
		else if (fputs(line, fp) == EOF)
			return -1;
	}
	return 0;
}

static int
swp_csv_file(cmd_ctx *ctx, const as_sweep *sw, const char *path)
{
	FILE *fp;
	int bad;

	if (strcmp(path, "-") == 0)
		return swp_write_csv(ctx, sw, NULL) == 0 ? CMD_OK : CMD_ERROR;
	fp = fopen(path, "w");
	if (fp == NULL)
		return ctx_error(ctx, "sweep: cannot write %s", path);
	bad = swp_write_csv(ctx, sw, fp) != 0;
	bad |= fclose(fp) != 0;
	if (bad)
		return ctx_error(ctx, "sweep: writing %s failed", path);
	return CMD_OK;
}

static void
swp_quantiles(cmd_ctx *ctx, const char *name, const double q[3],
              const char *unit)
{
	if (isnan(q[1]))
		ctx_printf(ctx, "%-12s  -\n", name);
	else
		ctx_printf(ctx, "%-12s  q5 %.6g  q50 %.6g  q95 %.6g%s%s\n", name,
		           q[0], q[1], q[2], *unit ? " " : "", unit);
}

static void
swp_summary(cmd_ctx *ctx, const as_sweep *sw, const swp_args *a)
{
	as_sweep_summary s;

	as_sweep_summarize(sw, &s);
	ctx_printf(ctx, "sweep: %d runs, %d starts%s, seed %ld\n", s.runs,
	           s.starts, a->campaign ? " (campaigns)" : "", a->seed);
	ctx_printf(ctx, "success rate  %.1f %% (%d of %d starts)\n",
	           100.0 * s.success_rate, s.ok, s.starts);
	if (a->campaign)
		swp_quantiles(ctx, "starts_ok", s.starts_ok, "");
	swp_quantiles(ctx, "air_used_kg", s.air_kg, "kg");
	swp_quantiles(ctx, "t_fuel_on_s", s.t_fuel_on_s, "s");
	ctx_printf(ctx, "%-12s  %d of %d starts\n", "fuel-on", s.n_fuel_on,
	           s.starts);
}

/* A median or "-" when nothing was measured. */
static void
swp_median(char *buf, size_t len, double q50, const char *unit)
{
	if (isnan(q50))
		snprintf(buf, len, "-");
	else
		snprintf(buf, len, "%.4g%s%s", q50, *unit ? " " : "", unit);
}

/*
 * What a sweep is for is comparing its points: a line per mode and grid
 * point with its success rate and medians, after the pooled figures.  A
 * long grid shows its first SWP_MAX_POINTS lines; the CSV has every run.
 */
#define SWP_MAX_POINTS 100

static void
swp_points(cmd_ctx *ctx, const as_sweep *sw, const swp_args *a)
{
	int n = as_sweep_points(sw), g, w = 10;
	char label[1024], air[32], tfo[32], sok[32];
	as_sweep_summary s;

	if (n < 2)
		return;
	for (g = 0; g < n && g < SWP_MAX_POINTS; g++) {
		int l = as_sweep_point_label(sw, g, label, sizeof label);

		w = l > w ? (l < 60 ? l : 60) : w;
	}
	ctx_printf(ctx, "\n%-*s  %6s  %7s  %15s  %15s%s\n", w, "grid point",
	           "starts", "success", "air_used_kg q50", "t_fuel_on_s q50",
	           a->campaign ? "  starts_ok q50" : "");
	for (g = 0; g < n && g < SWP_MAX_POINTS; g++) {
		as_sweep_point_label(sw, g, label, sizeof label);
		as_sweep_summarize_point(sw, g, &s);
		swp_median(air, sizeof air, s.air_kg[1], "kg");
		swp_median(tfo, sizeof tfo, s.t_fuel_on_s[1], "s");
		swp_median(sok, sizeof sok, s.starts_ok[1], "");
		ctx_printf(ctx, "%-*s  %6d  %5.1f %%  %15s  %15s", w, label,
		           s.starts, 100.0 * s.success_rate, air, tfo);
		if (a->campaign)
			ctx_printf(ctx, "  %14s", sok);
		ctx_printf(ctx, "\n");
	}
	if (n > SWP_MAX_POINTS)
		ctx_printf(ctx, "... and %d more grid points: every run is in "
		           "--csv\n", n - SWP_MAX_POINTS);
}

static int
swp_sweep(cmd_ctx *ctx, int argc, char **argv)
{
	swp_progress prog = { ctx, -1 };
	as_sweep *sw;
	swp_args a;
	char err[256];
	int st, show;

	if ((st = swp_parse(ctx, argc, argv, &a)) != CMD_OK)
		return st;
	if ((sw = swp_build(ctx, &a)) == NULL)
		return CMD_ERROR;
	show = ctx->interactive && ctx->source == NULL && !ctx->quiet &&
	       isatty(fileno(ctx->err));
	as_sweep_set_interrupt(sw, ctx->interrupt);
	st = as_sweep_run(sw, show ? swp_show_progress : NULL, &prog, err,
	                  sizeof err);
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED) {
		as_sweep_free(sw);
		return ctx_error(ctx, "%s", err);
	}
	/* Ctrl-C: the runs that completed, and the session goes on */
	if (st != 0)
		ctx_printf(ctx, "%ssweep: %s\n", show || ctx->interactive ?
		           "\n" : "", err);
	st = a.csv != NULL ? swp_csv_file(ctx, sw, a.csv) : CMD_OK;
	if (st == CMD_OK) {
		as_scenario *own;
		const as_scenario *sc = cmd_fault_scenario(ctx, "sweep",
		                                           a.no_faults, &own);

		if (sc != NULL)
			cmd_faults_line(ctx, sc, a.no_faults, a.csv != NULL &&
			                strcmp(a.csv, "-") == 0);
		as_scenario_free(own);
		swp_summary(ctx, sw, &a);
		swp_points(ctx, sw, &a);
		plot_store_sweep(ctx, sw);
	}
	if (st == CMD_OK && show)
		ctx_printf(ctx, "(%d threads)\n", as_sweep_threads_used(sw));
	as_sweep_free(sw);
	return st;
}
