/*
 * dash_trainee.c - the dashboard in the trainee's view (`watch --trainee'
 * here, or a terminal joined to a shared session): a control room's
 * keys only (start, stop, acknowledge, the overlay, the `:' line, q), no
 * fault menu and no instructor's keys (pause, one revolution, speed,
 * reset).  A joined terminal's command lines go to the instructor's
 * session, which checks them itself; here they are checked against the
 * same list before they run.
 */
#include "tui/dash_impl.h"

#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "cli/share.h"
#include "cli/share_client.h"

/* The plant view's keys a control room has: choose an engine, its
 * panel and back, its start button (dash_plant.c; not blackout, which is
 * the instructor's event to give). */
static int
trainee_plant_key(const dash *d, int ch)
{
	if (!dash_plant_on(d))
		return 0;
	return (ch >= '1' && ch <= '9') || ch == KEY_UP || ch == KEY_DOWN ||
	       ch == '\n' || ch == '\r' || ch == KEY_ENTER || ch == 'v' ||
	       ch == 27 || ch == 's';
}

int
dash_trainee_key(dash *d, int ch)
{
	if (trainee_plant_key(d, ch))
		return 0;                /* the plant view's (dash_plant.c) */
	switch (ch) {
	case 'q': case ':': case 'o': case KEY_RESIZE:
		return 0;                /* as the instructor's */
	case 's': case 'a': case 'k':
		d->nout = 0;
		d->msg[0] = '\0';
		dash_command(d, ch == 's' ? "start" : ch == 'a' ? "stop" :
		             "ack all");
		return 1;
	case '?': case 'h':
		d->nout = 0;
		if (dash_plant_on(d)) {
			dash_message(d, 0, "1-9 engine's panel  Up Down choose  v "
			             "plant  s start  : command  q %s",
			             d->remote != NULL ? "leave" : "REPL");
			return 1;
		}
		dash_message(d, 0, "s start  a stop  k ack all  o overlay  "
		             ": command (start, purge, ack...)  q %s",
		             d->remote != NULL ? "leave" : "REPL");
		return 1;
	default:
		d->nout = 0;             /* any key closes an answer or news */
		if (ch > 0x20 && ch < 0x7f)
			dash_message(d, 1, "%c: not a key of the trainee's view (? "
			             "lists them)", ch);
		return 1;
	}
}

int
dash_trainee_command(dash *d, const char *line)
{
	char why[320];

	if (d->remote != NULL) {
		/* the instructor's session decides, and answers */
		if (share_client_send(d->remote, line, why, sizeof why) != 0)
			dash_message(d, 1, "%s", why);
		else
			dash_message(d, 0, "%s: sent to the instructor's session",
			             line);
		return 1;
	}
	if (!share_trainee_allowed(d->ctx, line, why, sizeof why)) {
		dash_message(d, 1, "%s", why);
		return 1;
	}
	return 0;                    /* runs here, in the trainee's view */
}

void
dash_trainee_footer(const dash *d, double t, char *buf, size_t len)
{
	if (dash_plant_on(d)) {
		snprintf(buf, len, " t %.2f s | TRAINEE%s | 1-9 panel v plant s "
		         "start : command ? keys q %s", d->pl.t,
		         d->ctx->frozen ? " PAUSED" : "",
		         d->remote != NULL ? "leave" : "REPL");
		return;
	}
	snprintf(buf, len, " t %.2f s | TRAINEE%s | s start a stop k ack "
	         ": command ? keys q %s", t, d->ctx->frozen ? " PAUSED" : "",
	         d->remote != NULL ? "leave" : "REPL");
}
