/*
 * cmd-blackout.c - `blackout': the power management system's recovery
 * on the session's plant (pms.h decides it all): the sequence's events
 * with the engines' names, the outcome, and with --table the recoveries
 * in a row the receivers as filled allow, compressors off and running.
 * The figures go to `expect' as blackout.* answers; --csv writes them as
 * one table (cmd-blackout-csv.c).  --live begins it and returns: the
 * plant's clock (`run', `step', the dashboard's) carries it, the same
 * sequence (pms.h) the run to its end is.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/pms.h"
#include "cli/cmd-blackout.h"
#include "cli/cmd-opt.h"
#include "cli/journal.h"

static int bk_exec(cmd_ctx *, int, char **);

static const cmd_opt bk_opt_table = {
	.name = "--table", .kind = CMD_OPT_FLAG,
	.help = "instead of one blackout: how many recoveries in a row the "
	        "receivers as filled allow, compressors off and running, a "
	        "row per recovery ([pms] interval between them)",
};
static const cmd_opt bk_opt_max = {
	.name = "--max", .arg = "N", .kind = CMD_OPT_LONG, .lo = 1,
	.hi = AS_PMS_TABLE_MAX,
	.help = "with --table: stop after N recoveries (default 20)",
};
static const cmd_opt bk_opt_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "the answer as one CSV table to FILE (- for standard "
	        "output): a row per engine, or with --table a row per "
	        "recovery",
};
static const cmd_opt bk_opt_live = {
	.name = "--live", .kind = CMD_OPT_FLAG,
	.help = "begin the blackout and return: run, step or the dashboard's "
	        "clock carries the sequence, its events as they come, the "
	        "outcome at its end",
};
static const cmd_opt *const bk_opts[] = {
	&bk_opt_table, &bk_opt_max, &bk_opt_csv, &bk_opt_live, NULL
};

const cmd_entry cmd_blackout_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"blackout", NULL, "plant", 0, -1, "[OPTION...]",
	"the power management system's recovery from a blackout on the "
	"plant ([pms]): events, the engines that run, the receivers after; "
	"--live: run carries it",
	bk_exec, NULL, bk_opts
};

/* An engine's name, or the PMS's. */
static const char *
who(const as_plant_desc *d, int i)
{
	return i < 0 ? "PMS" : as_plant_desc_engine(d, i)->name;
}

/* One event of a plant's sequence as a line, with its engine's name (or
 * the PMS's, or the plant part's a fault acted on). */
void
bk_event_text(const as_plant_desc *d, const as_pms_event *e, char *buf,
              size_t len)
{
	/* a receiver's or compressor's fault names its part */
	const char *name = e->part[0] ? e->part : who(d, e->engine);

	snprintf(buf, len, "%8.3f s  %-4s  %-14s  %s", e->t, name,
	         e->kind < 0 ? "" : as_event_name(e->kind), e->text);
}

/* The event printed unless the output is quiet or a pane lists events,
 * and handed to the journal either way. */
void
bk_event(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_event *e)
{
	const char *name = e->part[0] ? e->part : who(d, e->engine);
	char line[400];

	if (!ctx->io.quiet && !ctx->io.event_pane) {
		bk_event_text(d, e, line, sizeof line);
		ctx_printf(ctx, "%s\n", line);
	}
	journal_plant_event(ctx, name, e->t, e->kind, e->text);
}

static void
print_events(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_outcome *o)
{
	for (int k = 0; k < o->nev; k++)
		bk_event(ctx, d, &o->ev[k]);
}

