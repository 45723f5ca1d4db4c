/*
 * fuzz_script.c - a whole script (lines, backslash continuations, a byte-
 * order mark, the line-length limit, errors that go on as with -k) run
 * against the built-in scenario in the sandbox (ctx.h): the commands that
 * touch files, terminals or sockets are refused, and the starts stop once
 * the session has had 15 s of simulated time or made six simulations.
 */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>

#include "cli/script.h"

#define FZ_SCRIPT_SAMPLES 1500   /* 15 s of simulated time: a whole start */
#define FZ_SCRIPT_SIMS 6          /* starts and fresh simulations */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	cmd_ctx ctx;
	lineinput *li;
	char *copy;
	FILE *fp;

	/* fmemopen reads the bytes as they are, NULs and all */
	if (size == 0 || (copy = fz_cstring(data, size)) == NULL)
		return 0;
	if ((fp = fmemopen(copy, size, "r")) == NULL) {
		free(copy);
		return 0;
	}
	if ((li = lineinput_new(fp, NULL)) != NULL &&
	    fz_ctx_open(&ctx, FZ_SCRIPT_SAMPLES, FZ_SCRIPT_SIMS) == 0) {
		script_run(&ctx, li, "fuzz.air");
		fz_ctx_close(&ctx);
	}
	lineinput_free(li);
	fclose(fp);
	free(copy);
	return 0;
}
