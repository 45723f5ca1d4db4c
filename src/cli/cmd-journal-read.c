/*
 * cmd-journal-read.c - a journal read back for `replay': its lines, the
 * fields of a line, a cmd line's command and who gave it, and what the
 * replay says of where it stands.
 */
#include "cli/cmd-journal.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
rp_free(journal_replay *r)
{
	for (long i = 0; i < r->nlines; i++)
		free(r->lines[i]);
	free(r->lines);
	free(r);
}

/* Every line of the file; -1 (errno set) when it cannot be read. */
int
rp_load(journal_replay *r, FILE *fp)
{
	char *buf = NULL;
	size_t cap = 0, room = 0;
	ssize_t n;

	while ((n = getline(&buf, &cap, fp)) >= 0) {
		if (n > 0 && buf[n - 1] == '\n')
			buf[--n] = '\0';
		if ((size_t)r->nlines == room) {
			char **more;

			room = room ? 2 * room : 256;
			if ((more = realloc(r->lines, room * sizeof *more)) == NULL)
				break;
			r->lines = more;
		}
		if ((r->lines[r->nlines] = strdup(buf)) == NULL)
			break;
		r->nlines++;
	}
	free(buf);
	if (ferror(fp) || !feof(fp)) {
		if (errno == 0)
			errno = ENOMEM;
		return -1;
	}
	return 0;
}

/* The next line into r->buf; 0 at the end. */
int
rp_next(journal_replay *r)
{
	if (r->pos >= r->nlines) {
		r->buf = NULL;
		return 0;
	}
	r->buf = r->lines[r->pos++];
	r->line = r->pos;
	return 1;
}

/* Field k (0-based, tab-separated) of line, or NULL (none, or longer
 * than len - 1: a cut field is no field of a journal); the last field
 * takes the rest of the line. */
const char *
rp_field(const char *line, int k, char *out, size_t len, int last)
{
	const char *p = line, *e;

	for (int i = 0; i < k; i++) {
		if ((p = strchr(p, '\t')) == NULL)
			return NULL;
		p++;
	}
	e = last ? p + strlen(p) : strchr(p, '\t');
	if (e == NULL)
		e = p + strlen(p);
	/* a field longer than its place is no field of a journal: read cut
	 * short it would name another file or run another command */
	if ((size_t)(e - p) >= len)
		return NULL;
	snprintf(out, len, "%.*s", (int)(e - p), p);
	return out;
}

/* The first difference: kept as the replay's result and reported. */
int
rp_fail(cmd_ctx *ctx, journal_replay *r, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
int
rp_fail(cmd_ctx *ctx, journal_replay *r, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(r->result, sizeof r->result, fmt, ap);
	va_end(ap);
	r->mismatch = 1;
	r->done = 1;
	return ctx_error(ctx, "%s", r->result);
}

/* A journal line for a message: its tabs as spaces, at most len - 1
 * bytes. */
const char *
rp_shown(const char *line, char *out, size_t len)
{
	size_t i;

	for (i = 0; line[i] != '\0' && i + 1 < len; i++)
		out[i] = line[i] == '\t' ? ' ' : line[i];
	out[i] = '\0';
	return out;
}

/*
 * The first word of a command line as script_run_line reads it (blanks
 * are spaces and tabs; a quoted run with \" and \\ its only escapes)
 * into word; 0, or -1 when the line holds more than one command (a `;'
 * or `#' outside quotes), which a journal never writes: such a line could
 * hide a `record' after a `;'.
 */
int
rp_first_word(const char *line, char *word, size_t len)
{
	size_t o = 0;
	int quoted = 0, words = 0, inword = 0;

	for (const char *p = line; *p != '\0'; p++) {
		if (!quoted && (*p == ';' || *p == '#'))
			return -1;
		if (!quoted && (*p == ' ' || *p == '\t')) {
			words += inword;
			inword = 0;
			continue;
		}
		inword = 1;
		if (*p == '"') {
			quoted = !quoted;
			continue;
		}
		if (quoted && *p == '\\' && (p[1] == '"' || p[1] == '\\'))
			p++;
		if (words == 0 && o + 1 < len)
			word[o++] = *p;
	}
	word[o] = '\0';
	return 0;
}

/* A cmd line's command into cmdline and who gave it into *by (0 the
 * instructor, N trainee N); -1 (reported) when it is no cmd line. */
int
rp_command(cmd_ctx *ctx, journal_replay *r, char *cmdline, size_t len,
           int *by)
{
	char who[32], seen[64];
	int k = r->version >= 2 ? 5 : 4;
	char *end;
	long n;

	*by = 0;
	if (strncmp(r->buf, "cmd\t", 4) != 0 ||
	    !rp_field(r->buf, k, cmdline, len, 1) ||
	    (k == 5 && !rp_field(r->buf, 4, who, sizeof who, 0))) {
		rp_fail(ctx, r, "replay: %s:%ld: not a journal line: '%s'",
		        r->path, r->line, rp_shown(r->buf, seen, sizeof seen));
		return -1;
	}
	if (k == 4 || strcmp(who, "instructor") == 0)
		return 0;
	n = strncmp(who, "trainee ", 8) == 0 ? strtol(who + 8, &end, 10) : 0;
	if (n <= 0 || n > 1000000 || *end != '\0') {
		rp_fail(ctx, r, "replay: %s:%ld: '%s' gave the command: expected "
		        "'instructor' or 'trainee N'", r->path, r->line,
		        rp_shown(who, seen, sizeof seen));
		return -1;
	}
	*by = (int)n;
	return 0;
}

/* The simulated time of the cmd line at or after line index i, and that
 * index; -1 when there is none. */
static long
rp_cmd_at(const journal_replay *r, long i, double *t)
{
	char f[64];

	for (; i < r->nlines; i++)
		if (strncmp(r->lines[i], "cmd\t", 4) == 0) {
			*t = rp_field(r->lines[i], 3, f, sizeof f, 0) != NULL ?
			     strtod(f, NULL) : 0.0;
			return i;
		}
	return -1;
}

double
journal_replay_next_cost(const journal_replay *r)
{
	double t0, t1;
	long i;

	if (r->done || (i = rp_cmd_at(r, r->pos, &t0)) < 0)
		return 0.0;
	/* the time to the command after it: what this one ran, as recorded
	 * (none for a new start or a restore, whose clock went back) */
	if (rp_cmd_at(r, i + 1, &t1) < 0 || !(t1 > t0))
		return 0.0;
	return t1 - t0;
}

int
journal_replay_done(const journal_replay *r)
{
	return r->done;
}

int
journal_replay_failed(const journal_replay *r)
{
	return r->mismatch;
}

const char *
journal_replay_result(const journal_replay *r)
{
	return r->result;
}

const char *
journal_replay_last(const journal_replay *r)
{
	return r->last;
}

void
journal_replay_where(const journal_replay *r, long *line, long *nlines,
                     long *events)
{
	*line = r->line;
	*nlines = r->nlines;
	*events = r->events;
}

