/*
 * cmd-report.c - the metrics of the current start: a table for people,
 * CSV for machines, the whole session as an HTML page (report-html.c),
 * and `expect' checks that decide a script's exit status.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "cli/cmd-opt.h"
#include "cli/report-html.h"
#include "airstart/words.h"

static int rep_report(cmd_ctx *, int, char **);
static int rep_expect(cmd_ctx *, int, char **);

static const cmd_opt rep_opt_csv = {
	.name = "--csv", .kind = CMD_OPT_FLAG,
	.help = "a header line of the metric names and one data row, in the "
	        "units the names carry",
};
static const cmd_opt rep_opt_html = {
	.name = "--html", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "the whole session as one self-contained HTML page: scenario, "
	        "faults, starts, plots, the studies kept",
};
static const cmd_opt *const rep_opts[] = {
	&rep_opt_csv, &rep_opt_html, NULL
};

/* No limit on the words: the parser refuses the extra ones, after an
 * unknown option among them has been named. */
const cmd_entry cmd_report_entry = {
	.flags = 0,
	"report", NULL, "report", 0, -1, "[--csv | --html FILE]",
	"the metrics of the current start; --html: the session as a page",
	rep_report,
	cpl_args_report, rep_opts
};
const cmd_entry cmd_expect_entry = {
	.flags = 0,
	"expect", NULL, "report", 3, 4, "METRIC OP VALUE [UNIT]",
	"check a metric or a campaign; a failure exits 1",
	rep_expect,
	cpl_args_expect, NULL
};

enum rep_op { OP_EQ, OP_NE, OP_LT, OP_LE, OP_GT, OP_GE };
static const char *const rep_ops[] = { "==", "!=", "<", "<=", ">", ">=" };

/* The quantity behind a metric's unit, so that `expect' can take the
 * value in any unit of it; AS_QTY_NONE: only the unit itself. */
static as_quantity
rep_quantity(const char *unit)
{
	static const struct { const char *unit; as_quantity q; } map[] = {
		{ "s", AS_QTY_TIME }, { "kg", AS_QTY_MASS },
		{ "bar", AS_QTY_PRESSURE }, { "m3", AS_QTY_VOLUME },
		{ "rpm", AS_QTY_SPEED }, { "rev", AS_QTY_ANGLE },
		{ "%", AS_QTY_FRACTION },
	};
	size_t i;

	for (i = 0; i < sizeof map / sizeof map[0]; i++)
		if (strcmp(unit, map[i].unit) == 0)
			return map[i].q;
	return AS_QTY_NONE;
}

/* The nearest metric name, for "did you mean". */
static const char *
rep_suggest(const char *name)
{
	const char *best = as_metric_name(0);
	int i, d, bd = 1 << 30;

	for (i = 0; i < as_metric_count_all(); i++) {
		d = as_edit_distance(name, as_metric_name(i));
		if (d < bd) {
			bd = d;
			best = as_metric_name(i);
		}
	}
	return best;
}

static int
rep_need_start(cmd_ctx *ctx)
{
	if (cmd_addressed_sim(ctx) != NULL)
		return CMD_OK;
	return ctx_error(ctx, "no start yet; use 'start' and 'run' first");
}

/* The engine `report' speaks of when a plant of more than one engine is
 * loaded (the one `engine NAME' chose), else NULL: a plant of one engine
 * reports as the single start does, byte for byte. */
static const char *
rep_engine(const cmd_ctx *ctx)
{
	const as_plant_desc *d;

	if (ctx->ses.plant == NULL)
		return NULL;
	d = as_plant_desc_of(ctx->ses.plant);
	if (as_plant_desc_engines(d) < 2)
		return NULL;
	return as_plant_desc_engine(d, (int)ctx->ses.plant_sel)->name;
}

/*
 * The one option of `report', if any, into *v (v->opt NULL for none).  An
 * unknown option is named with the nearest one; a second option, a word
 * that is none, or `--html' without its file: the usage says what is
 * allowed, as the two exclude each other.  CMD_OK or reported.
 */
