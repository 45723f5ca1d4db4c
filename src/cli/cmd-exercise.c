/*
 * cmd-exercise.c - exercises in words: `exercise' and its header
 * directives (title, objective, fault, limit, ...), `exercise FILE' to load
 * a header and leave the trainee to act, `exercise begin|end', `score',
 * `trainee'.  The header is commands, so a header line is checked, and its
 * error placed at FILE:LINE, exactly like any other script line.
 */
#include "cli/cmd.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "airstart/params.h"
#include "airstart/plant.h"
#include "cli/cmd-opt.h"
#include "cli/runs.h"
#include "cli/script.h"

static int ex_exercise(cmd_ctx *, int, char **);
static int ex_score(cmd_ctx *, int, char **);
static int ex_trainee(cmd_ctx *, int, char **);
static int ex_view(cmd_ctx *, int, char **);

static const cmd_opt ex_opt_keep = {
	.name = "--keep", .kind = CMD_OPT_FLAG,
	.help = "with FILE: keep the session's settings and faults (each "
	        "one listed) instead of starting from the scenario as loaded",
};
static const cmd_opt *const ex_opts[] = { &ex_opt_keep, NULL };

const cmd_entry cmd_exercise_entry = {
	.flags = 0,   /* the sandbox refuses its file words (cmd-sandbox.c) */
	"exercise", NULL, "exercises", 0, -1, "[FILE|DIRECTIVE ARGS]",
	"load an exercise FILE, or a header directive; 'help exercise'",
	ex_exercise,
	NULL, ex_opts
};
const cmd_entry cmd_score_entry = {
	.flags = CMD_TRAINEE,
	"score", NULL, "exercises", 0, 0, "",
	"the exercise's score and its breakdown of penalties", ex_score,
	NULL, NULL
};
const cmd_entry cmd_trainee_entry = {
	.flags = 0,
	"trainee", NULL, "exercises", 1, -1, "NAME",
	"the trainee's name, for the results file", ex_trainee,
	NULL, NULL
};
const cmd_entry cmd_view_entry = {
	.flags = 0,
	"view", NULL, "exercises", 0, 1, "[trainee|instructor]",
	"whose view: the trainee's hides the exercise's prepared faults",
	ex_view,
	NULL, NULL
};

/* `help exercise': the directives, one line each. */
const char *const cmd_exercise_help[] = {
	"  exercise FILE [--keep]            from the scenario as loaded (what "
	"it drops",
	"                                    listed; --keep: kept, listed), read",
	"                                    FILE's header (to 'exercise begin'), "
	"then",
	"                                    the trainee acts",
	"  exercise title TEXT               the exercise's title",
	"  exercise objective TEXT           one objective (up to 6)",
	"  exercise fault NAME FAULT         a prepared fault under NAME, in "
	"'inject' words",
	"  exercise allow COMMAND...         a joined trainee may run these "
	"too",
	"  exercise plant FILE               load the plant FILE names "
	"(relative to",
	"                                    the exercise file's folder) for "
	"the exercise",
	"  exercise limit VAR >=|<= V weight W   W points per second outside; "
	"VAR:",
	"                                    speed (rpm), bottle, pipe, starter "
	"(bar), gas (%LEL);",
	"                                    with a plant: running (engines), "
	"receivers (bar)",
	"  exercise require VAR >=|<= V weight W  W points unless so at the "
	"end (plant VARs)",
	"  exercise ack-within T weight W    W points per alarm not acked "
	"within T (30 s, 5)",
	"  exercise penalty interlock|purge W  per start refused (10) / "
	"without the purge (20)",
	"  exercise penalty failed W         per start that failed (0: not "
	"scored)",
	"  exercise abort gas V %LEL|off     gas admitted at V or more fails "
	"(40 %LEL)",
	"  exercise time-limit T|off         simulated time, then the "
	"exercise ends",
	"  exercise pass POINTS              the pass mark (70)",
	"  exercise results FILE|off         CSV appended at the end "
	"(" EX_RESULTS_DEFAULT ")",
	"  exercise begin                    end of the header: scoring starts",
	"  exercise end                      print the score, append the CSV "
	"line",
	"  exercise                          the exercise as it stands",
	"arm NAME, disarm NAME and fire NAME work on the prepared faults; score 100",
	"less the penalties, 0 on an abort.",
	NULL
};

