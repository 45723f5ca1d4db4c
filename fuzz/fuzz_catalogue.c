/*
 * fuzz_catalogue.c - the starter catalogue CSV reader.  A table it accepts
 * must give finite torque and flow everywhere the engine asks, inside the
 * grid, beyond its edges and below its lowest pressure: a NaN there would
 * reach the crankshaft.  Anything else is a finding (abort).
 */
#include "fuzz.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "sim/catalogue_csv.h"

static void fz_probe(const as_catalogue *c, double w, double p)
{
	double tq, fl, dfl, free_w, dw;

	cat_eval_dp(c, w, p, &tq, &fl, &dfl);
	free_w = cat_free_speed(c, p, &dw);
	if (!isfinite(tq) || !isfinite(fl) || !isfinite(dfl) ||
	    !isfinite(free_w) || !isfinite(dw)) {
		fprintf(stderr, "fuzz: catalogue at %g rad/s, %g Pa: torque %g "
		        "N m, flow %g kg/s (slope %g), free speed %g rad/s "
		        "(slope %g)\n", w, p, tq, fl, dfl, free_w, dw);
		abort();
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *text = fz_cstring(data, size), err[1024];
	as_catalogue *c = calloc(1, sizeof *c);
	int i, j;

	if (text != NULL && c != NULL &&
	    cat_csv_parse(text, "fuzz.csv", c, err, sizeof err) == 0) {
		double w0 = c->speed[0], w1 = c->speed[c->n_speed - 1];
		double p0 = c->pressure[0], p1 = c->pressure[c->n_pressure - 1];

		/* a 7 x 7 lattice over the grid and half its span beyond */
		for (i = 0; i <= 6; i++)
			for (j = 0; j <= 6; j++)
				fz_probe(c, w0 + (w1 - w0) * (i - 1) / 4.0,
				         p0 + (p1 - p0) * (j - 1) / 4.0);
		fz_probe(c, w0, p0 / 2);
		fz_probe(c, -w1, 0.0);
	}
	free(c);
	free(text);
	return 0;
}
