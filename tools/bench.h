/*
 * bench.h - what the parts of `make bench' share (bench.c runs them).
 */
#ifndef AS_TOOLS_BENCH_H
#define AS_TOOLS_BENCH_H

double bench_now(void);          /* s, monotonic */
int bench_cmp_double(const void *a, const void *b);

/* Plants of 1, 2, 4 and 8 generator sets pressing start together, each
 * to its outcome, after a reset and made afresh: the CPU time, the
 * real-time factor, and the one-engine plant against the single start
 * of the same start (bench_plant.c). */
void plant_bench(void);

#endif
