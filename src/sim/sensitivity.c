/*
 * sensitivity.c - one-at-a-time sensitivity of a start's measure to the
 * parameters an engineer would doubt: each varied by +-by alone in a copy
 * of the scenario, everything else as set, the prepared faults kept (as
 * every study keeps them).  The starter catalogue, the model's largest
 * uncertainty, is varied by scaling its torque or its air-flow table.
 */
#include "airstart/sensitivity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "airstart/metrics.h"
#include "airstart/params.h"
#include "airstart/sim.h"
#include "sim/param_table.h"
#include "sim/scenario_impl.h"

const char *const as_sens_default_params[] = {
	"friction.static", "friction.coulomb", "friction.viscous",
	"engine.inertia", AS_SENS_TORQUE, AS_SENS_FLOW, "pipe.diameter",
	"pipe.length", "valve.delay", "tank.temperature", NULL,
};

/* The measure of sc: one start's metric, or the starts held from full. */
static int
measure(as_scenario *sc, const char *metric, double *v, int *sims, char *err,
        size_t errlen)
{
	if (strcmp(metric, "starts") == 0) {
		as_starts_left sl;

		if (as_starts_remaining(sc, sc->p.tank_pressure, &sl, err,
		                        errlen) != 0)
			return -1;
		*v = sl.starts;
		*sims += sl.starts + 1;
		return 0;
	} else {
		as_sim *s = as_sim_new(sc, err, errlen);
		const char *word;
		int r = -1;

		if (s != NULL && as_sim_start(s, err, errlen) == 0 &&
		    as_sim_run(s, AS_RUN_OUTCOME, 0, AS_EV_START, err, errlen) <
		    AS_ERR_STATE) {
			r = as_metric_get(as_sim_metrics(s), metric, v, &word) == 1 ?
			    0 : -1;
			if (r != 0)
				snprintf(err, errlen, "'%s' is not a number of a start",
				         metric);
		}
		as_sim_free(s);
		(*sims)++;
		return r;
	}
}

/* A copy of sc with param at base x (1 + sign by); NULL with a note when
 * that value is not one the parameter takes. */
static as_scenario *
varied(const as_scenario *sc, const char *param, const as_param_info *pi,
       double factor, char *shown, size_t slen, char *note, size_t nlen)
{
	as_scenario *v = as_scenario_dup(sc);
	char err[200];

	if (v == NULL) {
		snprintf(note, nlen, "out of memory");
		return NULL;
	}
	if (pi == NULL) {
		sc_scale_catalogue(v, strcmp(param, AS_SENS_FLOW) == 0, factor);
		snprintf(shown, slen, "%.3g", factor);
		return v;
	}
	if (param_set(&v->p, pi, param_get(&sc->p, pi) * factor, err,
	              sizeof err) != 0) {
		snprintf(note, nlen, "%.90s", err);
		as_scenario_free(v);
		return NULL;
	}
	param_show(&v->p, pi, shown, slen);
	return v;
}

static int
by_swing(const void *a, const void *b)
{
	const as_sens_row *x = a, *y = b;
	double sx = isnan(x->swing) ? -1.0 : x->swing;
	double sy = isnan(y->swing) ? -1.0 : y->swing;

	return sx < sy ? 1 : sx > sy ? -1 : strcmp(x->param, y->param);
}