static int
rep_option(cmd_ctx *ctx, int argc, char **argv, cmd_optval *v)
{
	cmd_optval one;

	memset(v, 0, sizeof *v);
	for (int i = 1; i < argc; i++) {
		if (argv[i][0] != '-' || (i + 1 == argc &&
		    cmd_opt_find(rep_opts, argv[i]) == &rep_opt_html))
			return cmd_usage(ctx, &cmd_report_entry);
		if (cmd_opt_read(ctx, "report", rep_opts, argc, argv, &i,
		                 &one) != CMD_OK)
			return CMD_ERROR;
		if (v->opt != NULL)
			return cmd_usage(ctx, &cmd_report_entry);
		*v = one;
	}
	return CMD_OK;
}

static int
rep_report(cmd_ctx *ctx, int argc, char **argv)
{
	int csv, i, n = as_metric_count_all(), w = 0, st, kind, two;
	const as_metrics *m;
	const char *text;
	char num[sizeof m->reason + 64];   /* the whole reason fits */
	double v;
	cmd_optval opt;
	const char *who;

	if (rep_option(ctx, argc, argv, &opt) != CMD_OK)
		return CMD_ERROR;
	if (opt.opt == &rep_opt_html)
		return report_html(ctx, opt.text);
	csv = opt.opt == &rep_opt_csv;
	if ((st = rep_need_start(ctx)) != CMD_OK)
		return st;
	m = as_sim_metrics(cmd_addressed_sim(ctx));
	two = as_metrics_per_receiver(m);
	who = rep_engine(ctx);
	if (csv) {
		char row[2048];

		as_metrics_csv_header_ex(two, row, sizeof row);
		ctx_printf(ctx, "%s%s\n", who != NULL ? "engine," : "", row);
		as_metrics_csv_row_ex(m, two, row, sizeof row);
		ctx_printf(ctx, "%s%s%s\n", who != NULL ? who : "",
		           who != NULL ? "," : "", row);
		return CMD_OK;
	}
	if (who != NULL)
		ctx_printf(ctx, "engine %s of plant %s ('engine NAME' chooses "
		           "another)\n", who,
		           as_plant_desc_name(as_plant_desc_of(ctx->ses.plant)));
	/* the per-receiver names are longer: with one receiver the column
	 * stays as wide as before */
	for (i = 0; i < n; i++) {
		int l = (int)strlen(as_metric_name(i));

		if (as_metric_shown(m, i))
			w = l > w ? l : w;
	}
	for (i = 0; i < n; i++) {
		if (!as_metric_shown(m, i))
			continue;
		text = NULL;
		v = NAN;
		kind = as_metric_get(m, as_metric_name(i), &v, &text);
		if (kind == 2)
			snprintf(num, sizeof num, "%s",
			         text != NULL && *text ? text : "-");
		else if (isnan(v))
			snprintf(num, sizeof num, "-");
		else
			snprintf(num, sizeof num, "%.6g", v);
		ctx_printf(ctx, "%-*s  %s%s%s\n", w, as_metric_name(i), num,
		           kind == 1 && !isnan(v) && *as_metric_unit(i) ?
		           " " : "", kind == 1 && !isnan(v) ?
		           as_metric_unit(i) : "");
	}
	/* at the outcome, before the valve has shut: the air figures still
	 * move, and the start's record (runs, debrief) waits for them */
	if (m->ended && !as_sim_air_final(cmd_addressed_sim(ctx)))
		ctx_printf(ctx, "(the release valve is still closing: the air and "
		           "bottle figures are not final; run on)\n");
	return CMD_OK;
}

/*
 * The expected value is brought to the metric's own unit: a bare number is
 * already in it, and another unit of the same quantity goes through SI
 * ("400 psi" for a bar metric).  Returns CMD_OK and *out, or reports.
 */
