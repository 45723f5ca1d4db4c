/*
 * cmd-opt.c - option values of the campaign commands: whole numbers and
 * quantities with units, so every command words its errors alike.
 */
#include "cli/cmd-opt.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

int
cmd_opt_long(cmd_ctx *ctx, const char *cmd, int argc, char **argv, int *i,
             long lo, long hi, long *out)
{
	const char *opt = argv[*i];
	char *end;
	long v;

	if (*i + 1 >= argc)
		return ctx_error(ctx, "%s: %s needs a whole number (%ld to %ld)",
		                 cmd, opt, lo, hi);
	errno = 0;
	v = strtol(argv[*i + 1], &end, 10);
	if (end == argv[*i + 1] || *end != '\0' || errno != 0 || v < lo ||
	    v > hi)
		return ctx_error(ctx, "%s: %s '%s': give a whole number from %ld "
		                 "to %ld", cmd, opt, argv[*i + 1], lo, hi);
	*out = v;
	*i += 1;
	return CMD_OK;
}

int
cmd_opt_quantity(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                 int *i, as_quantity q, const char *default_unit,
                 double *si)
{
	const char *opt = argv[*i];
	char text[128], err[256];

	if (*i + 1 >= argc)
		return ctx_error(ctx, "%s: %s needs a value (units: %s)", cmd, opt,
		                 as_unit_list(q));
	/* "30 bar" as two words: take the second when it makes a value */
	if (*i + 2 < argc) {
		snprintf(text, sizeof text, "%s %s", argv[*i + 1], argv[*i + 2]);
		if (as_unit_parse(q, default_unit, text, si, err, sizeof err) ==
		    0) {
			*i += 2;
			return CMD_OK;
		}
	}
	if (as_unit_parse(q, default_unit, argv[*i + 1], si, err,
	                  sizeof err) != 0)
		return ctx_error(ctx, "%s: %s: %s", cmd, opt, err);
	*i += 1;
	return CMD_OK;
}
