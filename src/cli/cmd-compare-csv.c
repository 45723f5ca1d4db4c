/*
 * cmd-compare-csv.c - what `compare' leaves besides its text
 * (cmd-compare-csv.h): --csv FILE, a row per mode (or design) and
 * revolution, long rather than side by side so that every row has one
 * header's columns; --summary FILE, a row per mode with every metric;
 * and the metrics as named answers, compare.MODE.METRIC.  A design's row
 * carries the parameters the designs differ in, each in its unit.
 */
#include "cli/cmd-compare-csv.h"

#include <math.h>
#include <string.h>

#include "airstart/physics.h"
#include "cli/answers.h"
#include "cli/csv_put.h"
#include "cli/study-csv.h"

/* The columns of a revolution, in the units their names carry. */
const char *const cmp_col_names[CMP_NCOLS] = {
	"t_s", "speed_rpm", "bottle_bar", "air_used_kg", "purge_pct",
	"valve_pct", "setpoint_bar",
};

void
cmp_values(const as_sample *s, double v[CMP_NCOLS])
{
	v[0] = s->t;
	v[1] = s->speed * AS_RPM;
	v[2] = s->p_tank / 1e5;
	v[3] = s->air_used;
	v[4] = 100.0 * s->purge;
	v[5] = 100.0 * s->valve;
	/* for the pressure-control modes the set point is the number that
	 * moves; onoff has none (INFINITY), a blank */
	v[6] = isfinite(s->setpoint) ? s->setpoint / 1e5 : NAN;
}

/* Designs carry their differences; modes are told by their name. */
static int
cmp_diffs(const as_compare *c)
{
	return strcmp(c->kind, "mode") == 0 ? 0 : c->ndiff;
}

/* "design" (or "mode"), then each differing parameter's column */
static void
cmp_key_header(FILE *fp, const as_compare *c)
{
	char col[128];

	fputs(c->kind, fp);
	for (int k = 0; k < cmp_diffs(c); k++) {
		const as_param_info *pi = as_param_at(c->diff[k]);

		study_column(col, sizeof col, pi->name, pi->unit);
		fprintf(fp, ",%s", col);
	}
}

static void
cmp_key_cells(FILE *fp, const as_compare *c, int m)
{
	csv_put_field(fp, c->mode[m]);
	for (int k = 0; k < cmp_diffs(c); k++) {
		as_quantity q = as_param_at(c->diff[k])->qty;

		fputc(',', fp);
		study_put_value(fp, c->diff_value[k][m], q != AS_QTY_CHOICE &&
		                q != AS_QTY_FILE);
	}
}

int
cmp_csv_rows(FILE *fp, const void *a, const void *b)
{
	const as_compare *c = a;
	double v[CMP_NCOLS];

	(void)b;
	cmp_key_header(fp, c);
	fprintf(fp, ",rev");
	for (int k = 0; k < CMP_NCOLS; k++)
		fprintf(fp, ",%s", cmp_col_names[k]);
	fputc('\n', fp);
	for (int m = 0; m < c->nmodes; m++)
		for (int r = 0; r <= c->nrevs; r++) {
			const as_sample *s = as_compare_at(c, r, m);

			if (s == NULL)
				break;   /* the mode had ended: no more rows */
			cmp_values(s, v);
			cmp_key_cells(fp, c, m);
			fprintf(fp, ",%d", r);
			for (int k = 0; k < CMP_NCOLS; k++) {
				fputc(',', fp);
				csv_put_number(fp, v[k]);
			}
			fputc('\n', fp);
		}
	return ferror(fp) ? -1 : 0;
}

int
cmp_csv_summary(FILE *fp, const void *a, const void *b)
{
	const as_compare *c = a;
	char row[2048];

	(void)b;
	cmp_key_header(fp, c);
	as_metrics_csv_header(row, sizeof row);
	fprintf(fp, ",%s\n", row);
	for (int m = 0; m < c->nmodes; m++) {
		cmp_key_cells(fp, c, m);
		as_metrics_csv_row(&c->metrics[m], row, sizeof row);
		fprintf(fp, ",%s\n", row);
	}
	return ferror(fp) ? -1 : 0;
}

/* A mode's answers under its name, a design's under "designK" (its
 * label holds '=' and dots, a file's name anything). */
void
cmp_answers(cmd_ctx *ctx, const as_compare *c)
{
	ses_answers *t = &ctx->ses.answers;
	char key[40], name[ANSWER_NAME_MAX + 40];

	answers_forget(t, "compare");
	answers_set(t, "compare.revs", c->nrevs, "");
	for (int m = 0; m < c->nmodes; m++) {
		const as_metrics *mt = &c->metrics[m];

		if (strcmp(c->kind, "mode") == 0)
			snprintf(key, sizeof key, "%s", c->mode[m]);
		else
			snprintf(key, sizeof key, "design%d", m + 1);
		snprintf(name, sizeof name, "compare.%s.success", key);
		answers_set(t, name, mt->success, "");
		for (int i = 0; i < as_metric_count(); i++) {
			const char *text = NULL;
			double v = NAN;

			if (as_metric_get(mt, as_metric_name(i), &v, &text) == 2)
				continue;   /* words: outcome, reason */
			snprintf(name, sizeof name, "compare.%s.%s", key,
			         as_metric_name(i));
			answers_set(t, name, v, as_metric_unit(i));
		}
	}
}
