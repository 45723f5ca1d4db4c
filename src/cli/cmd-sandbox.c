/*
 * cmd-sandbox.c - the commands the fuzz targets (fuzz/) may not run: random
 * input must not write or read files (the loaders have targets of their
 * own), wait on a terminal, a socket or stdin, or start the campaigns that
 * run many starts.  Only a context with sandbox.on asks; the front ends
 * never set it.
 */
#include "cli/cmd.h"

#include <string.h>

#include "airstart/params.h"

/* Commands refused whatever their words. */
static const cmd_entry *const sandbox_refused[] = {
	&cmd_load_entry,        /* reads a file */
	&cmd_save_entry,        /* writes one */
	&cmd_watch_entry,       /* a terminal, or a line a second for ever */
	&cmd_exercise_entry,    /* reads a file; writes results */
	&cmd_share_entry,       /* a socket */
	&cmd_join_entry,
	&cmd_debrief_entry,     /* writes FILE */
	&cmd_record_entry,
	&cmd_replay_entry,
	&cmd_campaign_entry,    /* many starts each */
	&cmd_compare_entry,
	&cmd_size_entry,
	&cmd_sensitivity_entry,
	&cmd_sweep_entry,
	&cmd_air_entry,         /* whole starts until one fails */
	&cmd_source_entry,      /* a file, or stdin with '-' */
};

int
cmd_sandbox_check(cmd_ctx *ctx, const cmd_entry *ce, int argc, char **argv)
{
	size_t i;
	int k;

	for (i = 0; i < sizeof sandbox_refused / sizeof sandbox_refused[0]; i++)
		if (ce == sandbox_refused[i])
			return ctx_error(ctx, "%s: not run in the fuzz sandbox",
			                 ce->name);
	/* file words: `trace FILE' (but `trace off'), `snapshot save|load',
	 * `plot ... --svg FILE' */
	if ((ce == &cmd_trace_entry && strcmp(argv[1], "off") != 0) ||
	    (ce == &cmd_snapshot_entry && (strcmp(argv[1], "save") == 0 ||
	                                   strcmp(argv[1], "load") == 0)))
		return ctx_error(ctx, "%s %s: not run in the fuzz sandbox",
		                 ce->name, argv[1]);
	/* the limit the least-start search's probes run under (the target
	 * sets it low), and the one parameter that reads a file */
	if (ce == &cmd_set_entry &&
	    (as_param_find(argv[1]) == as_param_find("sequence.time_limit") ||
	     as_param_find(argv[1]) == as_param_find("starter.catalogue")))
		return ctx_error(ctx, "set %s: not run in the fuzz sandbox",
		                 argv[1]);
	for (k = 1; ce == &cmd_plot_entry && k < argc; k++)
		if (strcmp(argv[k], "--svg") == 0)
			return ctx_error(ctx, "plot --svg: not run in the fuzz "
			                 "sandbox");
	return CMD_OK;
}
