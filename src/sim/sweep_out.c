/*
 * sweep_out.c - a sweep's results for machines and people: CSV lines (the
 * varied parameters in their display units, then the metrics) and the
 * summary (success rate, 5/50/95 % quantiles).  Numbers are written in the
 * C locale whatever the front end set.
 */
#include "sim/sweep_impl.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/csvbuf.h"
#include "sim/units.h"

static const char *const campaign_cols[] = {
	"starts_ok", "starts", "air_used_kg", "air_used_m3",
	"bottle_start_bar", "bottle_end_bar"
};
#define N_CAMPAIGN_COLS ((int)(sizeof campaign_cols / sizeof campaign_cols[0]))


int
as_sweep_csv_header(const as_sweep *sw, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };
	int i, first = 1;

	for (i = 0; i < sw->nparams; i++, first = 0)
		csvbuf_add(&o, "%s%s", first ? "" : ",", sw->par[i].column);
	if (sw->campaign) {
		for (i = 0; i < N_CAMPAIGN_COLS; i++, first = 0)
			csvbuf_add(&o, "%s%s", first ? "" : ",", campaign_cols[i]);
	} else {
		for (i = 0; i < as_metric_count(); i++, first = 0) {
			char col[64];

			as_metric_column(i, col, sizeof col);
			csvbuf_add(&o, "%s%s", first ? "" : ",", col);
		}
	}
	csvbuf_add(&o, "\n");
	return csvbuf_finish(&o);
}

static void
out_metrics(csvbuf *o, const as_metrics *m)
{
	char row[2048];

	as_metrics_csv_row(m, row, sizeof row);
	csvbuf_add(o, "%s", row);
}

static void
out_campaign(csvbuf *o, const as_campaign *c)
{
	csvbuf_add(o, "%d,%d,", c->starts_ok, c->n);
	csvbuf_number(o, c->air_used_kg);
	csvbuf_add(o, ",");
	csvbuf_number(o, c->air_used_m3);
	csvbuf_add(o, ",");
	csvbuf_number(o, c->n > 0 ? c->starts[0].m.bottle_start_bar : NAN);
	csvbuf_add(o, ",");
	csvbuf_number(o, c->n > 0 ? c->starts[c->n - 1].m.bottle_end_bar : NAN);
}

int
as_sweep_csv_row(const as_sweep *sw, long i, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };
	const sweep_row *row;
	unit_locale loc;

	if (i < 0 || i >= sw->nrows) {
		if (len > 0)
			buf[0] = '\0';
		return 0;
	}
	row = &sw->rows[i];
	unit_locale_push(&loc);
	for (int k = 0; k < sw->nparams; k++) {
		const sweep_param *p = &sw->par[k];
		double x;

		if (k > 0)
			csvbuf_add(&o, ",");
		if (!p->numeric)
			csvbuf_word(&o, p->word[row->pick[k]]);
		else if (as_unit_from_si(p->info->qty, p->info->unit,
		                         row->value[k], &x) == 0)
			csvbuf_number(&o, x);
		else
			csvbuf_number(&o, row->value[k]);
	}
	if (sw->nparams > 0)
		csvbuf_add(&o, ",");
	if (sw->campaign)
		out_campaign(&o, &row->c);
	else
		out_metrics(&o, &row->m);
	csvbuf_add(&o, "\n");
	unit_locale_pop(&loc);
	return csvbuf_finish(&o);
}

const as_metrics *
as_sweep_metrics(const as_sweep *sw, long i)
{
	if (sw->campaign || i < 0 || i >= sw->nrows)
		return NULL;
	return &sw->rows[i].m;
}

static int
out_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Quantiles 5, 50, 95 % of v[0..n-1] (sorted here), as every figure of
 * the summary (as_sweep_quantile).  NAN when n is 0. */
static void
out_quantiles(double *v, int n, double q[3])
{
	static const double at[3] = { 0.05, 0.50, 0.95 };

	qsort(v, (size_t)n, sizeof v[0], out_cmp);
	for (int k = 0; k < 3; k++)
		q[k] = as_sweep_quantile(v, n, at[k]);
}

