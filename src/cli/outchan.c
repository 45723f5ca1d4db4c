/*
 * outchan.c - the output channel: command output and error messages.
 */
#include "cli/outchan.h"

#include <errno.h>

void
chan_vprintf(out_chan *ch, const char *fmt, va_list ap)
{
	if (vfprintf(ch->out, fmt, ap) < 0 && ch->out_errno == 0)
		ch->out_errno = errno;
}

/*
 * Errors name the script line they come from, as a compiler does, so that
 * an editor can jump there; lines typed at the prompt have no source (the
 * REPL leaves it NULL), so only `error:' is shown.  Command output is
 * flushed first so that stdout and stderr interleave in order when both go
 * to one place.
 */
void
chan_vmessage(out_chan *ch, const char *fmt, va_list ap)
{
	fflush(ch->out);
	if (ch->source != NULL)
		fprintf(ch->err, "%s:%ld: ", ch->source, ch->line);
	else
		fputs("error: ", ch->err);
	vfprintf(ch->err, fmt, ap);
	fputc('\n', ch->err);
	fflush(ch->err);
}
