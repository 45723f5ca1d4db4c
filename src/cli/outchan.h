/*
 * outchan.h - the output channel of a command context: where a command's
 * output and its errors go, and how errors name their place.
 *
 * A leaf: it writes to its two streams and calls nothing of the command
 * language, the session or the front end, so any layer may hand it on.
 */
#ifndef AS_CLI_OUTCHAN_H
#define AS_CLI_OUTCHAN_H

#include <stdarg.h>
#include <stdio.h>

#if defined(__GNUC__) || defined(__clang__)
#define CTX_PRINTFLIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define CTX_PRINTFLIKE(f, a)
#endif

typedef struct out_chan {
	FILE *out;              /* command output */
	int out_errno;          /* errno of a failed write to out, until
	                           the command's end reports it (cmd.c) */
	FILE *err;              /* error messages */
	const char *source;     /* script name for messages; NULL: typed at
	                           the prompt, errors read `error: msg' */
	long line;              /* line in source, 1-based */
	int interactive;        /* a person at a terminal reads the output */
	int quiet;              /* -q: no banner, no progress lines */
	int event_pane;         /* the dashboard's event pane shows the
	                           start's events: the commands it runs leave
	                           them out of their output */
} out_chan;

/* Output to out; a failed write is remembered in out_errno. */
void chan_vprintf(out_chan *ch, const char *fmt, va_list ap)
	CTX_PRINTFLIKE(2, 0);
/* A message to err: `FILE:LINE: msg' in a script, `error: msg' typed;
 * out is flushed first so both interleave in order on one terminal. */
void chan_vmessage(out_chan *ch, const char *fmt, va_list ap)
	CTX_PRINTFLIKE(2, 0);

#endif
