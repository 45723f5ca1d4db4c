/*
 * cmd-campaign.c - consecutive starts from one bottle (`campaign'):
 * options in, the engine library's results out as a table for people or
 * CSV for machines; the options and lines that the class-rule sizing
 * built on it (`size', cmd-size.c) shares.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/campaign.h"
#include "cli/cmd-campaign.h"
#include "cli/cmd-campaign-csv.h"
#include "cli/cmd-ensemble.h"
#include "cli/cmd-opt.h"
#include "cli/plot-store.h"
#include "cli/study-csv.h"

static int camp_campaign(cmd_ctx *, int, char **);

static const char *const camp_angles[] = { "fixed", "random", NULL };

/* The options of the campaigns, shared by campaign and size
 * (cmd-campaign.h). */
const cmd_opt camp_opt_angle = {
	.name = "--angle", .arg = "fixed|random", .kind = CMD_OPT_WORD,
	.words = camp_angles,
	.help = "the initial crank angle: engine.crank_angle every time "
	        "(default), or drawn over the working cycle, 0 to 720 deg",
};
const cmd_opt camp_opt_seed = {
	.name = "--seed", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = 0, .hi = 2147483647L,
	.help = "seed of the drawn angles (default 1)",
};
const cmd_opt camp_opt_keep_temperature = {
	.name = "--keep-temperature", .kind = CMD_OPT_FLAG,
	.help = "the receiver held cold: each start at once from the previous "
	        "one's end pressure and temperature (by default the "
	        "temperature goes back to tank.temperature at that pressure, "
	        "as the thesis's Sec. 6.7.1 does: air mass is lost)",
};
const cmd_opt camp_opt_rest = {
	.name = "--rest", .arg = "TIME", .kind = CMD_OPT_QTY,
	.qty = AS_QTY_TIME, .unit = "s",
	.help = "rest this long between starts: the engine stopped, the "
	        "plant run on at rest at constant mass (compressor as set), "
	        "the receiver warming as the model has it; a bare number is "
	        "in seconds",
};
static const cmd_opt camp_opt_max = {
	.name = "--max", .arg = "N", .kind = CMD_OPT_LONG, .lo = 1, .hi = 10000,
	.help = "stop after N starts (default 100)",
};

static const cmd_opt *const camp_campaign_opts[] = {
	&study_opt_csv, &study_opt_summary, &camp_opt_max, &camp_opt_angle,
	&camp_opt_seed,
	&camp_opt_keep_temperature, &camp_opt_rest, &cmd_opt_no_faults,
	&cmd_opt_ensemble, &cmd_opt_ensemble_seed, NULL
};

const cmd_entry cmd_campaign_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"campaign", NULL, "campaigns", 0, -1, "[OPTION...]",
	"consecutive starts from the bottle until one fails or an interlock "
	"refuses one; --ensemble N: their spread over drawn catalogues and "
	"friction", camp_campaign,
	cpl_args_options, camp_campaign_opts
};

/* The human table: the columns that tell a campaign's story, each as wide
 * as its name (the metric names, so the table and the CSV agree). */
static const struct {
	const char *metric;
	int decimals;
} camp_cols[] = {
	{ "bottle_start_bar", 3 }, { "bottle_drop_bar", 3 },
	{ "air_used_m3", 3 }, { "air_used_kg", 3 }, { "t_fuel_on_s", 3 },
	{ "purge_volumes", 2 }, { "max_purge_rpm", 1 },
	/* with two receivers apart: each one's pressure at the button and
	 * at the end, so a switch-over shows which receiver gave the air */
	{ "receiver1_start_bar", 3 }, { "receiver1_end_bar", 3 },
	{ "receiver2_start_bar", 3 }, { "receiver2_end_bar", 3 },
};
#define CAMP_NCOLS ((int)(sizeof camp_cols / sizeof camp_cols[0]))
#define CAMP_NCOLS_ONE (CAMP_NCOLS - 4)

/* Whether the campaign's starts have the per-receiver figures: one
 * scenario, so the first start says it for all. */
static int
camp_two(const as_campaign *c)
{
	return c->n > 0 && as_metrics_per_receiver(&c->starts[0].m);
}

/* What ended the count, for the summary line. */
static void
camp_ended_by(const as_campaign *c, char *buf, size_t len)
{
	if (c->refused && c->refused_by >= 0)
		snprintf(buf, len, " (start %d refused by the %s interlock)",
		         c->refused, as_interlock_name(c->refused_by));
	else if (c->refused)
		snprintf(buf, len, " (start %d refused)", c->refused);
	else if (c->failed)
		buf[0] = '\0';
	else
		snprintf(buf, len, "%s", c->interrupted ? " (interrupted)" :
		         " (--max reached)");
}

