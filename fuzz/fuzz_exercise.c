/*
 * fuzz_exercise.c - an exercise file (as scenarios/exercises/ ships
 * them) loaded as `exercise FILE' loads it: its header, each line a command (the
 * directives title, objective, fault, limit, time-limit, ... and the
 * settings) up to its `exercise begin', in the sandbox (ctx.h) with a
 * tiny budget of simulated time; the script body after the begin is not
 * run.  The exercise is then shown as `exercise' and `score' show it, and
 * what the header left must lie within the exercise's bounds
 * (exercise_valid: the check a snapshot read back gets).
 */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>

#include "cli/cmd.h"

#define FZ_EXERCISE_SAMPLES 200   /* 2 s of simulated time */
#define FZ_EXERCISE_SIMS 2

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char path[1100], why[256];
	const char *dir = fz_tmpdir();
	char *load[2], *show[1], *score[1];
	cmd_ctx ctx;

	if (dir == NULL || fz_write(dir, "ex.air", data, size) != 0)
		return 0;
	snprintf(path, sizeof path, "%s/ex.air", dir);
	if (fz_ctx_open(&ctx, FZ_EXERCISE_SAMPLES, FZ_EXERCISE_SIMS) != 0)
		return 0;
	load[0] = "exercise";
	load[1] = path;
	show[0] = "exercise";
	score[0] = "score";
	/* the one file command of the input's session is this one, past the
	 * sandbox: every line of the header runs through it */
	(void)cmd_exercise_entry.exec(&ctx, 2, load);
	if (exercise_valid(&ctx.ses.ex, why, sizeof why) != 0) {
		fprintf(stderr, "fuzz_exercise: the header left %s\n", why);
		abort();
	}
	(void)cmd_execute(&ctx, 1, show);
	(void)cmd_execute(&ctx, 1, score);
	fz_ctx_close(&ctx);
	return 0;
}