static int
rep_expected_number(cmd_ctx *ctx, int argc, char **argv, const char *unit,
                    double *out)
{
	char err[256] = "", *text, *end;
	const char *given;
	as_quantity q = rep_quantity(unit);
	double v = strtod(argv[3], &end), si;
	size_t len = 1;
	int i, bad;

	if (end == argv[3])
		return ctx_error(ctx, "expect: '%s' is not a number", argv[3]);
	/* strtod reads "nan" and "inf": no metric is compared with those */
	if (!isfinite(v))
		return ctx_error(ctx, "expect: '%s' is not a finite number",
		                 argv[3]);
	given = *end != '\0' ? end : argc > 4 ? argv[4] : "";
	if (*end != '\0' && argc > 4)
		return cmd_usage(ctx, &cmd_expect_entry);
	if (*given == '\0' || strcmp(given, unit) == 0) {
		*out = v;
		return CMD_OK;
	}
	if (q == AS_QTY_NONE && *unit == '\0')
		return ctx_error(ctx, "expect: %s has no unit, not '%s'",
		                 argv[1], given);
	if (q == AS_QTY_NONE)
		return ctx_error(ctx, "expect: %s is in '%s', not '%s'", argv[1],
		                 unit, given);
	/* sized to the words: a line may be as long as LINEINPUT_MAX */
	for (i = 3; i < argc; i++)
		len += strlen(argv[i]) + 1;
	if ((text = malloc(len)) == NULL)
		return ctx_error(ctx, "out of memory");
	bad = cmd_join(argc, argv, 3, text, len) != 0 ||
	      as_unit_parse(q, unit, text, &si, err, sizeof err) != 0;
	free(text);
	if (bad)
		return ctx_error(ctx, "expect: %s", err[0] ? err :
		                 "the value does not fit");
	if (as_unit_from_si(q, unit, si, out) != 0)
		return ctx_error(ctx, "expect: cannot convert to %s", unit);
	return CMD_OK;
}

/* A word that a choice metric cannot take is a typo, not a failed check:
 * `expect outcome == sucess' would otherwise pass with != and fail with
 * == whatever the start did. */
static int
rep_check_word(cmd_ctx *ctx, const char *name, const char *want)
{
	const char *const *ch = NULL;
	char list[256] = "";
	int i;

	for (i = 0; i < as_metric_count_all(); i++)
		if (strcmp(as_metric_name(i), name) == 0)
			ch = as_metric_choices(i);
	if (ch == NULL)
		return CMD_OK;
	for (i = 0; ch[i] != NULL; i++) {
		if (strcmp(ch[i], want) == 0)
			return CMD_OK;
		if (strlen(list) + strlen(ch[i]) + 3 < sizeof list) {
			if (i > 0)
				strcat(list, ", ");
			strcat(list, ch[i]);
		}
	}
	return ctx_error(ctx, "expect: %s is never '%s'; use one of %s",
	                 name, want, list);
}

static int
rep_compare(int op, double a, double b)
{
	switch (op) {
	case OP_EQ: return a == b;
	case OP_NE: return a != b;
	case OP_LT: return a < b;
	case OP_LE: return a <= b;
	case OP_GT: return a > b;
	default:    return a >= b;
	}
}

/*
 * `campaign.FIELD' is the last campaign's, `campaign.MODE.LOGIC.FIELD'
 * the last one run in that mode and fuel logic, FIELD one of starts_ok,
 * starts, air_used_kg.  Returns CMD_OK and *v, or reports.
 */
static int
rep_campaign_value(cmd_ctx *ctx, const char *name, double *v)
{
	static const char *const fields[] = {
		"starts_ok", "starts", "air_used_kg"
	};
	const char *field = strrchr(name, '.') + 1;
	size_t klen = (size_t)(field - name) - 1 - strlen("campaign");
	const ctx_campaign *c = NULL;
	int f, i;

	for (f = 0; f < 3 && strcmp(field, fields[f]) != 0; f++)
		;
	if (f == 3)
		return ctx_error(ctx, "expect: unknown campaign figure '%s'; "
		                 "use campaign.starts_ok, campaign.starts or "
		                 "campaign.air_used_kg, or campaign.MODE.LOGIC."
		                 "starts_ok (onoff.time)", name);
	if (ctx->ses.ncampaigns == 0)
		return ctx_error(ctx, "expect: no campaign yet; run 'campaign' "
		                 "first");
	if (klen == 0)
		c = &ctx->ses.campaigns[0];
	for (i = 1; c == NULL && i < ctx->ses.ncampaigns; i++)
		if (strlen(ctx->ses.campaigns[i].key) == klen - 1 &&
		    strncmp(ctx->ses.campaigns[i].key, name + 9, klen - 1) == 0)
			c = &ctx->ses.campaigns[i];
	if (c == NULL)
		return ctx_error(ctx, "expect: no campaign '%.*s' in this "
		                 "session (give MODE.LOGIC, such as onoff.time)",
		                 (int)(klen > 0 ? klen - 1 : 0), name + 9);
	*v = f == 0 ? c->starts_ok : f == 1 ? c->starts : c->air_used_kg;
	return CMD_OK;
}