/* The count and the air in all, after the rows (or for them, when the
 * rows went to the standard output as CSV). */
static void
camp_print_total(cmd_ctx *ctx, const as_campaign *c)
{
	char why[96];

	if (c->refused)
		ctx_printf(ctx, "%5d  %s\n", c->refused, c->refused_why);
	camp_ended_by(c, why, sizeof why);
	ctx_printf(ctx, "starts_ok %d of %d%s; air used %.3f kg in all\n",
	           c->starts_ok, c->n, why, c->air_used_kg);
}

static void
camp_print_table(cmd_ctx *ctx, const as_campaign *c)
{
	int i, k, ncols = camp_two(c) ? CAMP_NCOLS : CAMP_NCOLS_ONE;

	ctx_printf(ctx, "start");
	for (i = 0; i < ncols; i++)
		ctx_printf(ctx, "  %s", camp_cols[i].metric);
	ctx_printf(ctx, "  outcome  reason\n");
	for (k = 0; k < c->n; k++) {
		const as_metrics *m = &c->starts[k].m;

		ctx_printf(ctx, "%5d", k + 1);
		for (i = 0; i < ncols; i++) {
			int w = (int)strlen(camp_cols[i].metric);
			const char *text;
			double v = NAN;

			as_metric_get(m, camp_cols[i].metric, &v, &text);
			if (isnan(v))
				ctx_printf(ctx, "  %*s", w, "-");
			else
				ctx_printf(ctx, "  %*.*f", w, camp_cols[i].decimals,
				           v);
		}
		ctx_printf(ctx, "  %-7s  %s\n", m->success ? "success" :
		           "failure", m->reason);
	}
}

/* How the starts met between them: the thermal rule (the thesis's
 * reset says what it cost) and the low-air interlock, each a line. */
void
camp_rules(cmd_ctx *ctx, as_scenario *sc, const as_campaign_opts *o,
           const as_campaign *c)
{
	char note[320], err[256];

	if (o->rest_s > 0)
		ctx_printf(ctx, "between starts: %g s at rest (--rest), the "
		           "receiver at constant mass as the model warms it\n",
		           o->rest_s);
	else if (o->keep_temperature)
		ctx_printf(ctx, "between starts: none, the receiver held cold "
		           "(--keep-temperature)\n");
	else if (c != NULL)
		ctx_printf(ctx, "between starts: the temperature reset to "
		           "tank.temperature at the end pressure (Sec. 6.7.1); "
		           "%.3f kg of air lost to it (--keep-temperature, --rest "
		           "TIME: at constant mass)\n", c->reset_loss_kg);
	else
		ctx_printf(ctx, "between starts: the temperature reset to "
		           "tank.temperature at the end pressure (Sec. 6.7.1), "
		           "which loses air mass (--keep-temperature, --rest "
		           "TIME: at constant mass)\n");
	/* the level as the study met it: the session's scenario keeps it */
	if (c != NULL)
		(void)as_study_prepare(sc, err, sizeof err);
	as_study_interlock_note(sc, c != NULL, note, sizeof note);
	ctx_printf(ctx, "%s\n", note);
}

/* Ctrl-C is the operator's wish, not a failure: say what completed (the
 * terminal echoed ^C, so start a fresh line there). */
void
camp_interrupted(cmd_ctx *ctx, const char *cmd, const char *what)
{
	ctx_printf(ctx, "%s%s: %s\n", ctx->io.interactive ? "\n" : "", cmd, what);
}

/* The campaign options campaign and size share, as cmd_opt_read found
 * them: 1 when v was one of them (kept in o), else 0. */
int
camp_option(const cmd_optval *v, as_campaign_opts *o)
{
	if (v->opt == &camp_opt_keep_temperature)
		o->keep_temperature = 1;
	else if (v->opt == &camp_opt_rest)
		o->rest_s = v->si > 0.0 ? v->si : -1.0;   /* -1: refused */
	else if (v->opt == &camp_opt_angle)
		o->angle = v->word == 0 ? AS_ANGLE_FIXED : AS_ANGLE_RANDOM;
	else if (v->opt == &camp_opt_seed)
		o->seed = (uint64_t)v->n;
	else
		return 0;
	return 1;
}

/* A rest is a time from above 0 to a day (CAMP_REST_MAX_S): a typo must
 * not keep the campaign busy for months of plant time. */
