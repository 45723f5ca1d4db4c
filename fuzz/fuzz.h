/*
 * fuzz.h - what the fuzz targets share.  Each fuzz_NAME.c defines the
 * libFuzzer entry point; clang links it with libFuzzer's main (make fuzz),
 * gcc with replay_main.c, which feeds it the kept findings (make test).
 */
#ifndef AS_FUZZ_H
#define AS_FUZZ_H

#include <stddef.h>
#include <stdint.h>

#include "cli/ctx.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* data as a NUL-terminated string (malloc'd; an inner NUL ends it early,
 * as it would end a C string read from a file).  NULL: out of memory. */
char *fz_cstring(const uint8_t *data, size_t size);

/* A private folder under $TMPDIR for this process, made on the first call
 * and removed with its files at exit; NULL if it cannot be made. */
const char *fz_tmpdir(void);

/* Write len bytes to dir/name (0), or -1. */
int fz_write(const char *dir, const char *name, const void *p, size_t len);

/* A command context on a copy of the built-in scenario (its time limit
 * 10 s), in the sandbox (ctx.h) with `samples' samples of simulated time
 * and `sims' fresh simulations, its output and errors thrown away (on
 * stdout with FUZZ_SHOW set).  0, or -1 (then nothing to free). */
int fz_ctx_open(cmd_ctx *ctx, long samples, int sims);
void fz_ctx_close(cmd_ctx *ctx);

#endif
