/*
 * cmd-scenario.c - the scenario commands: load a configuration, set one
 * parameter with its unit, show values against their defaults and ranges,
 * and list parameter names.  All of them read the one parameter table.
 */
#include "cli/cmd.h"

#include <fnmatch.h>
#include <math.h>
#include <string.h>

#include "airstart/params.h"
#include "airstart/words.h"

static int scn_load(cmd_ctx *, int, char **);
static int scn_set(cmd_ctx *, int, char **);
static int scn_show(cmd_ctx *, int, char **);
static int scn_params(cmd_ctx *, int, char **);

const cmd_entry cmd_load_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"load", NULL, "scenario", 1, 1, "FILE",
	"load a scenario file (INI)", scn_load,
	NULL, NULL
};
const cmd_entry cmd_set_entry = {
	.flags = 0,
	"set", NULL, "scenario", 2, 3, "NAME VALUE [UNIT]",
	"set a parameter: set tank.pressure 24.9 bar", scn_set,
	cpl_args_set, NULL
};
const cmd_entry cmd_show_entry = {
	.flags = 0,
	"show", NULL, "scenario", 0, 1, "[NAME|SECTION|changed]",
	"values with their default, range and help", scn_show,
	cpl_args_show, NULL
};
const cmd_entry cmd_params_entry = {
	.flags = 0,
	"params", NULL, "scenario", 0, 1, "[PATTERN]",
	"parameter names matching a text or glob",
	scn_params,
	cpl_args_params, NULL
};

/* Widest parameter name, so columns line up the same in every listing. */
static int
scn_name_width(void)
{
	int i, w = 0, n;

	for (i = 0; i < as_param_count(); i++) {
		n = (int)strlen(as_param_at(i)->name);
		if (n > w)
			w = n;
	}
	return w;
}

/* An SI number of pi's quantity in its display unit, with the unit when
 * with_unit is set (never the "-" of a dimensionless one). */
static void
scn_format_si(const as_param_info *pi, double si, int with_unit, char *buf,
              size_t len)
{
	int u = with_unit && pi->unit != NULL && pi->unit[0] != '\0' &&
	        strcmp(pi->unit, "-") != 0;
	size_t n;

	if (pi->qty == AS_QTY_CHOICE || pi->qty == AS_QTY_FILE) {
		snprintf(buf, len, "%s", pi->def_text ? pi->def_text : "-");
		return;
	}
	if (isinf(si)) {
		snprintf(buf, len, "%s", si > 0 ? "inf" : "-inf");
		return;
	}
	as_param_show_si(pi, si, buf, len);
	n = strlen(buf);
	if (u && n + 1 < len)
		snprintf(buf + n, len - n, " %s", pi->unit);
}

static void
scn_range(const as_param_info *pi, char *buf, size_t len)
{
	char lo[48], hi[48];
	size_t used = 0;
	int i;

	if (pi->qty == AS_QTY_FILE) {
		snprintf(buf, len, "a CSV file");
		return;
	}
	if (pi->qty == AS_QTY_CHOICE && pi->choices != NULL) {
		buf[0] = '\0';
		for (i = 0; pi->choices[i] != NULL && used + 1 < len; i++)
			used += (size_t)snprintf(buf + used, len - used, "%s%s",
			                         i ? "|" : "", pi->choices[i]);
		return;
	}
	scn_format_si(pi, pi->min, 0, lo, sizeof lo);
	scn_format_si(pi, pi->max, 1, hi, sizeof hi);
	snprintf(buf, len, "%s .. %s", lo, hi);
}

static void
scn_show_one(cmd_ctx *ctx, const as_param_info *pi, int width)
{
	char val[640], def[640], range[160];

	if (as_scenario_show(ctx->ses.sc, pi->name, val, sizeof val) != 0)
		snprintf(val, sizeof val, "?");
	scn_format_si(pi, pi->def, 1, def, sizeof def);
	scn_range(pi, range, sizeof range);
	ctx_printf(ctx, "%-*s  %-14s default %-14s range %-26s %s\n", width,
	           pi->name, val, def, range, pi->help);
}

/* The nearest section or parameter name: `show tnak' means the section. */
static const char *
scn_suggest(const char *what, char *best, size_t len)
{
	const char *pname = as_param_suggest(what);
	int i, d, bd = as_edit_distance(what, pname);
	char sec[64];

	snprintf(best, len, "%s", pname);
	for (i = 0; i < as_param_count(); i++) {
		const char *n = as_param_at(i)->name;

		snprintf(sec, sizeof sec, "%.*s", (int)strcspn(n, "."), n);
		d = as_edit_distance(what, sec);
		if (d < bd) {
			bd = d;
			snprintf(best, len, "%s", sec);
		}
	}
	return best;
}

