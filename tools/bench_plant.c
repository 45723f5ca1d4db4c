/*
 * bench_plant.c - `make bench''s plant part: N C26:33L9 generator sets on
 * two receivers and two compressors (gensets-4.ini's plant, with N
 * engines) all pressing start at once, simulated to every outcome; the
 * cost per plant start against the single start, for the README's "how
 * the cost grows with the number of engines" and the 2000x real
 * time for four.
 */
#include "tools/bench.h"

#include <stdio.h>
#include <stdlib.h>

#include "airstart/plant.h"

#define PLANT_DIR "scenarios/plants"

/* The plant file's text for n generator sets. */
static char *
plant_text(int n)
{
	size_t cap = 2048 + 160 * (size_t)n, at = 0;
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
	for (int i = 1; i <= n; i++)
		at += (size_t)snprintf(t + at, cap - at,
		        "[engine G%d]\nscenario = ../c26-33l9.ini\n"
		        "role = genset\ndraws = R1 R2\n", i);
	return t;
}

/* One plant start: made, every button pressed, run to the outcomes;
 * the simulated time it took into *t_sim. */
static void
plant_start_once(const as_plant_desc *d, double *t_sim)
{
	char err[400];
	as_plant *p = as_plant_new(d, err, sizeof err);

	if (p == NULL) {
		fprintf(stderr, "bench: plant: %s\n", err);
		exit(1);
	}
	for (int i = 0; i < as_plant_desc_engines(d); i++)
		if (as_plant_start(p, i, err, sizeof err) != 0) {
			fprintf(stderr, "bench: plant: %s\n", err);
			exit(1);
		}
	if (as_plant_run_outcome(p, err, sizeof err) >= AS_ERR_STATE) {
		fprintf(stderr, "bench: plant: %s\n", err);
		exit(1);
	}
	*t_sim = as_plant_time(p);
	as_plant_free(p);
}

void
plant_bench(double single_s)
{
	enum { BATCHES = 5, PER_BATCH = 8 };
	static const int sizes[] = { 1, 2, 4, 8 };

	printf("plant start, every generator set at once, to the outcomes "
	       "(making the plant included):\n");
	for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
		char err[400], *text = plant_text(sizes[k]);
		as_plant_desc *d;
		double per[BATCHES], t_sim = 0;

		if (text == NULL ||
		    (d = as_plant_desc_parse(text, PLANT_DIR "/bench.ini", err,
		                             sizeof err)) == NULL) {
			fprintf(stderr, "bench: plant: %s\n",
			        text ? err : "out of memory");
			exit(1);
		}
		free(text);
		for (int b = 0; b < BATCHES; b++) {
			double t0 = bench_now();

			for (int i = 0; i < PER_BATCH; i++)
				plant_start_once(d, &t_sim);
			per[b] = (bench_now() - t0) / PER_BATCH;
		}
		qsort(per, BATCHES, sizeof per[0], bench_cmp_double);
		printf("  %d engine%s: %.3f ms (median of %d batches of %d), "
		       "%.2f s simulated, %.0fx real time, %.2f single starts\n",
		       sizes[k], sizes[k] > 1 ? "s" : " ", per[BATCHES / 2] * 1e3,
		       BATCHES, PER_BATCH, t_sim, t_sim / per[BATCHES / 2],
		       per[BATCHES / 2] / single_s);
		as_plant_desc_free(d);
	}
	printf("  (budget: four engines at 2000x real time; one within 10 %% "
	       "of the single start)\n");
}
