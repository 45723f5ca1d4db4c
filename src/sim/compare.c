/*
 * compare.c - several configurations side by side (the same scenario
 * under several control modes, or designs that differ in parameters or
 * files), one simulation per column advanced one crankshaft revolution at
 * a time, so that row k of every column is the engine after k turns.
 */
#include "airstart/campaign.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/params.h"

static void
compare_free_sims(as_sim **sims, int n)
{
	for (int i = 0; i < n; i++)
		as_sim_free(sims[i]);
}

/* A simulation of sc, start button pressed; kind and label name it in
 * errors ("mode pid"). */
static as_sim *
compare_new_sim(const as_scenario *sc, const char *kind, const char *label,
                const as_interrupt_flag *interrupt, char *err,
                size_t errlen)
{
	char why[256];
	as_sim *s = as_sim_new(sc, why, sizeof why);

	if (s != NULL && as_sim_start(s, why, sizeof why) != 0) {
		as_sim_free(s);
		s = NULL;
	}
	if (s != NULL)
		as_sim_set_interrupt(s, interrupt);
	if (s == NULL)
		snprintf(err, errlen, "compare: %s %s: %s", kind, label, why);
	return s;
}

/*
 * The outcome stops a revolution request early; the start then still runs
 * on until the release valve has closed, which AS_RUN_OUTCOME finishes so
 * that the mode's metrics (air used above all) are complete.  When the
 * valve is already closed that request answers AS_ERR_STATE, which is fine.
 * Returns 0, -1 with a message, or AS_CAMPAIGN_INTERRUPTED.
 */
static int
compare_finish(as_sim *s, char *err, size_t errlen)
{
	char why[256];
	as_status st = as_sim_run(s, AS_RUN_OUTCOME, 0.0, AS_EV_START, why,
	                          sizeof why);

	if (st == AS_INTERRUPTED)
		return AS_CAMPAIGN_INTERRUPTED;
	if (st == AS_ERR_NUMERIC || st == AS_ERR_ARG) {
		snprintf(err, errlen, "compare: %s", why);
		return -1;
	}
	return 0;
}

/* Row k of every live mode: 0, -1 with a message, or
 * AS_CAMPAIGN_INTERRUPTED (row k then incomplete). */
static int
compare_step_all(as_compare *c, as_sim **sims, unsigned char *live, int k,
                 char *err, size_t errlen)
{
	char why[256];
	as_status st;

	for (int m = 0; m < c->nmodes; m++) {
		size_t at = (size_t)k * c->nmodes + m;

		if (!live[m])
			continue;
		st = as_sim_run(sims[m], AS_RUN_REVS, 1.0, AS_EV_START, why,
		                sizeof why);
		if (st == AS_INTERRUPTED)
			return AS_CAMPAIGN_INTERRUPTED;
		if (st >= AS_ERR_STATE) {
			snprintf(err, errlen, "compare: %s %s: %s", c->kind,
			         c->mode[m], why);
			return -1;
		}
		as_sim_sample(sims[m], &c->rows[at]);
		c->valid[at] = 1;
		if (as_sim_metrics(sims[m])->ended) {
			int fs = compare_finish(sims[m], err, errlen);

			if (fs != 0)
				return fs;
			live[m] = 0;
		}
	}
	return 0;
}

static int
compare_any(const unsigned char *live, int n)
{
	for (int i = 0; i < n; i++)
		if (live[i])
			return 1;
	return 0;
}

int
as_compare_run(const as_scenario *sc, int nmodes, const char *const modes[],
               int max_revs, const as_interrupt_flag *interrupt,
               as_compare *out, char *err, size_t errlen)
{
	as_scenario *scs[AS_COMPARE_MAX] = { 0 };
	char why[256];
	const char *labels[AS_COMPARE_MAX];
	int m, st = -1;

	memset(out, 0, sizeof *out);
	if (nmodes < 1 || nmodes > AS_COMPARE_MAX) {
		snprintf(err, errlen, "compare: give 1 to %d modes",
		         AS_COMPARE_MAX);
		return -1;
	}
	for (m = 0; m < nmodes; m++) {
		labels[m] = modes[m];
		if ((scs[m] = as_scenario_dup(sc)) == NULL) {
			snprintf(err, errlen, "compare: out of memory");
			goto done;
		}
		if (as_scenario_set(scs[m], "control.mode", modes[m], why,
		                    sizeof why) != 0) {
			snprintf(err, errlen, "compare: mode %s: %s", modes[m], why);
			goto done;
		}
	}
	st = as_compare_run_scenarios(nmodes, (const as_scenario *const *)scs,
	                              labels, "mode", max_revs, interrupt, out,
	                              err, errlen);
done:
	for (m = 0; m < nmodes; m++)
		as_scenario_free(scs[m]);
	return st;
}

