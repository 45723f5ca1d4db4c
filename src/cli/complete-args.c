/*
 * complete-args.c - what the arguments of the commands that take more
 * than their usage template says complete to: parameters and their units,
 * events, metrics, fault words and triggers, the studies' modes and
 * where their options go (the options themselves are their tables',
 * cmd-opt.h, which complete.c reads).
 * Each function is the `complete' of one entry of the command table
 * (cmd.h); complete.c calls it with the words typed so far.
 */
#include "cli/complete_impl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "airstart/sensitivity.h"
#include "airstart/sim.h"
#include "cli/cmd.h"
#include "cli/cmd-plant-fault.h"
#include "cli/plot-cmd.h"

static int
ca_keyword(const char *w)
{
	return strcmp(w, "at") == 0 || strcmp(w, "after") == 0 ||
	       strcmp(w, "on") == 0 || strcmp(w, "for") == 0 ||
	       strcmp(w, "when") == 0;
}

static int
ca_cond_var(const char *w)
{
	for (int i = 0; i < AS_CV_COUNT; i++)
		if (strcmp(w, as_cond_var_name(i)) == 0)
			return 1;
	return 0;
}

static int
ca_cond_op(const char *w)
{
	for (int i = 0; i < AS_OP_COUNT; i++)
		if (strcmp(w, as_cond_op_name(i)) == 0)
			return 1;
	return 0;
}

/* After 'when': ATOM [and|or ATOM]... [once|every], an ATOM being
 * time|revs|speed|bottle OP VALUE or event NAME.  Returns 1 when the
 * words are inside a condition (and completed here). */
static int
ca_when(cpl *c, int nw, char **w)
{
	static const char *const joints[] = {
		"and", "or", "once", "every", "for", NULL
	};
	const char *last = w[nw - 1];
	int i;

	for (i = nw - 1; i >= 2 && strcmp(w[i], "when") != 0; i--)
		if (strcmp(w[i], "for") == 0)
			return 0;   /* past the condition */
	if (i < 2)
		return 0;
	if (strcmp(last, "when") == 0 || strcmp(last, "and") == 0 ||
	    strcmp(last, "or") == 0) {
		for (i = 0; i < AS_CV_COUNT; i++)
			cpl_add(c, as_cond_var_name(i));
	} else if (strcmp(last, "event") == 0) {
		cpl_events(c);
	} else if (ca_cond_var(last)) {
		for (i = 0; i < AS_OP_COUNT; i++)
			cpl_add(c, as_cond_op_name(i));
	} else if (!ca_cond_op(last) && strcmp(last, "once") != 0 &&
	           strcmp(last, "every") != 0) {
		cpl_words(c, joints);
	}
	return 1;
}

/* inject KIND ARGS [at T | after T | on EVENT [+ DELAY] | when COND]
 * [for D] */
void
cpl_args_inject(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const valve[] = { "open", "closed", NULL };
	static const char *const stuck[] = { "stuck", NULL };
	static const char *const kws[] = {
		"at", "after", "on", "for", "when", NULL
	};
	const char *kind;

	int i;

	if (plant_fault_complete(c, ctx, nw, w))
		return;
	if (nw == 1) {
		for (i = 0; i < as_fault_word_count(); i++)
			cpl_add(c, as_fault_word_at(i)->name);
		return;
	}
	kind = w[1];
	if (ca_when(c, nw, w))
		return;
	if (strcmp(w[nw - 1], "on") == 0) {
		cpl_events(c);
		return;
	}
	if (nw == 2 && (strcmp(kind, "misfire") == 0 ||
	                strcmp(kind, "fuel-delay") == 0)) {
		cpl_cylinders(c, ctx);
	} else if (nw == 3 && strcmp(kind, "fuel-delay") == 0) {
		return;   /* the delay comes before any trigger */
	} else if (nw == 2 && strcmp(kind, "friction") == 0) {
		for (i = AS_FT_ALL; i <= AS_FT_STRIBECK; i++)
			cpl_add(c, as_friction_term_name(i));
	} else if (nw == 2 && strcmp(kind, "valve") == 0) {
		cpl_words(c, stuck);
	} else if (nw == 3 && strcmp(kind, "valve") == 0) {
		cpl_words(c, valve);
	} else if (nw == 2 && strcmp(kind, "sensor") == 0) {
		for (i = AS_SENSOR_NOISE; i <= AS_SENSOR_BIAS; i++)
			cpl_add(c, as_sensor_fault_name(i));
	} else if (nw == 3 && strcmp(kind, "sensor") == 0) {
		/* noise and bias want their value first */
		if (strcmp(w[2], "dropout") == 0)
			cpl_words(c, kws);
	} else if (nw >= 3 && !ca_keyword(w[nw - 1])) {
		cpl_words(c, kws);
	}
}

/* The prepared faults, then any of this start alone. */
void
cpl_args_clear(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	as_fault_info fi;
	char id[16];
	int i, n = ctx->ses.sim != NULL ? as_sim_fault_count(ctx->ses.sim) : 0;

	(void)w;
	if (nw != 1)
		return;
	cpl_add(c, "all");
	for (i = 0; i < as_scenario_fault_count(ctx->ses.sc); i++) {
		snprintf(id, sizeof id, "%d",
		         as_scenario_fault_at(ctx->ses.sc, i, NULL));
		cpl_add(c, id);
	}
	for (i = 0; i < n; i++) {
		as_sim_fault_at(ctx->ses.sim, i, &fi);
		snprintf(id, sizeof id, "%d", fi.id);
		cpl_add(c, id);
	}
}

