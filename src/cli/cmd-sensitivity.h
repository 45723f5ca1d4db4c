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

typedef struct sens_result {
	const as_sensitivity *oat;
	const as_sens_sobol *sobol;   /* NULL without --sobol */
} sens_result;

/* A unit as it ends a column or an answer's name: "kg", "%" "pct". */
void sens_unit_token(const char *unit, char *buf, size_t len);

/* The points to csv and the parameters to summary (either NULL: not
 * asked; "-": the output).  CMD_OK or CMD_ERROR (said). */
int sens_write_tables(cmd_ctx *ctx, const sens_result *res, const char *csv,
                      const char *summary);

/* Forget the last sensitivity's answers and store these.  -1 when a name
 * did not fit (a parameter's name too long), the others stored. */
int sens_store_answers(cmd_ctx *ctx, const sens_result *res);

#endif
