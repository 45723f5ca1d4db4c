/*
 * cmd-campaign-csv.c - campaign's and size's tables and answers
 * (cmd-campaign-csv.h): one rectangular table per file, the units in the
 * column names, so that pandas reads each as it is.
 */
#include "cli/cmd-campaign-csv.h"

#include <math.h>
#include <string.h>

#include "cli/answers.h"
#include "cli/csv_put.h"

int
camp_csv_rows(FILE *fp, const void *a, const void *b)
{
	const as_campaign *c = a;
	/* one scenario: the first start says whether there are receivers */
	int two = c->n > 0 && as_metrics_per_receiver(&c->starts[0].m);
	char row[2048];

	(void)b;
	as_metrics_csv_header_ex(two, row, sizeof row);
	fprintf(fp, "start,%s\n", row);
	for (int k = 0; k < c->n; k++) {
		as_metrics_csv_row_ex(&c->starts[k].m, two, row, sizeof row);
		fprintf(fp, "%d,%s\n", k + 1, row);
	}
	return ferror(fp) ? -1 : 0;
}

/* What ended the count, a word: failure, refused, max, interrupted. */
static const char *
camp_ended(const as_campaign *c)
{
	return c->interrupted ? "interrupted" : c->refused ? "refused" :
	       c->failed ? "failure" : "max";
}

int
camp_csv_summary(FILE *fp, const void *a, const void *b)
{
	const as_campaign *c = a;

	(void)b;
	fprintf(fp, "starts_ok,starts,air_used_kg,air_used_m3,reset_loss_kg,"
	        "ended_by,refused_start,refused_by\n%d,%d,", c->starts_ok,
	        c->n);
	csv_put_number(fp, c->air_used_kg);
	fputc(',', fp);
	csv_put_number(fp, c->air_used_m3);
	fputc(',', fp);
	csv_put_number(fp, c->reset_loss_kg);
	fprintf(fp, ",%s,", camp_ended(c));
	if (c->refused)
		fprintf(fp, "%d", c->refused);
	fputc(',', fp);
	if (c->refused && c->refused_by >= 0)
		csv_put_field(fp, as_interlock_name(c->refused_by));
	fputc('\n', fp);
	return ferror(fp) ? -1 : 0;
}

void
camp_answers(cmd_ctx *ctx, const as_campaign *c)
{
	ses_answers *t = &ctx->ses.answers;

	answers_forget(t, "campaign");
	answers_set(t, "campaign.starts_ok", c->starts_ok, "");
	answers_set(t, "campaign.starts", c->n, "");
	answers_set(t, "campaign.air_used_kg", c->air_used_kg, "kg");
	answers_set(t, "campaign.air_used_m3", c->air_used_m3, "m3");
	answers_set(t, "campaign.reset_loss_kg", c->reset_loss_kg, "kg");
	answers_set(t, "campaign.refused", c->refused, "");
}

double
camp_size_volume(const as_size_result *r)
{
	return r->found ? ceil(r->volume * 1e4) / 1e4 : NAN;
}

double
camp_size_fails_at(const as_size_result *r)
{
	return r->found ? floor(r->volume_fail * 1e4) / 1e4 : NAN;
}

int
camp_size_csv(FILE *fp, const void *a, const void *b)
{
	const camp_size_table *t = a;

	(void)b;
	fprintf(fp, "mode,starts,from_bar,found,volume_m3,fails_at_m3,"
	        "vmax_m3,starts_at_vmax,campaigns,sims\n");
	for (int i = 0; i < t->n; i++) {
		const as_size_result *r = &t->res[i];

		csv_put_field(fp, t->mode[i]);
		fprintf(fp, ",%d,", t->o->starts);
		csv_put_number(fp, t->from_bar);
		fprintf(fp, ",%d,", r->found);
		csv_put_number(fp, camp_size_volume(r));
		fputc(',', fp);
		csv_put_number(fp, camp_size_fails_at(r));
		fputc(',', fp);
		csv_put_number(fp, t->o->v_max);
		fputc(',', fp);
		if (!r->found)
			fprintf(fp, "%d", r->starts_at_max);
		fprintf(fp, ",%d,%ld\n", r->campaigns, r->sims);
	}
	return ferror(fp) ? -1 : 0;
}

/* size.MODE.FIELD = v unit */
static void
camp_size_set(ses_answers *t, const char *mode, const char *field,
              double v, const char *unit)
{
	char name[ANSWER_NAME_MAX];

	if (snprintf(name, sizeof name, "size.%s.%s", mode, field) <
	    (int)sizeof name)
		answers_set(t, name, v, unit);
}

void
camp_size_answers(cmd_ctx *ctx, const camp_size_table *t)
{
	ses_answers *a = &ctx->ses.answers;

	answers_forget(a, "size");
	answers_set(a, "size.starts", t->o->starts, "");
	answers_set(a, "size.from_bar", t->from_bar, "bar");
	for (int i = 0; i < t->n; i++) {
		const as_size_result *r = &t->res[i];

		camp_size_set(a, t->mode[i], "found", r->found, "");
		camp_size_set(a, t->mode[i], "volume_m3", camp_size_volume(r),
		              "m3");
		camp_size_set(a, t->mode[i], "fails_at_m3", camp_size_fails_at(r),
		              "m3");
		if (!r->found)
			camp_size_set(a, t->mode[i], "starts_at_vmax",
			              r->starts_at_max, "");
		camp_size_set(a, t->mode[i], "campaigns", r->campaigns, "");
		camp_size_set(a, t->mode[i], "sims", (double)r->sims, "");
	}
}
