/*
 * plot-compare.c - what `plot compare' draws between the compare's rows:
 * compare keeps a sample per revolution of each column, too coarse for a
 * picture (a start's first revolution alone takes over a second), so the
 * store keeps a copy of each column's scenario and a plot runs it again
 * with a sample every PLOT_REC_DT.  Tracing never changes the numbers
 * (the samples are interpolated between the integrator's steps), and a
 * start is deterministic, so the curve passes through the compare's rows.
 */
#include "cli/plot-store.h"

#include <stdlib.h>
#include <string.h>

typedef struct cmp_trace {
	as_sample *s;
	int n, cap;
} cmp_trace;

static void
cmp_trace_fn(void *ud, const as_sample *smp)
{
	cmp_trace *t = ud;

	if (t->n == t->cap) {
		int cap = t->cap ? t->cap * 2 : 1024;
		as_sample *ns;

		if (cap > PLOT_REC_MAX ||
		    (ns = realloc(t->s, (size_t)cap * sizeof *ns)) == NULL)
			return;   /* what could not be kept is not drawn */
		t->s = ns;
		t->cap = cap;
	}
	t->s[t->n++] = *smp;
}

void
plot_store_compare_runs(cmd_ctx *ctx, int n, const as_scenario *const scs[],
                        const char *const modes[])
{
	plot_store *ps = plot_store_get(ctx);
	char why[256];

	if (ps == NULL)
		return;
	plot_store_compare_drop(ps);
	for (int m = 0; m < n && m < AS_COMPARE_MAX; m++) {
		as_scenario *sc = as_scenario_dup(scs[modes != NULL ? 0 : m]);

		if (sc != NULL && modes != NULL &&
		    as_scenario_set(sc, "control.mode", modes[m], why,
		                    sizeof why) != 0) {
			as_scenario_free(sc);
			sc = NULL;
		}
		ps->cmp_sc[m] = sc;
	}
	ps->cmp_sc_n = n;
	ps->cmp_sc_pending = 1;
}

void
plot_store_compare_drop(plot_store *ps)
{
	for (int m = 0; m < AS_COMPARE_MAX; m++) {
		as_scenario_free(ps->cmp_sc[m]);
		ps->cmp_sc[m] = NULL;
	}
	ps->cmp_sc_n = 0;
	ps->cmp_sc_pending = 0;
}

int
plot_store_compare_trace(const plot_store *ps, int m, double t_end,
                         as_sample **out)
{
	char why[256];
	cmp_trace t = { NULL, 0, 0 };
	as_sample now;
	as_sim *s;

	*out = NULL;
	if (m < 0 || m >= ps->cmp_sc_n || ps->cmp_sc[m] == NULL)
		return -1;
	if ((s = as_sim_new(ps->cmp_sc[m], why, sizeof why)) == NULL)
		return -1;
	as_sim_set_sink(s, AS_SINK_TRACE, cmp_trace_fn, &t, PLOT_REC_DT);
	if (as_sim_start(s, why, sizeof why) != 0 ||
	    (as_sim_sample(s, &now), t_end - now.t > 0 &&
	     as_sim_run(s, AS_RUN_TIME, t_end - now.t, AS_EV_START, why,
	                sizeof why) >= AS_ERR_STATE)) {
		as_sim_free(s);
		free(t.s);
		return -1;
	}
	/* the last instant exactly, as the compare's last row has it (unless
	 * a sample fell on it) */
	as_sim_sample(s, &now);
	if (t.n == 0 || now.t > t.s[t.n - 1].t + 1e-12)
		cmp_trace_fn(&t, &now);
	as_sim_set_sink(s, AS_SINK_TRACE, NULL, NULL, 0);
	as_sim_free(s);
	*out = t.s;
	return t.n;
}
