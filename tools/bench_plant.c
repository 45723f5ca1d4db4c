/*
 * bench_plant.c - `make bench''s plant part: N C26:33L9 generator sets on
 * two receivers and two compressors (gensets-4.ini's plant, with N
 * engines), every one started at once, simulated to every outcome; the
 * cost of a plant start against the single start, for the README's "how
 * the cost grows with the number of engines" and the 2000x real
 * time for a blackout of four.
 *
 * The headline is the blackout (as_plant_blackout, the REPL's `blackout':
 * the PMS's sequence and its record) of four generator sets each at its
 * own crank angle, as four sets at rest after a blackout stand, beside the
 * single start; the same four at one crank angle (gensets-4.ini as
 * shipped) stand in step and are stepped once (plant.c, sim_twin.c).  The
 * table gives 1, 2, 4 and 8 engines pressed together (as_plant_start on
 * each, then as_plant_run_outcome), in step and apart.
 *
 * Two prices of a plant start: after a `reset' (as_plant_at_rest: the
 * engines copied from the plant as first made, what the REPL's `reset;
 * blackout' pays) and with the plant made afresh (as_plant_new from the
 * loaded description: every engine's scenario prepared and its model
 * built, what a first `plant FILE' pays).  The real-time factor is taken
 * on the last engine's outcome (its t_end_s, as the check reads
 * it from `report'), not on the plant's clock, which runs on to the end
 * of the synchronisation interval in which the last release valve shut.
 * The plant of one engine is set beside the single start of the same
 * start (its scenario with the plant's receivers and compressors as its
 * own), like for like: made afresh against as_sim_new from the loaded
 * scenario (tools/bench.c's single start: its model built, the scenario's
 * loading not timed, as the plant's description's is not), and after a
 * reset against as_sim_new_like sharing the model (the single engine's
 * own `reset').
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
#include "airstart/pms.h"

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
	int blackout;            /* as_plant_blackout, not start on each */
	double t_end;            /* s: the last outcome */
	double t_clock;          /* s: the plant's clock at the end */
	as_metrics m0;           /* engine 1's (or the single start's) */
} plant_job;

/* Every engine of p pressed at once: the PMS's blackout, or start on
 * each and the plant run to every outcome. */
static void
press_all(const plant_job *j, as_plant *p)
{
	char err[400];

	if (j->blackout) {
		as_pms_outcome out;
		int rc = as_plant_blackout(p, as_plant_desc_pms(j->d), &out, err,
		                           sizeof err);
		int running = out.running;
		as_pms_outcome_free(&out);
		if (rc != 0)
			die("blackout", err);
		if (running != as_plant_desc_engines(j->d))
			die("blackout", "not every generator set runs");
		return;
	}
	for (int i = 0; i < as_plant_desc_engines(j->d); i++)
		if (as_plant_start(p, i, err, sizeof err) != 0)
			die("start", err);
	if (as_plant_run_outcome(p, err, sizeof err) >= AS_ERR_STATE)
		die("run", err);
}

