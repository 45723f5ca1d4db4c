/*
 * bench.h - what the parts of `make bench' share (bench.c runs them).
 */
#ifndef AS_TOOLS_BENCH_H
#define AS_TOOLS_BENCH_H

double bench_now(void);          /* s, monotonic */
int bench_cmp_double(const void *a, const void *b);

/* Plants of 1, 2, 4 and 8 generator sets pressing start together, each
 * to its outcome: the wall time, the real-time factor and the cost
 * against single_s, the single start's wall time (bench_plant.c). */
void plant_bench(double single_s);

#endif
