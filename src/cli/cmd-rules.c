/*
 * cmd-rules.c - `rules [--csv FILE]': the class rules' table of the
 * loaded plant beside its simulated figures (plant_rules.h), pass or fail
 * and the margin per line, the answers kept for `expect' (rules.*), and
 * the table as one CSV ("-": standard output, the table then not
 * printed).  The figures come from the plant's description as loaded
 * (the receivers as filled), not from where the session's plant stands.
 */
#include "cli/cmd-rules.h"
#include "cli/study-csv.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "airstart/plant_rules.h"
#include "cli/answers.h"
#include "cli/cmd-opt.h"
#include "cli/csv_put.h"
#include "cli/rules_fmt.h"

static int rl_rules(cmd_ctx *, int, char **);

const cmd_opt cmd_opt_rules_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "write the table as CSV to FILE (-: standard output, the "
	        "table then not printed)"
};
static const cmd_opt *const rl_opts[] = { &cmd_opt_rules_csv, NULL };

const cmd_entry cmd_rules_entry = {
	.flags = CMD_SANDBOX_REFUSED,  /* many starts, as size */
	"rules", NULL, "plant", 0, -1, "[--csv FILE]",
	"the class rules checked on the loaded plant by simulation: a line "
	"per requirement, pass or fail and the margin", rl_rules,
	NULL, rl_opts
};

/* The units a line's numbers come in (rules.h), as the columns name
 * them: a count of receivers or compressors is a count. */
static const struct { const char *unit, *col; } rl_units[] = {
	{ "starts", "starts" }, { "receivers", "count" },
	{ "compressors", "count" }, { "%", "pct" }, { "min", "min" },
};
#define RL_NUNITS ((int)(sizeof rl_units / sizeof rl_units[0]))
/* The distinct column units, in the header's order. */
static const char *const rl_cols[] = { "starts", "count", "pct", "min" };
#define RL_NCOLS ((int)(sizeof rl_cols / sizeof rl_cols[0]))

static int
rl_col_of(const char *unit)
{
	for (int k = 0; k < RL_NUNITS; k++)
		if (strcmp(unit, rl_units[k].unit) == 0)
			for (int c = 0; c < RL_NCOLS; c++)
				if (strcmp(rl_units[k].col, rl_cols[c]) == 0)
					return c;
	return -1;
}

/* The whole table, a row per line: one header line, the unit in every
 * number's column name (required_starts, simulated_min, ...), a line's
 * numbers in the columns of its unit and the others empty, so a column
 * holds one quantity in one unit. */
