/*
 * cmd-blackout.h - the CSV of `blackout' (cmd-blackout-csv.c): one
 * rectangular table with one header line, units in the column names.
 */
#ifndef AS_CLI_CMD_BLACKOUT_H
#define AS_CLI_CMD_BLACKOUT_H

#include "airstart/pms.h"
#include "cli/ctx.h"

/* A row per engine of the plant.  path "-": standard output.  CMD_OK or
 * reported. */
int bk_csv_outcome(cmd_ctx *ctx, const as_plant_desc *d,
                   const as_pms_outcome *o, const char *path);
/* A row per recovery, the compressors off first, then running (t[0],
 * t[1]). */
int bk_csv_table(cmd_ctx *ctx, const as_plant_desc *d,
                 const as_pms_table t[2], const char *path);

#endif
