/*
 * plot-store.c - keeping the data `plot' draws.  Out of memory is never a
 * reason for a start, a compare or a campaign to fail: what could not be
 * kept is simply not there to plot.
 */
#include "cli/plot-store.h"

#include "airstart/metrics.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

plot_store *
plot_store_get(cmd_ctx *ctx)
{
	if (ctx->plots == NULL)
		ctx->plots = calloc(1, sizeof *ctx->plots);
	return ctx->plots;
}

void
plot_store_sample(cmd_ctx *ctx, const as_sample *s)
{
	plot_store *ps = plot_store_get(ctx);

	if (ps == NULL)
		return;
	while (ps->n > 0 && ps->rec[ps->n - 1].t >= s->t)
		ps->n--;
	if (ps->n == 0) {
		ps->stride = 1;
		ps->skip = 0;
	}
	if (ps->skip > 0) {
		ps->skip--;
		return;
	}
	if (ps->n == PLOT_REC_MAX) {
		/* keep every other sample and take every other one from now */
		for (int i = 0; i < ps->n / 2; i++)
			ps->rec[i] = ps->rec[2 * i];
		ps->n /= 2;
		ps->stride *= 2;
	}
	if (ps->n == ps->cap) {
		int cap = ps->cap ? ps->cap * 2 : 1024;
		as_sample *nr;

		if (cap > PLOT_REC_MAX)
			cap = PLOT_REC_MAX;
		if ((nr = realloc(ps->rec, (size_t)cap * sizeof *nr)) == NULL)
			return;
		ps->rec = nr;
		ps->cap = cap;
	}
	ps->rec[ps->n++] = *s;
	ps->skip = ps->stride - 1;
}

void
plot_store_compare(cmd_ctx *ctx, const as_compare *c)
{
	plot_store *ps = plot_store_get(ctx);
	size_t cells = (size_t)(c->nrevs + 1) * (size_t)c->nmodes;
	as_sample *rows;
	unsigned char *valid;

	if (ps == NULL)
		return;
	rows = malloc(cells * sizeof *rows);
	valid = malloc(cells);
	if (rows == NULL || valid == NULL) {
		free(rows);
		free(valid);
		return;
	}
	for (int r = 0; r <= c->nrevs; r++)
		for (int m = 0; m < c->nmodes; m++) {
			const as_sample *s = as_compare_at(c, r, m);
			size_t at = (size_t)r * (size_t)c->nmodes + (size_t)m;

			valid[at] = s != NULL;
			if (s != NULL)
				rows[at] = *s;
		}
	free(ps->cmp_rows);
	free(ps->cmp_valid);
	ps->cmp_rows = rows;
	ps->cmp_valid = valid;
	ps->nmodes = c->nmodes;
	ps->nrevs = c->nrevs;
	memcpy(ps->mode, c->mode, sizeof ps->mode);
	memcpy(ps->cmp_metrics, c->metrics, sizeof ps->cmp_metrics);
	snprintf(ps->cmp_kind, sizeof ps->cmp_kind, "%s", c->kind);
	ps->have_compare = 1;
	/* the scenarios are this compare's only when given just before */
	if (!ps->cmp_sc_pending || ps->cmp_sc_n != c->nmodes)
		plot_store_compare_drop(ps);
	ps->cmp_sc_pending = 0;
}

void
plot_store_campaign(cmd_ctx *ctx, const as_campaign *c)
{
	plot_store *ps = plot_store_get(ctx);
	double *bar;
	unsigned char *ok;
	as_metrics *m;

	if (ps == NULL)
		return;
	bar = malloc((size_t)(c->n > 0 ? c->n : 1) * sizeof *bar);
	ok = malloc((size_t)(c->n > 0 ? c->n : 1));
	m = malloc((size_t)(c->n > 0 ? c->n : 1) * sizeof *m);
	if (bar == NULL || ok == NULL || m == NULL) {
		free(bar);
		free(ok);
		free(m);
		return;
	}
	for (int i = 0; i < c->n; i++) {
		bar[i] = c->starts[i].p_start / 1e5;
		ok[i] = c->starts[i].m.success != 0;
		m[i] = c->starts[i].m;
	}
	free(ps->camp_bar);
	free(ps->camp_ok);
	free(ps->camp_m);
	ps->camp_bar = bar;
	ps->camp_ok = ok;
	ps->camp_m = m;
	ps->camp_n = c->n;
	if (as_scenario_format(ctx->ses.sc, "control.mode", ps->camp_mode,
	                       sizeof ps->camp_mode) != 0)
		ps->camp_mode[0] = '\0';
	ps->have_campaign = 1;
}

/* Split a CSV line into at most max fields in place (quoted fields
 * unquoted; a reason holds no '"'); the count. */
static int
plot_csv_split(char *line, char **field, int max)
{
	int n = 0;
	char *p = line;

	line[strcspn(line, "\n")] = '\0';
	while (n < max) {
		if (*p == '"') {
			field[n++] = ++p;
			p += strcspn(p, "\"");
			if (*p == '"')
				*p++ = '\0';
		} else {
			field[n++] = p;
			p += strcspn(p, ",");
		}
		if (*p != ',')
			break;
		*p++ = '\0';
	}
	return n;
}

/* The first metric column: where the parameters end. */
static int
plot_sweep_params(char **name, int n)
{
	for (int i = 0; i < n; i++)
		if (strcmp(name[i], as_metric_name(0)) == 0 ||
		    strcmp(name[i], "starts_ok") == 0)
			return i;
	return -1;
}

