/*
 * cmd-journal-write.c - a journal's lines: each built whole and written
 * in one write, cut back to the last whole command when a write fails;
 * and what the recording and the replay share (an event's escaped text,
 * the events logged since the last look, the commands a replay skips).
 */
#include "cli/cmd-journal.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A write failed: the file is cut back to the end of its last whole
 * command (a full disk took part of this line, and a command without
 * all its events would read as a difference), and nothing more is
 * written. */
static void
jr_lost(journal *j, int e)
{
	j->write_failed = 1;
	j->write_errno = e;
	j->plen = 0;
	/* fails (EINVAL) only on a FIFO or a device: nothing to cut back */
	int cut = ftruncate(fileno(j->fp), (off_t)j->commit_end);
	(void)cut;
}

/* The pending line to the file in one write (the stream is unbuffered),
 * flushed; its end is the new place to cut back to. */
static void
jr_flush_line(journal *j)
{
	if (fwrite(j->pend, 1, j->plen, j->fp) != j->plen ||
	    fflush(j->fp) != 0) {
		jr_lost(j, errno ? errno : EIO);
		return;
	}
	j->good_end += (long long)j->plen;
	j->plen = 0;
}

/* A piece of a line; the line goes to the file whole at its newline.  A
 * failure is kept for `record' to report. */
void
jr_line(journal *j, const char *fmt, ...)
{
	va_list ap;
	int n;

	if (j->write_failed)
		return;
	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0 || j->plen + (size_t)n + 1 > j->pcap) {
		size_t cap = j->pcap ? j->pcap : 256;
		char *nb;

		while (n >= 0 && j->plen + (size_t)n + 1 > cap)
			cap *= 2;
		if (n < 0 || (nb = realloc(j->pend, cap)) == NULL) {
			jr_lost(j, n < 0 ? EINVAL : ENOMEM);
			return;
		}
		j->pend = nb;
		j->pcap = cap;
	}
	va_start(ap, fmt);
	vsnprintf(j->pend + j->plen, j->pcap - j->plen, fmt, ap);
	va_end(ap);
	j->plen += (size_t)n;
	if (j->plen > 0 && j->pend[j->plen - 1] == '\n')
		jr_flush_line(j);
}

/* An argument as the tokenizer reads it back: quoted when it holds a
 * blank, ';', '#' or '"', with \" and \\ escaped. */
void
jr_word(journal *j, const char *w)
{
	if (w[0] != '\0' && strpbrk(w, " \t;#\"\\") == NULL) {
		jr_line(j, "%s", w);
		return;
	}
	jr_line(j, "\"");
	for (; *w; w++)
		jr_line(j, "%s%c", (*w == '"' || *w == '\\') ? "\\" : "", *w);
	jr_line(j, "\"");
}

/* The events the current simulation logged since the last call, each
 * to fn: a fresh simulation from its first event (a restored one is
 * marked by journal_restored). */
static void jr_plant_events(cmd_ctx *ctx, journal *j, jr_event_fn fn,
                            void *ud);

void
jr_each_event(cmd_ctx *ctx, journal *j, jr_event_fn fn, void *ud)
{
	int n;

	jr_plant_events(ctx, j, fn, ud);
	if (ctx->ses.sim == NULL)
		return;
	if (ctx->ses.sim != j->sim) {
		j->sim = ctx->ses.sim;
		j->events_written = 0;
	}
	n = as_sim_event_count(ctx->ses.sim);
	for (; j->events_written < n; j->events_written++)
		fn(ctx, ud, as_sim_event_at(ctx->ses.sim, j->events_written));
}

/* An event's kind as the journal writes it: the PMS's own decisions
 * (journal_plant_event with kind -1) are "pms". */
const char *
jr_kind_name(const as_event *e)
{
	return (int)e->kind < 0 ? "pms" : as_event_name(e->kind);
}

/* The plant's events delivered since the last look, then forgotten. */
static void
jr_plant_events(cmd_ctx *ctx, journal *j, jr_event_fn fn, void *ud)
{
	for (int k = 0; k < j->npq; k++)
		fn(ctx, ud, &j->pq[k]);
	j->npq = 0;
}

void
journal_plant_event(cmd_ctx *ctx, const char *who, double t, int kind,
                    const char *text)
{
	journal *j = ctx->journal;
	as_event *e;

	if (j == NULL)
		return;
	if (j->npq == j->capq) {
		int cap = j->capq ? 2 * j->capq : 64;
		as_event *q = realloc(j->pq, (size_t)cap * sizeof *q);
		if (q == NULL)
			return;   /* the replay will say the event is missing */
		j->pq = q;
		j->capq = cap;
	}
	e = &j->pq[j->npq++];
	e->t = t;
	e->kind = (as_event_kind)kind;
	snprintf(e->text, sizeof e->text, "%s: %s", who, text);
}

/* An event's text as one field: tab, newline, CR and backslash
 * escaped (\t \n \r \\); out holds at least 2 * strlen + 1. */
void
jr_escape(const char *in, char *out, size_t len)
{
	size_t o = 0;

	for (; *in != '\0' && o + 3 < len; in++) {
		char c = *in == '\t' ? 't' : *in == '\n' ? 'n' :
		         *in == '\r' ? 'r' : *in == '\\' ? '\\' : 0;

		if (c != 0) {
			out[o++] = '\\';
			out[o++] = c;
		} else {
			out[o++] = *in;
		}
	}
	out[o] = '\0';
}

/* Commands a replay does not run again: the journal's own, the
 * interactive dashboard (whose clock and keys are journaled as commands
 * of their own), leaving, and the trainees' socket (whose commands are
 * journaled as theirs). */
int
jr_skipped_entry(const cmd_entry *ce)
{
	return ce == &cmd_record_entry || ce == &cmd_replay_entry ||
	       ce == &cmd_watch_entry || ce == &cmd_quit_entry ||
	       ce == &cmd_share_entry || ce == &cmd_join_entry;
}
