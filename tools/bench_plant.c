/*
 * bench_plant.c - `make bench''s plant part: N C26:33L9 generator sets on
 * two receivers and two compressors (gensets-4.ini's plant, with N
 * engines) all pressing start at once, simulated to every outcome; the
 * cost per plant start against the single start, for the README's "how
 * the cost grows with the number of engines" and the 2000x real
 * time for four.
 *
 * Two prices of a plant start: after a `reset' (as_plant_at_rest: the
 * engines copied from the plant as first made, what the REPL's `reset;
 * start all' pays) and with the plant made afresh (as_plant_new from the
 * description: every engine's scenario prepared and its model built,
 * what a first `plant FILE' pays).  The real-time factor is taken on the
 * last engine's outcome (its t_end_s, as the check reads it from
 * `report'), not on the plant's clock, which runs on to the end of the
 * synchronisation interval in which the last release valve shut.  The
 * plant of one engine is set beside the single start of the same start
 * (its scenario with the plant's receivers and compressors as its own):
 * made afresh (as_sim_new) and as the REPL's `reset' makes it (its model
 * shared, as_sim_new_like).
 *
 * The times here are the process's CPU time, not the wall clock: the
 * machines this runs on are shared, and a start on one core takes its
 * CPU time there when nothing else runs (the wall clock under a load of
 * three on two cores reads two to three times that).
 */
#include "tools/bench.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "airstart/plant.h"

#define PLANT_DIR "scenarios/plants"
#define BATCHES 7
#define PER_BATCH 8

static void
die(const char *what, const char *err)
{
	fprintf(stderr, "bench: plant: %s%s%s\n", what, err ? ": " : "",
	        err ? err : "");
	exit(1);
}

/* The plant file's text for n generator sets; apart: each at its own
 * crank angle (90 degrees apart), so no two stand in step. */
static char *
plant_text(int n, int apart)
{
	size_t cap = 2048 + 200 * (size_t)n, at = 0;
	char *t = malloc(cap);

	if (t == NULL)
		return NULL;
	at += (size_t)snprintf(t + at, cap - at,
	        "[plant]\nname = bench-%d\n"
	        "[receiver R1]\nvolume = 2 m3\npressure = 30 bar\n"
	        "temperature = 318 K\n"
	        "[receiver R2]\nvolume = 2 m3\npressure = 30 bar\n"
	        "temperature = 318 K\n"
	        "[compressor C1]\nrate = 60 m3/h\ncut_in = 25 bar\n"
	        "cut_out = 30 bar\ncharges = R1 R2\n"
	        "[compressor C2]\nrate = 60 m3/h\ncut_in = 24 bar\n"
	        "cut_out = 30 bar\ncharges = R1 R2\n", n);
	for (int i = 1; i <= n; i++) {
		at += (size_t)snprintf(t + at, cap - at,
		        "[engine G%d]\nscenario = ../c26-33l9.ini\n"
		        "role = genset\ndraws = R1 R2\n", i);
		if (apart)
			at += (size_t)snprintf(t + at, cap - at, "set = "
			        "engine.crank_angle %d deg\n", 90 * (i - 1) % 720);
	}
	return t;
}

/* What one timed start works on and what it leaves. */
typedef struct plant_job {
	const as_plant_desc *d;
	const as_plant *made;    /* reset from it; NULL: made afresh */
	const as_scenario *sc;   /* a single start of it instead */
	const as_sim *like;      /* the single start's model shared */
	double t_end;            /* s: the last outcome */
	double t_clock;          /* s: the plant's clock at the end */
	as_metrics m0;           /* engine 1's (or the single start's) */
} plant_job;

static void
plant_start_once(plant_job *j)
{
	char err[400];
	as_plant *p = j->made ? as_plant_at_rest(j->made, err, sizeof err) :
	              as_plant_new(j->d, err, sizeof err);

	if (p == NULL)
		die("made", err);
	for (int i = 0; i < as_plant_desc_engines(j->d); i++)
		if (as_plant_start(p, i, err, sizeof err) != 0)
			die("start", err);
	if (as_plant_run_outcome(p, err, sizeof err) >= AS_ERR_STATE)
		die("run", err);
	j->t_end = 0.0;
	for (int i = 0; i < as_plant_desc_engines(j->d); i++) {
		const as_metrics *m = as_sim_metrics(as_plant_sim(p, i));
		if (m->t_end_s > j->t_end)
			j->t_end = m->t_end_s;
	}
	j->m0 = *as_sim_metrics(as_plant_sim(p, 0));
	j->t_clock = as_plant_time(p);
	as_plant_free(p);
}

static void
single_start_once(plant_job *j)
{
	char err[400];
	as_sim *s = as_sim_new_like(j->sc, NULL, j->like, err, sizeof err);

	if (s == NULL || as_sim_start(s, err, sizeof err) != 0 ||
	    as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, sizeof err) >=
	    AS_ERR_STATE)
		die("single start", err);
	j->m0 = *as_sim_metrics(s);
	j->t_end = j->t_clock = j->m0.t_end_s;
	as_sim_free(s);
}