static int
scn_load(cmd_ctx *ctx, int argc, char **argv)
{
	char err[512];
	as_scenario *sc;

	(void)argc;
	sc = as_scenario_load(argv[1], err, sizeof err);
	if (sc == NULL)
		return ctx_error(ctx, "%s", err);
	ctx_set_scenario(ctx, sc);
	ctx_set_loaded(ctx);   /* what `reset --scenario' returns to */
	ctx_info(ctx, "loaded scenario %s from %s\n", as_scenario_name(sc),
	         argv[1]);
	return CMD_OK;
}

/* The bottle is filled to tank.pressure only by refill and reset: after a
 * start it stands where that start left it, which `set' says. */
static void
scn_bottle_note(cmd_ctx *ctx, const char *name)
{
	as_bottle b;

	if (ctx->ses.sim == NULL || (strcmp(name, "tank.pressure") != 0 &&
	    strcmp(name, "tank.temperature") != 0))
		return;
	as_sim_bottle(ctx->ses.sim, 0, &b);
	if (b.starts > 0)
		ctx_info(ctx, "note: the bottle stands at %.2f bar after %d "
		         "start%s; 'refill' or 'reset' fills it to tank.pressure\n",
		         b.pressure / 1e5, b.starts, b.starts == 1 ? "" : "s");
}

/*
 * The change is made on a copy that replaces the scenario only when it
 * succeeded, so a failed set (bad unit, out of range, a catalogue file that
 * does not load) leaves every value as it was.
 */
static int
scn_set(cmd_ctx *ctx, int argc, char **argv)
{
	const as_param_info *pi = as_param_find(argv[1]);
	char value[1024], err[512], was[640], now[640];
	as_scenario *copy;

	if (pi == NULL)
		return ctx_error(ctx, "unknown parameter '%s'; did you mean "
		                 "'%s'?", argv[1], as_param_suggest(argv[1]));
	if (cmd_join(argc, argv, 2, value, sizeof value) != 0)
		return ctx_error(ctx, "value too long");
	copy = as_scenario_dup(ctx->ses.sc);
	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	if (as_scenario_set(copy, pi->name, value, err, sizeof err) != 0) {
		as_scenario_free(copy);
		return ctx_error(ctx, "%s", err);
	}
	if (as_scenario_show(ctx->ses.sc, pi->name, was, sizeof was) != 0)
		snprintf(was, sizeof was, "?");
	ctx_set_scenario(ctx, copy);
	/* a person at the prompt sees what the value became in the display
	 * unit ("30 bar" typed as "435 psi"); scripts and -q stay silent, so
	 * their transcripts do not change */
	if (ctx->io.interactive && ctx->io.source == NULL && !ctx->io.quiet &&
	    as_scenario_show(ctx->ses.sc, pi->name, now, sizeof now) == 0)
		ctx_printf(ctx, "%s = %s (was %s)\n", pi->name, now, was);
	if (ctx->ses.sim != NULL && !as_sim_metrics(ctx->ses.sim)->ended)
		ctx_info(ctx, "note: %s applies from the next start\n",
		         pi->name);
	scn_bottle_note(ctx, pi->name);
	return CMD_OK;
}

static int
scn_show(cmd_ctx *ctx, int argc, char **argv)
{
	const char *what = argc > 1 ? argv[1] : NULL;
	const as_param_info *pi;
	char near[128];
	int i, width = scn_name_width(), shown = 0;
	size_t wl = what != NULL ? strlen(what) : 0;

	if (what != NULL && strcmp(what, "changed") != 0 &&
	    (pi = as_param_find(what)) != NULL) {
		scn_show_one(ctx, pi, width);
		return CMD_OK;
	}
	for (i = 0; i < as_param_count(); i++) {
		pi = as_param_at(i);
		if (what == NULL)
			;
		else if (strcmp(what, "changed") == 0) {
			if (!as_scenario_changed(ctx->ses.sc, pi->name))
				continue;
		} else if (strncmp(pi->name, what, wl) != 0 ||
		           pi->name[wl] != '.')
			continue;
		scn_show_one(ctx, pi, width);
		shown++;
	}
	if (shown == 0 && what != NULL && strcmp(what, "changed") != 0)
		return ctx_error(ctx, "no parameter or section '%s'; did you "
		                 "mean '%s'?", what,
		                 scn_suggest(what, near, sizeof near));
	return CMD_OK;
}

static int
scn_params(cmd_ctx *ctx, int argc, char **argv)
{
	const char *pat = argc > 1 ? argv[1] : NULL;
	int glob = pat != NULL && strpbrk(pat, "*?[") != NULL;
	int i, width = scn_name_width(), shown = 0;

	for (i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);

		if (pat != NULL && (glob ? fnmatch(pat, pi->name, 0) != 0 :
		                    strstr(pi->name, pat) == NULL))
			continue;
		ctx_printf(ctx, "%-*s  %-8s %s\n", width, pi->name,
		           pi->unit != NULL ? pi->unit : "", pi->help);
		shown++;
	}
	if (shown == 0)
		return ctx_error(ctx, "no parameter matches '%s'", pat);
	return CMD_OK;
}