static void
plant_start_once(plant_job *j)
{
	char err[400];
	as_plant *p = j->made ? as_plant_at_rest(j->made, err, sizeof err) :
	              as_plant_new(j->d, err, sizeof err);

	if (p == NULL)
		die("made", err);
	press_all(j, p);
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

/* The plant of n generator sets (apart: each at its own crank angle). */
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

/* What one plant costs: a start after a reset and made afresh, s, and
 * the last outcome, s simulated. */
typedef struct plant_cost {
	double rest, afresh, t_end;
	plant_job one;           /* the last job made afresh, for engine 1 */
} plant_cost;

static void
plant_cost_of(int n, int apart, int blackout, plant_cost *c)
{
	char err[400];
	as_plant_desc *d = bench_desc(n, apart);
	as_plant *made = as_plant_new(d, err, sizeof err);
	plant_job j = { .d = d, .made = made, .blackout = blackout };

	if (made == NULL)
		die("made", err);
	c->rest = per_start(&j);
	j.made = NULL;
	c->afresh = per_start(&j);
	c->t_end = j.t_end;
	j.d = NULL;
	c->one = j;
	as_plant_free(made);
	as_plant_desc_free(d);
}

/* The single start of the one-engine plant's start, made afresh and with
 * its model shared (*fresh_s, *shared_s), checked to be that plant's. */
static void
single_cost(const plant_job *plant, double *fresh_s, double *shared_s,
            double *t_end)
{
	char err[400];
	as_scenario *sc = single_of_plant();
	as_sim *like = as_sim_new(sc, err, sizeof err);
	plant_job j = { .sc = sc };

	if (like == NULL)
		die("single start", err);
	*fresh_s = per_start(&j);
	if (memcmp(&j.m0, &plant->m0, sizeof j.m0) != 0)
		die("the single start is not the one-engine plant's", NULL);
	j.like = like;
	*shared_s = per_start(&j);
	*t_end = j.t_end;
	as_sim_free(like);
	as_scenario_free(sc);
}

static void
blackout_line(const char *what, int apart, double single_s)
{
	plant_cost c;

	plant_cost_of(4, apart, 1, &c);
	printf("  blackout of four generator sets %s: %.3f ms after a reset, "
	       "%.0fx real time (last outcome %.2f s), %.2f single starts; "
	       "made afresh %.3f ms, %.0fx\n", what, c.rest * 1e3,
	       c.t_end / c.rest, c.t_end, c.rest / single_s, c.afresh * 1e3,
	       c.t_end / c.afresh);
}

void
plant_bench(void)
{
	static const int sizes[] = { 1, 2, 4, 8 };
	plant_cost step[4], apart[4];
	double fresh_s, shared_s, t_single;

	printf("plant: N C26:33L9 generator sets on two shared receivers, every "
	       "one started at once, to every outcome\n(CPU time of one core, "
	       "median of %d batches of %d):\n", BATCHES, PER_BATCH);
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		plant_cost_of(sizes[k], 0, 0, &step[k]);
		if (sizes[k] > 1)
			plant_cost_of(sizes[k], 1, 0, &apart[k]);
	}
	single_cost(&step[0].one, &fresh_s, &shared_s, &t_single);
	printf("  single start of the same start: %.3f ms made afresh, %.0fx "
	       "real time (outcome %.2f s); %.3f ms its model shared, %.0fx\n",
	       fresh_s * 1e3, t_single / fresh_s, t_single, shared_s * 1e3,
	       t_single / shared_s);
	blackout_line("each at its own crank angle", 1, shared_s);
	blackout_line("in step (gensets-4.ini)", 0, shared_s);
	printf("  engines pressed together, ms after a reset (x real time) "
	       "and made afresh:\n  engines  in step                        "
	       "each at its own crank angle\n");
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		const plant_cost *a = &step[k], *b = &apart[k];
		printf("  %5d    %6.3f (%5.0fx)  %6.3f (%5.0fx)", sizes[k],
		       a->rest * 1e3, a->t_end / a->rest, a->afresh * 1e3,
		       a->t_end / a->afresh);
		if (sizes[k] > 1)
			printf("  %6.3f (%5.0fx)  %6.3f (%5.0fx)", b->rest * 1e3,
			       b->t_end / b->rest, b->afresh * 1e3,
			       b->t_end / b->afresh);
		else
			printf("  (the same)");
		printf("\n");
	}
	printf("  one engine against the single start of the same start: after "
	       "a reset %.2f of one whose model is shared, made afresh %.2f of "
	       "one made afresh\n", step[0].rest / shared_s,
	       step[0].afresh / fresh_s);
	printf("  (budget: a blackout of four at 2000x real time; one engine "
	       "within 10 %% of the single start)\n");
}
