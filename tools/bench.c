/*
 * bench.c - `make bench': how fast and how accurately the engine runs the
 * nominal start (C26:33L9, 0.5 m3 at 24.9 bar, on/off valve, to success).
 *
 * Prints the wall time per start and the real-time factor (median of
 * several batches), what a copy of a simulation costs (a snapshot's, a
 * backtrack point's: the state only, the model shared), and the accuracy
 * check: air used and the speed trace against a run with ten times
 * tighter tolerance and ten times shorter steps.  A long lesson of live
 * starts through the command layer is tools/bench-lesson.sh; plants of
 * several engines starting at once are bench_plant.c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "airstart/campaign.h"
#include "airstart/sim.h"
#include "airstart/scenario.h"
#include "airstart/physics.h"
#include "cli/heap.h"
#include "tools/bench.h"

#define TRACE_DT 0.001
#define MAX_SAMPLES 40000

typedef struct trace_buf {
	int n;
	double speed[MAX_SAMPLES];
} trace_buf;

static void
record(void *ud, const as_sample *smp)
{
	trace_buf *tb = ud;

	if (tb->n < MAX_SAMPLES)
		tb->speed[tb->n++] = smp->speed;
}

double
bench_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static as_sim *
one_start(const as_scenario *sc, trace_buf *tb)
{
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err);

	if (!s || as_sim_start(s, err, sizeof err)) {
		fprintf(stderr, "bench: %s\n", err);
		exit(1);
	}
	if (tb)
		as_sim_set_trace(s, record, tb, TRACE_DT);
	if (as_sim_run(s, AS_RUN_OUTCOME, 0, 0, err, sizeof err) >= AS_ERR_STATE) {
		fprintf(stderr, "bench: %s\n", err);
		exit(1);
	}
	return s;
}

int
bench_cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Returns the median wall time of a start, s. */
static double
speed_bench(const as_scenario *sc)
{
	enum { BATCHES = 9, PER_BATCH = 40 };
	double per_start[BATCHES], t_sim = 0;
	long steps = 0;

	for (int b = 0; b < BATCHES; b++) {
		double t0 = bench_now();
		for (int i = 0; i < PER_BATCH; i++) {
			as_sim *s = one_start(sc, NULL);
			t_sim = as_sim_metrics(s)->t_end_s;
			steps = as_sim_steps(s);
			as_sim_free(s);
		}
		per_start[b] = (bench_now() - t0) / PER_BATCH;
	}
	qsort(per_start, BATCHES, sizeof per_start[0], bench_cmp_double);
	printf("nominal start: %.3f s simulated, %ld steps\n", t_sim, steps);
	printf("  wall time per start: median %.3f ms (min %.3f, max %.3f) "
	       "over %d batches of %d\n", per_start[BATCHES / 2] * 1e3,
	       per_start[0] * 1e3, per_start[BATCHES - 1] * 1e3, BATCHES,
	       PER_BATCH);
	printf("  real-time factor: %.0fx  (budget: 10 ms, 1000x)\n",
	       t_sim / per_start[BATCHES / 2]);
	return per_start[BATCHES / 2];
}

/* A copy of a simulation halfway through a start, and an image of it:
 * time each and their bytes (the model is shared, not copied). */
static void
copy_bench(const as_scenario *sc)
{
	enum { COPIES = 2000 };
	char err[256];
	as_sim *s = as_sim_new(sc, err, sizeof err), *d;
	double t0, per;
	size_t len = 0, blen = 0;
	void *img;

	if (!s || as_sim_start(s, err, sizeof err) ||
	    as_sim_run(s, AS_RUN_TIME, 3.0, AS_EV_COUNT, err, sizeof err) !=
	    AS_OK) {
		fprintf(stderr, "bench: %s\n", err);
		exit(1);
	}
	t0 = bench_now();
	for (int i = 0; i < COPIES; i++) {
		if ((d = as_sim_dup(s)) == NULL) {
			fprintf(stderr, "bench: out of memory\n");
			exit(1);
		}
		as_sim_free(d);
	}
	per = (bench_now() - t0) / COPIES;
	img = as_sim_image(s, &len);
	free(img);
	img = as_sim_image_on(s, sc, &blen);
	free(img);
	printf("copy of a simulation 3 s into a start: %.2f us, %.1f KB of "
	       "state with its %d events (the model shared)\n", per * 1e6,
	       (double)as_sim_state_bytes(s) / 1024.0, as_sim_event_count(s));
	printf("  its image: %.1f KB, %.1f KB beside its scenario (snapshot "
	       "file)\n", (double)len / 1024.0, (double)blen / 1024.0);
	as_sim_free(s);
}

static void
accuracy_check(as_scenario *sc)
{
	static trace_buf base, fine;
	char err[256], buf[64];
	as_scenario *f = as_scenario_dup(sc);
	as_sim *a, *b;
	double air_a, air_b, dmax = 0.0;
	int n;

	as_scenario_format(sc, "solver.rtol", buf, sizeof buf);
	printf("accuracy: default solver.rtol %s", buf);
	as_scenario_format(sc, "solver.max_step", buf, sizeof buf);
	printf(", solver.max_step %s; fine run 10x tighter and shorter\n", buf);
	{
		char v[64];
		double rtol, step;
		as_scenario_format(sc, "solver.rtol", v, sizeof v);
		rtol = atof(v);
		as_scenario_format(sc, "solver.max_step", v, sizeof v);
		step = atof(v);
		snprintf(v, sizeof v, "%.17g", rtol / 10);
		as_scenario_set(f, "solver.rtol", v, err, sizeof err);
		snprintf(v, sizeof v, "%.17g deg", step / 10);
		as_scenario_set(f, "solver.max_step", v, err, sizeof err);
	}
	a = one_start(sc, &base);
	b = one_start(f, &fine);
	air_a = as_sim_metrics(a)->air_used_kg;
	air_b = as_sim_metrics(b)->air_used_kg;
	n = base.n < fine.n ? base.n : fine.n;
	for (int i = 0; i < n; i++)
		dmax = fmax(dmax, fabs(base.speed[i] - fine.speed[i]) * AS_RPM);
	printf("  air used %.6f kg vs %.6f kg: %.4f %% (limit 0.1 %%)\n", air_a,
	       air_b, 100 * fabs(air_a - air_b) / air_b);
	printf("  speed: largest difference %.4f rpm over %d samples at %g s "
	       "(limit 0.2 rpm)\n", dmax, n, TRACE_DT);
	printf("  steps %ld vs %ld\n", as_sim_steps(a), as_sim_steps(b));
	as_sim_free(a);
	as_sim_free(b);
	as_scenario_free(f);
}