static int
ex_cylinders(const cmd_ctx *ctx)
{
	char buf[32];

	if (as_scenario_format(ctx->ses.sc, "engine.cylinders", buf,
	                       sizeof buf) != 0)
		return 0;
	return (int)strtol(buf, NULL, 10);
}

/* Remove the exercise's faults from the scenario and the start: a new
 * exercise starts from the lesson's own faults. */
static void
ex_drop_faults(cmd_ctx *ctx)
{
	for (int i = 0; i < ctx->ses.ex.nfaults; i++) {
		int id = ctx->ses.ex.fault[i].id;

		if (id <= 0)
			continue;
		as_scenario_fault_clear(ctx->ses.sc, id, NULL, 0);
		if (ctx->ses.sim != NULL)
			as_sim_fault_clear(ctx->ses.sim, id, NULL, 0);
	}
}

/* A directive after the end (or before any header) opens a new exercise;
 * the trainee, the results file and the blow-throughs stay. */
static void
ex_open(cmd_ctx *ctx)
{
	int loading = ctx->ses.ex.loading;

	if (ctx->ses.ex.state != EX_NONE && ctx->ses.ex.state != EX_ENDED)
		return;
	ex_drop_faults(ctx);
	exercise_renew(&ctx->ses.ex);
	ctx->ses.ex.loading = loading;
	ctx->ses.ex.state = EX_HEADER;
	snprintf(ctx->ses.ex.file, sizeof ctx->ses.ex.file, "%s",
	         ctx->io.source != NULL ? ctx->io.source : "");
}

/* argv[from..] up to the word `weight', joined into text, and the number
 * after it (with an optional unit word) into *w; no weight: *w kept. */
static int
ex_split_weight(cmd_ctx *ctx, int argc, char **argv, int from, char *text,
                size_t len, double *w)
{
	int i;
	char *end;

	for (i = from; i < argc && strcmp(argv[i], "weight") != 0; i++)
		;
	if (i == from || cmd_join(i, argv, from, text, len) != 0)
		return ctx_error(ctx, "exercise %s: a value is missing before "
		                 "'weight'", argv[1]);
	if (i == argc)
		return CMD_OK;
	if (i + 1 >= argc || i + 3 < argc)
		return ctx_error(ctx, "exercise %s: 'weight' takes one number "
		                 "of points", argv[1]);
	*w = strtod(argv[i + 1], &end);
	if (end == argv[i + 1] || *end != '\0' || !(*w > 0) || !isfinite(*w))
		return ctx_error(ctx, "exercise %s: weight '%s': expected a "
		                 "positive number of points", argv[1], argv[i + 1]);
	return CMD_OK;
}

static int
ex_time(cmd_ctx *ctx, const char *what, const char *text, double *t)
{
	char err[256];

	if (as_unit_parse(AS_QTY_TIME, "s", text, t, err, sizeof err) != 0 ||
	    !(*t > 0) || !isfinite(*t))
		return ctx_error(ctx, "exercise %s: '%s': expected a positive "
		                 "time (20 s, 2 min)", what, text);
	return CMD_OK;
}

/* A value of var in its display unit unless one is given; gas in %LEL. */
static int
ex_value(cmd_ctx *ctx, as_assess_var var, const char *text, double *si)
{
	static const as_quantity q[AS_AV_COUNT] = {
		AS_QTY_SPEED, AS_QTY_PRESSURE, AS_QTY_PRESSURE, AS_QTY_PRESSURE, 0,
		0, AS_QTY_PRESSURE
	};
	char err[256], *end;
	double k;
	const char *unit = as_assess_var_unit(var, &k);

	if (var == AS_AV_RUNNING) {
		*si = strtod(text, &end);
		while (*end == ' ')
			end++;
		if (end == text || (*end != '\0' && strcmp(end, "engines") != 0) ||
		    !(*si >= 0) || *si != floor(*si) || *si > AS_PLANT_MAX_ENGINES)
			return ctx_error(ctx, "exercise: running '%s': expected a "
			                 "number of engines (3, 3 engines)", text);
		return CMD_OK;
	}

	if (var == AS_AV_GAS) {
		*si = strtod(text, &end) / 100.0;
		while (*end == ' ')
			end++;
		if (end == text || (*end != '\0' && strcmp(end, "%LEL") != 0 &&
		    strcmp(end, "%") != 0) || !isfinite(*si))
			return ctx_error(ctx, "exercise: gas '%s': expected %%LEL "
			                 "(40 %%LEL)", text);
		return CMD_OK;
	}
	if (as_unit_parse(q[var], unit, text, si, err, sizeof err) != 0)
		return ctx_error(ctx, "exercise: %s '%s': %s",
		                 as_assess_var_name(var), text, err);
	return CMD_OK;
}

