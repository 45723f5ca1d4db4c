/*
 * cmd-blackout-csv.c - `blackout --csv FILE': the answer as one table for
 * machines (a header line, units in the column names, numbers in SI or
 * the unit named, never localized; a missing figure an empty cell), to a
 * file written whole (airstart/files.h) or to standard output.
 */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* open_memstream */
#endif
#include "cli/cmd-blackout.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/files.h"
#include "cli/csv_put.h"

static void
outcome_csv(FILE *fp, const as_plant_desc *d, const as_pms_outcome *o)
{
	const as_pms *m = as_plant_desc_pms(d);

	fprintf(fp, "engine,role,standby,asked,attempts,blow_throughs,ran,"
	        "t_run_s,air_used_kg,why\n");
	for (int i = 0; i < o->nengines; i++) {
		const as_pms_engine *e = &o->eng[i];
		int sb = 0;
		for (int k = 0; k < m->nstandby; k++)
			if (m->standby[k] == i)
				sb = k + 1;
		fprintf(fp, "%s,%s,%d,%d,%d,%d,%d,", as_plant_desc_engine(d, i)->name,
		        as_plant_role_name(as_plant_desc_engine(d, i)->role), sb,
		        e->asked, e->attempts, e->blow_throughs, e->ran);
		csv_put_number(fp, e->t_run);
		fprintf(fp, ",%.6g,", e->air_used_kg);
		csv_put_quoted(fp, e->why);
		fputc('\n', fp);
	}
}

static void
table_csv(FILE *fp, const as_plant_desc *d, const as_pms_table t[2])
{
	fprintf(fp, "compressors,recovery,running,recovered,t_first_s,"
	        "air_used_kg,receiver_min_bar");
	for (int r = 0; r < as_plant_desc_receivers(d); r++)
		fprintf(fp, ",receiver_%s_bar", as_plant_desc_receiver(d, r)->name);
	fputc('\n', fp);
	for (int c = 0; c < 2; c++)
		for (int n = 0; n < t[c].nrows; n++) {
			const as_pms_row *w = &t[c].row[n];
			fprintf(fp, "%s,%d,%d,%d,", c ? "running" : "off", n + 1,
			        w->running, n < t[c].recoveries);
			csv_put_number(fp, w->t_first);
			fprintf(fp, ",%.6g,%.6g", w->air_used_kg, w->receiver_min_bar);
			for (int r = 0; r < as_plant_desc_receivers(d); r++)
				fprintf(fp, ",%.6g", w->receiver_bar[r]);
			fputc('\n', fp);
		}
}

static int
write_text(FILE *fp, const void *ud)
{
	return fputs(ud, fp) < 0 ? -1 : 0;
}

/* The text to path, or to the output for "-". */
static int
deliver(cmd_ctx *ctx, char *text, const char *path)
{
	char err[700];
	int st = CMD_OK;

	if (text == NULL)
		return ctx_error(ctx, "out of memory");
	if (strcmp(path, "-") == 0)
		ctx_printf(ctx, "%s", text);
	else if (as_file_write(path, write_text, text, err, sizeof err) != 0)
		st = ctx_error(ctx, "blackout: %s", err);
	free(text);
	return st;
}

int
bk_csv_outcome(cmd_ctx *ctx, const as_plant_desc *d,
               const as_pms_outcome *o, const char *path)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);

	if (fp == NULL)
		return ctx_error(ctx, "out of memory");
	outcome_csv(fp, d, o);
	if (fclose(fp) != 0) {
		free(buf);
		buf = NULL;
	}
	return deliver(ctx, buf, path);
}

int
bk_csv_table(cmd_ctx *ctx, const as_plant_desc *d, const as_pms_table t[2],
             const char *path)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&buf, &len);

	if (fp == NULL)
		return ctx_error(ctx, "out of memory");
	table_csv(fp, d, t);
	if (fclose(fp) != 0) {
		free(buf);
		buf = NULL;
	}
	return deliver(ctx, buf, path);
}