/* name ends in one of the campaigns' own figures */
static int
rep_campaign_figure(const char *name)
{
	const char *field = strrchr(name, '.') + 1;

	return strcmp(field, "starts_ok") == 0 || strcmp(field, "starts") == 0 ||
	       strcmp(field, "air_used_kg") == 0;
}

/* expect campaign.X OP VALUE, VALUE a number (kg for air_used_kg) or
 * another campaign figure: a relation between two modes holds whatever
 * a recalibration does to both counts. */
static int
rep_expect_campaign(cmd_ctx *ctx, int argc, char **argv, int op)
{
	const char *unit = strstr(argv[1], "air_used_kg") != NULL ? "kg" : "";
	double v, want;
	int st;

	if ((st = rep_campaign_value(ctx, argv[1], &v)) != CMD_OK)
		return st;
	if (strncmp(argv[3], "campaign.", 9) == 0) {
		if (argc > 4)
			return cmd_usage(ctx, &cmd_expect_entry);
		if ((st = rep_campaign_value(ctx, argv[3], &want)) != CMD_OK)
			return st;
		if (rep_compare(op, v, want))
			return CMD_OK;
		return ctx_fail(ctx, "expect failed: %s %s %s (actual %.6g%s%s "
		                "against %.6g%s%s)", argv[1], argv[2], argv[3],
		                v, *unit ? " " : "", unit, want, *unit ? " " : "",
		                unit);
	}
	if ((st = rep_expected_number(ctx, argc, argv, unit, &want)) != CMD_OK)
		return st;
	if (rep_compare(op, v, want))
		return CMD_OK;
	return ctx_fail(ctx, "expect failed: %s %s %s%s%s (actual %.6g%s%s)",
	                argv[1], argv[2], argv[3], argc > 4 ? " " : "",
	                argc > 4 ? argv[4] : "", v, *unit ? " " : "", unit);
}

/* expect STUDY.FIELD OP VALUE [UNIT]: a figure a study stored in the
 * session's answers (answers.h), in its unit. */
static int
rep_expect_answer(cmd_ctx *ctx, int argc, char **argv, int op)
{
	const char *name = argv[1];
	const answer_study *study = answers_study_of(name);
	const ses_answer *a = answers_find(&ctx->ses.answers, name);
	double want;
	int st;

	if (a == NULL) {
		size_t n = strlen(study->prefix);
		int have = 0;

		for (int64_t i = 0; i < ctx->ses.answers.n; i++)
			if (strncmp(ctx->ses.answers.a[i].name, name, n) == 0)
				have = 1;
		if (!have)
			return ctx_error(ctx, "expect: no answer '%s' yet: run "
			                 "'%s' first", name, study->command);
		return ctx_error(ctx, "expect: '%s' has no answer '%s'; "
		                 "'answers %s' lists them", study->command,
		                 name + n + 1, study->prefix);
	}
	if ((st = rep_expected_number(ctx, argc, argv, a->unit, &want)) !=
	    CMD_OK)
		return st;
	if (isnan(a->value))
		return ctx_fail(ctx, "expect failed: %s %s %s%s%s (%s not "
		                "reached)", name, argv[2], argv[3],
		                argc > 4 ? " " : "", argc > 4 ? argv[4] : "",
		                name);
	if (rep_compare(op, a->value, want))
		return CMD_OK;
	return ctx_fail(ctx, "expect failed: %s %s %s%s%s (actual %.6g%s%s)",
	                name, argv[2], argv[3], argc > 4 ? " " : "",
	                argc > 4 ? argv[4] : "", a->value,
	                a->unit[0] ? " " : "", a->unit);
}

