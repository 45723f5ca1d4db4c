/*
 * cmd-sensitivity-csv.c - what `sensitivity' hands on besides its text:
 * the tidy CSV of every point it ran (--csv: one start's measure a row),
 * the summary of every parameter (--summary: its ends, swing, shape and
 * Sobol indices a row), and the named answers `expect' reads.
 */
#include "cli/cmd-sensitivity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "cli/csv_put.h"

void
sens_unit_token(const char *unit, char *buf, size_t len)
{
	size_t o = 0;

	/* "kg" stays, "%" reads "pct", anything else not a name's '_';
	 * starts are a count, which has no unit to name */
	if (strcmp(unit, "starts") == 0)
		unit = "";
	for (const char *c = unit; *c && o + 4 < len; c++) {
		if (*c == '%') {
			memcpy(buf + o, "pct", 3);
			o += 3;
		} else {
			buf[o++] = (char)((*c >= 'a' && *c <= 'z') ||
			                  (*c >= 'A' && *c <= 'Z') ||
			                  (*c >= '0' && *c <= '9') ? *c : '_');
		}
	}
	buf[o] = '\0';
}

/* "swing_kg", or "swing" for a measure without unit. */
static void
with_unit(char *buf, size_t len, const char *word, const char *unit)
{
	char u[24];

	sens_unit_token(unit, u, sizeof u);
	snprintf(buf, len, "%s%s%s", word, u[0] ? "_" : "", u);
}

/* The Sobol input of param in so, or -1. */
static int
sobol_of(const as_sens_sobol *so, const char *param)
{
	for (int q = 0; so != NULL && q < so->k; q++)
		if (strcmp(so->param[q], param) == 0)
			return q;
	return -1;
}

static int
write_points(FILE *fp, const void *ud)
{
	const sens_result *res = ud;
	const as_sensitivity *s = res->oat;
	char ch[40];

	with_unit(ch, sizeof ch, "change", s->unit);
	fprintf(fp, "rank,param,param_unit,point,offset_pct,param_factor,"
	        "param_value,%s,%s\n", s->metric, ch);
	for (int i = 0; i < s->n; i++) {
		const as_sens_row *r = &s->row[i];

		for (int j = 0; j < AS_SENS_PTS; j++) {
			if (isnan(r->v[j]))
				continue;     /* not tried: no observation */
			fprintf(fp, "%d,", i + 1);
			csv_put_field(fp, r->param);
			fputc(',', fp);
			csv_put_field(fp, r->unit);
			fprintf(fp, ",%d,", j - AS_SENS_MID);
			csv_put_number(fp, (r->f[j] - 1.0) * 100.0);
			fputc(',', fp);
			csv_put_number(fp, r->f[j]);
			fputc(',', fp);
			csv_put_number(fp, r->v[j]);
			fputc(',', fp);
			csv_put_number(fp, r->m[j]);
			fputc(',', fp);
			csv_put_number(fp, r->m[j] - s->m_base);
			fputc('\n', fp);
		}
	}
	return ferror(fp) ? -1 : 0;
}

static void
put_numbers(FILE *fp, const double *v, int n)
{
	for (int i = 0; i < n; i++) {
		fputc(',', fp);
		csv_put_number(fp, v[i]);
	}
}

