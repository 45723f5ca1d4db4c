/*
 * cmd-size-plant.c - `size --plant [--ensemble N [--ensemble-seed S]]
 * [--csv FILE]': the least volume of the loaded plant's main receivers,
 * all equal, that meets every line of its class rules (plant_rules.h),
 * the line that decides it, and the table at that volume; with an
 * ensemble, the volume's spread as `size --ensemble' gives it for one
 * engine.  The answers go to `expect' as size.plant.*.
 */
#include "cli/cmd-rules.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "cli/answers.h"
#include "cli/cmd-ensemble.h"
#include "cli/cmd-ensemble-impl.h"

const cmd_opt cmd_opt_size_plant = {
	.name = "--plant", .kind = CMD_OPT_FLAG,
	.help = "instead of N starts: the least equal volume of the loaded "
	        "plant's main receivers meeting every class-rules line, and "
	        "the line that decides it",
};
const cmd_opt cmd_opt_size_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "with --plant: the answer (an ensemble: a row per member) as "
	        "CSV to FILE (-: standard output)",
};
static const cmd_opt *const sp_opts[] = {
	&cmd_opt_size_plant, &cmd_opt_size_csv, &cmd_opt_ensemble,
	&cmd_opt_ensemble_seed, NULL
};

static int
sp_main_receivers(const as_plant_desc *d)
{
	int n = 0;

	for (int r = 0; r < as_plant_desc_receivers(d); r++)
		n += as_plant_main_receiver(d, r);
	return n;
}

static int
sp_csv_one(FILE *fp, const void *a, const void *b)
{
	const as_plant_size *s = a;
	(void)b;
	fprintf(fp, "found,volume_m3,below_m3,charge_max_m3,deciding\n");
	fprintf(fp, "%d,%.6g,%.6g,%.6g,\"%s\"\n", s->found, s->volume, s->v_lo,
	        s->v_charge_max, s->deciding);
	return ferror(fp) ? -1 : 0;
}

