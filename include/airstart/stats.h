/*
 * stats.h - the uncertainty of what a study counts or ranks: a success
 * rate's Wilson score interval and a quantile's interval from order
 * statistics (distribution-free: no assumption about the metric).
 *
 * Studies print a rate or a quantile with one of these beside it, in the
 * text, the CSV and the HTML report, so a reader knows how many runs the
 * figure rests on.
 */
#ifndef AIRSTART_STATS_H
#define AIRSTART_STATS_H

/* z of a two-sided 95 % normal interval */
#define AS_Z95 1.959963984540054

/* Wilson's score interval of a proportion: k successes in n trials, at
 * the normal quantile z (AS_Z95).  *lo and *hi in [0, 1]; both NaN when
 * n < 1 or k is outside 0..n. */
void as_wilson(long k, long n, double z, double *lo, double *hi);

/* The ranks (1-based) of the order statistics X(lo) <= X(hi) that hold
 * the p-quantile (0 < p < 1) of n runs with probability at least conf
 * (e.g. 0.95), each tail's miss at most (1 - conf) / 2.  Returns the
 * coverage reached, or -1 with both ranks 0 when n runs are too few for
 * that confidence (n = 5 cannot bound a median at 95 %). */
double as_quantile_ranks(long n, double p, double conf, long *lo, long *hi);

/* The interval of the p-quantile of sorted[0..n) at conf: the values at
 * as_quantile_ranks's ranks.  0, or -1 with both NaN when n is too few. */
int as_quantile_interval(const double *sorted, long n, double p, double conf,
                         double *lo, double *hi);

#endif
