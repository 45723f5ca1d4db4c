/*
 * ensemble_impl.h - what the ensemble files share: the member pool that
 * runs jobs 0 .. n-1 on threads (ensemble_pool.c), and the factors table
 * every result keeps.
 */
#ifndef AS_SIM_ENSEMBLE_IMPL_H
#define AS_SIM_ENSEMBLE_IMPL_H

#include "airstart/ensemble.h"

/* Job i of a pool: 0 done, -1 failed (its own message kept by the job),
 * AS_CAMPAIGN_INTERRUPTED stopped by the flag (not done). */
typedef int (*ens_job_fn)(void *ud, int i);

/* Run jobs 0 .. n-1 on up to threads workers (<= 0: one per core), each
 * job into its own slot, so the results are those of a serial run;
 * progress (may be NULL) is called from this thread with the jobs done.
 * Once the flag is set no new job begins.  done[i] (n entries, zeroed by
 * the caller) is set for each job that returned 0 or -1.  Returns the
 * count of leading jobs done (0 .. n-1 all done up to it), so a cut run
 * reads as a smaller ensemble. */
int ens_pool_run(int n, int threads, ens_job_fn job, void *ud,
                 unsigned char *done, const as_interrupt_flag *interrupt,
                 as_progress_fn progress, void *pud);

/* The factors of members 0 .. n-1 in one array (n * nbounds); NULL when
 * out of memory. */
double *ens_factors(const as_ens_opts *o, int n);

#endif
