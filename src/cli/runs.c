/*
 * runs.c - keeping the record of every start of the session as it reaches
 * its outcome (or is abandoned), for the `runs' command.
 */
#include "cli/runs.h"

#include "airstart/plant.h"
#include "airstart/plant_faults.h"
#include "airstart/pms.h"

#include "airstart/params.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static runs_list *
runs_get(cmd_ctx *ctx)
{
	if (ctx->ses.runs == NULL)
		ctx->ses.runs = calloc(1, sizeof *ctx->ses.runs);
	return ctx->ses.runs;
}

/* The settings of ctx->ses.sc that differ from the scenario as loaded, as
 * "name value (scenario value); ...". */
static void
runs_settings(const cmd_ctx *ctx, char *buf, size_t len)
{
	char now[256], was[256];
	size_t used = 0;

	buf[0] = '\0';
	if (ctx->ses.loaded == NULL)
		return;
	for (int i = 0; i < as_param_count() && used + 1 < len; i++) {
		const char *name = as_param_at(i)->name;
		int k;

		if (as_scenario_same_at(ctx->ses.sc, ctx->ses.loaded, i) ||
		    as_scenario_format(ctx->ses.sc, name, now, sizeof now) != 0 ||
		    as_scenario_format(ctx->ses.loaded, name, was, sizeof was) != 0 ||
		    strcmp(now, was) == 0)
			continue;
		k = snprintf(buf + used, len - used, "%s%s %s (scenario %s)",
		             used ? "; " : "", name, now, was);
		if (k < 0 || (size_t)k >= len - used) {
			buf[used] = '\0';   /* the whole entry or none */
			break;
		}
		used += (size_t)k;
	}
}

/* A record's block: the record, then its events and alarms on the heap,
 * shared by the lists that hold it (refs of them). */
struct run_block {
	int refs;
	int cap_ev, cap_al;
	as_event *ev;
	as_alarm_info *al;
	run_record rec;
};

static const struct run_block *
blk_of(const run_record *r)
{
	return (const struct run_block *)(const void *)
	       ((const char *)r - offsetof(struct run_block, rec));
}

static void
blk_unref(struct run_block *b)
{
	if (b != NULL && --b->refs == 0) {
		free(b->ev);
		free(b->al);
		free(b);
	}
}

/* Room for n items of size sz in *base (of *cap); 0, or -1 out of memory
 * with the pool as it was. */
static int
pool_room(void **base, int *cap, int n, size_t sz)
{
	void *nb;
	int c = *cap;

	if (n <= c)
		return 0;
	while (n > c)
		c = c ? 2 * c : 16;
	if ((nb = realloc(*base, (size_t)c * sz)) == NULL)
		return -1;
	*base = nb;
	*cap = c;
	return 0;
}

/* A block holding r with n_ev events and n_al alarms copied from ev, al;
 * NULL out of memory. */
static struct run_block *
blk_make(const run_record *r, const as_event *ev, int n_ev,
         const as_alarm_info *al, int n_al)
{
	struct run_block *b = calloc(1, sizeof *b);

	if (b == NULL)
		return NULL;
	b->refs = 1;
	b->rec = *r;
	if (pool_room((void **)&b->ev, &b->cap_ev, n_ev, sizeof *ev) != 0 ||
	    pool_room((void **)&b->al, &b->cap_al, n_al, sizeof *al) != 0) {
		blk_unref(b);
		return NULL;
	}
	if (n_ev > 0)
		memcpy(b->ev, ev, (size_t)n_ev * sizeof *ev);
	if (n_al > 0)
		memcpy(b->al, al, (size_t)n_al * sizeof *al);
	return b;
}

/* The chunks: RUN_CHUNK records' blocks each, shared by the lists that
 * hold them (refs of them) and, but for the last, full and never written
 * again.  A copy of a list takes the chunks, not the records, so a
 * backtrack point costs a few dozen counts whatever the lesson's length. */
struct run_chunk {
	int refs;
	int n;
	struct run_block *b[RUN_CHUNK];
};