int
rules_csv_write(FILE *fp, const as_plant_desc *d, const as_rules_table *t)
{
	static const char *const qty[] = { "required", "simulated", "margin" };

	fputs("line,requirement,engine,rule,comparison", fp);
	for (int c = 0; c < RL_NCOLS; c++)
		for (int q = 0; q < 3; q++)
			fprintf(fp, ",%s_%s", qty[q], rl_cols[c]);
	fputs(",verdict,source\n", fp);
	for (int i = 0; i < t->n; i++) {
		const as_rule_line *l = &t->line[i];
		const double v[3] = { l->required, l->figure, l->margin };
		int col = rl_col_of(l->unit);
		fprintf(fp, "%d,", i + 1);
		csv_put_field(fp, l->what);
		fputc(',', fp);
		if (l->engine >= 0)
			csv_put_field(fp, as_plant_desc_engine(d, l->engine)->name);
		fprintf(fp, ",%s,%s", as_rules_key(l->rule),
		        l->cmp == AS_RULE_AT_LEAST ? "at least" : "at most");
		for (int c = 0; c < RL_NCOLS; c++)
			for (int q = 0; q < 3; q++) {
				fputc(',', fp);
				if (c == col)
					csv_put_number(fp, v[q]);
			}
		fprintf(fp, ",%s,", as_rule_verdict_name(l->verdict));
		csv_put_field(fp, l->source);
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

int
rules_csv_file(cmd_ctx *ctx, const char *cmd, const char *path,
               rules_csv_fn fn, const void *a, const void *b)
{
	return study_table_to(ctx, cmd, path, fn, a, b);
}

static int
rl_csv(FILE *fp, const void *a, const void *b)
{
	return rules_csv_write(fp, a, b);
}

/* rules.passed, rules.failed, rules.plant_starts, rules.charge_time_min,
 * rules.NAME.starts and rules.NAME.least_bar. */
static void
rl_answers(cmd_ctx *ctx, const as_plant_desc *d, const as_plant_figures *f,
           const as_rules_table *t)
{
	ses_answers *a = &ctx->ses.answers;
	char name[ANSWER_NAME_MAX];

	answers_forget(a, "rules");
	answers_set(a, "rules.passed", t->passed, "");
	answers_set(a, "rules.failed", t->failed, "");
	answers_set(a, "rules.unknown", t->unknown, "");
	answers_set(a, "rules.plant_starts", f->plant_starts < 0 ? NAN :
	            f->plant_starts, "");
	answers_set(a, "rules.plant_needed", t->need.main_total, "");
	for (int i = 0; i < t->n; i++)
		if (t->line[i].rule == AS_RULE_CHARGE_TIME)
			answers_set(a, "rules.charge_time_min", t->line[i].figure,
			            "min");
	for (int i = 0; i < f->n_engines; i++) {
		const char *e = as_plant_desc_engine(d, i)->name;
		snprintf(name, sizeof name, "rules.%s.starts", e);
		answers_set(a, name, f->starts[i], "");
		snprintf(name, sizeof name, "rules.%s.least_bar", e);
		answers_set(a, name, f->p_least[i] / 1e5, "bar");
	}
}

/* The lines above the table: how the figures were simulated. */
void
rules_print_how(cmd_ctx *ctx, const as_plant_desc *d,
                const as_plant_figures *f)
{
	ctx_printf(ctx, "figures simulated from the receivers as filled, "
	           "compressors off; a start from below the engine's least "
	           "starting pressure is not made\n");
	ctx_printf(ctx, "least starting pressure:");
	for (int i = 0; i < f->n_engines; i++)
		ctx_printf(ctx, "%s %s %.2f bar", i ? "," : "",
		           as_plant_desc_engine(d, i)->name, f->p_least[i] / 1e5);
	ctx_printf(ctx, "\n");
	if (f->n_order > 0) {
		ctx_printf(ctx, "worst order of %d tried:", f->orders_tried);
		for (int i = 0; i < f->n_order; i++)
			ctx_printf(ctx, " %s", as_plant_desc_engine(d,
			           f->worst_order[i])->name);
		ctx_printf(ctx, ", each its own count in turn, repeated\n");
	}
}

/* Ctrl-C is the operator's wish: said, nothing stored, CMD_OK. */
int
rules_interrupted(cmd_ctx *ctx, const char *cmd)
{
	ctx_printf(ctx, "%s%s: interrupted; no figures kept\n",
	           ctx->io.interactive ? "\n" : "", cmd);
	return CMD_OK;
}

/* The table and its closing count. */
int
rules_print_table(cmd_ctx *ctx, const as_rules_table *t)
{
	char *text = rules_fmt_table(t);

	if (text == NULL)
		return ctx_error(ctx, "rules: out of memory");
	ctx_printf(ctx, "%s", text);
	free(text);
	ctx_printf(ctx, "%d passed, %d failed\n", t->passed, t->failed);
	return CMD_OK;
}

static int
rl_rules(cmd_ctx *ctx, int argc, char **argv)
{
	const char *csv = NULL;
	const as_plant_desc *d;
	as_plant_figures f;
	as_rules_table t;
	char err[900];
	cmd_optval v;
	int st;

	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-')
			return ctx_error(ctx, "rules: '%s': the command takes only "
			                 "--csv FILE", argv[i]);
		if (cmd_opt_read(ctx, "rules", rl_opts, argc, argv, &i, &v) !=
		    CMD_OK)
			return CMD_ERROR;
		csv = v.text;
	}
	if (ctx->ses.plant == NULL)
		return ctx_error(ctx, "rules: no plant loaded; use plant FILE "
		                 "first");
	d = as_plant_desc_of(ctx->ses.plant);
	st = as_plant_figures_sim(d, 0, ctx->interrupt, &f, err, sizeof err);
	if (st == AS_CAMPAIGN_INTERRUPTED)
		return rules_interrupted(ctx, "rules");
	if (st != 0 || as_plant_rules_table(d, &f, &t, err, sizeof err) != 0)
		return ctx_error(ctx, "rules: %s", err);
	rl_answers(ctx, d, &f, &t);
	if (csv == NULL || strcmp(csv, "-") != 0) {
		ctx_printf(ctx, "rules: plant %s\n", as_plant_desc_name(d));
		rules_print_how(ctx, d, &f);
		if (rules_print_table(ctx, &t) != CMD_OK)
			return CMD_ERROR;
	}
	if (csv != NULL)
		return rules_csv_file(ctx, "rules", csv, rl_csv, d, &t);
	return CMD_OK;
}
