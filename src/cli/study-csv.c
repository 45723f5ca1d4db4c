/*
 * study-csv.c - a study's tables, --csv FILE and --summary FILE
 * (study-csv.h).
 */
#include "cli/study-csv.h"

#include <errno.h>
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "cli/cmd.h"
#include "cli/csv_put.h"

const cmd_opt study_opt_csv = {
	.name = "--csv", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "the rows as one CSV table to FILE (-: standard output, the "
	        "text then on the error stream)",
};
const cmd_opt study_opt_summary = {
	.name = "--summary", .arg = "FILE", .kind = CMD_OPT_FILE,
	.help = "the summary as its own CSV table to FILE (-: standard "
	        "output); without it the summary is the text's",
};

int
study_out_take(study_out *o, const cmd_optval *v)
{
	if (v->opt == &study_opt_csv)
		o->csv = v->text;
	else if (v->opt == &study_opt_summary)
		o->summary = v->text;
	else
		return 0;
	return 1;
}

static int
is_dash(const char *path)
{
	return path != NULL && strcmp(path, "-") == 0;
}

int
study_out_check(cmd_ctx *ctx, const char *cmd, const study_out *o)
{
	if (is_dash(o->csv) && is_dash(o->summary))
		return ctx_error(ctx, "%s: --csv - and --summary -: one table to "
		                 "the standard output, the other to a file", cmd);
	return CMD_OK;
}

int
study_out_rows_here(const study_out *o)
{
	return is_dash(o->csv);
}

void
study_out_begin(cmd_ctx *ctx, study_out *o)
{
	if (o->saved == NULL && (is_dash(o->csv) || is_dash(o->summary))) {
		fflush(ctx->io.out);
		o->saved = ctx->io.out;
		ctx->io.out = ctx->io.err;
	}
}

void
study_out_end(cmd_ctx *ctx, study_out *o)
{
	if (o->saved != NULL) {
		fflush(ctx->io.err);
		ctx->io.out = o->saved;
		o->saved = NULL;
	}
}

/* One table to a file, through a temporary beside it. */
static int
study_file(cmd_ctx *ctx, const char *cmd, const char *path,
           study_table_fn fn, const void *a, const void *b)
{
	char err[700];
	as_file_out *f = as_file_begin(path, err, sizeof err);

	if (f == NULL)
		return ctx_error(ctx, "%s: %s", cmd, err);
	errno = 0;
	if (fn(as_file_stream(f), a, b) != 0) {
		int e = errno;

		as_file_discard(f);
		return ctx_error(ctx, "%s: %s: cannot write: %s", cmd, path,
		                 strerror(e));
	}
	if (as_file_commit(f, err, sizeof err) != 0)
		return ctx_error(ctx, "%s: %s", cmd, err);
	ctx_printf(ctx, "%s: wrote %s\n", cmd, path);
	return CMD_OK;
}

/* One table to the command's output (a journal, the dashboard's pane
 * and a script all take it there). */
static int
study_here(cmd_ctx *ctx, const char *cmd, study_table_fn fn, const void *a,
           const void *b)
{
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);

	if (m == NULL)
		return ctx_error(ctx, "%s: out of memory", cmd);
	fn(m, a, b);
	fclose(m);
	ctx_printf(ctx, "%s", text);
	free(text);
	return CMD_OK;
}

int
study_table_to(cmd_ctx *ctx, const char *cmd, const char *path,
               study_table_fn fn, const void *a, const void *b)
{
	return is_dash(path) ? study_here(ctx, cmd, fn, a, b)
	                     : study_file(ctx, cmd, path, fn, a, b);
}

int
study_out_write(cmd_ctx *ctx, study_out *o, const char *cmd,
                study_table_fn rows, study_table_fn summary,
                const void *a, const void *b)
{
	int st = CMD_OK;

	if (o->csv != NULL && !is_dash(o->csv))
		st = study_file(ctx, cmd, o->csv, rows, a, b);
	if (st == CMD_OK && o->summary != NULL && !is_dash(o->summary))
		st = study_file(ctx, cmd, o->summary, summary, a, b);
	study_out_end(ctx, o);
	if (st == CMD_OK && is_dash(o->csv))
		st = study_here(ctx, cmd, rows, a, b);
	if (st == CMD_OK && is_dash(o->summary))
		st = study_here(ctx, cmd, summary, a, b);
	return st;
}

void
study_column(char *buf, size_t len, const char *name, const char *unit)
{
	size_t at;

	snprintf(buf, len, "%s", name);
	if (unit == NULL || !*unit || strcmp(unit, "-") == 0 ||
	    strcmp(unit, "cylinders") == 0)
		return;
	/* a unit as a name's end: % is pct, the rest letters, digits and _ */
	at = strlen(buf);
	if (at + 1 < len)
		buf[at++] = '_';
	for (const char *u = unit; *u && at + 4 < len; u++) {
		if (*u == '%')
			at += (size_t)snprintf(buf + at, len - at, "pct");
		else if (isalnum((unsigned char)*u))
			buf[at++] = *u;
		else if (buf[at - 1] != '_')
			buf[at++] = '_';
	}
	while (at > 0 && buf[at - 1] == '_')
		at--;
	buf[at] = '\0';
}

void
study_put_value(FILE *fp, const char *text, int numeric)
{
	const char *sp = strchr(text, ' ');

	if (numeric && sp != NULL)
		fprintf(fp, "%.*s", (int)(sp - text), text);
	else
		csv_put_field(fp, text);
}