/* A limit's or requirement's variable must be of what the exercise runs:
 * an engine's sample alone, a plant's figures with a plant. */
static int
ex_var_fits(cmd_ctx *ctx, const char *d, int var)
{
	int plant = as_assess_var_plant((as_assess_var)var);

	if (plant && ctx->ses.plant == NULL)
		return ctx_error(ctx, "exercise %s: %s is a plant's figure; "
		                 "'exercise plant FILE' first", d,
		                 as_assess_var_name((as_assess_var)var));
	if (!plant && ctx->ses.plant != NULL)
		return ctx_error(ctx, "exercise %s: %s is the single engine's; "
		                 "with a plant use running or receivers", d,
		                 as_assess_var_name((as_assess_var)var));
	if (!plant && strcmp(d, "require") == 0)
		return ctx_error(ctx, "exercise require: %s: a requirement reads "
		                 "a plant's figure, running or receivers; 'exercise "
		                 "limit' watches the engine's", as_assess_var_name(
		                 (as_assess_var)var));
	return CMD_OK;
}

/* `exercise limit ...' and `exercise require ...' (at_end). */
static int
ex_limit(cmd_ctx *ctx, int argc, char **argv)
{
	char text[256], err[256];
	double w = 1.0, v;
	int var, st, at_end = strcmp(argv[1], "require") == 0;

	if (argc < 5)
		return ctx_error(ctx, "usage: exercise %s VAR >=|<= VALUE "
		                 "[UNIT] weight POINTS", argv[1]);
	var = as_assess_var_parse(argv[2]);
	if (var < 0)
		return ctx_error(ctx, "exercise %s: unknown variable '%s'; use "
		                 "speed, bottle, pipe, starter or gas (with a "
		                 "plant: running or receivers)", argv[1], argv[2]);
	if ((st = ex_var_fits(ctx, argv[1], var)) != CMD_OK)
		return st;
	if (var == AS_AV_GAS && as_scenario_gas_rule(ctx->ses.sc,
	    "exercise limit gas", err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	if (strcmp(argv[3], ">=") != 0 && strcmp(argv[3], "<=") != 0)
		return ctx_error(ctx, "exercise %s: '%s': use >= (must stay at "
		                 "or above) or <= (at or below)", argv[1], argv[3]);
	if ((st = ex_split_weight(ctx, argc, argv, 4, text, sizeof text,
	                          &w)) != CMD_OK ||
	    (st = ex_value(ctx, (as_assess_var)var, text, &v)) != CMD_OK)
		return st;
	if ((at_end ? as_assess_add_require : as_assess_add_limit)(
	        &ctx->ses.ex.as, (as_assess_var)var, argv[3][0] == '<', v, w,
	        err, sizeof err) != 0)
		return ctx_error(ctx, "exercise %s: %s", argv[1], err);
	return CMD_OK;
}

/* name as the exercise file names it: relative to that file's folder
 * when the line comes from a file, as given when typed.  CMD_OK, or
 * reported (too long). */
static int
ex_resolve(cmd_ctx *ctx, const char *name, char *out, size_t len)
{
	const char *src = ctx->io.source, *slash;
	struct stat st;
	int n;

	if (name[0] == '/' || src == NULL || (slash = strrchr(src, '/')) ==
	    NULL || stat(src, &st) != 0 || !S_ISREG(st.st_mode))
		n = snprintf(out, len, "%s", name);
	else
		n = snprintf(out, len, "%.*s/%s", (int)(slash - src), src, name);
	if (n < 0 || (size_t)n >= len)
		return ctx_error(ctx, "exercise plant: a file name longer than "
		                 "%zu characters", len - 1);
	return CMD_OK;
}

/*
 * `exercise plant FILE': the plant loaded now, at rest with its
 * receivers as filled, in place of the session's, so that the header's
 * further lines (faults, limits on its figures) and the trainee's
 * commands act on it.  Refused once limits on the single engine are set
 * (they would watch nothing).
 */
static int
ex_plant(cmd_ctx *ctx, int argc, char **argv)
{
	char path[sizeof ctx->ses.ex.plant], err[900];
	as_plant_desc *d;
	as_plant *p;
	int st;

	if (argc != 3)
		return ctx_error(ctx, "usage: exercise plant FILE");
	for (int i = 0; i < ctx->ses.ex.as.nlimits; i++)
		if (!as_assess_var_plant(ctx->ses.ex.as.limit[i].var))
			return ctx_error(ctx, "exercise plant: the header has a "
			                 "limit on the single engine's %s; name the "
			                 "plant before the limits",
			                 as_assess_var_name(ctx->ses.ex.as.limit[i].var));
	if ((st = ex_resolve(ctx, argv[2], path, sizeof path)) != CMD_OK)
		return st;
	if ((d = as_plant_desc_load(path, err, sizeof err)) == NULL)
		return ctx_error(ctx, "exercise plant: %s", err);
	p = as_plant_new(d, err, sizeof err);
	as_plant_desc_free(d);
	if (p == NULL)
		return ctx_error(ctx, "exercise plant: %s: %s", path, err);
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = p;
	ctx->ses.plant_sel = 0;
	memcpy(ctx->ses.ex.plant, path, sizeof path);
	return CMD_OK;
}

static int
ex_prepare(cmd_ctx *ctx, int argc, char **argv)
{
	ex_fault *xf;
	char text[512], err[512];
	const char *nm = argv[2];
	int id;

	if (argc < 4)
		return ctx_error(ctx, "usage: exercise fault NAME KIND ARGS "
		                 "[WHEN] [for T]");
	if (strlen(nm) >= sizeof xf->name || strspn(nm, "ABCDEFGHIJKLMNOPQRS"
	    "TUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_") != strlen(nm))
		return ctx_error(ctx, "exercise fault: name '%s': letters, digits, "
		                 "- and _, at most %zu", nm, sizeof xf->name - 1);
	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		if (strcmp(ctx->ses.ex.fault[i].name, nm) == 0)
			return ctx_error(ctx, "exercise fault: %s is already "
			                 "prepared", nm);
	if (ctx->ses.ex.nfaults >= EX_FAULTS)
		return ctx_error(ctx, "exercise fault: at most %d", EX_FAULTS);
	xf = &ctx->ses.ex.fault[ctx->ses.ex.nfaults];
	/* too long to join: said as such (err has no reason to print yet) */
	if (cmd_join(argc, argv, 3, text, sizeof text) != 0)
		return ctx_error(ctx, "exercise fault %s: longer than %zu "
		                 "characters", nm, sizeof text - 1);
	if (as_fault_parse(text, ex_cylinders(ctx), 0.0, &xf->f, err,
	                   sizeof err) != 0)
		return ctx_error(ctx, "exercise fault %s: %s", nm, err);
	id = as_scenario_fault_add(ctx->ses.sc, &xf->f, err, sizeof err);
	if (id < 0)
		return ctx_error(ctx, "exercise fault %s: %s", nm, err);
	if (ctx->ses.sim != NULL && !as_sim_metrics(ctx->ses.sim)->started &&
	    as_sim_fault_add_id(ctx->ses.sim, id, &xf->f, err, sizeof err) < 0) {
		as_scenario_fault_clear(ctx->ses.sc, id, NULL, 0);
		return ctx_error(ctx, "exercise fault %s: %s", nm, err);
	}
	snprintf(xf->name, sizeof xf->name, "%s", nm);
	xf->id = id;
	xf->revealed = 0;
	ctx->ses.ex.nfaults++;
	return CMD_OK;
}

/* The exercise's rules, as the briefing shows them. */
static void
ex_show_rules(cmd_ctx *ctx)
{
	const as_assess *a = &ctx->ses.ex.as;

	if (ctx->ses.ex.plant[0])
		ctx_printf(ctx, "  plant: %s\n", ctx->ses.ex.plant);
	for (int i = 0; i < ctx->ses.ex.nobjectives; i++)
		ctx_printf(ctx, "  objective: %s\n", ctx->ses.ex.objective[i]);
	for (int i = 0; i < a->nlimits; i++) {
		double k;
		const char *u = as_assess_var_unit(a->limit[i].var, &k);

		ctx_printf(ctx, a->limit[i].at_end ? "  require: %s %s %g %s at "
		           "the end (%g points if not)\n" : "  limit: %s %s %g %s "
		           "(%g points/s outside)\n",
		           as_assess_var_name(a->limit[i].var),
		           a->limit[i].upper ? "<=" : ">=", a->limit[i].value * k,
		           u, a->limit[i].weight);
	}
	ctx_printf(ctx, "  alarms: acknowledge within %g s (%g points each "
	           "late)\n", a->ack_within, a->ack_weight);
	ctx_printf(ctx, "  starts: %g points per start refused, %g per start "
	           "without the required purge\n", a->interlock_weight,
	           a->purge_weight);
	if (a->failed_weight > 0.0)
		ctx_printf(ctx, "  failed starts: %g points each\n",
		           a->failed_weight);
	if (isfinite(a->abort_lel) && as_scenario_has_gas(ctx->ses.sc))
		ctx_printf(ctx, "  abort: gas admitted at %g %%LEL or more in the "
		           "manifold fails the exercise\n", a->abort_lel * 100.0);
	if (isfinite(a->time_limit))
		ctx_printf(ctx, "  time limit: %g s\n", a->time_limit);
}

static void
ex_show_faults(cmd_ctx *ctx)
{
	char words[600];
	int hidden = 0;

	for (int i = 0; i < ctx->ses.ex.nfaults; i++) {
		const ex_fault *xf = &ctx->ses.ex.fault[i];

		if (xf->id > 0 && exercise_fault_hidden(ctx, xf->id)) {
			hidden++;
			continue;
		}
		as_fault_format(&xf->f, words, sizeof words);
		if (xf->id > 0)
			ctx_printf(ctx, "  fault %s (#%d): %s\n", xf->name, xf->id,
			           words);
		else
			ctx_printf(ctx, "  fault %s (disarmed): %s\n", xf->name, words);
	}
	if (hidden > 0)
		ctx_printf(ctx, "  %d prepared fault%s hidden\n", hidden,
		           hidden == 1 ? "" : "s");
}

static int
ex_show(cmd_ctx *ctx)
{
	static const char *const states[] = {
		"none", "header read, not begun", "running", "ended"
	};

	if (ctx->ses.ex.state == EX_NONE) {
		ctx_printf(ctx, "no exercise; 'exercise FILE' loads one\n");
		return CMD_OK;
	}
	ctx_printf(ctx, "exercise: %s (%s)%s%s\n", ctx->ses.ex.title[0] ?
	           ctx->ses.ex.title : "(untitled)", states[ctx->ses.ex.state],
	           ctx->ses.ex.trainee[0] ? ", trainee " : "", ctx->ses.ex.trainee);
	ex_show_rules(ctx);
	ex_show_faults(ctx);
	return CMD_OK;
}

static int
ex_begin(cmd_ctx *ctx)
{
	ex_open(ctx);
	if (ctx->ses.ex.state == EX_RUNNING)
		return ctx_error(ctx, "exercise begin: the exercise is already "
		                 "running; 'exercise end' ends it");
	as_assess_begin(&ctx->ses.ex.as);
	as_assess_new_sim(&ctx->ses.ex.as);
	if (ctx->ses.sim != NULL) {
		/* the alarms already standing count from now */
		as_sample smp;

		as_sim_sample(ctx->ses.sim, &smp);
		ctx->ses.ex.as.alarm_from = smp.t;
	}
	ctx->ses.ex.events_fed = ctx->ses.sim != NULL ?
	                     as_sim_event_count(ctx->ses.sim) : 0;
	for (int i = 0; i < ctx->ses.ex.nfaults; i++)
		ctx->ses.ex.fault[i].revealed = 0;
	exercise_plant_begin(ctx);
	ctx->ses.ex.state = EX_RUNNING;
	ctx_printf(ctx, "exercise begins: %s\n", ctx->ses.ex.title[0] ?
	           ctx->ses.ex.title : "(untitled)");
	ex_show_rules(ctx);
	if (ctx->ses.ex.loading) {
		/* the header ends here: the trainee acts now */
		ctx->ses.ex.stop = 1;
		ctx->quit = 1;
	}
	return CMD_OK;
}

/* What the session holds that the scenario as loaded does not: each
 * parameter set with both values, each prepared fault, a line each
 * after `verb' ("dropped", "kept").  Returns how many. */
static int
ex_carried(cmd_ctx *ctx, const char *verb)
{
	char now[640], file[640], what[96], was[96];
	as_fault f, g;
	int n = 0, nl = as_scenario_fault_count(ctx->ses.loaded);

	for (int i = 0; i < as_param_count(); i++) {
		const char *name = as_param_at(i)->name;

		if (as_scenario_same_at(ctx->ses.sc, ctx->ses.loaded, i) ||
		    as_scenario_format(ctx->ses.sc, name, now, sizeof now) != 0 ||
		    as_scenario_format(ctx->ses.loaded, name, file, sizeof file) != 0 ||
		    strcmp(now, file) == 0)
			continue;
		ctx_printf(ctx, "exercise: %s %s %s (as loaded %s)\n", verb, name,
		           now, file);
		n++;
	}
	for (int i = 0; i < as_scenario_fault_count(ctx->ses.sc); i++) {
		int id = as_scenario_fault_at(ctx->ses.sc, i, &f), j;

		as_fault_describe(&f, what, sizeof what);
		for (j = 0; j < nl; j++) {
			if (as_scenario_fault_at(ctx->ses.loaded, j, &g) != id)
				continue;
			as_fault_describe(&g, was, sizeof was);
			if (strcmp(was, what) == 0)
				break;
		}
		if (j == nl) {
			ctx_printf(ctx, "exercise: %s fault #%d %s\n", verb, id, what);
			n++;
		}
	}
	return n;
}

/*
 * An exercise starts from its own conditions: the scenario as loaded
 * (the session's `load', or the header's own), the engine at rest on a
 * full receiver, no fault but the header's; what the session had set is
 * dropped and said, so nothing is carried in silently.  With keep the
 * session's settings stay, each one said.  CMD_OK or reported.
 */
static int
ex_clean(cmd_ctx *ctx, int keep)
{
	char err[256];
	as_scenario *copy;
	as_sim *fresh;

	if (ctx->ses.loaded == NULL)
		return ctx_error(ctx, "exercise: out of memory");
	if (ctx->ses.plant != NULL)
		ctx_printf(ctx, "exercise: %s plant %s\n", keep ? "kept" :
		           "dropped", as_plant_desc_name(as_plant_desc_of(
		           ctx->ses.plant)));
	if (keep) {
		if (ex_carried(ctx, "kept") > 0)
			ctx_printf(ctx, "exercise: the session's settings above are "
			           "kept (--keep)\n");
		return CMD_OK;
	}
	/* the exercise names its own plant, or runs the single engine */
	as_plant_free(ctx->ses.plant);
	ctx->ses.plant = NULL;
	ctx->ses.plant_sel = 0;
	if (ex_carried(ctx, "dropped") > 0)
		ctx_printf(ctx, "exercise: starts from scenario %s as loaded "
		           "('exercise FILE --keep' keeps the settings)\n",
		           as_scenario_name(ctx->ses.loaded));
	if ((copy = as_scenario_dup(ctx->ses.loaded)) == NULL)
		return ctx_error(ctx, "exercise: out of memory");
	ctx_set_scenario(ctx, copy);
	if ((fresh = as_sim_new(ctx->ses.sc, err, sizeof err)) == NULL)
		return ctx_error(ctx, "exercise: %s", err);
	runs_abandon(ctx);
	ctx_set_sim(ctx, fresh);
	ctx->ses.events_shown = as_sim_event_count(fresh);
	return CMD_OK;
}

static int
ex_load(cmd_ctx *ctx, const char *path, int keep)
{
	int st;

	if (ctx->ses.ex.state == EX_RUNNING)
		return ctx_error(ctx, "exercise: '%s' is running; 'exercise end' "
		                 "first", ctx->ses.ex.title);
	ex_drop_faults(ctx);
	if ((st = ex_clean(ctx, keep)) != CMD_OK)
		return st;
	ctx->ses.ex.state = EX_NONE;
	ctx->ses.ex.nfaults = 0;
	ctx->ses.ex.loading = 1;
	ctx->ses.ex.stop = 0;
	st = script_run_file(ctx, path);
	ctx->ses.ex.loading = 0;
	if (ctx->ses.ex.stop) {
		ctx->ses.ex.stop = 0;
		ctx->quit = 0;
		return st;
	}
	ctx_error(ctx, "exercise: '%s' has no 'exercise begin' line to end "
	          "its header; scoring is not armed", path);
	return CMD_ERROR;
}

/* `exercise FILE [--keep]', the option before or after the file. */
static int
ex_file(cmd_ctx *ctx, int argc, char **argv)
{
	const char *file = NULL;
	int keep = 0;

	for (int i = 1; i < argc; i++) {
		cmd_optval v;

		if (argv[i][0] != '-') {
			if (file != NULL)
				return ctx_error(ctx, "usage: exercise FILE [--keep]");
			file = argv[i];
			continue;
		}
		if (cmd_opt_read(ctx, "exercise", ex_opts, argc, argv, &i, &v) !=
		    CMD_OK)
			return CMD_ERROR;
		keep = 1;   /* --keep is its one option */
	}
	if (file == NULL)
		return ctx_error(ctx, "usage: exercise FILE [--keep]");
	return ex_load(ctx, file, keep);
}

/* A directive's words too long to read whole: refused, never read cut
 * short (a cut value could read as another, valid one). */
static int
ex_long(cmd_ctx *ctx, const char *d, size_t len)
{
	return ctx_error(ctx, "exercise %s: longer than %zu characters", d,
	                 len - 1);
}

/* `exercise DIRECTIVE ARGS' in the header; W a weight. */
static int
ex_directive(cmd_ctx *ctx, int argc, char **argv)
{
	const char *d = argv[1];
	as_assess *a = &ctx->ses.ex.as;
	char text[256], *end;
	double v;
	int st;

	if (strcmp(d, "limit") == 0 || strcmp(d, "require") == 0)
		return ex_limit(ctx, argc, argv);
	if (strcmp(d, "plant") == 0)
		return ex_plant(ctx, argc, argv);
	if (strcmp(d, "fault") == 0)
		return ex_prepare(ctx, argc, argv);
	if (strcmp(d, "allow") == 0)
		return share_exercise_allow(ctx, argc, argv);
	if (argc < 3)
		return ctx_error(ctx, "exercise %s: an argument is missing; see "
		                 "'help exercise'", d);
	if (strcmp(d, "title") == 0 || strcmp(d, "objective") == 0) {
		int obj = d[0] == 'o';
		char *dst = obj ? ctx->ses.ex.objective[ctx->ses.ex.nobjectives] :
		            ctx->ses.ex.title;

		if (obj && ctx->ses.ex.nobjectives >= EX_OBJECTIVES)
			return ctx_error(ctx, "exercise objective: at most %d",
			                 EX_OBJECTIVES);
		if (cmd_join(argc, argv, 2, dst, sizeof ctx->ses.ex.title) != 0)
			return ctx_error(ctx, "exercise %s: longer than %zu "
			                 "characters", d, sizeof ctx->ses.ex.title - 1);
		ctx->ses.ex.nobjectives += obj;
		return CMD_OK;
	}
	if (strcmp(d, "ack-within") == 0) {
		v = a->ack_weight;
		if ((st = ex_split_weight(ctx, argc, argv, 2, text, sizeof text,
		                          &v)) != CMD_OK ||
		    (st = ex_time(ctx, d, text, &a->ack_within)) != CMD_OK)
			return st;
		a->ack_weight = v;
		return CMD_OK;
	}
	if (strcmp(d, "time-limit") == 0) {
		if (argc == 3 && strcmp(argv[2], "off") == 0) {
			a->time_limit = INFINITY;
			return CMD_OK;
		}
		if (cmd_join(argc, argv, 2, text, sizeof text) != 0)
			return ex_long(ctx, d, sizeof text);
		return ex_time(ctx, d, text, &a->time_limit);
	}
	if (strcmp(d, "results") == 0) {
		if (argc != 3)
			return ctx_error(ctx, "usage: exercise results FILE|off");
		snprintf(ctx->ses.ex.results, sizeof ctx->ses.ex.results, "%s",
		         strcmp(argv[2], "off") == 0 ? "" : argv[2]);
		return CMD_OK;
	}
	if (strcmp(d, "abort") == 0) {
		if (argc == 3 && strcmp(argv[2], "off") == 0) {
			a->abort_lel = INFINITY;
			return CMD_OK;
		}
		if (strcmp(argv[2], "gas") != 0 || argc < 4)
			return ctx_error(ctx, "usage: exercise abort gas VALUE %%LEL|"
			                 "off");
		if (as_scenario_gas_rule(ctx->ses.sc, "exercise abort gas", text,
		                         sizeof text) != 0)
			return ctx_error(ctx, "%s", text);
		if (cmd_join(argc, argv, 3, text, sizeof text) != 0)
			return ex_long(ctx, d, sizeof text);
		if ((st = ex_value(ctx, AS_AV_GAS, text, &v)) != CMD_OK)
			return st;
		if (!(v > 0))
			return ctx_error(ctx, "exercise abort: the level must be "
			                 "above 0 %%LEL");
		a->abort_lel = v;
		return CMD_OK;
	}
	if (strcmp(d, "penalty") == 0 || strcmp(d, "pass") == 0) {
		int pen = d[0] == 'p' && d[1] == 'e';
		const char *num = argv[pen ? 3 : 2];

		if (argc != (pen ? 4 : 3) || (pen &&
		    strcmp(argv[2], "interlock") != 0 &&
		    strcmp(argv[2], "purge") != 0 &&
		    strcmp(argv[2], "failed") != 0))
			return ctx_error(ctx, pen ? "usage: exercise penalty "
			                 "interlock|purge|failed POINTS" :
			                 "usage: exercise pass POINTS");
		v = strtod(num, &end);
		if (end == num || *end != '\0' || !(v >= 0) || v > 100)
			return ctx_error(ctx, "exercise %s: '%s': expected points "
			                 "from 0 to 100", d, num);
		if (!pen)
			a->pass = v;
		else if (argv[2][0] == 'i')
			a->interlock_weight = v;
		else if (argv[2][0] == 'f')
			a->failed_weight = v;
		else if (v > 0 && as_scenario_gas_rule(ctx->ses.sc,
		         "exercise penalty purge", text, sizeof text) != 0)
			return ctx_error(ctx, "%s", text);
		else
			a->purge_weight = v;
		return CMD_OK;
	}
	return ctx_error(ctx, "exercise: unknown directive '%s'; use title, "
	                 "objective, plant, fault, allow, limit, require, "
	                 "ack-within, penalty, "
	                 "abort, time-limit, pass, results, begin, end, or a FILE "
	                 "(with a . or /)", d);
}

static int
ex_exercise(cmd_ctx *ctx, int argc, char **argv)
{
	const char *d;

	if (argc == 1)
		return ex_show(ctx);
	d = argv[1];
	if (strcmp(d, "begin") == 0 || strcmp(d, "end") == 0) {
		if (argc != 2)
			return ctx_error(ctx, "usage: exercise %s", d);
		if (d[0] == 'b')
			return ex_begin(ctx);
		if (ctx->ses.ex.state != EX_RUNNING)
			return ctx_error(ctx, "exercise end: no exercise is running");
		return exercise_finish(ctx, "exercise end");
	}
	if (d[0] == '-' || strchr(d, '.') != NULL || strchr(d, '/') != NULL)
		return ex_file(ctx, argc, argv);
	if (ctx->trainee_view && strcmp(d, "fault") == 0)
		return ctx_error(ctx, "exercise fault: the trainee's view cannot "
		                 "prepare faults; 'view instructor' first");
	ex_open(ctx);
	return ex_directive(ctx, argc, argv);
}

static int
ex_score(cmd_ctx *ctx, int argc, char **argv)
{
	(void)argc;
	(void)argv;
	if (ctx->ses.ex.state < EX_RUNNING)
		return ctx_error(ctx, "score: no exercise is being scored; "
		                 "'exercise FILE' loads one, 'exercise begin' "
		                 "starts the scoring");
	if (ctx->ses.ex.state == EX_RUNNING) {
		/* the time limit may end it here, which prints the score */
		exercise_after_command(ctx);
		if (ctx->ses.ex.state == EX_ENDED)
			return CMD_OK;
	}
	exercise_print_score(ctx);
	return CMD_OK;
}

static int
ex_trainee(cmd_ctx *ctx, int argc, char **argv)
{
	char name[sizeof ctx->ses.ex.trainee];

	if (cmd_join(argc, argv, 1, name, sizeof name) != 0)
		return ctx_error(ctx, "trainee: a name of at most %zu characters",
		                 sizeof name - 1);
	memcpy(ctx->ses.ex.trainee, name, sizeof name);
	ctx_info(ctx, "trainee: %s\n", name);
	return CMD_OK;
}

static int
ex_view(cmd_ctx *ctx, int argc, char **argv)
{
	if (argc == 2) {
		if (strcmp(argv[1], "trainee") != 0 &&
		    strcmp(argv[1], "instructor") != 0)
			return ctx_error(ctx, "view: '%s': use trainee or instructor",
			                 argv[1]);
		ctx->trainee_view = argv[1][0] == 't';
	}
	ctx_printf(ctx, "view: %s\n", ctx->trainee_view ? "trainee (the "
	           "exercise's prepared faults hidden until they act)" :
	           "instructor");
	return CMD_OK;
}
