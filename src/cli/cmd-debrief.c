/*
 * cmd-debrief.c - `debrief FILE': the session's record for the talk after
 * the exercise.  For each start (a plant's: each engine's, by its name,
 * every attempt of a sequence's retries with its number): its number and
 * mode, the outcome and its
 * reason, the settings that differed from the scenario as loaded, the
 * faults prepared, every metric with its unit, the alarms with the times
 * they were raised, acknowledged and cleared, the events, the exercise's
 * score after it; the blow-throughs after it (what each did, whether a
 * re-purge required it); at the end the instructor's remarks and the
 * exercise's breakdown.  `--csv'
 * writes one row a start instead, for a spreadsheet.  The records are the
 * runs list's (runs.c); the file is written through a temporary file.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

#include "airstart/files.h"
#include "airstart/metrics.h"
#include "cli/cmd-opt.h"
#include "cli/csv_put.h"
#include "cli/runs.h"

static int dbf_debrief(cmd_ctx *, int, char **);

static const cmd_opt dbf_opt_csv = {
	.name = "--csv", .kind = CMD_OPT_FLAG,
	.help = "one row a start (number, engine and attempt, mode, settings, "
	        "faults, score, "
	        "alarms, events, the metrics as report --csv) for a "
	        "spreadsheet",
};
static const cmd_opt *const dbf_opts[] = { &dbf_opt_csv, NULL };

const cmd_entry cmd_debrief_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"debrief", NULL, "report", 1, 2, "[--csv] FILE",
	"the session's record: each start's settings, faults, alarms, "
	"events, metrics", dbf_debrief,
	NULL, dbf_opts
};

typedef struct dbf_job {
	const runs_list *rl;
	const char *scenario;
	const cmd_exercise *ex;
} dbf_job;

static void
dbf_time(FILE *fp, double t)
{
	if (isnan(t))
		fprintf(fp, "%10s", "-");
	else
		fprintf(fp, "%8.3f s", t);
}

static void
dbf_start_text(FILE *fp, const runs_list *rl, const run_record *r)
{
	/* a plant's engine by its name and its attempt before its mode */
	fprintf(fp, "start %d  %s%s", r->number, r->engine,
	        r->engine[0] ? "  " : "");
	if (r->engine[0] && r->attempt > 0)
		fprintf(fp, "attempt %d  ", r->attempt);
	fprintf(fp, "%s  %s: %s\n", r->mode, r->outcome, r->reason);
	fprintf(fp, "  settings  %s\n", r->settings[0] ? r->settings :
	        "as the scenario");
	fprintf(fp, "  faults    %s\n", r->faults[0] ? r->faults : "none");
	if (!isnan(r->score))
		fprintf(fp, "  score     %.1f points after this start\n", r->score);
	fprintf(fp, "  metrics\n");
	for (int i = 0; i < as_metric_count_all(); i++) {
		const char *name = as_metric_name(i), *text;
		double v;
		int kind = as_metric_get(&r->m, name, &v, &text);

		if (kind == 2 || !as_metric_shown(&r->m, i))
			continue;   /* outcome and reason are in the heading */
		if (isnan(v))
			fprintf(fp, "    %-22s -\n", name);
		else
			fprintf(fp, "    %-22s %g %s\n", name, v, as_metric_unit(i));
	}
	fprintf(fp, "  alarms%s\n", r->n_alarms ? "" : "    none");
	for (int i = 0; i < r->n_alarms; i++) {
		const as_alarm_info *a = runs_alarm(rl, r, i);

		fprintf(fp, "    %2d  %-11s  raised ", a->id,
		        as_alarm_kind_name(a->kind));
		dbf_time(fp, a->t_raised);
		fprintf(fp, "  acked ");
		dbf_time(fp, a->t_acked);
		fprintf(fp, "  cleared ");
		dbf_time(fp, a->t_cleared);
		fprintf(fp, "  %s\n", a->text);
	}
	fprintf(fp, "  events\n");
	for (int i = 0; i < r->n_events; i++) {
		const as_event *ev = runs_event(rl, r, i);

		fprintf(fp, "    %8.3f s  %-14s  %s\n", ev->t,
		        as_event_name(ev->kind), ev->text);
	}
	if (r->events_total > r->n_events)
		fprintf(fp, "    ... %d more events\n",
		        r->events_total - r->n_events);
	fputc('\n', fp);
}

/* The blow-throughs given after start k (0: before the first), each
 * with what it did and whether a re-purge required it. */
static void
dbf_blows_text(FILE *fp, const ex_log *lg, int k)
{
	char words[400];

	for (int i = 0; i < lg->nblows; i++) {
		const ex_blow *b = &lg->blow[i];

		if (b->after_start != k)
			continue;
		exercise_blow_words(b, words, sizeof words);
		fprintf(fp, "blow-through %d  after start %d%s\n  %s\n", i + 1, k,
		        b->scored ? "  (scored)" : "", words);
		if (b->end[0] != '\0')
			fprintf(fp, "  %s\n", b->end);
		fputc('\n', fp);
	}
}

