/*
 * plot-store.c - keeping the data `plot' draws.  Out of memory is never a
 * reason for a start, a compare or a campaign to fail: what could not be
 * kept is simply not there to plot.
 */
#include "cli/plot-store.h"

#include <stdlib.h>
#include <string.h>

static plot_store *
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
	ps->have_compare = 1;
}

void
plot_store_campaign(cmd_ctx *ctx, const as_campaign *c)
{
	plot_store *ps = plot_store_get(ctx);
	double *bar;
	unsigned char *ok;

	if (ps == NULL)
		return;
	bar = malloc((size_t)(c->n > 0 ? c->n : 1) * sizeof *bar);
	ok = malloc((size_t)(c->n > 0 ? c->n : 1));
	if (bar == NULL || ok == NULL) {
		free(bar);
		free(ok);
		return;
	}
	for (int i = 0; i < c->n; i++) {
		bar[i] = c->starts[i].p_start / 1e5;
		ok[i] = c->starts[i].m.success != 0;
	}
	free(ps->camp_bar);
	free(ps->camp_ok);
	ps->camp_bar = bar;
	ps->camp_ok = ok;
	ps->camp_n = c->n;
	if (as_scenario_format(ctx->sc, "control.mode", ps->camp_mode,
	                       sizeof ps->camp_mode) != 0)
		ps->camp_mode[0] = '\0';
	ps->have_campaign = 1;
}

void
plot_store_free(plot_store *ps)
{
	if (ps == NULL)
		return;
	free(ps->rec);
	free(ps->cmp_rows);
	free(ps->cmp_valid);
	free(ps->camp_bar);
	free(ps->camp_ok);
	free(ps);
}
