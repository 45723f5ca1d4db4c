/*
 * bench_plot.c - how long `plot hist' and `plot cdf' take on a Monte
 * Carlo of 10^5 starts (the issue asks under 0.5 s for the histogram):
 * a sweep's kept rows made up here (a spread of air used, one start in
 * fifty failed), then the figure built and drawn as SVG and as braille,
 * timed.  A benchmark, never a test: `make bench' prints it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli/ctx.h"
#include "cli/plot-cmd.h"
#include "cli/plot-store.h"
#include "plot/plot.h"

#define BENCH_ROWS 100000L

static double
ms_since(const struct timespec *a)
{
	struct timespec b;

	clock_gettime(CLOCK_MONOTONIC, &b);
	return (double)(b.tv_sec - a->tv_sec) * 1e3 +
	       (double)(b.tv_nsec - a->tv_nsec) / 1e6;
}

/* The kept rows of a sweep of one drawn parameter and air_used_kg. */
static int
fake_sweep(cmd_ctx *ctx)
{
	plot_store *ps = plot_store_get(ctx);
	unsigned s = 1;

	if (ps == NULL)
		return -1;
	ps->sw_cols = 2;
	ps->sw_params = 1;
	ps->sw_rows = BENCH_ROWS;
	ps->sw_name = calloc(2, sizeof *ps->sw_name);
	ps->sw_val = malloc((size_t)BENCH_ROWS * 2 * sizeof *ps->sw_val);
	ps->sw_text = calloc((size_t)BENCH_ROWS, sizeof *ps->sw_text);
	ps->sw_ok = malloc((size_t)BENCH_ROWS);
	if (!ps->sw_name || !ps->sw_val || !ps->sw_text || !ps->sw_ok)
		return -1;
	strcpy(ps->sw_name[0], "tank.pressure_bar");
	strcpy(ps->sw_name[1], "air_used_kg");
	for (long r = 0; r < BENCH_ROWS; r++) {
		s = s * 1103515245u + 12345u;   /* any spread will do */
		ps->sw_val[2 * r] = 25.0;
		ps->sw_val[2 * r + 1] = 3.5 + (double)(s >> 16 & 0x7fff) / 32768.0;
		ps->sw_ok[r] = r % 50 != 0;
	}
	ps->have_sweep = 1;
	return 0;
}

static void
bench(cmd_ctx *ctx, char *kind, FILE *null)
{
	char plot[] = "plot", metric[] = "air_used_kg", err[128];
	char *argv[] = { plot, kind, metric };
	plot_text_opts t = { 80, 23, 1, 0 };
	struct timespec a;
	plot_req o;
	plot_fig f;
	char *text;

	clock_gettime(CLOCK_MONOTONIC, &a);
	if (plot_build(ctx, 3, argv, &o, &f) != 0) {
		printf("plot %s: failed\n", kind);
		return;
	}
	plot_write_svg(null, &f, 800, 500);
	text = plot_render_text(&f, &t, err, sizeof err);
	printf("plot %-4s of %ld starts: %7.1f ms (built, SVG and braille; "
	       "%d points)\n", kind, BENCH_ROWS, ms_since(&a), plot_points(&f));
	free(text);
	plot_free(&f);
}

int
main(void)
{
	char err[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	FILE *null = fopen("/dev/null", "w");
	cmd_ctx ctx;
	char hist[] = "hist", cdf[] = "cdf";

	if (sc == NULL || null == NULL)
		return 1;
	ctx_init(&ctx, sc, null, null);
	if (fake_sweep(&ctx) != 0)
		return 1;
	bench(&ctx, hist, null);
	bench(&ctx, cdf, null);
	ctx_free(&ctx);
	fclose(null);
	return 0;
}
