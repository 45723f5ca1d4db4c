/*
 * cmd-misc.c - the commands about the session itself rather than the
 * engine: echo, help from the command table, version, quit, and running
 * another script with source.
 */
#include "cli/cmd.h"
#include "cli/cmd-opt.h"

#include <string.h>

#include "airstart/metrics.h"
#include "airstart/params.h"
#include "airstart/sim.h"
#include "cli/script.h"

#ifndef AS_VERSION
#define AS_VERSION "unknown"
#endif

static int misc_echo(cmd_ctx *, int, char **);
static int misc_help(cmd_ctx *, int, char **);
static int misc_version(cmd_ctx *, int, char **);
static int misc_quit(cmd_ctx *, int, char **);
static int misc_source(cmd_ctx *, int, char **);

const cmd_entry cmd_echo_entry = {
	.flags = 0,
	"echo", NULL, "session", 0, -1, "[TEXT...]",
	"print the words", misc_echo,
	NULL, NULL
};
const cmd_entry cmd_source_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"source", NULL, "session", 1, 1, "FILE",
	"run the commands of a script file here", misc_source,
	NULL, NULL
};
const cmd_entry cmd_help_entry = {
	.flags = 0,
	"help", NULL, "session", 0, 1, "[COMMAND | params | units]",
	"the commands, one command, the parameters or the units", misc_help,
	cpl_args_help, NULL
};
const cmd_entry cmd_version_entry = {
	.flags = 0,
	"version", NULL, "session", 0, 0, "",
	"print the version", misc_version,
	NULL, NULL
};
const cmd_entry cmd_quit_entry = {
	.flags = 0,
	"quit", "exit", "session", 0, 0, "",
	"leave airstart", misc_quit,
	NULL, NULL
};

static int
misc_echo(cmd_ctx *ctx, int argc, char **argv)
{
	int i;

	for (i = 1; i < argc; i++)
		ctx_printf(ctx, "%s%s", i > 1 ? " " : "", argv[i]);
	ctx_printf(ctx, "\n");
	return CMD_OK;
}

static void
misc_help_all(cmd_ctx *ctx)
{
	const char *group = NULL;
	char use[96];
	int i, w = 0, n;

	for (i = 0; i < cmd_count(); i++) {
		n = (int)(strlen(cmd_at(i)->name) + 1 + strlen(cmd_at(i)->args));
		w = n > w ? n : w;
	}
	for (i = 0; i < cmd_count(); i++) {
		const cmd_entry *ce = cmd_at(i);

		if (group == NULL || strcmp(group, ce->group) != 0) {
			group = ce->group;
			ctx_printf(ctx, "%s%s:\n", i ? "\n" : "", group);
		}
		snprintf(use, sizeof use, "%s%s%s", ce->name,
		         *ce->args ? " " : "", ce->args);
		ctx_printf(ctx, "  %-*s  %s\n", w, use, ce->help);
	}
	ctx_printf(ctx, "\nA unique prefix of a command is enough.  'help COMMAND' "
	           "shows one;\nman airstart describes them all.\n");
}

/* Every parameter from the one table, with its unit and range. */
static int
misc_help_params(cmd_ctx *ctx)
{
	int i, w = 0, n;

	for (i = 0; i < as_param_count(); i++) {
		n = (int)strlen(as_param_at(i)->name);
		w = n > w ? n : w;
	}
	for (i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);

		ctx_printf(ctx, "%-*s  %-9s %s\n", w, pi->name,
		           pi->unit != NULL && *pi->unit ? pi->unit : "-",
		           pi->help);
	}
	ctx_printf(ctx, "\n'show NAME' gives the value, default and range.\n");
	return CMD_OK;
}