/* s of CPU time of this process */
static double
cpu_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The median CPU time of one of j's starts, s. */
static double
per_start(plant_job *j)
{
	double per[BATCHES];

	for (int b = 0; b < BATCHES; b++) {
		double t0 = cpu_now();

		for (int i = 0; i < PER_BATCH; i++) {
			if (j->sc != NULL)
				single_start_once(j);
			else
				plant_start_once(j);
		}
		per[b] = (cpu_now() - t0) / PER_BATCH;
	}
	qsort(per, BATCHES, sizeof per[0], bench_cmp_double);
	return per[BATCHES / 2];
}

static int
set_or_die(as_scenario *sc, const char *name, const char *value)
{
	char err[400];

	if (as_scenario_set(sc, name, value, err, sizeof err) != 0)
		die(name, err);
	return 0;
}

/* The one-engine plant's start as a single start: the scenario with the
 * plant's two receivers, both in use, and its compressors' air (the
 * cut-out set first: the scenario keeps cut-in below it at every set). */
static as_scenario *
single_of_plant(void)
{
	char err[400];
	as_scenario *sc = as_scenario_load("scenarios/c26-33l9.ini", err,
	                                   sizeof err);
	static const char *const sets[][2] = {
		{ "tank.count", "2" }, { "tank.volume", "2 m3" },
		{ "tank.pressure", "30 bar" }, { "tank.temperature", "318 K" },
		{ "tank2.volume", "2 m3" }, { "tank2.pressure", "30 bar" },
		{ "compressor.rate", "120 m3/h" }, { "compressor.cut_out", "30 bar" },
		{ "compressor.cut_in", "25 bar" }, { "compressor.mode", "auto" },
		{ "tank.selector", "both" },
	};

	if (sc == NULL)
		die("scenarios/c26-33l9.ini", err);
	for (size_t k = 0; k < sizeof sets / sizeof sets[0]; k++)
		set_or_die(sc, sets[k][0], sets[k][1]);
	return sc;
}

/* The single start of the one-engine plant's start, made afresh and with
 * its model shared, beside the plant's two prices (rest_s, afresh_s). */
static void
one_engine_beside_single(const plant_job *plant, double rest_s,
                         double afresh_s)
{
	char err[400];
	as_scenario *sc = single_of_plant();
	as_sim *like = as_sim_new(sc, err, sizeof err);
	plant_job j = { .sc = sc };
	double fresh_s, shared_s;

	if (like == NULL)
		die("single start", err);
	fresh_s = per_start(&j);
	if (memcmp(&j.m0, &plant->m0, sizeof j.m0) != 0)
		die("the single start is not the one-engine plant's", NULL);
	j.like = like;
	shared_s = per_start(&j);
	printf("  one engine beside the single start of the same start "
	       "(%.3f ms made afresh, %.3f ms its model shared as a reset "
	       "makes it):\n    after a reset %.2f and %.2f single starts, "
	       "made afresh %.2f and %.2f\n", fresh_s * 1e3, shared_s * 1e3,
	       rest_s / fresh_s, rest_s / shared_s, afresh_s / fresh_s,
	       afresh_s / shared_s);
	as_sim_free(like);
	as_scenario_free(sc);
}

static as_plant_desc *
bench_desc(int n, int apart)
{
	char err[400], *text = plant_text(n, apart);
	as_plant_desc *d;

	if (text == NULL)
		die("bench.ini", "out of memory");
	d = as_plant_desc_parse(text, PLANT_DIR "/bench.ini", err, sizeof err);
	if (d == NULL)
		die("bench.ini", err);
	free(text);
	return d;
}

/* A plant of n generator sets after a reset and made afresh; apart:
 * each at its own crank angle.  Engine 1's job into *one. */
static void
plant_line(int n, int apart, plant_job *one, double *rest_out,
           double *afresh_out)
{
	char err[400];
	as_plant_desc *d = bench_desc(n, apart);
	as_plant *made = as_plant_new(d, err, sizeof err);
	plant_job j = { .d = d, .made = made };
	double rest_s, afresh_s;

	if (made == NULL)
		die("made", err);
	rest_s = per_start(&j);
	j.made = NULL;
	afresh_s = per_start(&j);
	printf("  %d engine%s%s: %.3f ms after a reset, %.0fx real time "
	       "(last outcome %.2f s); made afresh %.3f ms, %.0fx\n", n,
	       n > 1 ? "s" : " ", apart ? " apart" : "", rest_s * 1e3,
	       j.t_end / rest_s, j.t_end, afresh_s * 1e3, j.t_end / afresh_s);
	*one = j;
	*rest_out = rest_s;
	*afresh_out = afresh_s;
	as_plant_free(made);
	as_plant_desc_free(d);
}

void
plant_bench(void)
{
	static const int sizes[] = { 1, 2, 4, 8 };
	plant_job one = { 0 }, j;
	double one_rest = 0, one_afresh = 0, r, a;

	printf("plant start, every generator set at once, to the outcomes "
	       "(CPU time, median of %d batches of %d);\nengines of one "
	       "scenario stand in step and are stepped once, 'apart' each at "
	       "its own crank angle:\n", BATCHES, PER_BATCH);
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		plant_line(sizes[k], 0, &j, &r, &a);
		if (sizes[k] == 1) {
			one = j;
			one_rest = r;
			one_afresh = a;
		}
	}
	for (size_t k = 1; k < sizeof sizes / sizeof sizes[0]; k++)
		plant_line(sizes[k], 1, &j, &r, &a);
	one_engine_beside_single(&one, one_rest, one_afresh);
	printf("  (budget: four engines at 2000x real time; one within 10 %% "
	       "of the single start)\n");
}
