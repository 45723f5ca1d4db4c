/*
 * study-csv.h - the tables a study writes beside its text: `--csv FILE'
 * (the rows, an observation each) and `--summary FILE' (what the rows
 * add up to), each one rectangular table with one header line, `-' for
 * the standard output.  When a table goes to the standard output the
 * study's text goes to the error stream, so that the output is the table
 * alone (`airstart -c "campaign --csv -" > starts.csv').
 */
#ifndef AS_CLI_STUDY_CSV_H
#define AS_CLI_STUDY_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "cli/cmd-opt.h"
#include "cli/ctx.h"

/* The options every study of rows shares: --csv FILE, --summary FILE. */
extern const cmd_opt study_opt_csv, study_opt_summary;

typedef struct study_out {
	const char *csv;        /* NULL, "-" or a file */
	const char *summary;    /* NULL, "-" or a file */
	FILE *saved;            /* the output while the text is moved */
} study_out;

/* v is an option cmd_opt_read found: 1 when it was --csv or --summary
 * (kept in o), else 0. */
int study_out_take(study_out *o, const cmd_optval *v);
/* After the options: CMD_OK, or CMD_ERROR when both tables would go to
 * the standard output (two tables in one stream are no table). */
int study_out_check(cmd_ctx *ctx, const char *cmd, const study_out *o);
/* Whether the rows are on the standard output (so the text leaves out
 * the rows it would show). */
int study_out_rows_here(const study_out *o);

/* Before the study's text: the text to the error stream when a table
 * goes to the standard output.  study_out_end puts it back. */
void study_out_begin(cmd_ctx *ctx, study_out *o);
void study_out_end(cmd_ctx *ctx, study_out *o);

/* A table writer: the header and the rows to fp, 0 or -1 (errno). */
typedef int (*study_table_fn)(FILE *fp, const void *a, const void *b);

/* Both tables, each when asked for: the files first (through a temporary
 * file, "CMD: wrote FILE" said with the text), then the text put back and
 * the table for "-" written to the output.  Call between study_out_begin
 * and where study_out_end would be (it ends the move itself).  CMD_OK or
 * reported as "CMD: ...". */
/* One table fn(a, b) to path, through a temporary beside it ("wrote
 * PATH" said), or "-": to the command's output. */
int study_table_to(cmd_ctx *ctx, const char *cmd, const char *path,
                   study_table_fn fn, const void *a, const void *b);
int study_out_write(cmd_ctx *ctx, study_out *o, const char *cmd,
                    study_table_fn rows, study_table_fn summary,
                    const void *a, const void *b);

/* A column for a quantity in a unit: "tank.volume_m3", "x_pct" for %,
 * the name alone for no unit ("", "-") or a count ("cylinders"). */
void study_column(char *buf, size_t len, const char *name, const char *unit);
/* A value as as_scenario_format writes it ("1.5 m3", "pid") as a CSV
 * cell: the number alone when it has a unit, else the words. */
void study_put_value(FILE *fp, const char *text, int numeric);

#endif