/* The parameters the designs do not all share, each design's value as
 * text: what a table of designs puts beside each one's figures. */
static void
compare_differences(as_compare *out, const as_scenario *const scs[], int n)
{
	for (int i = 0; i < as_param_count(); i++) {
		int same = 1;

		for (int m = 1; m < n && same; m++)
			same = as_scenario_same_at(scs[0], scs[m], i);
		if (same)
			continue;
		if (out->ndiff < AS_COMPARE_DIFF_MAX) {
			int k = out->ndiff++;

			out->diff[k] = i;
			for (int m = 0; m < n; m++)
				if (as_scenario_format(scs[m], as_param_at(i)->name,
				                       out->diff_value[k][m],
				                       sizeof out->diff_value[k][m]) != 0)
					out->diff_value[k][m][0] = '\0';
		}
		out->ndiff_all++;
	}
}

int
as_compare_run_scenarios(int n, const as_scenario *const scs[],
                         const char *const labels[], const char *kind,
                         int max_revs,
                         const as_interrupt_flag *interrupt, as_compare *out,
                         char *err, size_t errlen)
{
	const char *const *modes = labels;
	int nmodes = n;
	as_sim *sims[AS_COMPARE_MAX] = { 0 };
	unsigned char live[AS_COMPARE_MAX] = { 0 };
	size_t cells;
	int m, k, st = 0;

	memset(out, 0, sizeof *out);
	if (nmodes < 1 || nmodes > AS_COMPARE_MAX) {
		snprintf(err, errlen, "compare: give 1 to %d configurations",
		         AS_COMPARE_MAX);
		return -1;
	}
	if (max_revs < 1 || max_revs > 100000) {
		snprintf(err, errlen, "compare: revolutions must be 1 to 100000");
		return -1;
	}
	cells = (size_t)(max_revs + 1) * nmodes;
	out->rows = calloc(cells, sizeof out->rows[0]);
	out->valid = calloc(cells, 1);
	if (out->rows == NULL || out->valid == NULL) {
		snprintf(err, errlen, "compare: out of memory");
		goto fail;
	}
	out->nmodes = nmodes;
	out->max_revs = max_revs;
	snprintf(out->kind, sizeof out->kind, "%s", kind);
	for (m = 0; m < nmodes; m++) {
		snprintf(out->mode[m], sizeof out->mode[m], "%s", modes[m]);
		sims[m] = compare_new_sim(scs[m], out->kind, modes[m], interrupt,
		                          err, errlen);
		if (sims[m] == NULL)
			goto fail;
		as_sim_sample(sims[m], &out->rows[m]);
		out->valid[m] = 1;
		live[m] = 1;
	}
	for (k = 1; k <= max_revs && compare_any(live, nmodes); k++) {
		st = compare_step_all(out, sims, live, k, err, errlen);
		if (st == AS_CAMPAIGN_INTERRUPTED)
			break;   /* rows up to k - 1 are complete */
		if (st != 0)
			goto fail;
		out->nrevs = k;
	}
	/* an interrupted mode's metrics are those of where it stands */
	for (m = 0; m < nmodes; m++)
		out->metrics[m] = *as_sim_metrics(sims[m]);
	compare_free_sims(sims, nmodes);
	compare_differences(out, scs, nmodes);
	if (st == AS_CAMPAIGN_INTERRUPTED) {
		out->interrupted = 1;
		snprintf(err, errlen, "interrupted after %d of %d revolutions",
		         out->nrevs, max_revs);
	}
	return st;
fail:
	compare_free_sims(sims, nmodes);
	as_compare_free(out);
	return -1;
}

const as_sample *
as_compare_at(const as_compare *c, int rev, int m)
{
	size_t at;

	if (rev < 0 || rev > c->nrevs || m < 0 || m >= c->nmodes)
		return NULL;
	at = (size_t)rev * c->nmodes + m;
	return c->valid[at] ? &c->rows[at] : NULL;
}

void
as_compare_free(as_compare *c)
{
	if (c == NULL)
		return;
	free(c->rows);
	free(c->valid);
	memset(c, 0, sizeof *c);
}