static void
chunk_unref(struct run_chunk *c)
{
	if (c != NULL && --c->refs == 0) {
		for (int i = 0; i < c->n; i++)
			blk_unref(c->b[i]);
		free(c);
	}
}

/* Chunk ci of rl, unshared (copied first, its blocks then held by both
 * copies), to write; NULL out of memory. */
static struct run_chunk *
chunk_own(runs_list *rl, int ci)
{
	struct run_chunk *c = rl->c[ci], *d;

	if (c->refs == 1)
		return c;
	if ((d = malloc(sizeof *d)) == NULL)
		return NULL;
	*d = *c;
	d->refs = 1;
	for (int i = 0; i < d->n; i++)
		d->b[i]->refs++;
	c->refs--;
	return rl->c[ci] = d;
}

/* Record i's place: chunk and slot. */
static void
runs_place(const runs_list *rl, int i, int *ci, int *slot)
{
	int k = i - rl->first + rl->skip;

	*ci = k / RUN_CHUNK;
	*slot = k % RUN_CHUNK;
}

static struct run_block *
blk_at(const runs_list *rl, int i)
{
	int ci, slot;

	runs_place(rl, i, &ci, &slot);
	return rl->c[ci]->b[slot];
}

/* The newest record's block, unshared (its chunk and itself copied first
 * when a snapshot holds them too), to write; NULL out of memory. */
static struct run_block *
runs_own_last(runs_list *rl)
{
	struct run_chunk *c;
	struct run_block **bp;
	int ci, slot;

	runs_place(rl, rl->n - 1, &ci, &slot);
	if ((c = chunk_own(rl, ci)) == NULL)
		return NULL;
	bp = &c->b[slot];
	if ((*bp)->refs > 1) {
		struct run_block *d = blk_make(&(*bp)->rec, (*bp)->ev,
		                               (*bp)->rec.n_events, (*bp)->al,
		                               (*bp)->rec.n_alarms);
		if (d == NULL)
			return NULL;
		(*bp)->refs--;
		*bp = d;
	}
	return *bp;
}

/* The newest record's events and alarms from the simulation as it is now
 * (out of memory, what did not fit is left out: the list is a
 * convenience). */
static void
runs_refresh(runs_list *rl, const as_sim *s)
{
	struct run_block *b = runs_own_last(rl);
	int n = as_sim_event_count(s), na = as_sim_alarm_count(s);

	if (b == NULL)
		return;
	b->rec.events_total = n;
	if (n > RUN_EVENTS_MAX)
		n = RUN_EVENTS_MAX;
	if (na > AS_MAX_ALARMS)
		na = AS_MAX_ALARMS;
	if (pool_room((void **)&b->ev, &b->cap_ev, n, sizeof b->ev[0]) != 0)
		n = 0;
	for (int i = 0; i < n; i++)
		b->ev[i] = *as_sim_event_at(s, i);
	b->rec.n_events = n;
	if (pool_room((void **)&b->al, &b->cap_al, na, sizeof b->al[0]) != 0)
		na = 0;
	for (int i = 0; i < na; i++)
		as_sim_alarm_at(s, i, &b->al[i]);
	b->rec.n_alarms = na;
}

const run_record *
runs_at(const runs_list *rl, int i)
{
	if (rl == NULL || i < rl->first || i >= rl->n)
		return NULL;
	return &blk_at(rl, i)->rec;
}

const as_event *
runs_event(const runs_list *rl, const run_record *r, int i)
{
	(void)rl;
	return &blk_of(r)->ev[i];
}

const as_alarm_info *
runs_alarm(const runs_list *rl, const run_record *r, int i)
{
	(void)rl;
	return &blk_of(r)->al[i];
}

/* The oldest record kept let go: its chunk goes with the last of its
 * records. */
static void
runs_drop_oldest(runs_list *rl)
{
	rl->first++;
	if (++rl->skip == rl->c[0]->n) {
		chunk_unref(rl->c[0]);
		memmove(&rl->c[0], &rl->c[1], (size_t)(rl->nc - 1) *
		        sizeof rl->c[0]);
		rl->nc--;
		rl->skip = 0;
	}
}

