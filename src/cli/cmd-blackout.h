/*
 * cmd-blackout.h - the CSV of `blackout' (cmd-blackout-csv.c): one
 * rectangular table with one header line, units in the column names;
 * and the blackout's printing, which a blackout carried by `run'
 * (cmd-plant-seq.c) shares.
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

/* One event of a plant's sequence (its engine's name, or PMS), printed
 * as the blackout prints its events and handed to the journal. */
void bk_event(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_event *e);
/* Its line as bk_event prints it (no newline): the dashboard's plant
 * view lists the same lines live. */
void bk_event_text(const as_plant_desc *d, const as_pms_event *e, char *buf,
                   size_t len);
/* A blackout's outcome: a line per engine asked, then one sentence; and
 * its figures as blackout.* answers for `expect'. */
void bk_print_outcome(cmd_ctx *ctx, const as_plant_desc *d,
                      const as_pms_outcome *o);
void bk_store_outcome(cmd_ctx *ctx, const as_pms_outcome *o);

#endif
