/*
 * sensitivity_sobol.c - `sensitivity --sobol N': the Sobol indices of a
 * start's measure over the bounds the ensemble states (ensemble.c's
 * table: what an engineer doubts and by how much), Saltelli's scheme
 * from sobol.c with the engine as its model, the starts on the
 * ensemble's thread pool.
 */
#include "airstart/sensitivity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "airstart/params.h"
#include "sim/campaign_impl.h"
#include "sim/ensemble_impl.h"
#include "sim/param_table.h"
#include "sim/scenario_impl.h"
#include "sim/sensitivity_impl.h"

typedef struct sob_model {
	const as_scenario *sc;
	const char *metric;
	const as_sens_sobol *out;
	const as_sens_sobol_opts *o;
	const double *x;      /* the points, k a row */
	double *y;
	int *sims;            /* each run's starts, summed after */
} sob_model;

/* Run i: a copy of the scenario with each input's factor, 1 - half at
 * u 0 to 1 + half at u 1, as an ensemble member draws it. */
static int
sob_job(void *ud, int i)
{
	sob_model *m = ud;
	const as_sens_sobol *out = m->out;
	const double *u = m->x + (size_t)i * (size_t)out->k;
	as_scenario *c = as_scenario_dup(m->sc);
	char why[200];

	if (m->o->interrupt != NULL && *m->o->interrupt) {
		as_scenario_free(c);
		return AS_CAMPAIGN_INTERRUPTED;
	}
	m->y[i] = NAN;
	if (c == NULL)
		return -1;
	for (int q = 0; q < out->k; q++) {
		double f = 1.0 + out->half[q] * (2.0 * u[q] - 1.0);
		const char *name = out->param[q];

		if (strcmp(name, AS_SENS_TORQUE) == 0 ||
		    strcmp(name, AS_SENS_FLOW) == 0) {
			sc_scale_catalogue(c, strcmp(name, AS_SENS_FLOW) == 0, f);
		} else if (campaign_set_number(c, name, param_get(&c->p,
		           as_param_find(name)) * f, why, sizeof why) != 0) {
			as_scenario_free(c);
			return 0;   /* out of the parameter's range: no value */
		}
	}
	if (sens_measure(c, m->metric, &m->y[i], &m->sims[i], why,
	                 sizeof why) != 0)
		m->y[i] = NAN;
	as_scenario_free(c);
	if (m->o->interrupt != NULL && *m->o->interrupt)
		return AS_CAMPAIGN_INTERRUPTED;
	return 0;
}

static int
sob_eval(void *ud, int n, int k, const double *x, double *y, char *err,
         size_t errlen)
{
	sob_model *m = ud;
	unsigned char *done = calloc((size_t)n, 1);
	int lead;

	(void)k;
	m->sims = calloc((size_t)n, sizeof *m->sims);
	if (done == NULL || m->sims == NULL) {
		free(done);
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	m->x = x;
	m->y = y;
	lead = ens_pool_run(n, m->o->threads, sob_job, m, done, m->o->interrupt,
	                    m->o->progress, m->o->ud);
	free(done);
	if (lead < n) {
		snprintf(err, errlen, "interrupted after %d of %d starts", lead, n);
		return AS_CAMPAIGN_INTERRUPTED;
	}
	return 0;
}

/* The inputs: each asked parameter with a bound in the ensemble's table
 * (all of the table without any asked), the others named. */
static int
sob_inputs(const char *const *params, int n, as_sens_sobol *out, char *err,
           size_t errlen)
{
	int nb = as_ens_bound_count();

	for (int b = 0; b < nb && n == 0; b++) {
		snprintf(out->param[out->k], sizeof out->param[0], "%s",
		         as_ens_bounds[b].name);
		out->half[out->k++] = as_ens_bounds[b].half;
	}
	for (int i = 0; i < n; i++) {
		int b = 0;

		while (b < nb && strcmp(as_ens_bounds[b].name, params[i]) != 0)
			b++;
		if (b == nb) {
			size_t len = strlen(out->unbounded);

			snprintf(out->unbounded + len, sizeof out->unbounded - len,
			         "%s%s", len ? ", " : "", params[i]);
		} else if (out->k < AS_SOBOL_MAX_K && out->k < AS_SENS_MAX) {
			snprintf(out->param[out->k], sizeof out->param[0], "%s",
			         params[i]);
			out->half[out->k++] = as_ens_bounds[b].half;
		}
	}
	if (out->k == 0) {
		snprintf(err, errlen, "--sobol: none of %s has a bound the "
		         "ensemble states (ensemble's table: starter.torque_scale, "
		         "starter.flow_scale, friction.*, engine.inertia, "
		         "pipe.diameter)", out->unbounded);
		return -1;
	}
	return 0;
}

int
as_sens_sobol_run(const as_scenario *sc, const char *metric,
                  const char *const *params, int n,
                  const as_sens_sobol_opts *o, as_sens_sobol *out,
                  char *err, size_t errlen)
{
	as_sobol_opts so = { .n = o->n, .seed = o->seed };
	sob_model m = { .sc = sc, .metric = metric, .out = out, .o = o };
	int rc;

	memset(out, 0, sizeof *out);
	if (sens_metric_unit(metric, out->unit, sizeof out->unit, err,
	                     errlen) != 0)
		return -1;
	snprintf(out->metric, sizeof out->metric, "%s", metric);
	for (int i = 0; i < n; i++)
		if (strcmp(params[i], AS_SENS_TORQUE) != 0 &&
		    strcmp(params[i], AS_SENS_FLOW) != 0 &&
		    as_param_find(params[i]) == NULL) {
			snprintf(err, errlen, "'%s' is no parameter (did you mean "
			         "%s?)", params[i], as_param_suggest(params[i]));
			return -1;
		}
	if (sob_inputs(params, n, out, err, errlen) != 0)
		return -1;
	so.k = out->k;
	rc = as_sobol_run(&so, sob_eval, &m, &out->s, err, errlen);
	if (m.sims != NULL) {
		for (int r = 0; r < so.n * (so.k + 2); r++)
			out->sims += m.sims[r];
		free(m.sims);
	}
	out->no_value = out->s.runs > 0 ? (out->s.n - out->s.used) : 0;
	for (int q = 0; q < out->k; q++)
		out->rank[q] = q;
	/* largest total index first: what a parameter does with all others
	 * free, the ranking that survives interactions */
	for (int a = 1; a < out->k; a++)
		for (int b = a; b > 0 && out->s.ix[out->rank[b]].st >
		     out->s.ix[out->rank[b - 1]].st; b--) {
			int t = out->rank[b];

			out->rank[b] = out->rank[b - 1];
			out->rank[b - 1] = t;
		}
	return rc;
}