/* A line per engine asked, then the outcome in one sentence. */
void
bk_print_outcome(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_outcome *o)
{
	for (int i = 0; i < o->nengines; i++) {
		const as_pms_engine *e = &o->eng[i];
		if (!e->asked)
			continue;
		if (e->ran)
			ctx_printf(ctx, "%-4s runs: ran at %.2f s after %d attempt%s; "
			           "air used %.2f kg\n", who(d, i), e->t_run,
			           e->attempts, e->attempts == 1 ? "" : "s",
			           e->air_used_kg);
		else
			ctx_printf(ctx, "%-4s does not run: %s (%d attempt%s, %d "
			           "blow-through%s); air used %.2f kg\n", who(d, i),
			           e->why, e->attempts, e->attempts == 1 ? "" : "s",
			           e->blow_throughs, e->blow_throughs == 1 ? "" : "s",
			           e->air_used_kg);
	}
	ctx_printf(ctx, "%d of %d standby engine%s running (%d needed: %s)",
	           o->running, o->nstandby, o->nstandby == 1 ? "" : "s",
	           o->needed, o->recovered ? "recovered" : "not recovered");
	if (o->running > 0)
		ctx_printf(ctx, "; the first ran at %.2f s, the last at %.2f s",
		           o->t_first, o->t_last);
	ctx_printf(ctx, "; receivers");
	for (int r = 0; r < o->nreceivers; r++)
		ctx_printf(ctx, "%s %s %.2f bar", r ? "," : "",
		           as_plant_desc_receiver(d, r)->name, o->receiver_bar[r]);
	ctx_printf(ctx, "; air used %.2f kg\n", o->air_used_kg);
}

void
bk_store_outcome(cmd_ctx *ctx, const as_pms_outcome *o)
{
	ses_answers *a = &ctx->ses.answers;

	/* every name of the one blackout is set each time (NaN: none), so
	 * none is left from an earlier run; the table's own stay */
	answers_set(a, "blackout.running", o->running, "");
	answers_set(a, "blackout.failed", o->failed, "");
	answers_set(a, "blackout.needed", o->needed, "");
	answers_set(a, "blackout.recovered", o->recovered, "");
	answers_set(a, "blackout.first_run_s", o->t_first, "s");
	answers_set(a, "blackout.last_run_s", o->t_last, "s");
	answers_set(a, "blackout.air_used_kg", o->air_used_kg, "kg");
	answers_set(a, "blackout.receiver_min_bar", o->receiver_min_bar, "bar");
}

/* One blackout on a copy of the session's plant, which then becomes the
 * session's (status, air and report show what it left). */
static int
bk_once(cmd_ctx *ctx, const char *csv)
{
	const as_plant_desc *d = as_plant_desc_of(ctx->ses.plant);
	as_plant *p = as_plant_dup(ctx->ses.plant);
	as_pms_outcome o;
	char err[600];

	if (p == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_plant_blackout(p, as_plant_desc_pms(d), &o, err,
	                      sizeof err) != 0) {
		as_pms_outcome_free(&o);
		as_plant_free(p);
		return ctx_error(ctx, "%s", err);
	}
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	d = as_plant_desc_of(p);
	bk_store_outcome(ctx, &o);
	if (csv == NULL || strcmp(csv, "-") != 0) {
		print_events(ctx, d, &o);
		bk_print_outcome(ctx, d, &o);
	} else {
		/* the events into the journal all the same */
		int q = ctx->io.quiet;
		ctx->io.quiet = 1;
		print_events(ctx, d, &o);
		ctx->io.quiet = q;
	}
	int st = csv != NULL ? bk_csv_outcome(ctx, d, &o, csv) : CMD_OK;
	as_pms_outcome_free(&o);
	return st;
}

/* `blackout --live': the sequence begun on a copy of the session's
 * plant, which becomes the session's; `run' carries it (cmd-plant-seq.c
 * prints its events and, at its end, this command's outcome). */
static int
bk_live(cmd_ctx *ctx)
{
	const as_plant_desc *d = as_plant_desc_of(ctx->ses.plant);
	as_plant *p = as_plant_dup(ctx->ses.plant);
	char err[600];
	int n0 = plant_seq_count(ctx);

	if (p == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_plant_seq_kind_of(p) == AS_PLANT_SEQ_OPERATOR)
		n0 = 0;     /* the operator's starts are superseded */
	if (as_plant_blackout_begin(p, as_plant_desc_pms(d), err,
	                            sizeof err) != 0) {
		as_plant_free(p);
		return ctx_error(ctx, "%s", err);
	}
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	if (!ctx->io.quiet)
		ctx_printf(ctx, "blackout at t = %.3f s: the power management "
		           "system's sequence begins (run carries it)\n",
		           as_plant_time(p));
	plant_seq_news(ctx, n0);
	return CMD_OK;
}

