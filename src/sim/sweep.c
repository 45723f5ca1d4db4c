/*
 * sweep.c - running a sweep's rows in parallel on POSIX threads.  Workers
 * take the next row number from a shared counter; every row's inputs
 * depend only on (seed, row number) and its result goes to its own slot,
 * so the results are the same whatever the thread count or the order the
 * rows finish in.  Progress is reported from the calling thread.  Once the
 * interrupt flag is set no worker takes a new row, and the rows running
 * stop (their simulations carry the flag).  A shard (as_sweep_set_shard)
 * runs only its rows, each with the inputs it has in the whole sweep.
 * The rows are handed to the front end's row function (as_sweep_set_row_fn)
 * from the calling thread too, each once every row before it is done: the
 * workers take rows in order, so the rows waiting for an earlier one are
 * at most about one per thread, and the first row comes out after one
 * start's time rather than the whole sweep's.
 */
#include "sim/sweep_impl.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim/campaign_impl.h"
#include "sim/scenario_impl.h"

typedef struct sweep_pool {
	as_sweep *sw;
	pthread_mutex_t lock;
	pthread_cond_t changed;
	long next;          /* next row to take */
	long done;          /* rows finished */
	int workers;        /* still taking rows */
	long given;         /* rows handed to the row function */
	int stop;           /* the row function asked to stop */
} sweep_pool;

static int
sweep_interrupted(const as_sweep *sw)
{
	return sw->interrupt != NULL && *sw->interrupt;
}

/* Hand the rows done from pool->given on, in order, to the row function,
 * outside the lock (it writes to a terminal or a pipe, which may block);
 * a row is written by its worker before the lock that counts it done, so
 * once seen done under the lock it is whole.  Called with the lock held. */
static void
sweep_give(sweep_pool *pool)
{
	as_sweep *sw = pool->sw;

	while (sw->row_fn != NULL && !pool->stop && pool->given < sw->nrows &&
	       sw->rows[pool->given].done && !sw->rows[pool->given].failed) {
		long j = pool->given++;
		int st;

		pthread_mutex_unlock(&pool->lock);
		st = sw->row_fn(sw->row_ud, j);
		pthread_mutex_lock(&pool->lock);
		if (st != 0)
			pool->stop = 1;
	}
}

/* Build row i's scenario and run its start or campaign; an interrupted
 * row is left not done. */
static void
sweep_run_row(const as_sweep *sw, long i, sweep_row *row)
{
	as_scenario *sc = as_scenario_dup(sw->base);
	uint64_t seed = sweep_row_values(sw, i, row);
	as_start_result res;
	int k, rc = 0;

	if (sc == NULL) {
		row->failed = 1;
		snprintf(row->err, sizeof row->err, "out of memory");
		return;
	}
	for (k = 0; k < sw->nparams && rc == 0; k++)
		rc = sweep_set_param(sc, &sw->par[k], row->value[k],
		                     row->pick[k], row->err, sizeof row->err);
	if (rc == 0)
		rc = sweep_check_row(sc, row->err, sizeof row->err);
	if (rc == 0 && sw->campaign) {
		as_campaign_opts o = sw->co;

		o.seed = seed;
		o.interrupt = sw->interrupt;
		rc = as_campaign_run(sc, &o, &row->c, row->err, sizeof row->err);
	} else if (rc == 0) {
		as_campaign_opts o;

		/* the row's own low-air level (its parameters may move it),
		 * then the one predicate: a refused start counts as one that
		 * did not succeed, its reason the refusal */
		as_campaign_opts_default(&o);
		o.interrupt = sw->interrupt;
		rc = study_prepare_at(sc, sc->p.tank_pressure, row->err,
		                      sizeof row->err);
		if (rc == 0 &&
		    (rc = campaign_start(sc, NULL, &o, &res, NULL, row->err,
		                         sizeof row->err)) == 0)
			row->m = res.m;
	}
	as_scenario_free(sc);
	if (rc == AS_CAMPAIGN_INTERRUPTED)
		return;
	row->failed = rc != 0;
	row->done = 1;
}

static void *
sweep_worker(void *arg)
{
	sweep_pool *pool = arg;
	as_sweep *sw = pool->sw;

	for (;;) {
		long i;

		pthread_mutex_lock(&pool->lock);
		i = pool->next < sw->nrows && !sweep_interrupted(sw) &&
		    !pool->stop ? pool->next++ : -1;
		if (i < 0) {
			pool->workers--;
			pthread_cond_signal(&pool->changed);
		}
		pthread_mutex_unlock(&pool->lock);
		if (i < 0)
			return NULL;
		sweep_run_row(sw, sweep_global(sw, i), &sw->rows[i]);
		pthread_mutex_lock(&pool->lock);
		pool->done++;
		pthread_cond_signal(&pool->changed);
		pthread_mutex_unlock(&pool->lock);
	}
}

