/*
 * fuzz_journal.c - a journal (`record FILE', format version 2 and 1:
 * src/cli/cmd-journal.h) played back as `replay FILE' plays it, one
 * command at a time (journal_replay_step), in the sandbox (ctx.h) with a
 * small budget of simulated time.  The input is the journal; the session
 * it starts from is a sound one, written once as FILE.snap beside it (the
 * snapshot reader has its own target), so that every input reaches the
 * commands and the event check rather than stopping at its first line.
 */
#include "fuzz.h"

#include <stdio.h>
#include <stdlib.h>

#include "cli/journal.h"
#include "cli/snapshot.h"

#define FZ_JOURNAL_SAMPLES 300   /* 3 s of simulated time */
#define FZ_JOURNAL_SIMS 2         /* starts and fresh simulations */
#define FZ_JOURNAL_STEPS 200      /* commands replayed at most */

static char fz_journal[1024];

/* dir/j.txt, with the sandbox's own session at its start in
 * dir/j.txt.snap (the name `record j.txt' gives it, which the seeds'
 * session lines carry). */
static const char *fz_journal_path(void)
{
	const char *dir;
	char snap[1100], err[700];
	session_snap s;
	cmd_ctx ctx;

	if (fz_journal[0] != '\0')
		return fz_journal;
	if ((dir = fz_tmpdir()) == NULL ||
	    fz_ctx_open(&ctx, FZ_JOURNAL_SAMPLES, FZ_JOURNAL_SIMS) != 0)
		return NULL;
	snprintf(snap, sizeof snap, "%s/j.txt.snap", dir);
	if (snap_take(&ctx, &s) != 0) {
		fz_ctx_close(&ctx);
		return NULL;
	}
	if (snap_write(&s, snap, err, sizeof err) != 0) {
		fprintf(stderr, "fuzz_journal: %s\n", err);
		abort();
	}
	snap_free(&s);
	fz_ctx_close(&ctx);
	snprintf(fz_journal, sizeof fz_journal, "%s/j.txt", dir);
	return fz_journal;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fz_journal_path();
	journal_replay *r;
	cmd_ctx ctx;
	long line, nlines, events;

	if (path == NULL || fz_write(fz_tmpdir(), "j.txt", data, size) != 0 ||
	    fz_ctx_open(&ctx, FZ_JOURNAL_SAMPLES, FZ_JOURNAL_SIMS) != 0)
		return 0;
	if ((r = journal_replay_open(&ctx, path)) != NULL) {
		/* what the dashboard's playback asks between the steps */
		for (int k = 0; k < FZ_JOURNAL_STEPS; k++) {
			(void)journal_replay_next_cost(r);
			if (!journal_replay_step(&ctx, r))
				break;
			(void)journal_replay_last(r);
		}
		journal_replay_where(r, &line, &nlines, &events);
		if (line < 0 || line > nlines || events < 0)
			abort();   /* the replay's place lies outside its file */
		(void)journal_replay_result(r);
		journal_replay_close(&ctx, r);
	}
	fz_ctx_close(&ctx);
	return 0;
}
