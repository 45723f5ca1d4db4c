/*
 * sweep.c - running a sweep's rows in parallel on POSIX threads.  Workers
 * take the next row number from a shared counter; every row's inputs
 * depend only on (seed, row number) and its result goes to its own slot,
 * so the results are the same whatever the thread count or the order the
 * rows finish in.  Progress is reported from the calling thread.
 */
#include "sim/sweep_impl.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sim/campaign_impl.h"

typedef struct sweep_pool {
	as_sweep *sw;
	pthread_mutex_t lock;
	pthread_cond_t changed;
	long next;          /* next row to take */
	long done;          /* rows finished */
} sweep_pool;

/* Build row i's scenario and run its start or campaign. */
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
	for (k = 0; k < sw->nparams && rc == 0; k++) {
		const sweep_param *p = &sw->par[k];

		if (p->numeric)
			rc = campaign_set_number(sc, p->info->name, row->value[k],
			                         row->err, sizeof row->err);
		else
			rc = as_scenario_set(sc, p->info->name,
			                     p->word[row->pick[k]], row->err,
			                     sizeof row->err);
	}
	if (rc == 0 && sw->campaign) {
		as_campaign_opts o = sw->co;

		o.seed = seed;
		rc = as_campaign_run(sc, &o, &row->c, row->err, sizeof row->err);
	} else if (rc == 0) {
		rc = as_start_once(sc, &res, row->err, sizeof row->err);
		row->m = res.m;
	}
	row->failed = rc != 0;
	as_scenario_free(sc);
}

static void *
sweep_worker(void *arg)
{
	sweep_pool *pool = arg;
	as_sweep *sw = pool->sw;

	for (;;) {
		long i;

		pthread_mutex_lock(&pool->lock);
		i = pool->next < sw->nrows ? pool->next++ : -1;
		pthread_mutex_unlock(&pool->lock);
		if (i < 0)
			return NULL;
		sweep_run_row(sw, i, &sw->rows[i]);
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

/* Wait for the workers, reporting progress here, in the caller's thread. */
static void
sweep_wait(sweep_pool *pool, as_progress_fn progress, void *ud)
{
	long shown = -1, total = pool->sw->nrows;

	pthread_mutex_lock(&pool->lock);
	while (shown < total) {
		long done = pool->done;

		if (done != shown && progress != NULL) {
			pthread_mutex_unlock(&pool->lock);
			progress(ud, (int)done, (int)total);
			pthread_mutex_lock(&pool->lock);
		}
		shown = done;
		if (shown < total && pool->done == shown)
			pthread_cond_wait(&pool->changed, &pool->lock);
	}
	pthread_mutex_unlock(&pool->lock);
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
	if (n < 0) {
		snprintf(err, errlen, "sweep: more than %ld runs", SWEEP_MAX_ROWS);
		return -1;
	}
	sw->rows = calloc((size_t)n, sizeof sw->rows[0]);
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
	for (t = 0; t < sw->threads_used; t++) {
		if (pthread_create(&tid[t], NULL, sweep_worker, &pool) != 0)
			break;
		started++;
	}
	if (started == 0)
		sweep_worker(&pool);   /* no thread to be had: run them here */
	sweep_wait(&pool, progress, ud);
	for (t = 0; t < started; t++)
		pthread_join(tid[t], NULL);
	sw->threads_used = started > 0 ? started : 1;
	pthread_cond_destroy(&pool.changed);
	pthread_mutex_destroy(&pool.lock);
	for (i = 0; i < n; i++) {
		if (sw->rows[i].failed) {
			snprintf(err, errlen, "sweep: run %ld: %s", i + 1,
			         sw->rows[i].err);
			return -1;
		}
	}
	return 0;
}

int
as_sweep_threads_used(const as_sweep *sw)
{
	return sw->threads_used;
}