/* b as record n of rl (the list's count moves on); 0, or -1 out of memory
 * (b freed). */
static int
runs_append(runs_list *rl, struct run_block *b)
{
	struct run_chunk *c;

	if (rl->nc == 0 || rl->c[rl->nc - 1]->n == RUN_CHUNK) {
		if (rl->nc == RUNS_CHUNKS || (c = calloc(1, sizeof *c)) == NULL) {
			blk_unref(b);
			return -1;
		}
		c->refs = 1;
		rl->c[rl->nc++] = c;
	} else if ((c = chunk_own(rl, rl->nc - 1)) == NULL) {
		blk_unref(b);
		return -1;
	}
	c->b[c->n++] = b;
	rl->n++;
	return 0;
}

/* One more record at the end, the oldest dropped beyond RUNS_KEEP; the
 * new block, or NULL out of memory. */
static struct run_block *
runs_push(runs_list *rl)
{
	run_record blank;
	struct run_block *b;

	memset(&blank, 0, sizeof blank);
	if ((b = blk_make(&blank, NULL, 0, NULL, 0)) == NULL)
		return NULL;
	if (rl->n - rl->first == RUNS_KEEP)
		runs_drop_oldest(rl);
	return runs_append(rl, b) == 0 ? b : NULL;
}

static void
runs_add(cmd_ctx *ctx, const char *outcome)
{
	runs_list *rl = ctx->ses.runs;
	const as_metrics *m = as_sim_metrics(ctx->ses.sim);
	struct run_block *b;
	run_record *r;

	rl->pending = 0;
	if ((b = runs_push(rl)) == NULL)
		return;
	r = &b->rec;
	r->number = rl->n;
	snprintf(r->scenario, sizeof r->scenario, "%s",
	         as_scenario_name(ctx->ses.sc));
	snprintf(r->mode, sizeof r->mode, "%s", rl->mode);
	r->bottle_start_bar = m->bottle_start_bar;
	r->bottle_end_bar = m->bottle_end_bar;
	r->air_used_kg = m->air_used_kg;
	r->t_fuel_on_s = m->t_fuel_on_s;
	snprintf(r->outcome, sizeof r->outcome, "%s", outcome);
	snprintf(r->reason, sizeof r->reason, "%s", m->reason);
	r->m = *m;
	r->score = ctx->ses.ex.state == EX_RUNNING || ctx->ses.ex.state == EX_ENDED ?
	           as_assess_score(&ctx->ses.ex.as) : NAN;
	runs_settings(ctx, r->settings, sizeof r->settings);
	(void)as_scenario_faults_line(ctx->ses.sc, r->faults, sizeof r->faults);
	runs_refresh(rl, ctx->ses.sim);
	rl->last_sim = ctx->ses.sim;
}

void
runs_free(runs_list *rl)
{
	if (rl == NULL)
		return;
	for (int i = 0; i < rl->nc; i++)
		chunk_unref(rl->c[i]);
	free(rl);
}

runs_list *
runs_dup(const runs_list *rl)
{
	runs_list *d;

	if (rl == NULL || (d = malloc(sizeof *d)) == NULL)
		return NULL;
	*d = *rl;
	d->last_sim = NULL;   /* the copy's simulation is another one */
	for (int i = 0; i < d->nc; i++)
		d->c[i]->refs++;
	return d;
}

void
runs_flat_free(runs_flat *f)
{
	free(f->r);
	free(f->ev);
	free(f->al);
	memset(f, 0, sizeof *f);
}

