/*
 * cmd-rules.h - what `rules' (cmd-rules.c) and `size --plant'
 * (cmd-size-plant.c) share: the table printed, the lines saying how its
 * figures were simulated, a CSV to a file or standard output.
 */
#ifndef AS_CLI_CMD_RULES_H
#define AS_CLI_CMD_RULES_H

#include <stdio.h>

#include "airstart/plant_rules.h"
#include "cli/cmd.h"
#include "cli/cmd-opt.h"

/* size's --plant and --csv (cmd-size-plant.c), in size's option table */
extern const cmd_opt cmd_opt_size_plant, cmd_opt_size_csv;

/* The table as one CSV, a row per line (cmd-rules.c).  0 or -1. */
int rules_csv_write(FILE *fp, const as_plant_desc *d,
                    const as_rules_table *t);

/* Write a CSV with fn(fp, a, b) to path, through a temporary file, or to
 * the output for "-".  CMD_OK or reported as "CMD: ...". */
typedef int (*rules_csv_fn)(FILE *fp, const void *a, const void *b);
int rules_csv_file(cmd_ctx *ctx, const char *cmd, const char *path,
                   rules_csv_fn fn, const void *a, const void *b);

/* Ctrl-C during a study: said; CMD_OK. */
int rules_interrupted(cmd_ctx *ctx, const char *cmd);

void rules_print_how(cmd_ctx *ctx, const as_plant_desc *d,
                     const as_plant_figures *f);
/* The table (rules_fmt.c) and "N passed, M failed".  CMD_OK or
 * reported. */
int rules_print_table(cmd_ctx *ctx, const as_rules_table *t);

/* `size' hands over to its plant form when its words hold --plant:
 * returns 1 with *st the command's status, else 0. */
int cmd_size_plant_handover(cmd_ctx *ctx, int argc, char **argv, int *st);

#endif
