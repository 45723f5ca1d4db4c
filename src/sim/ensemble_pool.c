/*
 * ensemble_pool.c - an ensemble's members on POSIX threads: workers take
 * the next member number from a shared counter and write its own slot,
 * so the answers are those of a serial run whatever the thread count.
 * Progress is reported from the calling thread, as the sweep does.
 */
#include "sim/ensemble_impl.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define ENS_MAX_THREADS 256

typedef struct ens_pool {
	ens_job_fn job;
	void *ud;
	unsigned char *done;
	const as_interrupt_flag *interrupt;
	pthread_mutex_t lock;
	pthread_cond_t changed;
	int n, next, finished, workers;
} ens_pool;

static void *
ens_worker(void *arg)
{
	ens_pool *p = arg;

	for (;;) {
		int i, rc;

		pthread_mutex_lock(&p->lock);
		i = p->next < p->n && !(p->interrupt != NULL && *p->interrupt) ?
		    p->next++ : -1;
		if (i < 0) {
			p->workers--;
			pthread_cond_signal(&p->changed);
		}
		pthread_mutex_unlock(&p->lock);
		if (i < 0)
			return NULL;
		rc = p->job(p->ud, i);
		pthread_mutex_lock(&p->lock);
		if (rc != AS_CAMPAIGN_INTERRUPTED)
			p->done[i] = 1;
		p->finished++;
		pthread_cond_signal(&p->changed);
		pthread_mutex_unlock(&p->lock);
	}
}

int
ens_pool_run(int n, int threads, ens_job_fn job, void *ud,
             unsigned char *done, const as_interrupt_flag *interrupt,
             as_progress_fn progress, void *pud)
{
	pthread_t tid[ENS_MAX_THREADS];
	ens_pool p;
	long t = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
	int started = 0, shown = -1, lead = 0;

	memset(&p, 0, sizeof p);
	p.job = job;
	p.ud = ud;
	p.done = done;
	p.interrupt = interrupt;
	p.n = n;
	t = t < 1 ? 1 : t > ENS_MAX_THREADS ? ENS_MAX_THREADS : t;
	t = t < n ? t : n;
	pthread_mutex_init(&p.lock, NULL);
	pthread_cond_init(&p.changed, NULL);
	p.workers = (int)t;
	for (int k = 0; k < t; k++)
		if (pthread_create(&tid[started], NULL, ens_worker, &p) == 0)
			started++;
	pthread_mutex_lock(&p.lock);
	p.workers -= (int)t - started;
	pthread_mutex_unlock(&p.lock);
	if (started == 0) {
		p.workers = 1;
		ens_worker(&p);   /* no thread to be had: every member here */
	}
	pthread_mutex_lock(&p.lock);
	for (;;) {
		int fin = p.finished;

		if (fin != shown && progress != NULL) {
			pthread_mutex_unlock(&p.lock);
			progress(pud, fin, n);
			pthread_mutex_lock(&p.lock);
		}
		shown = fin;
		if (p.finished != shown)
			continue;
		if (shown >= n || p.workers == 0)
			break;
		pthread_cond_wait(&p.changed, &p.lock);
	}
	pthread_mutex_unlock(&p.lock);
	for (int k = 0; k < started; k++)
		pthread_join(tid[k], NULL);
	pthread_cond_destroy(&p.changed);
	pthread_mutex_destroy(&p.lock);
	while (lead < n && done[lead])
		lead++;
	return lead;
}
