/*
 * cmd-sensitivity.h - what the sensitivity command's files share: the
 * study's results (the one-at-a-time table and, with --sobol, the
 * indices) and the writers of its tables and answers.
 */
#ifndef AS_CLI_CMD_SENSITIVITY_H
#define AS_CLI_CMD_SENSITIVITY_H

#include <stddef.h>

#include "airstart/sensitivity.h"
#include "cli/cmd.h"

/* What the command was asked. */
typedef struct sens_args {
	const char *params[AS_SENS_MAX];
	int n;
	double by;
	const char *csv, *summary;
	long sobol, seed, threads;
	int to_err;            /* a table on the output: the text to stderr */
} sens_args;

typedef struct sens_result {
	const as_sensitivity *oat;
	const as_sens_sobol *sobol;   /* NULL without --sobol */
} sens_result;

/* The command's text: on the output, or on stderr when a table is
 * there (--csv - or --summary -). */
void sens_say(cmd_ctx *ctx, const sens_args *a, const char *fmt, ...)
	CTX_PRINTFLIKE(3, 4);

/* The Sobol indices of a->sobol rows into so (cmd-sensitivity-sobol.c):
 * CMD_OK, CMD_ERROR (said), or CMD_OK with *cut set when Ctrl-C stopped
 * them (said; no indices). */
int sens_sobol(cmd_ctx *ctx, const sens_args *a, const char *metric,
               as_sens_sobol *so, int *cut);
/* Their table, largest total index first. */
void sens_sobol_table(cmd_ctx *ctx, const sens_args *a,
                      const as_sens_sobol *so);

/* A unit as it ends a column or an answer's name: "kg", "%" "pct". */
void sens_unit_token(const char *unit, char *buf, size_t len);

/* The points to csv and the parameters to summary (either NULL: not
 * asked; "-": the output).  CMD_OK or CMD_ERROR (said). */
int sens_write_tables(cmd_ctx *ctx, const sens_result *res, const char *csv,
                      const char *summary);

/* Forget the last sensitivity's answers and store these: 0, or with the
 * others stored, 1 when a name did not fit (a parameter's name too long)
 * and 2 when the session's table was full (either bit may be set). */
int sens_store_answers(cmd_ctx *ctx, const sens_result *res);

#endif