#define CAMP_REST_MAX_S 86400.0
int
camp_check_rest(cmd_ctx *ctx, const char *cmd, const as_campaign_opts *o)
{
	if (o->rest_s < 0.0 || o->rest_s > CAMP_REST_MAX_S)
		return ctx_error(ctx, "%s: --rest: give a time above 0 s and at "
		                 "most %g s (24 h)", cmd, CAMP_REST_MAX_S);
	return CMD_OK;
}

/* Keep the count for `expect campaign.starts_ok' (the last campaign) and
 * `expect campaign.MODE.LOGIC.starts_ok', so that a script can check how
 * two modes compare without writing down numbers a recalibration moves. */
static void
camp_record(cmd_ctx *ctx, const as_campaign *c)
{
	char mode[24], logic[16];
	ctx_campaign r;
	int i;

	if (as_scenario_format(ctx->ses.sc, "control.mode", mode, sizeof mode) ||
	    as_scenario_format(ctx->ses.sc, "fuel.logic", logic, sizeof logic))
		return;
	snprintf(r.key, sizeof r.key, "%s.%s", mode, logic);
	r.starts_ok = c->starts_ok;
	r.starts = c->n;
	r.air_used_kg = c->air_used_kg;
	ctx->ses.campaigns[0] = r;
	for (i = 1; i < ctx->ses.ncampaigns; i++)
		if (strcmp(ctx->ses.campaigns[i].key, r.key) == 0)
			break;
	if (i == CTX_CAMPAIGNS)
		return;   /* more than 15 kinds: only the last is kept */
	ctx->ses.campaigns[i] = r;
	if (i >= ctx->ses.ncampaigns)
		ctx->ses.ncampaigns = i + 1;
}

static int
camp_campaign(cmd_ctx *ctx, int argc, char **argv)
{
	as_campaign_opts o;
	as_campaign c;
	as_scenario *own;
	const as_scenario *sc;
	char err[256];
	int i, st, no_faults = 0;
	cmd_optval v;
	cmd_ens ens;
	study_out so = { 0 };

	as_campaign_opts_default(&o);
	cmd_ens_init(&ens);
	for (i = 1; i < argc; i++) {
		if (cmd_opt_read(ctx, "campaign", camp_campaign_opts, argc, argv,
		                 &i, &v) != CMD_OK)
			return CMD_ERROR;
		if (study_out_take(&so, &v))
			continue;
		if (v.opt == &cmd_opt_no_faults)
			no_faults = 1;
		else if (v.opt == &camp_opt_max)
			o.max_starts = (int)v.n;
		else if (!camp_option(&v, &o))
			cmd_ens_take(&ens, &v);
	}
	if (camp_check_rest(ctx, "campaign", &o) != CMD_OK ||
	    cmd_ens_check(ctx, "campaign", &ens) != CMD_OK ||
	    study_out_check(ctx, "campaign", &so) != CMD_OK)
		return CMD_ERROR;
	if (ens.members > 0)
		return cmd_ens_campaign(ctx, &ens, &o, no_faults, &so);
	o.interrupt = ctx->interrupt;
	if ((sc = cmd_fault_scenario(ctx, "campaign", no_faults, &own)) == NULL)
		return CMD_ERROR;
	st = as_campaign_run(sc, &o, &c, err, sizeof err);
	study_out_begin(ctx, &so);
	cmd_faults_line(ctx, sc, no_faults, 0);
	as_scenario_free(own);
	if (st != 0 && st != AS_CAMPAIGN_INTERRUPTED) {
		study_out_end(ctx, &so);
		return ctx_error(ctx, "campaign: %s", err);
	}
	/* Ctrl-C: the starts that completed, and the session goes on; what
	 * it answered is forgotten, not kept as a whole campaign's */
	answers_forget(&ctx->ses.answers, "campaign");
	if (st != 0) {
		camp_interrupted(ctx, "campaign", err);
	} else {
		camp_record(ctx, &c);
		camp_answers(ctx, &c);
	}
	/* the rows as a table unless they are on the output as CSV */
	if (!study_out_rows_here(&so))
		camp_print_table(ctx, &c);
	camp_print_total(ctx, &c);
	camp_rules(ctx, ctx->ses.sc, &o, &c);
	st = study_out_write(ctx, &so, "campaign", camp_csv_rows,
	                     camp_csv_summary, &c, NULL);
	plot_store_campaign(ctx, &c);
	as_campaign_free(&c);
	return st;
}