static int
one_param(const as_scenario *sc, const char *metric, const char *param,
          double by, as_sensitivity *out, char *err, size_t errlen)
{
	const as_param_info *pi = NULL;
	as_sens_row *r = &out->row[out->n];
	int catalogue = strcmp(param, AS_SENS_TORQUE) == 0 ||
	                strcmp(param, AS_SENS_FLOW) == 0;

	if (!catalogue) {
		pi = as_param_find(param);
		if (pi == NULL) {
			snprintf(err, errlen, "'%s' is no parameter (did you mean "
			         "%s?); %s and %s scale the starter catalogue", param,
			         as_param_suggest(param), AS_SENS_TORQUE, AS_SENS_FLOW);
			return -1;
		}
		if (pi->qty == AS_QTY_CHOICE || pi->qty == AS_QTY_FILE ||
		    pi->qty == AS_QTY_COUNT) {
			snprintf(err, errlen, "'%s' is not a continuous parameter; "
			         "sensitivity varies numbers by a fraction", param);
			return -1;
		}
	}
	memset(r, 0, sizeof *r);
	snprintf(r->param, sizeof r->param, "%s", param);
	if (catalogue)
		snprintf(r->base, sizeof r->base, "1");
	else
		param_show(&sc->p, pi, r->base, sizeof r->base);
	r->m_low = r->m_high = r->swing = NAN;
	if (!catalogue && param_get(&sc->p, pi) == 0.0) {
		snprintf(r->note, sizeof r->note, "zero: a fraction of it is "
		         "nothing to vary");
		out->n++;
		return 0;
	}
	for (int side = 0; side < 2; side++) {
		double factor = side ? 1.0 + by : 1.0 - by, m;
		char *shown = side ? r->high : r->low;
		as_scenario *v = varied(sc, param, pi, factor, shown, sizeof r->low,
		                        r->note, sizeof r->note);
		char why[200];

		if (v == NULL)
			continue;
		if (measure(v, metric, &m, &out->sims, why, sizeof why) == 0) {
			double d = fabs(m - out->m_base);

			if (side)
				r->m_high = m;
			else
				r->m_low = m;
			if (isfinite(d) && (isnan(r->swing) || d > r->swing))
				r->swing = d;
		} else {
			snprintf(r->note, sizeof r->note, "%.20s: %.70s", shown, why);
		}
		as_scenario_free(v);
	}
	out->n++;
	return 0;
}

int
as_sensitivity_run(const as_scenario *sc, const char *metric,
                   const char *const *params, int n, double by,
                   as_sensitivity *out, char *err, size_t errlen)
{
	as_scenario *base;
	int mi = -1;

	memset(out, 0, sizeof *out);
	if (!(by > 0.0 && by < 1.0)) {
		snprintf(err, errlen, "--by %g %%: a change between 0 and 100 %%",
		         by * 100.0);
		return -1;
	}
	if (strcmp(metric, "starts") != 0) {
		for (int i = 0; i < as_metric_count(); i++)
			if (strcmp(as_metric_name(i), metric) == 0)
				mi = i;
		if (mi < 0 || as_metric_choices(mi) != NULL ||
		    strcmp(metric, "reason") == 0) {
			snprintf(err, errlen, "'%s' is not a measure: a number of a "
			         "start's report (air_used_kg, t_fuel_on_s, "
			         "overshoot_rpm...) or starts", metric);
			return -1;
		}
	}
	if (params == NULL || n == 0) {
		params = as_sens_default_params;
		for (n = 0; params[n] != NULL; n++)
			;
	}
	if (n > AS_SENS_MAX) {
		snprintf(err, errlen, "at most %d parameters", AS_SENS_MAX);
		return -1;
	}
	snprintf(out->metric, sizeof out->metric, "%s", metric);
	snprintf(out->unit, sizeof out->unit, "%s", mi < 0 ? "starts" :
	         as_metric_unit(mi));
	out->by = by;
	if ((base = as_scenario_dup(sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (measure(base, metric, &out->m_base, &out->sims, err, errlen) != 0 ||
	    !isfinite(out->m_base)) {
		if (isnan(out->m_base))
			snprintf(err, errlen, "the scenario as set does not reach "
			         "%s (a failed start?): nothing to compare with",
			         metric);
		as_scenario_free(base);
		return -1;
	}
	as_scenario_free(base);
	for (int i = 0; i < n; i++)
		if (one_param(sc, metric, params[i], by, out, err, errlen) != 0)
			return -1;
	qsort(out->row, (size_t)out->n, sizeof out->row[0], by_swing);
	return 0;
}