static int
sweep_thread_count(const as_sweep *sw)
{
	long n = sw->threads;

	if (n <= 0)
		n = sysconf(_SC_NPROCESSORS_ONLN);
	if (n < 1)
		n = 1;
	if (n > 256)
		n = 256;
	return (int)(n < sw->nrows ? n : sw->nrows);
}

/* Wait for the workers, reporting progress here, in the caller's thread,
 * until every row is done or (interrupted) every worker has stopped. */
static void
sweep_wait(sweep_pool *pool, as_progress_fn progress, void *ud)
{
	long shown = -1, total = pool->sw->nrows;

	pthread_mutex_lock(&pool->lock);
	for (;;) {
		long done = pool->done;

		if (done != shown && progress != NULL) {
			pthread_mutex_unlock(&pool->lock);
			progress(ud, (int)done, (int)total);
			pthread_mutex_lock(&pool->lock);
		}
		shown = done;
		sweep_give(pool);
		if (pool->done != shown)
			continue;
		if (shown >= total || pool->workers == 0)
			break;
		pthread_cond_wait(&pool->changed, &pool->lock);
	}
	pthread_mutex_unlock(&pool->lock);
}

/* Interrupted: keep rows 0 .. P-1, the longest run of done rows from the
 * first, so the results read as a shorter sweep (the rows are numbered
 * and drawn the same); the few finished past a gap are dropped. */
static void
sweep_cut(as_sweep *sw)
{
	long p = 0;

	while (p < sw->nrows && sw->rows[p].done)
		p++;
	for (long i = p; i < sw->nrows; i++)
		as_campaign_free(&sw->rows[i].c);
	sw->nrows = p;
}

void
sweep_rows_free(as_sweep *sw)
{
	for (long i = 0; sw->rows != NULL && i < sw->nrows; i++)
		as_campaign_free(&sw->rows[i].c);
	free(sw->rows);
	sw->rows = NULL;
	sw->nrows = 0;
}

int
as_sweep_run(as_sweep *sw, as_progress_fn progress, void *ud, char *err,
             size_t errlen)
{
	pthread_t tid[256];
	sweep_pool pool;
	long n = as_sweep_count(sw), i;
	int t, started = 0;

	sweep_rows_free(sw);
	/* the rows that keep the base's parameters (a grid of tank.pressure)
	 * share its least starting pressure, found once here */
	if (as_study_prepare(sw->base, err, errlen) != 0)
		return -1;
	if (n < 0) {
		snprintf(err, errlen, "sweep: more than %ld runs", SWEEP_MAX_ROWS);
		return -1;
	}
	/* a shard past the last row has none: its file is still a part */
	n = sweep_shard_rows(n, sw->shard_k, sw->shard_n);
	sw->rows = calloc((size_t)n + 1, sizeof sw->rows[0]);
	if (sw->rows == NULL) {
		snprintf(err, errlen, "sweep: out of memory for %ld runs", n);
		return -1;
	}
	sw->nrows = n;
	memset(&pool, 0, sizeof pool);
	pool.sw = sw;
	pthread_mutex_init(&pool.lock, NULL);
	pthread_cond_init(&pool.changed, NULL);
	sw->threads_used = sweep_thread_count(sw);
	pool.workers = sw->threads_used;
	for (t = 0; t < sw->threads_used; t++) {
		if (pthread_create(&tid[t], NULL, sweep_worker, &pool) != 0)
			break;
		started++;
	}
	pthread_mutex_lock(&pool.lock);
	pool.workers -= sw->threads_used - started;
	pthread_mutex_unlock(&pool.lock);
	if (started == 0) {
		pool.workers = 1;
		sweep_worker(&pool);   /* no thread to be had: run them here */
	}
	sweep_wait(&pool, progress, ud);
	for (t = 0; t < started; t++)
		pthread_join(tid[t], NULL);
	int stopped = pool.stop;

	sw->threads_used = started > 0 ? started : 1;
	pthread_cond_destroy(&pool.changed);
	pthread_mutex_destroy(&pool.lock);
	sweep_cut(sw);
	for (i = 0; i < sw->nrows; i++) {
		if (sw->rows[i].failed) {
			snprintf(err, errlen, "sweep: run %ld: %s",
			         sweep_global(sw, i) + 1, sw->rows[i].err);
			return -1;
		}
	}
	if (stopped) {
		snprintf(err, errlen, "sweep: stopped after %ld of %ld runs: "
		         "their rows could not be written", sw->nrows, n);
		return -1;
	}
	if (sw->nrows < n) {
		snprintf(err, errlen, "interrupted after %ld of %ld runs",
		         sw->nrows, n);
		return AS_CAMPAIGN_INTERRUPTED;
	}
	return 0;
}

void
as_sweep_set_row_fn(as_sweep *sw, as_sweep_row_fn fn, void *ud)
{
	sw->row_fn = fn;
	sw->row_ud = ud;
}

int
as_sweep_threads_used(const as_sweep *sw)
{
	return sw->threads_used;
}

long
as_sweep_rows(const as_sweep *sw)
{
	return sw->nrows;
}
