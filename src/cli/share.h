/*
 * share.h - a shared session: the instructor's session listens on a
 * Unix-domain socket in a directory only the user can open (mode 0700),
 * and up to SHARE_MAX_TRAINEES trainee terminals of the same user join it
 * (`airstart --join PATH').  Each gets the control room's panel as frames
 * (filtered: no event that names a fault, share_event_shown) and may send
 * the commands a control room has (start, stop, purge, ack, ...), which
 * run in the instructor's session; anything else is refused with the
 * reason.
 *
 * The server is polled, never waited on: once per dashboard frame, while
 * the prompt waits for a key, and after every command.  A trainee that
 * is slow or gone is dropped; nothing a trainee does blocks or stops the
 * instructor.
 */
#ifndef AS_CLI_SHARE_H
#define AS_CLI_SHARE_H

#include <stddef.h>

#include "cli/ctx.h"
#include "tui/tui.h"

#define SHARE_MAX_TRAINEES 4

enum share_poll_flags {
	SHARE_ON = 1,      /* a session is shared */
	SHARE_RAN = 2,     /* a trainee's command ran in the session */
	SHARE_NOTE = 4     /* note holds news for the instructor */
};

/* The default socket: $XDG_RUNTIME_DIR/airstart/session-PID.sock, or
 * /tmp/airstart-UID/session-PID.sock without XDG_RUNTIME_DIR. */
void share_default_path(char *buf, size_t len);

/* Listen at path (NULL: the default).  Its directory is made with mode
 * 0700 when missing, and refused when it is another user's, not a
 * directory, or open to the group or others.  0, or -1 with the reason
 * in err (nothing changed). */
int share_open(cmd_ctx *ctx, const char *path, char *err, size_t errlen);
/* Tell every trainee why (why NULL: "session closed by the
 * instructor"), close them and the socket, remove it.  No-op when not
 * shared. */
void share_close(cmd_ctx *ctx, const char *why);
/* The socket's path, or NULL when not shared; the trainees joined. */
const char *share_path(const cmd_ctx *ctx);
int share_trainees(const cmd_ctx *ctx);

/* Service the socket: new trainees, their commands, a frame when the
 * session changed (at most 20 a second).  The news for the instructor
 * (a trainee joined, left, ran a command) goes into note (the newest,
 * flag SHARE_NOTE) when note is not NULL, else to ctx->io.err, a line each.
 * Returns enum share_poll_flags; 0 when not shared.  Re-entry (a
 * trainee's command that itself polls) does nothing. */
int share_poll(cmd_ctx *ctx, char *note, size_t notelen);

/* Whether a trainee may run line: a control room's commands (their
 * entries' CMD_TRAINEE) and those ctx's exercise allows, one to a line.
 * 1, or 0 with the reason ("inject: not allowed from the trainee's view
 * (it has: start, stop, ...)") in why. */
int share_trainee_allowed(const cmd_ctx *ctx, const char *line, char *why,
                          size_t whylen);

/* Whether a trainee may see event ev: not when it names a cause (the
 * engine's as_event_is_cause: a fault acting or removed, whoever gave
 * it).  The one filter of the frames and the answers a trainee gets. */
int share_event_shown(const as_event *ev);

/* The trainee's copy of a snapshot of sim (ctx's session): the events
 * share_event_shown refuses taken out, the newest TUI_EVENTS of the rest
 * kept, and no misfire mask. */
void share_filter_snap(const cmd_ctx *ctx, const as_sim *sim, tui_snap *sn);

#endif
