/*
 * starts_left.c - "starts remaining": how many more starts the receiver
 * holds from its pressure now, computed by the model, not by a rule of
 * thumb: consecutive whole starts on private simulations, each from the
 * pressure the one before left (at the scenario's bottle temperature, as
 * the session's starts are), counted until one fails.  Two modes may get
 * as many starts from a bottle (both 2 from the nominal 0.5 m3 at 24.9
 * bar) while one leaves far more air in it, hence the pressure left too.
 * The compressor is off in these starts: the count is what the receiver
 * holds, not what it will hold.
 */
#include "airstart/campaign.h"

#include <math.h>
#include <stdio.h>

#include "airstart/params.h"
#include "sim/scenario_impl.h"


int
as_starts_remaining(as_scenario *sc, double from_pa, as_starts_left *out,
                    char *err, size_t errlen)
{
	char buf[64];
	double p = from_pa, pa;
	int n = 0;

	out->starts = -1;
	out->left_pa = NAN;
	out->least_pa = NAN;
	out->required = 0;
	if (as_scenario_format(sc, "air.starts_required", buf, sizeof buf) == 0)
		sscanf(buf, "%d", &out->required);
	if (as_scenario_least_start(sc, &pa, err, errlen) != 0)
		return -1;
	out->least_pa = pa;
	if (isfinite(pa))
		while (n < AS_MAX_STARTS_LEFT && p >= pa - AS_LEAST_START_TOL) {
			double end = p;

			if (sc_trial_start(sc, p, 1, &end, buf, sizeof buf) != 1 ||
			    !(end < p))
				break;
			n++;
			p = end;
		}
	out->starts = n;
	out->left_pa = p;
	return 0;
}
