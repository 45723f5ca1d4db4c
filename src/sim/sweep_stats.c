/*
 * sweep_stats.c - what a sweep's summary states with its uncertainty: the
 * figures of its runs (every numeric metric per start; a campaign sweep's
 * starts_ok per run before them) sorted, for their quantiles and the
 * order-statistic intervals of those (stats.h).  The figure names are the
 * CSV's columns, units in the names (as_metric_column).
 */
#include "sim/sweep_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/stats.h"

/* The metric of figure c, or -1 for a campaign sweep's starts_ok (c 0). */
static int
stat_metric(const as_sweep *sw, int c)
{
	int k = sw->campaign ? c - 1 : c, i;

	if (k < 0)
		return -1;
	for (i = 0; i < as_metric_count(); i++) {
		const char *text;
		double v;
		as_metrics m;

		memset(&m, 0, sizeof m);
		if (as_metric_get(&m, as_metric_name(i), &v, &text) != 1)
			continue;   /* a word: no quantile */
		if (k-- == 0)
			return i;
	}
	return -2;
}

int
as_sweep_stat_count(const as_sweep *sw)
{
	int n = 0;

	while (stat_metric(sw, n) != -2)
		n++;
	return n;
}

int
as_sweep_stat_name(const as_sweep *sw, int c, char *buf, size_t len)
{
	int i = stat_metric(sw, c);

	if (i == -1)
		return snprintf(buf, len, "starts_ok");
	return as_metric_column(i < 0 ? -1 : i, buf, len);
}

const char *
as_sweep_stat_unit(const as_sweep *sw, int c)
{
	int i = stat_metric(sw, c);

	return i >= 0 ? as_metric_unit(i) : "";
}

static int
stat_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Rows [*from, *to) of point g, every row for g < 0. */
static void
stat_rows(const as_sweep *sw, int g, long *from, long *to)
{
	*from = 0;
	*to = sw->nrows;
	if (g >= 0) {
		*from = (long)g * sw->repeat;
		*to = *from + sw->repeat < sw->nrows ? *from + sw->repeat
		                                      : sw->nrows;
		if (*from > sw->nrows)
			*from = sw->nrows;
	}
}

double *
as_sweep_stat_sorted(const as_sweep *sw, int g, int c, long *n)
{
	int mi = stat_metric(sw, c);
	long from, to, room = 0, k = 0;
	double *v;

	*n = 0;
	stat_rows(sw, g, &from, &to);
	for (long r = from; r < to; r++)
		room += sw->campaign ? sw->rows[r].c.n + 1 : 1;
	if ((v = malloc(((size_t)room + 1) * sizeof *v)) == NULL)
		return NULL;
	for (long r = from; r < to && mi != -2; r++) {
		const sweep_row *row = &sw->rows[r];
		int ns = sw->campaign ? row->c.n : 1;

		if (mi == -1) {
			v[k++] = row->c.starts_ok;
			continue;
		}
		for (int s = 0; s < ns; s++) {
			const as_metrics *m = sw->campaign ? &row->c.starts[s].m
			                                   : &row->m;
			const char *text;
			double x;

			/* a start the interlocks refused drew no air and ran
			 * nothing: it is in the success rate, not the quantiles */
			if (!m->started ||
			    as_metric_get(m, as_metric_name(mi), &x, &text) != 1 ||
			    isnan(x))
				continue;
			v[k++] = x;
		}
	}
	qsort(v, (size_t)k, sizeof v[0], stat_cmp);
	*n = k;
	return v;
}

double
as_sweep_quantile(const double *sorted, long n, double p)
{
	double h = (double)(n - 1) * p;
	long lo = (long)floor(h);

	if (n <= 0)
		return NAN;
	if (lo + 1 >= n)
		return sorted[n - 1];
	return sorted[lo] + (h - (double)lo) * (sorted[lo + 1] - sorted[lo]);
}

int
as_sweep_stat_quantile(const as_sweep *sw, int g, int c, double p,
                       double *q, double *lo, double *hi)
{
	long n;
	double *v = as_sweep_stat_sorted(sw, g, c, &n);

	*q = *lo = *hi = NAN;
	if (v == NULL)
		return -1;
	*q = as_sweep_quantile(v, n, p);
	if (n > 0)
		as_quantile_interval(v, n, p, 0.95, lo, hi);
	free(v);
	return (int)(n < 0x7fffffff ? n : 0x7fffffff);
}
