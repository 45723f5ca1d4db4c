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
#include "sim/sensitivity_impl.h"

const char *const as_sens_default_params[] = {
	"friction.static", "friction.coulomb", "friction.viscous",
	"engine.inertia", AS_SENS_TORQUE, AS_SENS_FLOW, "pipe.diameter",
	"pipe.length", "valve.delay", "tank.temperature", NULL,
};

/* The measure of sc: one start's metric, or the starts held from full. */
int
sens_measure(as_scenario *sc, const char *metric, double *v, int *sims, char *err,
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

int
sens_metric_unit(const char *metric, char *unit, size_t ulen, char *err,
                 size_t errlen)
{
	int mi = -1;

	if (strcmp(metric, "starts") == 0) {
		snprintf(unit, ulen, "starts");
		return 0;
	}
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
	snprintf(unit, ulen, "%s", as_metric_unit(mi));
	return 0;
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

/* The measure at factor of the parameter, and the parameter's value
 * there in its display unit.  0, or -1 with why in note (a value the
 * parameter does not take, a start that does not reach the measure). */
static int
at_factor(const as_scenario *sc, const char *metric, const char *param,
          const as_param_info *pi, double factor, double *v, double *m,
          char *shown, size_t slen, int *sims, char *note, size_t nlen)
{
	as_scenario *c = varied(sc, param, pi, factor, shown, slen, note, nlen);
	char why[200], num[64];
	int r;

	*m = NAN;
	*v = factor;
	if (c == NULL)
		return -1;
	if (pi != NULL) {
		param_format_si(pi, param_get(&c->p, pi), num, sizeof num);
		*v = strtod(num, NULL);
	}
	r = sens_measure(c, metric, m, sims, why, sizeof why);
	if (r != 0) {
		*m = NAN;
		snprintf(note, nlen, "%.20s: %.70s", shown, why);
	}
	as_scenario_free(c);
	return r;
}

/* Narrow the jump between points at and at + 1 by bisection: the half
 * whose ends differ more holds it.  A few starts more, and the text can
 * name where the start's events rearrange themselves. */
static void
narrow_jump(const as_scenario *sc, const char *metric, const char *param,
            const as_param_info *pi, as_sens_row *r, int at, int q,
            int *sims)
{
	double fa = r->f[at], fb = r->f[at + 1];
	double ma = r->m[at], mb = r->m[at + 1];
	double va = r->v[at], vb = r->v[at + 1];

	for (int step = 0; step < 4; step++) {
		double fm = (fa + fb) / 2.0, vm, mm;
		char shown[48], note[96];

		if (at_factor(sc, metric, param, pi, fm, &vm, &mm, shown,
		              sizeof shown, sims, note, sizeof note) != 0)
			break;
		if (fabs(mm - ma) > fabs(mb - mm))
			fb = fm, mb = mm, vb = vm;
		else
			fa = fm, ma = mm, va = vm;
	}
	r->jump_v_lo[q] = va;
	r->jump_v_hi[q] = vb;
	r->jump_size[q] = mb - ma;
}

/* The words for a row that is not smooth, naming the metric. */
static void
shape_words(as_sens_row *r, const as_sensitivity *out)
{
	char what[112], words[sizeof r->shape];
	size_t len;

	snprintf(what, sizeof what, "%s", r->shape);
	if (!r->jump) {
		snprintf(words, sizeof words, "%s %.100s: not smooth over the "
		         "range; the bar is not a slope", out->metric, what);
		memcpy(r->shape, words, sizeof words);
		return;
	}
	len = (size_t)snprintf(words, sizeof words, "%s jumps", out->metric);
	for (int q = 0; q < r->njump && len < sizeof words; q++)
		len += (size_t)snprintf(words + len, sizeof words - len, "%s by "
		                        "%+.4g %s between %.5g and %.5g%s%s",
		                        q == 0 ? "" : " and", r->jump_size[q],
		                        fabs(r->jump_size[q]) == 1.0 &&
		                        strcmp(out->unit, "starts") == 0 ? "start" :
		                        out->unit, r->jump_v_lo[q],
		                        r->jump_v_hi[q], r->unit[0] ? " " : "",
		                        r->unit);
	if (len < sizeof words)
		snprintf(words + len, sizeof words - len, ": not smooth over the "
		         "range; the bar is not a slope");
	memcpy(r->shape, words, sizeof words);
}

/* The row's figures of old (the ends, the larger swing) and the sign of
 * each end as printed, from the points. */
static void
row_ends(as_sens_row *r, double base)
{
	double d;

	r->m_low = r->m[0];
	r->m_high = r->m[AS_SENS_PTS - 1];
	r->swing = NAN;
	for (int side = 0; side < 2; side++) {
		double m = side ? r->m_high : r->m_low;
		int *dir = side ? &r->dir_high : &r->dir_low;

		*dir = isnan(m) || as_sens_same_printed(m, base) ? 0 :
		       m > base ? 1 : -1;
		d = fabs(m - base);
		if (isfinite(d) && (isnan(r->swing) || d > r->swing))
			r->swing = d;
	}
}

static int
one_param(const as_scenario *sc, const char *metric, const char *param,
          double by, as_sensitivity *out, char *err, size_t errlen)
{
	const as_param_info *pi = NULL;
	as_sens_row *r = &out->row[out->n];
	int catalogue = strcmp(param, AS_SENS_TORQUE) == 0 ||
	                strcmp(param, AS_SENS_FLOW) == 0, at[AS_SENS_JUMPS];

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
	r->m_low = r->m_high = r->swing = NAN;
	for (int q = 0; q < AS_SENS_JUMPS; q++)
		r->jump_v_lo[q] = r->jump_v_hi[q] = r->jump_size[q] = NAN;
	r->v_base = 1.0;
	r->smooth = r->monotone = 1;
	if (catalogue) {
		snprintf(r->base, sizeof r->base, "1");
	} else {
		char num[64];

		param_show(&sc->p, pi, r->base, sizeof r->base);
		snprintf(r->unit, sizeof r->unit, "%s", pi->unit);
		param_format_si(pi, param_get(&sc->p, pi), num, sizeof num);
		r->v_base = strtod(num, NULL);
	}
	for (int j = 0; j < AS_SENS_PTS; j++) {
		r->f[j] = 1.0 + by * (j - AS_SENS_MID) / AS_SENS_MID;
		r->v[j] = r->m[j] = NAN;
	}
	if (!catalogue && param_get(&sc->p, pi) == 0.0) {
		snprintf(r->note, sizeof r->note, "zero: a fraction of it is "
		         "nothing to vary");
		r->smooth = r->monotone = 0;
		out->n++;
		return 0;
	}
	for (int j = 0; j < AS_SENS_PTS; j++) {
		char shown[48], note[96];

		if (j == AS_SENS_MID) {
			r->v[j] = r->v_base;
			r->m[j] = out->m_base;
			continue;
		}
		if (at_factor(sc, metric, param, pi, r->f[j], &r->v[j], &r->m[j],
		              shown, sizeof shown, &out->sims, note,
		              sizeof note) != 0 && r->note[0] == '\0')
			snprintf(r->note, sizeof r->note, "%s", note);
		if (j == 0 || j == AS_SENS_PTS - 1)
			snprintf(j ? r->high : r->low, sizeof r->low, "%s", shown);
	}
	row_ends(r, out->m_base);
	as_sens_shape(r->m, AS_SENS_PTS, r, at);
	for (int q = 0; q < r->njump; q++)
		narrow_jump(sc, metric, param, pi, r, at[q], q, &out->sims);
	if (!r->smooth)
		shape_words(r, out);
	out->n++;
	return 0;
}

int
as_sensitivity_run(const as_scenario *sc, const char *metric,
                   const char *const *params, int n, double by,
                   as_sensitivity *out, char *err, size_t errlen)
{
	as_scenario *base;

	memset(out, 0, sizeof *out);
	if (!(by > 0.0 && by < 1.0)) {
		snprintf(err, errlen, "--by %g %%: a change between 0 and 100 %%",
		         by * 100.0);
		return -1;
	}
	if (sens_metric_unit(metric, out->unit, sizeof out->unit, err,
	                     errlen) != 0)
		return -1;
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
	out->by = by;
	if ((base = as_scenario_dup(sc)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	if (sens_measure(base, metric, &out->m_base, &out->sims, err, errlen) != 0 ||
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