int
runs_flatten(const runs_list *rl, runs_flat *f)
{
	int kept = rl->n - rl->first, ev = 0, al = 0;

	memset(f, 0, sizeof *f);
	f->n = rl->n;
	f->first = rl->first;
	f->pending = rl->pending;
	memcpy(f->mode, rl->mode, sizeof f->mode);
	for (int i = rl->first; i < rl->n; i++) {
		ev += blk_at(rl, i)->rec.n_events;
		al += blk_at(rl, i)->rec.n_alarms;
	}
	if ((kept > 0 && (f->r = malloc((size_t)kept * sizeof *f->r)) == NULL) ||
	    (ev > 0 && (f->ev = malloc((size_t)ev * sizeof *f->ev)) == NULL) ||
	    (al > 0 && (f->al = malloc((size_t)al * sizeof *f->al)) == NULL)) {
		runs_flat_free(f);
		return -1;
	}
	for (int i = 0; i < kept; i++) {
		const struct run_block *b = blk_at(rl, rl->first + i);
		run_record *r = &f->r[f->nrec++];

		*r = b->rec;
		r->ev0 = f->nev;
		r->al0 = f->nal;
		if (r->n_events > 0)
			memcpy(f->ev + f->nev, b->ev,
			       (size_t)r->n_events * sizeof *f->ev);
		if (r->n_alarms > 0)
			memcpy(f->al + f->nal, b->al,
			       (size_t)r->n_alarms * sizeof *f->al);
		f->nev += r->n_events;
		f->nal += r->n_alarms;
	}
	return 0;
}

int
runs_valid(const runs_flat *f, char *err, size_t errlen)
{
	int ev = 0, al = 0;

	if (f->n < 0 || f->first < 0 || f->first > f->n ||
	    f->nrec != f->n - f->first || f->nrec > RUNS_KEEP ||
	    f->nev < 0 || f->nal < 0 || (f->nrec > 0 && f->r == NULL) ||
	    (f->nev > 0 && f->ev == NULL) || (f->nal > 0 && f->al == NULL)) {
		snprintf(err, errlen, "%d starts, %d records from start %d, %d "
		         "events, %d alarms: not what the records hold", f->n,
		         f->nrec, f->first + 1, f->nev, f->nal);
		return -1;
	}
	for (int i = 0; i < f->nrec; i++) {
		const run_record *r = &f->r[i];

		if (r->ev0 != ev || r->n_events < 0 ||
		    r->n_events > RUN_EVENTS_MAX ||
		    r->n_events > f->nev - ev || r->al0 != al ||
		    r->n_alarms < 0 || r->n_alarms > AS_MAX_ALARMS ||
		    r->n_alarms > f->nal - al) {
			snprintf(err, errlen, "start %d: its events or alarms lie "
			         "outside the kept ones", f->first + i + 1);
			return -1;
		}
		ev += r->n_events;
		al += r->n_alarms;
	}
	if (ev != f->nev || al != f->nal) {
		snprintf(err, errlen, "%d events and %d alarms kept, %d and %d "
		         "belong to a start", f->nev, f->nal, ev, al);
		return -1;
	}
	return 0;
}

runs_list *
runs_from_flat(const runs_flat *f, char *err, size_t errlen)
{
	runs_list *rl;

	if (runs_valid(f, err, errlen) != 0)
		return NULL;
	if ((rl = calloc(1, sizeof *rl)) == NULL) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	rl->first = rl->n = f->first;
	rl->pending = f->pending != 0;
	memcpy(rl->mode, f->mode, sizeof rl->mode);
	rl->mode[sizeof rl->mode - 1] = '\0';
	for (int i = 0; i < f->nrec; i++) {
		const run_record *r = &f->r[i];
		/* a file with no events (or alarms) kept has no block for
		 * them: no offset into a NULL one */
		struct run_block *b = blk_make(r, r->n_events ? f->ev + r->ev0 : NULL,
		                               r->n_events, r->n_alarms ?
		                               f->al + r->al0 : NULL, r->n_alarms);

		if (b == NULL || runs_append(rl, b) != 0) {
			runs_free(rl);
			snprintf(err, errlen, "out of memory");
			return NULL;
		}
	}
	return rl;
}

void
runs_begin(cmd_ctx *ctx)
{
	runs_list *rl = runs_get(ctx);

	if (rl == NULL)
		return;
	rl->pending = 1;
	if (as_scenario_format(ctx->ses.sc, "control.mode", rl->mode,
	                       sizeof rl->mode) != 0)
		snprintf(rl->mode, sizeof rl->mode, "?");
}