static int
sp_csv_ens(FILE *fp, const void *a, const void *b)
{
	const as_ens_size *s = a;
	(void)b;
	fprintf(fp, "member,volume_m3\n");
	for (int i = 0; i < s->n; i++) {
		fprintf(fp, "%d,", i + 1);
		if (isfinite(s->volume[i]))
			fprintf(fp, "%.6g", s->volume[i]);
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}

/* The table at the volume found, figures to the first failure. */
static int
sp_table(cmd_ctx *ctx, const as_plant_desc *d, double v)
{
	as_plant_desc *c = as_plant_desc_with_volume(d, v);
	as_plant_figures f;
	as_rules_table t;
	char err[900];
	int st = CMD_OK;

	if (c == NULL)
		return ctx_error(ctx, "size: out of memory");
	st = as_plant_figures_sim(c, 0, ctx->interrupt, &f, err, sizeof err);
	if (st == AS_CAMPAIGN_INTERRUPTED)
		st = rules_interrupted(ctx, "size --plant (its table)");
	else if (st != 0 ||
	         as_plant_rules_table(c, &f, &t, err, sizeof err) != 0)
		st = ctx_error(ctx, "size: %s", err);
	else
		st = rules_print_table(ctx, &t);
	as_plant_desc_free(c);
	return st;
}

static void
sp_answers(cmd_ctx *ctx, const as_plant_size *s)
{
	ses_answers *a = &ctx->ses.answers;

	answers_forget(a, "size.plant");
	answers_set(a, "size.plant.found", s->found, "");
	answers_set(a, "size.plant.volume_m3", s->found ? s->volume : NAN,
	            "m3");
	answers_set(a, "size.plant.charge_max_m3", s->v_charge_max, "m3");
}

static int
sp_one(cmd_ctx *ctx, const as_plant_desc *d, const char *csv)
{
	as_plant_size s;
	char err[900];
	int to_out = csv != NULL && strcmp(csv, "-") == 0;

	int st = as_plant_size_run(d, ctx->interrupt, &s, err, sizeof err);

	if (st == AS_CAMPAIGN_INTERRUPTED)
		return rules_interrupted(ctx, "size --plant");
	if (st != 0)
		return ctx_error(ctx, "size: %s", err);
	sp_answers(ctx, &s);
	if (!to_out) {
		ctx_printf(ctx, "size --plant: least volume of each of the %d "
		           "main receivers of plant %s (all equal) meeting every "
		           "line of the class rules %s; bisection to %g %%\n",
		           sp_main_receivers(d), as_plant_desc_name(d),
		           as_plant_desc_rules(d)->name, AS_PLANT_SIZE_TOL * 100);
		if (s.found) {
			ctx_printf(ctx, "volume: %.2f m3 per receiver (%.4f m3; "
			           "%.4f m3 fails)\n", ceil(s.volume * 100.0) / 100.0,
			           s.volume, s.v_lo);
			ctx_printf(ctx, "decided by: %s\n", s.deciding);
		} else {
			ctx_printf(ctx, "volume: none: %s\n", s.why);
		}
		if (isfinite(s.v_charge_max))
			ctx_printf(ctx, "the charge time allows at most %.3f m3 per "
			           "receiver\n", s.v_charge_max);
		if (s.found && sp_table(ctx, d, s.volume) != CMD_OK)
			return CMD_ERROR;
	}
	if (csv != NULL)
		return rules_csv_file(ctx, "size", csv, sp_csv_one, &s, NULL);
	return CMD_OK;
}

static void
sp_ens_answers(cmd_ctx *ctx, const as_ens_size *s)
{
	static const struct { const char *name; double q; } qs[] = {
		{ "size.plant.min_m3", 1e-9 }, { "size.plant.p10_m3", 0.1 },
		{ "size.plant.p50_m3", 0.5 }, { "size.plant.p90_m3", 0.9 },
		{ "size.plant.max_m3", 1.0 },
	};
	ses_answers *a = &ctx->ses.answers;

	answers_forget(a, "size.plant");
	answers_set(a, "size.plant.members", s->n, "");
	answers_set(a, "size.plant.found", s->found, "");
	for (size_t k = 0; k < sizeof qs / sizeof qs[0]; k++)
		answers_set(a, qs[k].name, as_ens_quantile(s->volume, s->n,
		            qs[k].q), "m3");
}

static int
sp_ensemble(cmd_ctx *ctx, const as_plant_desc *d, const cmd_ens *e,
            const char *csv)
{
	static const double q[] = { 1e-9, 0.1, 0.5, 0.9, 1.0 };
	int to_out = csv != NULL && strcmp(csv, "-") == 0, st;
	char err[900];
	ens_progress prog;
	as_ens_opts o;
	as_ens_size s;

	ens_opts(ctx, e, "size", &prog, &o);
	st = as_plant_size_ensemble(d, &o, &s, err, sizeof err);
	if (st != 0 && ens_failed(ctx, "size", st, err))
		return CMD_ERROR;
	sp_ens_answers(ctx, &s);
	if (!to_out) {
		ctx_printf(ctx, "size --plant: least volume of each main receiver "
		           "of plant %s meeting every class-rules line, per "
		           "member (every engine's scenario times the member's "
		           "factors)\n", as_plant_desc_name(d));
		ens_header(ctx, e, s.n, 0);
		ctx_printf(ctx, "members  found   min_m3   p10_m3   p50_m3   "
		           "p90_m3   max_m3\n%7d  %5d", s.n, s.found);
		for (int k = 0; k < 5; k++) {
			double v = as_ens_quantile(s.volume, s.n, q[k]);
			if (isnan(v))
				ctx_printf(ctx, "  %7s", "-");
			else if (isinf(v))
				ctx_printf(ctx, "  %7s", "none");
			else
				ctx_printf(ctx, "  %7.4f", v);
		}
		ctx_printf(ctx, "\npN: the least volume enough for N %% of the "
		           "members (nearest rank); none: no volume meets every "
		           "line\n");
	}
	st = csv != NULL ? rules_csv_file(ctx, "size", csv, sp_csv_ens, &s,
	                                  NULL) : CMD_OK;
	as_ens_size_free(&s);
	return st;
}

static int
sp_size(cmd_ctx *ctx, int argc, char **argv)
{
	const char *csv = NULL, *stray = NULL;
	cmd_optval v;
	cmd_ens e;

	cmd_ens_init(&e);
	/* the options first, so a wrong one is named before a stray word */
	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-') {
			stray = stray != NULL ? stray : argv[i];
			continue;
		}
		if (cmd_opt_read(ctx, "size --plant", sp_opts, argc, argv, &i,
		                 &v) != CMD_OK)
			return CMD_ERROR;
		if (v.opt == &cmd_opt_size_csv)
			csv = v.text;
		else
			cmd_ens_take(&e, &v);
	}
	if (stray != NULL)
		return ctx_error(ctx, "size: '%s': size --plant takes no count or "
		                 "mode (the rules give the starts)", stray);
	if (cmd_ens_check(ctx, "size", &e) != CMD_OK)
		return CMD_ERROR;
	if (ctx->ses.plant == NULL)
		return ctx_error(ctx, "size --plant: no plant loaded; use plant "
		                 "FILE first");
	if (e.members > 0)
		return sp_ensemble(ctx, as_plant_desc_of(ctx->ses.plant), &e, csv);
	return sp_one(ctx, as_plant_desc_of(ctx->ses.plant), csv);
}

int
cmd_size_plant_handover(cmd_ctx *ctx, int argc, char **argv, int *st)
{
	for (int i = 1; i < argc; i++)
		if (strcmp(argv[i], "--plant") == 0) {
			*st = sp_size(ctx, argc, argv);
			return 1;
		}
	return 0;
}
