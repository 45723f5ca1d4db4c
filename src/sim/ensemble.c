/*
 * ensemble.c - the members of an ensemble: the one table of what is
 * doubted and by how much, the seeded draw of each member's factors, and
 * the member's copy of the scenario with them applied.
 */
#include "airstart/ensemble.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/sensitivity.h"
#include "sim/campaign_impl.h"
#include "sim/ensemble_impl.h"
#include "sim/param_table.h"
#include "sim/rng.h"
#include "sim/scenario_impl.h"

/*
 * What an engineer doubts, each factor uniform on [1 - half, 1 + half).
 * The catalogue is the model's largest uncertainty (thesis 5.2.2: every
 * starter differs from the maker's test bed by leakage and wear), but the
 * thesis's robustness tests put the real one "well within" +-30 % (7.2.1)
 * and the validation starts matched to a few per cent, so +-10 % is a
 * spread a fleet of starters could have.  Friction takes the thesis's own
 * bound, 20 % (6.4.1), for each term, the Stribeck speed included (5.2.2
 * names it as uncertain).  The inertia and the pipe come from drawings and
 * the piping model matched the tests (5.2.2): 5 %, the bound the thesis
 * gives the well-defined piston geometry (6.4.2).
 */
const as_ens_bound as_ens_bounds[] = {
	{ AS_SENS_TORQUE, 0.10, "catalogue torque, thesis 5.2.2" },
	{ AS_SENS_FLOW, 0.10, "catalogue air flow, thesis 5.2.2" },
	{ "friction.static", 0.20, "friction bound, thesis 6.4.1" },
	{ "friction.coulomb", 0.20, "friction bound, thesis 6.4.1" },
	{ "friction.viscous", 0.20, "friction bound, thesis 6.4.1" },
	{ "friction.stribeck", 0.20, "friction bound, thesis 6.4.1" },
	{ "engine.inertia", 0.05, "from drawings, as 6.4.2's 5 %" },
	{ "pipe.diameter", 0.05, "piping matched tests, 5.2.2" },
};

int
as_ens_bound_count(void)
{
	return (int)(sizeof as_ens_bounds / sizeof as_ens_bounds[0]);
}

void
as_ens_opts_default(as_ens_opts *o, int members)
{
	memset(o, 0, sizeof *o);
	o->members = members;
	o->seed = 1;
}

const as_ens_bound *
as_ens_table(const as_ens_opts *o, int *n)
{
	if (o->bounds == NULL) {
		*n = as_ens_bound_count();
		return as_ens_bounds;
	}
	*n = o->nbounds;
	return o->bounds;
}

static int
ens_is_catalogue(const char *name)
{
	return strcmp(name, AS_SENS_TORQUE) == 0 ||
	       strcmp(name, AS_SENS_FLOW) == 0;
}

int
as_ens_check(const as_ens_opts *o, char *err, size_t errlen)
{
	int n;
	const as_ens_bound *b = as_ens_table(o, &n);

	if (o->members < AS_ENS_MIN_MEMBERS || o->members > AS_ENS_MAX_MEMBERS) {
		snprintf(err, errlen, "--ensemble %d: give %d to %d members (one "
		         "member has no spread: run without --ensemble for the "
		         "nominal answer)", o->members, AS_ENS_MIN_MEMBERS,
		         AS_ENS_MAX_MEMBERS);
		return -1;
	}
	if (n < 0 || n > AS_ENS_MAX_BOUNDS) {
		snprintf(err, errlen, "ensemble: 0 to %d bounds, not %d",
		         AS_ENS_MAX_BOUNDS, n);
		return -1;
	}
	for (int k = 0; k < n; k++) {
		const as_param_info *pi = ens_is_catalogue(b[k].name) ? NULL :
		                          as_param_find(b[k].name);

		if (!ens_is_catalogue(b[k].name) &&
		    (pi == NULL || pi->qty == AS_QTY_CHOICE ||
		     pi->qty == AS_QTY_FILE || pi->qty == AS_QTY_COUNT)) {
			snprintf(err, errlen, "ensemble: '%s' is not a number to "
			         "scale (a parameter, %s or %s)", b[k].name,
			         AS_SENS_TORQUE, AS_SENS_FLOW);
			return -1;
		}
		if (!(b[k].half >= 0.0 && b[k].half < 1.0)) {
			snprintf(err, errlen, "ensemble: %s +-%g %%: a half-width "
			         "from 0 to below 100 %%", b[k].name,
			         b[k].half * 100.0);
			return -1;
		}
	}
	return 0;
}

void
as_ens_draw(const as_ens_opts *o, int i, double *f)
{
	int n;
	const as_ens_bound *b = as_ens_table(o, &n);
	rng_state r;

	/* one uniform per bound whatever its width, so that narrowing one
	 * bound leaves every other draw as it was */
	rng_seed(&r, o->seed, (uint64_t)i);
	for (int k = 0; k < n; k++)
		f[k] = 1.0 + b[k].half * (2.0 * rng_uniform(&r) - 1.0);
}

as_scenario *
as_ens_member(const as_scenario *sc, const as_ens_opts *o, int i, double *f,
              char *err, size_t errlen)
{
	double own[AS_ENS_MAX_BOUNDS], *fac = f != NULL ? f : own;
	int n;
	const as_ens_bound *b = as_ens_table(o, &n);
	as_scenario *m = as_scenario_dup(sc);

	if (m == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	as_ens_draw(o, i, fac);
	for (int k = 0; k < n; k++) {
		const as_param_info *pi;
		char why[200];

		if (ens_is_catalogue(b[k].name)) {
			sc_scale_catalogue(m, strcmp(b[k].name, AS_SENS_FLOW) == 0,
			                   fac[k]);
			continue;
		}
		pi = as_param_find(b[k].name);
		if (campaign_set_number(m, b[k].name, param_get(&m->p, pi) * fac[k],
		                        why, sizeof why) != 0) {
			snprintf(err, errlen, "member %d: %s x%.4f: %.120s", i + 1,
			         b[k].name, fac[k], why);
			as_scenario_free(m);
			return NULL;
		}
	}
	return m;
}

double *
ens_factors(const as_ens_opts *o, int n)
{
	int nb;
	double *f;

	as_ens_table(o, &nb);
	f = calloc((size_t)n * (size_t)(nb > 0 ? nb : 1), sizeof *f);
	for (int i = 0; f != NULL && i < n; i++) {
		double one[AS_ENS_MAX_BOUNDS];

		as_ens_draw(o, i, one);
		memcpy(f + (size_t)i * (size_t)nb, one, (size_t)nb * sizeof *f);
	}
	return f;
}