/* The campaigns: consecutive starts for each mode on the thesis case
 * (1.5 m3 from 30 bar), and a 1000-start sweep on every core (budget:
 * 10 s on a 2-core machine). */
static void
campaign_bench(const as_scenario *nominal)
{
	static const char *const modes[] = {
		"onoff", "fixed", "dual", "pid", "pid-aw", "smc"
	};
	as_scenario *sc = as_scenario_dup(nominal);
	as_campaign_opts o;
	as_sweep_summary sum;
	as_sweep *sw;
	char err[256];

	as_scenario_set(sc, "tank.volume", "1.5 m3", err, sizeof err);
	as_scenario_set(sc, "tank.pressure", "30 bar", err, sizeof err);
	as_campaign_opts_default(&o);
	printf("campaigns: 1.5 m3 from 30 bar, until a start fails\n");
	for (size_t i = 0; i < sizeof modes / sizeof modes[0]; i++) {
		as_campaign c;
		double t0 = bench_now(), kg = 0;

		if (as_scenario_set(sc, "control.mode", modes[i], err,
		                    sizeof err) != 0 ||
		    as_campaign_run(sc, &o, &c, err, sizeof err) != 0) {
			printf("  %-7s %s\n", modes[i], err);
			continue;
		}
		for (int k = 0; k < c.starts_ok; k++)
			kg += c.starts[k].m.air_used_kg;
		printf("  %-7s %2d starts ok of %2d, %.3f kg per start, "
		       "wall %.3f s\n", modes[i], c.starts_ok, c.n,
		       c.starts_ok ? kg / c.starts_ok : 0.0, bench_now() - t0);
		as_campaign_free(&c);
	}
	as_scenario_free(sc);

	sw = as_sweep_new(nominal);
	if (as_sweep_add(sw, "tank.pressure=uniform(15,30)", err, sizeof err) ||
	    as_sweep_add(sw, "engine.crank_angle=uniform(0,720)", err,
	                 sizeof err) || as_sweep_set_repeat(sw, 1000)) {
		fprintf(stderr, "bench: %s\n", err);
		exit(1);
	}
	double t0 = bench_now();
	if (as_sweep_run(sw, NULL, NULL, err, sizeof err) != 0) {
		fprintf(stderr, "bench: %s\n", err);
		exit(1);
	}
	as_sweep_summarize(sw, &sum);
	printf("sweep: 1000 starts, tank.pressure uniform 15..30 bar, "
	       "engine.crank_angle uniform 0..720 deg\n");
	printf("  wall %.3f s on %d threads (budget: 10 s on 2 cores); "
	       "%d ok, air q50 %.3f kg\n", bench_now() - t0,
	       as_sweep_threads_used(sw), sum.ok, sum.air_kg[1]);
	as_sweep_free(sw);
}

/* `bench [NAME=VALUE ...] [--quick] [--glibc-heap]': the scenario's
 * parameters changed first (to weigh a solver setting: `bench
 * solver.max_step=20deg'), --quick leaves out the campaigns and the
 * sweep, and --glibc-heap measures under the C library's own heap policy
 * instead of the program's (src/cli/heap.h: freed memory kept). */
int
main(int argc, char **argv)
{
	char err[256];
	as_scenario *sc;
	int quick = 0, glibc_heap = 0;

	for (int i = 1; i < argc; i++)
		if (strcmp(argv[i], "--glibc-heap") == 0)
			glibc_heap = 1;
	/* the library measured as the program runs it (main.c sets this
	 * first thing too) */
	if (!glibc_heap && heap_keep_freed() != 0)
		printf("bench: this C library takes no heap policy\n");
	sc = as_scenario_new_default(err, sizeof err);
	if (!sc) {
		fprintf(stderr, "bench: %s\n", err);
		return 1;
	}
	for (int i = 1; i < argc; i++) {
		char name[128], *eq = strchr(argv[i], '=');

		if (strcmp(argv[i], "--quick") == 0) {
			quick = 1;
			continue;
		}
		if (strcmp(argv[i], "--glibc-heap") == 0)
			continue;
		if (eq == NULL || (size_t)(eq - argv[i]) >= sizeof name) {
			fprintf(stderr, "bench: '%s': expected NAME=VALUE or "
			        "--quick or --glibc-heap\n", argv[i]);
			return 2;
		}
		memcpy(name, argv[i], (size_t)(eq - argv[i]));
		name[eq - argv[i]] = '\0';
		if (as_scenario_set(sc, name, eq + 1, err, sizeof err) != 0) {
			fprintf(stderr, "bench: %s\n", err);
			return 2;
		}
		printf("bench: %s = %s\n", name, eq + 1);
	}
	speed_bench(sc);

	copy_bench(sc);
	plant_bench();
	accuracy_check(sc);
	if (!quick)
		campaign_bench(sc);
	as_scenario_free(sc);
	return 0;
}