static int
write_summary(FILE *fp, const void *ud)
{
	const sens_result *res = ud;
	const as_sensitivity *s = res->oat;
	const as_sens_sobol *so = res->sobol;
	char sw[40], jp[40];

	with_unit(sw, sizeof sw, "swing", s->unit);
	with_unit(jp, sizeof jp, "jump", s->unit);
	fprintf(fp, "rank,param,param_unit,param_base,param_low,param_high,"
	        "%s_base,%s_low,%s_high,%s,dir_low,dir_high,smooth,monotone,"
	        "jumps,jump_from,jump_to,%s,bound_pct,S1,S1_lo,S1_hi,ST,ST_lo,"
	        "ST_hi,ST_rank,note\n", s->metric, s->metric, s->metric, sw,
	        jp);
	for (int i = 0; i < s->n; i++) {
		const as_sens_row *r = &s->row[i];
		int q = sobol_of(so, r->param), rank = 0;
		double six[6] = { NAN, NAN, NAN, NAN, NAN, NAN };

		if (q >= 0) {
			const as_sobol_index *x = &so->s.ix[q];
			double v[6] = { x->s1, x->s1_lo, x->s1_hi, x->st, x->st_lo,
			                x->st_hi };

			memcpy(six, v, sizeof six);
			while (so->rank[rank] != q)
				rank++;
		}
		fprintf(fp, "%d,", i + 1);
		csv_put_field(fp, r->param);
		fputc(',', fp);
		csv_put_field(fp, r->unit);
		put_numbers(fp, (double[]){ r->v_base, r->v[0],
		            r->v[AS_SENS_PTS - 1], s->m_base, r->m_low, r->m_high,
		            r->swing }, 7);
		fprintf(fp, ",%d,%d,%d,%d,%d", r->dir_low, r->dir_high, r->smooth,
		        r->monotone, r->njump);
		put_numbers(fp, (double[]){ r->jump_v_lo[0], r->jump_v_hi[0],
		            r->jump_size[0], q >= 0 ? so->half[q] * 100.0 : NAN },
		            4);
		put_numbers(fp, six, 6);
		fputc(',', fp);
		if (q >= 0)
			fprintf(fp, "%d", rank + 1);
		fputc(',', fp);
		csv_put_field(fp, r->shape[0] ? r->shape : r->note);
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

/* fn's table to path, or to the output for "-" (by way of memory, so the
 * table reaches the session's output as the rest of its text does). */
static int
table_to(cmd_ctx *ctx, const char *path, as_write_fn fn, const void *ud)
{
	char err[700];

	if (strcmp(path, "-") == 0) {
		char *buf = NULL;
		size_t len = 0;
		FILE *fp = open_memstream(&buf, &len);

		if (fp == NULL)
			return ctx_error(ctx, "sensitivity: out of memory");
		fn(fp, ud);
		fclose(fp);
		ctx_printf(ctx, "%s", buf);
		free(buf);
		return CMD_OK;
	}
	if (as_file_write(path, fn, ud, err, sizeof err) != 0)
		return ctx_error(ctx, "sensitivity: %s", err);
	return CMD_OK;
}

int
sens_write_tables(cmd_ctx *ctx, const sens_result *res, const char *csv,
                  const char *summary)
{
	if (csv != NULL && table_to(ctx, csv, write_points, res) != CMD_OK)
		return CMD_ERROR;
	if (summary != NULL &&
	    table_to(ctx, summary, write_summary, res) != CMD_OK)
		return CMD_ERROR;
	return CMD_OK;
}

/* "sensitivity.PARAM.FIELD"; 0, 1 when it does not fit a name, 2 when
 * the table is full. */
static int
answer(cmd_ctx *ctx, const char *param, const char *field, double v,
       const char *unit)
{
	char name[ANSWER_NAME_MAX + 8];

	snprintf(name, sizeof name, "sensitivity.%s%s%s", param,
	         param[0] ? "." : "", field);
	if (strlen(name) >= ANSWER_NAME_MAX)
		return 1;
	return answers_set(&ctx->ses.answers, name, v, unit) != 0 ? 2 : 0;
}

int
sens_store_answers(cmd_ctx *ctx, const sens_result *res)
{
	const as_sensitivity *s = res->oat;
	const as_sens_sobol *so = res->sobol;
	const char *u = strcmp(s->unit, "starts") == 0 ? "" : s->unit;
	char sw[40], lo[40], hi[40], base[40];
	int bad = 0, rough = 0;

	answers_forget(&ctx->ses.answers, "sensitivity");
	with_unit(sw, sizeof sw, "swing", s->unit);
	with_unit(lo, sizeof lo, "low", s->unit);
	with_unit(hi, sizeof hi, "high", s->unit);
	with_unit(base, sizeof base, "base", s->unit);
	bad |= answer(ctx, "", base, s->m_base, u);
	for (int i = 0; i < s->n; i++) {
		const as_sens_row *r = &s->row[i];

		rough += r->smooth == 0;
		bad |= answer(ctx, r->param, "rank", i + 1, "");
		bad |= answer(ctx, r->param, sw, r->swing, u);
		bad |= answer(ctx, r->param, lo, r->m_low, u);
		bad |= answer(ctx, r->param, hi, r->m_high, u);
		bad |= answer(ctx, r->param, "smooth", r->smooth, "");
		bad |= answer(ctx, r->param, "monotone", r->monotone, "");
	}
	bad |= answer(ctx, "", "not_smooth", rough, "");
	for (int t = 0; so != NULL && t < so->k; t++) {
		int q = so->rank[t];
		const as_sobol_index *x = &so->s.ix[q];
		const char *p = so->param[q];

		bad |= answer(ctx, p, "ST_rank", t + 1, "");
		bad |= answer(ctx, p, "S1", x->s1, "");
		bad |= answer(ctx, p, "S1_lo", x->s1_lo, "");
		bad |= answer(ctx, p, "S1_hi", x->s1_hi, "");
		bad |= answer(ctx, p, "ST", x->st, "");
		bad |= answer(ctx, p, "ST_lo", x->st_lo, "");
		bad |= answer(ctx, p, "ST_hi", x->st_hi, "");
	}
	if (so != NULL)
		bad |= answer(ctx, "", "sobol_rows", so->s.used, "");
	return bad;
}