static void
dbf_remarks_text(FILE *fp, const ex_log *lg)
{
	char when[96];

	if (lg->nremarks == 0)
		return;
	fprintf(fp, "remarks\n");
	for (int i = 0; i < lg->nremarks; i++) {
		exercise_remark_when(&lg->remark[i], when, sizeof when);
		fprintf(fp, "  %d  %s: %s\n", i + 1, when, lg->remark[i].text);
	}
	fputc('\n', fp);
}

static int
dbf_write_text(FILE *fp, const void *ud)
{
	const dbf_job *j = ud;
	const ex_log *lg = &j->ex->log;
	char when[64];
	time_t now = time(NULL);

	strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", gmtime(&now));
	fprintf(fp, "airstart debrief: scenario %s, %d start%s, %d "
	        "blow-through%s, written %s\n\n", j->scenario, j->rl->n,
	        j->rl->n == 1 ? "" : "s", lg->blows_total,
	        lg->blows_total == 1 ? "" : "s", when);
	dbf_blows_text(fp, lg, 0);
	for (int i = j->rl->first; i < j->rl->n; i++) {
		const run_record *r = runs_at(j->rl, i);

		dbf_start_text(fp, j->rl, r);
		dbf_blows_text(fp, lg, r->number);
	}
	if (lg->blows_total > lg->nblows)
		fprintf(fp, "... %d more blow-throughs (the record keeps the "
		        "first %d)\n\n", lg->blows_total - lg->nblows, EX_BLOWS);
	dbf_remarks_text(fp, lg);
	if (j->ex->state == EX_RUNNING || j->ex->state == EX_ENDED) {
		char line[400];

		fprintf(fp, "exercise  %s%s%s\n", j->ex->title[0] ? j->ex->title :
		        "(untitled)", j->ex->trainee[0] ? ", trainee " : "",
		        j->ex->trainee);
		for (int i = 0; as_assess_line(&j->ex->as, i, line,
		                               sizeof line) == 0; i++)
			fprintf(fp, "  %s\n", line);
		fprintf(fp, "  score %.1f points of 100; %s\n",
		        as_assess_score(&j->ex->as),
		        as_assess_passed(&j->ex->as) ? "passed" : "not passed");
	}
	return ferror(fp) ? -1 : 0;
}

static int
dbf_write_csv(FILE *fp, const void *ud)
{
	const dbf_job *j = ud;
	char row[4096];
	int two = 0;

	/* the per-receiver columns when any start drew on two receivers */
	for (int i = j->rl->first; i < j->rl->n; i++)
		two |= as_metrics_per_receiver(&runs_at(j->rl, i)->m);
	as_metrics_csv_header_ex(two, row, sizeof row);
	fprintf(fp, "start,engine,attempt,mode,settings,faults,score,alarms,"
	        "alarms_unacked,events,%s\n", row);
	for (int i = j->rl->first; i < j->rl->n; i++) {
		const run_record *r = runs_at(j->rl, i);
		int unacked = 0;

		for (int k = 0; k < r->n_alarms; k++)
			unacked += isnan(runs_alarm(j->rl, r, k)->t_acked);
		as_metrics_csv_row_ex(&r->m, two, row, sizeof row);
		fprintf(fp, "%d,", r->number);
		csv_put_field(fp, r->engine);   /* "": the single engine */
		if (r->engine[0] && r->attempt > 0)
			fprintf(fp, ",%d", r->attempt);
		else
			fputc(',', fp);        /* none said */
		fprintf(fp, ",%s,", r->mode);
		csv_put_quoted(fp, r->settings);
		fputc(',', fp);
		csv_put_quoted(fp, r->faults[0] ? r->faults : "none");
		if (isnan(r->score))
			fputs(",", fp);
		else
			fprintf(fp, ",%.1f", r->score);
		fprintf(fp, ",%d,%d,%d,%s\n", r->n_alarms, unacked,
		        r->events_total, row);
	}
	return ferror(fp) ? -1 : 0;
}

/* debrief [--csv] FILE: the options, then the file as the last word;
 * without it, or with a word after it, the usage.  The file, or NULL with
 * the refusal reported. */
static const char *
dbf_words(cmd_ctx *ctx, int argc, char **argv, int *csv)
{
	cmd_optval v;

	*csv = 0;
	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-') {
			if (i + 1 == argc)
				return argv[i];
			break;
		}
		if (cmd_opt_read(ctx, "debrief", dbf_opts, argc, argv, &i, &v) !=
		    CMD_OK)
			return NULL;
		*csv = 1;   /* --csv is its one option */
	}
	cmd_usage(ctx, &cmd_debrief_entry);
	return NULL;
}

static int
dbf_debrief(cmd_ctx *ctx, int argc, char **argv)
{
	int csv;
	const char *path = dbf_words(ctx, argc, argv, &csv);
	runs_list none = { 0 };
	dbf_job j = { ctx->ses.runs != NULL ? ctx->ses.runs : &none,
	              as_scenario_name(ctx->ses.sc), &ctx->ses.ex };
	char err[600];

	if (path == NULL)
		return CMD_ERROR;
	runs_check(ctx);
	if (as_file_write(path, csv ? dbf_write_csv : dbf_write_text, &j, err,
	                  sizeof err) != 0)
		return ctx_error(ctx, "debrief: %s", err);
	ctx_info(ctx, "debrief of %d start%s written to %s\n", j.rl->n,
	         j.rl->n == 1 ? "" : "s", path);
	return CMD_OK;
}
