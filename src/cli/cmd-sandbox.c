/*
 * cmd-sandbox.c - the commands the fuzz targets (fuzz/) may not run: random
 * input must not write or read files (the loaders have targets of their
 * own), wait on a terminal, a socket or stdin, or start the campaigns that
 * run many starts.  A command refused whatever its words says so in its
 * entry (CMD_SANDBOX_REFUSED); the words that make others refused are
 * checked here.  Only a context with sandbox.on asks; the front ends
 * never set it.
 */
#include "cli/cmd.h"

#include <string.h>

#include "airstart/params.h"

int
cmd_sandbox_check(cmd_ctx *ctx, const cmd_entry *ce, int argc, char **argv)
{
	int k;

	/* refused whatever their words: the entry says (CMD_SANDBOX_REFUSED) */
	if (ce->flags & CMD_SANDBOX_REFUSED)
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
	/* `exercise FILE' and `exercise plant FILE' read a file and
	 * `exercise results FILE' names the one an end appends to; the
	 * header's other directives run (the exercise target loads its
	 * header through them) */
	if (ce == &cmd_exercise_entry && argc > 1 &&
	    (argv[1][0] == '-' || strchr(argv[1], '.') != NULL ||
	     strchr(argv[1], '/') != NULL || strcmp(argv[1], "plant") == 0 ||
	     (strcmp(argv[1], "results") == 0 &&
	      !(argc == 3 && strcmp(argv[2], "off") == 0))))
		return ctx_error(ctx, "exercise %s: not run in the fuzz sandbox",
		                 argv[1]);
	for (k = 1; ce == &cmd_plot_entry && k < argc; k++)
		if (strcmp(argv[k], "--svg") == 0)
			return ctx_error(ctx, "plot --svg: not run in the fuzz "
			                 "sandbox");
	return CMD_OK;
}