/* Engine i's `set' lines of the plant file, "; " between: what its
 * start ran with besides its scenario. */
static void
runs_plant_settings(const as_plant_desc *d, int i, char *buf, size_t len)
{
	const as_plant_engine *e = as_plant_desc_engine(d, i);
	size_t o = 0;

	buf[0] = '\0';
	for (int k = 0; k < e->nsets && o < len; k++)
		o += (size_t)snprintf(buf + o, len - o, "%s%s", k ? "; " : "",
		                      e->sets[k]);
}

/* Engine i's faults of the plant's table, "#1 misfire 3, ...". */
static void
runs_plant_faults(const as_plant *p, int i, char *buf, size_t len)
{
	as_plant_fault_info fi;
	char what[96];
	size_t o = 0;

	buf[0] = '\0';
	for (int k = 0; k < as_plant_fault_count(p) && o < len; k++) {
		if (as_plant_fault_at(p, k, &fi) < 0 ||
		    fi.pf.part != AS_PP_ENGINE || fi.pf.index != i)
			continue;
		as_plant_fault_describe(&fi.pf, what, sizeof what);
		o += (size_t)snprintf(buf + o, len - o, "%s#%d %s", o ? ", " : "",
		                      fi.id, what);
	}
}

/* Engine i's start, ended and its air final: a record, named by the
 * engine, its figures, settings, faults, alarms and events its own. */
static void
runs_add_plant(cmd_ctx *ctx, int i, const as_sim *s, int attempt)
{
	runs_list *rl = ctx->ses.runs;
	const as_plant *p = ctx->ses.plant;
	const as_plant_desc *d = as_plant_desc_of(p);
	const as_metrics *m = as_sim_metrics(s);
	struct run_block *b;
	run_record *r;

	if ((b = runs_push(rl)) == NULL)
		return;
	r = &b->rec;
	r->number = rl->n;
	snprintf(r->engine, sizeof r->engine, "%s",
	         as_plant_desc_engine(d, i)->name);
	r->attempt = attempt;
	snprintf(r->scenario, sizeof r->scenario, "%s",
	         as_scenario_name(as_plant_desc_scenario(d, i)));
	if (as_scenario_format(as_plant_desc_scenario(d, i), "control.mode",
	                       r->mode, sizeof r->mode) != 0)
		snprintf(r->mode, sizeof r->mode, "?");
	r->bottle_start_bar = m->bottle_start_bar;
	r->bottle_end_bar = m->bottle_end_bar;
	r->air_used_kg = m->air_used_kg;
	r->t_fuel_on_s = m->t_fuel_on_s;
	snprintf(r->outcome, sizeof r->outcome, "%s", m->success ? "success" :
	         "failure");
	snprintf(r->reason, sizeof r->reason, "%s", m->reason);
	r->m = *m;
	r->score = ctx->ses.ex.state == EX_RUNNING || ctx->ses.ex.state == EX_ENDED ?
	           as_assess_score(&ctx->ses.ex.as) : NAN;
	runs_plant_settings(d, i, r->settings, sizeof r->settings);
	runs_plant_faults(p, i, r->faults, sizeof r->faults);
	runs_refresh(rl, s);
	rl->last_sim = NULL;
}

/* A start of a plant's engine not yet recorded: the plant's time at
 * its button, and its attempt. */
typedef struct runs_cand {
	const as_sim *s;
	int engine, attempt;
	double t0;
} runs_cand;

/* Engine i's start at t0 is not recorded yet: later than its last
 * recorded one (a new plant's clock begins again: NAN then). */
static int
runs_plant_new(const runs_list *rl, int i, double t0)
{
	return isnan(rl->plant_t0[i]) || t0 > rl->plant_t0[i];
}

/* The starts of the plant's engines not yet recorded, ended: those a
 * sequence's retry made afresh in the command (the plant keeps them),
 * then each engine's current one once its release valve has shut; in
 * the order of their buttons, ties by the engine's name. */