static void
print_cell(cmd_ctx *ctx, const as_pms_table *t, int n)
{
	const as_pms_row *r = &t->row[n];

	if (n >= t->nrows) {
		ctx_printf(ctx, "  %-7s  %11s  %13s", "", "", "");
		return;
	}
	if (isnan(r->t_first))
		ctx_printf(ctx, "  %-7d  %11s  %13.2f", r->running, "-",
		           r->receiver_min_bar);
	else
		ctx_printf(ctx, "  %-7d  %11.2f  %13.2f", r->running, r->t_first,
		           r->receiver_min_bar);
}

static void
print_table(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_table *t)
{
	const as_pms *m = as_plant_desc_pms(d);
	int rows = t[0].nrows > t[1].nrows ? t[0].nrows : t[1].nrows;

	ctx_printf(ctx, "blackout recoveries in a row, plant %s as filled: %d "
	           "of %d standby engine%s needed, %g s between blackouts\n",
	           as_plant_desc_name(d), m->needed, m->nstandby,
	           m->nstandby == 1 ? "" : "s", m->interval);
	ctx_printf(ctx, "     %-36s  %s\n", "compressors off",
	           "compressors running");
	ctx_printf(ctx, "  n");
	for (int c = 0; c < 2; c++)
		ctx_printf(ctx, "  %-7s  %11s  %13s", "running", "first run s",
		           "receivers bar");
	ctx_printf(ctx, "\n");
	for (int n = 0; n < rows; n++) {
		ctx_printf(ctx, "%3d", n + 1);
		print_cell(ctx, &t[0], n);
		print_cell(ctx, &t[1], n);
		ctx_printf(ctx, "\n");
	}
	ctx_printf(ctx, "recoveries: %d%s with the compressors off, %d%s with "
	           "them running\n", t[0].recoveries, t[0].capped ? " (or more)" :
	           "", t[1].recoveries, t[1].capped ? " (or more)" : "");
}

static int
bk_table(cmd_ctx *ctx, long max, const char *csv)
{
	const as_plant_desc *d = as_plant_desc_of(ctx->ses.plant);
	as_pms_table t[2];
	char err[600];

	for (int c = 0; c < 2; c++)
		if (as_plant_recoveries(d, as_plant_desc_pms(d), c, (int)max, &t[c],
		                        err, sizeof err) != 0)
			return ctx_error(ctx, "blackout --table: %s", err);
	answers_set(&ctx->ses.answers, "blackout.recoveries", t[0].recoveries,
	            "");
	answers_set(&ctx->ses.answers, "blackout.recoveries_charging",
	            t[1].recoveries, "");
	if (csv == NULL || strcmp(csv, "-") != 0)
		print_table(ctx, d, t);
	return csv != NULL ? bk_csv_table(ctx, d, t, csv) : CMD_OK;
}

static int
bk_exec(cmd_ctx *ctx, int argc, char **argv)
{
	const char *csv = NULL;
	long max = 20;
	int table = 0, max_given = 0, live = 0;

	for (int i = 1; i < argc; i++) {
		cmd_optval v;
		if (argv[i][0] != '-')
			return ctx_error(ctx, "blackout: '%s': blackout takes options "
			                 "only (--table, --max N, --csv FILE)",
			                 argv[i]);
		if (cmd_opt_read(ctx, "blackout", bk_opts, argc, argv, &i,
		                 &v) != CMD_OK)
			return CMD_ERROR;
		if (v.opt == &bk_opt_table)
			table = 1;
		else if (v.opt == &bk_opt_max)
			max = v.n, max_given = 1;
		else if (v.opt == &bk_opt_live)
			live = 1;
		else
			csv = v.text;
	}
	if (ctx->ses.plant == NULL)
		return ctx_error(ctx, "blackout: no plant loaded; use plant FILE "
		                 "first (scenarios/plants/gensets-4.ini)");
	if (max_given && !table)
		return ctx_error(ctx, "blackout: --max belongs to --table");
	if (live && (table || csv != NULL))
		return ctx_error(ctx, "blackout: --live begins one blackout and "
		                 "returns; --table and --csv answer at once "
		                 "(without --live)");
	if (live)
		return bk_live(ctx);
	return table ? bk_table(ctx, max, csv) : bk_once(ctx, csv);
}
