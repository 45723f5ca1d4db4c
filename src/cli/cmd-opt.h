/*
 * cmd-opt.h - option values for the commands that take `--name value'
 * options (campaign, compare, size, sweep): whole numbers and quantities
 * with an optional unit, checked with one kind of message.
 */
#ifndef AS_CLI_CMD_OPT_H
#define AS_CLI_CMD_OPT_H

#include "cli/ctx.h"
#include "airstart/params.h"

/* argv[*i] is an option that takes a value: read argv[*i + 1] as a whole
 * number in [lo, hi] and step *i past it.  CMD_OK, or CMD_ERROR reported
 * as "CMD: OPTION needs ...". */
int cmd_opt_long(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                 int *i, long lo, long hi, long *out);

/* The same for a quantity: argv[*i + 1] is a number with an optional unit
 * ("30bar", "30 bar" quoted), a bare number in default_unit; a following
 * word that is a unit of q ("30 bar" as two words) is taken too. */
int cmd_opt_quantity(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                     int *i, as_quantity q, const char *default_unit,
                     double *si);

#endif