static int
runs_plant_cands(const runs_list *rl, const as_plant *p, runs_cand *c,
                 int max)
{
	const as_plant_desc *d = as_plant_desc_of(p);
	int ne = as_plant_desc_engines(d), n = 0;
	runs_cand x;

	for (int k = 0; n < max &&
	     (x.s = as_plant_attempt_at(p, k, &x.engine, &x.attempt,
	                                &x.t0)) != NULL; k++)
		if (x.engine < 16 && runs_plant_new(rl, x.engine, x.t0))
			c[n++] = x;
	for (int i = 0; i < ne && i < 16 && n < max; i++) {
		const as_metrics *m;

		x.s = as_plant_sim(p, i);
		m = as_sim_metrics(x.s);
		x.engine = i;
		x.attempt = as_plant_engine_attempt(p, i);
		x.t0 = as_plant_engine_clock(p, i);
		if (m->started && m->ended && as_sim_air_final(x.s) &&
		    x.t0 != rl->plant_t0[i])
			c[n++] = x;
	}
	for (int j = 1; j < n; j++) {
		runs_cand e = c[j];
		int k = j;

		for (; k > 0 && (c[k - 1].t0 > e.t0 || (c[k - 1].t0 == e.t0 &&
		     strcmp(as_plant_desc_engine(d, c[k - 1].engine)->name,
		            as_plant_desc_engine(d, e.engine)->name) > 0)); k--)
			c[k] = c[k - 1];
		c[k] = e;
	}
	return n;
}

/* A plant: each engine's start once it has ended and its release valve
 * has shut, once (by the plant's time at its button), every attempt of
 * a sequence's retries too. */
static void
runs_check_plant(cmd_ctx *ctx)
{
	runs_list *rl = runs_get(ctx);
	runs_cand c[48];
	int n;

	/* the starts a retry replaces are kept for this record */
	if (as_plant_keep_attempts(ctx->ses.plant) != 0 || rl == NULL)
		return;
	if (!rl->plant_seen) {
		for (int i = 0; i < 16; i++)
			rl->plant_t0[i] = NAN;
		rl->plant_seen = 1;
	}
	n = runs_plant_cands(rl, ctx->ses.plant, c, 48);
	for (int k = 0; k < n; k++) {
		rl->plant_t0[c[k].engine] = c[k].t0;
		runs_add_plant(ctx, c[k].engine, c[k].s, c[k].attempt);
	}
}

void
runs_check(cmd_ctx *ctx)
{
	const as_metrics *m;

	if (ctx->ses.plant != NULL) {
		runs_check_plant(ctx);
		return;
	}

	/* the last start recorded, still the current one: its alarms are
	 * acknowledged and cleared after the outcome */
	if (ctx->ses.runs != NULL && ctx->ses.runs->n > ctx->ses.runs->first &&
	    ctx->ses.sim != NULL && ctx->ses.runs->last_sim == (const void *)ctx->ses.sim)
		runs_refresh(ctx->ses.runs, ctx->ses.sim);
	if (ctx->ses.runs == NULL || !ctx->ses.runs->pending || ctx->ses.sim == NULL)
		return;
	/* once, when the start's air figures are final (the release valve
	 * shut behind the outcome), whichever view ran it: a dashboard frame
	 * that ends between the outcome and the valve's closing must not
	 * record air still flowing */
	m = as_sim_metrics(ctx->ses.sim);
	if (m->ended && as_sim_air_final(ctx->ses.sim))
		runs_add(ctx, m->success ? "success" : "failure");
}

void
runs_abandon(cmd_ctx *ctx)
{
	const as_metrics *m;

	runs_check(ctx);
	if (ctx->ses.runs == NULL || !ctx->ses.runs->pending || ctx->ses.sim == NULL)
		return;
	/* dropped with its valve still closing: its outcome, the figures as
	 * far as they came */
	m = as_sim_metrics(ctx->ses.sim);
	runs_add(ctx, !m->ended ? "unfinished" : m->success ? "success" :
	         "failure");
}