/* The alarms not yet acknowledged: the ones `ack' takes. */
void
cpl_args_ack(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	as_alarm_info a;
	char id[16];
	int n = ctx->ses.sim != NULL ? as_sim_alarm_count(ctx->ses.sim) : 0;

	(void)w;
	if (nw != 1)
		return;
	cpl_add(c, "all");
	for (int i = 0; i < n; i++) {
		as_sim_alarm_at(ctx->ses.sim, i, &a);
		if (!isnan(a.t_acked))
			continue;
		snprintf(id, sizeof id, "%d", a.id);
		cpl_add(c, id);
	}
}

/* Only `--' options (campaign): their names; what their values take is
 * their table's (complete.c). */
void
cpl_args_options(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)nw;
	cpl_options(c, w[0]);
}

/* compare MODE... [OPTION...]: the modes, then the options too. */
void
cpl_args_compare(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	cpl_choices(c, "control.mode");
	if (nw >= 2)
		cpl_options(c, w[0]);
}

/* size N [MODE...] [OPTION...]: the modes and options after its N. */
void
cpl_args_size(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	if (nw == 1 && ctx->ses.plant != NULL)  /* instead of N */
		cpl_add(c, "--plant");
	if (nw >= 2) {
		cpl_choices(c, "control.mode");
		cpl_options(c, w[0]);
	}
}

/* sweep PARAM=SPEC... [OPTION...]: the options (a spec is typed). */
void
cpl_args_sweep(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	cpl_args_options(c, ctx, nw, w);
}

void
cpl_args_set(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	const as_param_info *pi;

	(void)ctx;
	if (nw == 1)
		cpl_params(c, 0);
	else if ((pi = as_param_find(w[1])) != NULL && nw == 2 &&
	         pi->choices != NULL)
		cpl_words(c, pi->choices);
	else if (pi != NULL && nw == 2 && pi->qty == AS_QTY_FILE)
		cpl_files(c);
	else if (pi != NULL && nw == 3 && pi->qty != AS_QTY_CHOICE)
		cpl_units(c, pi->qty);
}

void
cpl_args_show(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)w;
	if (nw == 1) {
		cpl_add(c, "changed");
		cpl_params(c, 1);
	}
}

void
cpl_args_params(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)w;
	if (nw == 1)
		cpl_params(c, 1);
}

void
cpl_args_help(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const topics[] = { "params", "units", NULL };

	(void)ctx;
	(void)w;
	if (nw == 1) {
		cpl_words(c, topics);
		cpl_commands(c);
	}
}

static const char *const ca_amounts[] = { "s", "ms", "rev", NULL };

void
cpl_args_run(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const until[] = { "until", NULL };

	(void)ctx;
	if (nw == 1)
		cpl_words(c, until);
	else if (nw == 2 && strcmp(w[1], "until") == 0)
		cpl_events(c);
	else if (nw == 2)
		cpl_words(c, ca_amounts);
}

void
cpl_args_step(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	if (nw == 2 && strcmp(w[1], "until") == 0)
		cpl_events(c);
	else if (nw == 2)
		cpl_words(c, ca_amounts);
}

void
cpl_args_expect(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	static const char *const ops[] = { "==", "!=", "<", "<=", ">", ">=",
	                                   NULL };

	(void)w;
	if (nw == 1) {
		cpl_metrics(c);
		/* the studies' stored answers, as they are now */
		for (int64_t i = 0; i < ctx->ses.answers.n; i++)
			cpl_add(c, ctx->ses.answers.a[i].name);
	} else if (nw == 2) {
		cpl_words(c, ops);
	}
}

void
cpl_args_answers(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)w;
	if (nw == 1)
		for (const answer_study *s = answer_studies; s->prefix; s++)
			cpl_add(c, s->prefix);
}

void
cpl_args_plot(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	/* the studies' figures, then the trace's quantities; the options'
	 * values are their table's (complete.c) */
	static const char *const studies[] = { "compare", "campaign", "sweep",
		"sensitivity", "size", "hist", "cdf", "map", NULL };

	(void)ctx;
	if (nw == 1) {
		cpl_words(c, studies);
		for (int i = 0; plot_quantity_name(i) != NULL; i++)
			cpl_add(c, plot_quantity_name(i));
	} else if (nw == 2 && (strcmp(w[1], "sweep") == 0 ||
	                       strcmp(w[1], "hist") == 0 ||
	                       strcmp(w[1], "cdf") == 0 ||
	                       strcmp(w[1], "map") == 0)) {
		cpl_metrics(c);
	} else {
		cpl_options(c, w[0]);
	}
}

void
cpl_args_sensitivity(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	if (nw == 1) {
		cpl_add(c, "starts");
		cpl_metrics(c);
	} else {
		cpl_options(c, w[0]);
		cpl_add(c, AS_SENS_TORQUE);
		cpl_add(c, AS_SENS_FLOW);
		cpl_params(c, 0);
	}
}

void
cpl_args_mode(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)w;
	if (nw == 1)
		cpl_choices(c, "control.mode");
}

void
cpl_args_fuel_logic(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	(void)w;
	if (nw == 1)
		cpl_choices(c, "fuel.logic");
}

/* report [--csv | --html FILE]: one option, its table's (the file after
 * --html is the table's too, complete.c). */
void
cpl_args_report(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	(void)ctx;
	if (nw == 1)
		cpl_options(c, w[0]);
}