/* The units each quantity accepts, the bare number's unit first. */
static int
misc_help_units(cmd_ctx *ctx)
{
	int q;

	for (q = 0; q < AS_QTY_COUNT_; q++) {
		const char *list = as_unit_list((as_quantity)q);

		if (list == NULL || *list == '\0')
			continue;
		ctx_printf(ctx, "%-28s %s\n", as_quantity_name((as_quantity)q),
		           list);
	}
	ctx_printf(ctx, "\nA value may carry a unit of its parameter's "
	           "quantity: 30 bar, 435 psi, 80 rpm.\n");
	return CMD_OK;
}

void
cmd_help_item(cmd_ctx *ctx, int col, const char *head, const char *text)
{
	enum { WIDTH = 76 };
	size_t room = WIDTH - 2 - (size_t)col;

	ctx_printf(ctx, "  %-*s", col, head);
	if (strlen(head) >= (size_t)col)
		ctx_printf(ctx, "\n  %-*s", col, "");
	for (;;) {
		size_t n = strlen(text);

		if (n > room) {
			n = room;
			while (n > 0 && text[n] != ' ')
				n--;
			if (n == 0)
				n = strcspn(text, " ");
		}
		ctx_printf(ctx, "%.*s\n", (int)n, text);
		text += n;
		text += strspn(text, " ");
		if (*text == '\0')
			break;
		ctx_printf(ctx, "  %-*s", col, "");
	}
}

/* `help events' and `help report': the library's events and metrics with
 * what each means, in the column `help inject' uses for fault words. */
static void
misc_help_events(cmd_ctx *ctx)
{
	ctx_printf(ctx, "events (run until EVENT, inject ... on EVENT):\n");
	for (int k = 0; k < AS_EV_COUNT; k++)
		cmd_help_item(ctx, 17, as_event_name((as_event_kind)k),
		              as_event_help((as_event_kind)k));
}

static void
misc_help_metrics(cmd_ctx *ctx)
{
	ctx_printf(ctx, "metrics (report, expect, report --csv):\n");
	for (int i = 0; i < as_metric_count_all(); i++) {
		char name[64];

		snprintf(name, sizeof name, "%s%s%s%s", as_metric_name(i),
		         *as_metric_unit(i) ? " (" : "", as_metric_unit(i),
		         *as_metric_unit(i) ? ")" : "");
		cmd_help_item(ctx, 28, name, as_metric_help(i));
	}
}

static int
misc_help(cmd_ctx *ctx, int argc, char **argv)
{
	const cmd_entry *ce;

	if (argc == 1) {
		misc_help_all(ctx);
		return CMD_OK;
	}
	if (strcmp(argv[1], "params") == 0)
		return misc_help_params(ctx);
	if (strcmp(argv[1], "units") == 0)
		return misc_help_units(ctx);
	ce = cmd_find(ctx, argv[1]);
	if (ce == NULL)
		return CMD_ERROR;
	ctx_printf(ctx, "usage: %s%s%s\n%s\n", ce->name, *ce->args ? " " : "",
	           ce->args, ce->help);
	if (ce->alias != NULL)
		ctx_printf(ctx, "alias: %s\n", ce->alias);
	cmd_opt_help(ctx, ce->opts);
	if (ce == &cmd_inject_entry)
		cmd_fault_help(ctx);
	if (ce == &cmd_events_entry)
		misc_help_events(ctx);
	if (ce == &cmd_report_entry)
		misc_help_metrics(ctx);
	for (int i = 0; ce == &cmd_exercise_entry && cmd_exercise_help[i]; i++)
		ctx_printf(ctx, "%s\n", cmd_exercise_help[i]);
	return CMD_OK;
}

static int
misc_version(cmd_ctx *ctx, int argc, char **argv)
{
	(void)argc;
	(void)argv;
	ctx_printf(ctx, "airstart %s\n", AS_VERSION);
	return CMD_OK;
}

static int
misc_quit(cmd_ctx *ctx, int argc, char **argv)
{
	(void)argc;
	(void)argv;
	ctx->quit = 1;
	return CMD_OK;
}

static int
misc_source(cmd_ctx *ctx, int argc, char **argv)
{
	(void)argc;
	return script_run_file(ctx, argv[1]);
}