void
plot_store_sweep(cmd_ctx *ctx, const as_sweep *sw)
{
	plot_store *ps = plot_store_get(ctx);
	long rows = as_sweep_rows(sw);
	char line[8192], *field[256];
	int cols, params;
	char (*names)[48] = NULL, (*text)[32] = NULL, (*outc)[16] = NULL;
	double *val = NULL;
	unsigned char *ok = NULL;
	int oc = -1;

	if (ps == NULL || rows <= 0)
		return;
	if (rows > PLOT_SWEEP_MAX_ROWS)
		rows = PLOT_SWEEP_MAX_ROWS;
	if (as_sweep_csv_header(sw, line, sizeof line) >= (int)sizeof line)
		return;
	cols = plot_csv_split(line, field, 256);
	if ((params = plot_sweep_params(field, cols)) <= 0)
		return;
	names = malloc((size_t)cols * sizeof *names);
	val = malloc((size_t)rows * (size_t)cols * sizeof *val);
	text = malloc((size_t)rows * (size_t)params * sizeof *text);
	ok = malloc((size_t)rows);
	if (names == NULL || val == NULL || text == NULL || ok == NULL)
		goto fail;
	for (int c = 0; c < cols; c++) {
		snprintf(names[c], sizeof names[c], "%s", field[c]);
		if (strcmp(field[c], "outcome") == 0)
			oc = c;
	}
	if (oc >= 0 && (outc = calloc((size_t)rows, sizeof *outc)) == NULL)
		goto fail;
	for (long r = 0; r < rows; r++) {
		const as_metrics *m = as_sweep_metrics(sw, r);
		int n;

		/* the engine's verdict on the start, not a column's word */
		ok[r] = m == NULL || m->success;

		if (as_sweep_csv_row(sw, r, line, sizeof line) >= (int)sizeof line)
			goto fail;
		n = plot_csv_split(line, field, 256);
		for (int c = 0; c < cols; c++) {
			double *v = &val[(size_t)r * (size_t)cols + (size_t)c];
			char *end;

			*v = NAN;
			if (c < n && field[c][0] != '\0') {
				double d = strtod(field[c], &end);
				if (*end == '\0')
					*v = d;
			}
			if (c < params)
				snprintf(text[(size_t)r * (size_t)params + (size_t)c],
				         sizeof text[0], "%s", c < n ? field[c] : "");
			if (c == oc && c < n)
				snprintf(outc[r], sizeof outc[0], "%s", field[c]);
		}
	}
	free(ps->sw_name);
	free(ps->sw_val);
	free(ps->sw_text);
	free(ps->sw_ok);
	ps->sw_ok = ok;
	free(ps->sw_outcome);
	ps->sw_outcome = outc;
	ps->sw_name = names;
	ps->sw_val = val;
	ps->sw_text = text;
	ps->sw_cols = cols;
	ps->sw_params = params;
	ps->sw_rows = rows;
	ps->sw_once = as_sweep_points(sw) == as_sweep_rows(sw);
	ps->have_sweep = 1;
	return;
fail:
	free(ok);
	free(names);
	free(val);
	free(text);
	free(outc);
}

void
plot_store_sensitivity(cmd_ctx *ctx, const as_sensitivity *s)
{
	plot_store *ps = plot_store_get(ctx);

	if (ps == NULL)
		return;
	ps->sens = *s;
	ps->have_sens = 1;
}

void
plot_store_size(cmd_ctx *ctx, const as_size_opts *o,
                const char *const *modes, int n, const as_size_result *res)
{
	plot_store *ps = plot_store_get(ctx);
	char (*names)[32];
	as_size_result *r;

	if (ps == NULL || n < 1)
		return;
	names = malloc((size_t)n * sizeof *names);
	r = malloc((size_t)n * sizeof *r);
	if (names == NULL || r == NULL) {
		free(names);
		free(r);
		return;
	}
	for (int i = 0; i < n; i++) {
		if (modes != NULL)
			snprintf(names[i], sizeof names[i], "%s", modes[i]);
		else if (as_scenario_format(ctx->ses.sc, "control.mode", names[i],
		                            sizeof names[i]) != 0)
			names[i][0] = '\0';
		r[i] = res[i];
	}
	free(ps->size_mode);
	free(ps->size_res);
	ps->size_mode = names;
	ps->size_res = r;
	ps->size_n = n;
	ps->size_starts = o->starts;
	if (!isnan(o->p_from))
		snprintf(ps->size_from, sizeof ps->size_from, "%g bar",
		         o->p_from / 1e5);
	else if (as_scenario_format(ctx->ses.sc, "tank.pressure", ps->size_from,
	                            sizeof ps->size_from) != 0)
		ps->size_from[0] = '\0';
	ps->have_size = 1;
}

void
plot_store_free(plot_store *ps)
{
	if (ps == NULL)
		return;
	free(ps->sw_name);
	free(ps->sw_val);
	free(ps->sw_text);
	free(ps->sw_ok);
	free(ps->sw_outcome);
	free(ps->rec);
	free(ps->cmp_rows);
	free(ps->cmp_valid);
	plot_store_compare_drop(ps);
	free(ps->camp_bar);
	free(ps->camp_ok);
	free(ps->camp_m);
	free(ps->size_mode);
	free(ps->size_res);
	free(ps);
}