static int
rep_expect(cmd_ctx *ctx, int argc, char **argv)
{
	const char *name = argv[1], *text = NULL, *unit;
	char want[256];
	int op, i, kind, st;
	double v = NAN, expected;

	for (op = -1, i = 0; i < 6; i++)
		if (strcmp(argv[2], rep_ops[i]) == 0)
			op = i;
	if (op < 0)
		return ctx_error(ctx, "expect: unknown operator '%s'; use one "
		                 "of == != < <= > >=", argv[2]);
	/* campaign.[MODE.LOGIC.]starts_ok, starts, air_used_kg and a figure
	 * against a figure are the campaigns' own; every other campaign.*
	 * name is a stored answer */
	if (strncmp(name, "campaign.", 9) == 0 && rep_campaign_figure(name) &&
	    (answers_find(&ctx->ses.answers, name) == NULL ||
	     strncmp(argv[3], "campaign.", 9) == 0))
		return rep_expect_campaign(ctx, argc, argv, op);
	if (strcmp(name, "score") == 0 || strcmp(name, "penalty") == 0) {
		/* the exercise's, in points */
		if (exercise_value(ctx, name, &v) != 0)
			return ctx_error(ctx, "expect: no exercise is being scored "
			                 "('exercise begin' first)");
		if ((st = rep_expected_number(ctx, argc, argv, "points", &expected)) !=
		    CMD_OK)
			return st;
		if (rep_compare(op, v, expected))
			return CMD_OK;
		return ctx_fail(ctx, "expect failed: %s %s %s (actual %.1f "
		                "points)", name, argv[2], argv[3], v);
	}
	if (answers_study_of(name) != NULL)
		return rep_expect_answer(ctx, argc, argv, op);
	for (unit = NULL, i = 0; i < as_metric_count_all(); i++)
		if (strcmp(as_metric_name(i), name) == 0)
			unit = as_metric_unit(i);
	if (unit == NULL)
		return ctx_error(ctx, "unknown metric '%s'; did you mean '%s'?",
		                 name, rep_suggest(name));
	if ((st = rep_need_start(ctx)) != CMD_OK)
		return st;
	kind = as_metric_get(as_sim_metrics(cmd_addressed_sim(ctx)), name, &v,
	                     &text);
	if (kind == 0)
		return ctx_error(ctx, "unknown metric '%s'", name);
	/* the check as written, for a failure: argv[4] is a unit or absent */
#define REP_SAID "expect failed: %s %s %s%s%s"
#define REP_SAID_ARGS name, argv[2], argv[3], argc > 4 ? " " : "", \
	argc > 4 ? argv[4] : ""
	if (kind == 2) {
		if (op != OP_EQ && op != OP_NE)
			return ctx_error(ctx, "expect: %s is a word; compare "
			                 "it with == or !=", name);
		if (cmd_join(argc, argv, 3, want, sizeof want) != 0)
			return ctx_error(ctx, "expect: the value of %s is too "
			                 "long", name);
		if ((st = rep_check_word(ctx, name, want)) != CMD_OK)
			return st;
		if (text == NULL)
			text = "";
		if ((strcmp(text, want) == 0) == (op == OP_EQ))
			return CMD_OK;
		return ctx_fail(ctx, REP_SAID " (actual %s)", REP_SAID_ARGS,
		                *text ? text : "-");
	}
	if ((st = rep_expected_number(ctx, argc, argv, unit, &expected)) !=
	    CMD_OK)
		return st;
	if (isnan(v))
		return ctx_fail(ctx, REP_SAID " (%s not reached)",
		                REP_SAID_ARGS, name);
	if (rep_compare(op, v, expected))
		return CMD_OK;
	return ctx_fail(ctx, REP_SAID " (actual %.6g%s%s)", REP_SAID_ARGS, v,
	                *unit ? " " : "", unit);
#undef REP_SAID
#undef REP_SAID_ARGS
}
