/*
 * fuzz_cmdline.c - one line of the command language, as typed at the
 * prompt: the tokenizer (quotes, `;', `#'), the name resolution (prefixes,
 * aliases, "did you mean") and the arity check, then each command's own
 * argument parser, on the built-in scenario in the sandbox (ctx.h) with a
 * second of simulated time and two simulations at most.
 */
#include "fuzz.h"

#include "cli/cmd.h"
#include "cli/script.h"

#define FZ_LINE_SAMPLES 100   /* 1 s of simulated time */
#define FZ_LINE_SIMS 2

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	cmd_ctx ctx;

	if (fz_ctx_open(&ctx, FZ_LINE_SAMPLES, FZ_LINE_SIMS) != 0)
		return 0;
	script_run_line(&ctx, (const char *)data, size);
	fz_ctx_close(&ctx);
	return 0;
}