/* Visit every start of the sweep: the row's start or its campaign's. */
static const as_metrics *
out_start_at(const as_sweep *sw, long i, int k)
{
	const sweep_row *row = &sw->rows[i];

	if (!sw->campaign)
		return k == 0 ? &row->m : NULL;
	return k < row->c.n ? &row->c.starts[k].m : NULL;
}

/* The summary of rows [from, to). */
static void
out_summarize_rows(const as_sweep *sw, long from, long to,
                   as_sweep_summary *out)
{
	const as_metrics *m;
	double *air, *tfo, *sok;
	long total = 0, i;
	int k, nair = 0;

	memset(out, 0, sizeof *out);
	out->runs = (int)(to - from);
	for (i = from; i < to; i++)
		total += sw->campaign ? sw->rows[i].c.n : 1;
	air = calloc((size_t)total + 1, sizeof air[0]);
	tfo = calloc((size_t)total + 1, sizeof tfo[0]);
	sok = calloc((size_t)(to - from) + 1, sizeof sok[0]);
	if (air == NULL || tfo == NULL || sok == NULL)
		total = 0;
	for (i = from; total > 0 && i < to; i++) {
		for (k = 0; (m = out_start_at(sw, i, k)) != NULL; k++) {
			/* a start the interlocks refused counts as one that did
			 * not succeed, but it drew no air: not in the quantiles */
			out->starts++;
			if (m->started)
				air[nair++] = m->air_used_kg;
			out->ok += m->success;
			if (!isnan(m->t_fuel_on_s))
				tfo[out->n_fuel_on++] = m->t_fuel_on_s;
		}
		sok[i - from] = sw->rows[i].c.starts_ok;
	}
	out->success_rate = out->starts > 0 ? (double)out->ok / out->starts
	                                    : NAN;
	out_quantiles(air, nair, out->air_kg);
	out_quantiles(tfo, out->n_fuel_on, out->t_fuel_on_s);
	out_quantiles(sok, sw->campaign && total > 0 ? out->runs : 0,
	              out->starts_ok);
	free(air);
	free(tfo);
	free(sok);
}

void
as_sweep_summarize(const as_sweep *sw, as_sweep_summary *out)
{
	out_summarize_rows(sw, 0, sw->nrows, out);
}

/* Rows are laid out point by point, repeat rows each (sweep_row_values);
 * an interrupted sweep may end inside its last point. */
int
as_sweep_points(const as_sweep *sw)
{
	return (int)((sw->nrows + sw->repeat - 1) / sw->repeat);
}

void
as_sweep_summarize_point(const as_sweep *sw, int g, as_sweep_summary *out)
{
	long from = (long)g * sw->repeat, to = from + sw->repeat;

	if (g < 0 || from >= sw->nrows) {
		out_summarize_rows(sw, 0, 0, out);
		return;
	}
	out_summarize_rows(sw, from, to < sw->nrows ? to : sw->nrows, out);
}

int
as_sweep_point_label(const as_sweep *sw, int g, char *buf, size_t len)
{
	csvbuf o = { buf, len, 0 };
	const sweep_row *row;
	unit_locale loc;
	int first = 1;

	if (g < 0 || (long)g * sw->repeat >= sw->nrows) {
		if (len > 0)
			buf[0] = '\0';
		return 0;
	}
	row = &sw->rows[(long)g * sw->repeat];
	unit_locale_push(&loc);
	for (int k = 0; k < sw->nparams; k++) {
		const sweep_param *p = &sw->par[k];
		const char *u = p->info->unit;
		double x;

		if (p->kind > SWEEP_GRID)
			continue;   /* drawn per run: no value of the point */
		csvbuf_add(&o, "%s%s=", first ? "" : " ", p->info->name);
		first = 0;
		if (!p->numeric) {
			csvbuf_add(&o, "%s", p->word[row->pick[k]]);
			continue;
		}
		if (as_unit_from_si(p->info->qty, u, row->value[k], &x) != 0)
			x = row->value[k];
		csvbuf_add(&o, "%.6g", x);
		if (u != NULL && *u != '\0' && strcmp(u, "-") != 0)
			csvbuf_add(&o, " %s", u);
	}
	unit_locale_pop(&loc);
	return csvbuf_finish(&o);
}
