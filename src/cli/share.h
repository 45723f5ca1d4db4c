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
 * the prompt waits for a key, and after every command; one service
 * (share_poll.c) for all three.  A trainee's command runs only between
 * the instructor's (at the prompt, at a frame, after a command given at
 * the top): meanwhile it waits in a queue of SHARE_QUEUE, answered in
 * order; a line beyond it, or sent while a journal is replayed, is
 * refused with a reply.  A trainee that is slow or gone is dropped;
 * nothing a trainee does blocks or stops the instructor.
 */
#ifndef AS_CLI_SHARE_H
#define AS_CLI_SHARE_H

#include <stddef.h>

#include "airstart/campaign.h"
#include "cli/ctx.h"
#include "view/view.h"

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

/* Where share_poll is called from: between commands (the prompt's wait,
 * the end of a command), a dashboard frame (the dashboard itself runs in
 * the `watch' command), a frame of `watch --replay' (trainees' lines are
 * refused). */
enum share_at { SHARE_AT_COMMAND, SHARE_AT_FRAME, SHARE_AT_REPLAY };

/* The hooks of every command (cmd.c): one begins (argv its words), one
 * ended; the end polls the socket (SHARE_AT_COMMAND). */
void share_command_begins(cmd_ctx *ctx, int argc, char **argv);
void share_command_ends(cmd_ctx *ctx, int argc, char **argv);

/* Service the socket: new trainees, their commands, a frame when the
 * session changed (at most 20 a second).  The news for the instructor
 * (a trainee joined, left, ran a command) goes into note (the newest,
 * flag SHARE_NOTE) when note is not NULL, else to ctx->io.err, a line each.
 * Returns enum share_poll_flags; 0 when not shared.  Re-entry (a
 * trainee's command that itself polls) does nothing. */
int share_poll(cmd_ctx *ctx, int at, char *note, size_t notelen);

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

/* The one count of a trainee's starts left, which every trainee view
 * shows (the joined panel, and `air' and `watch --trainee' in the
 * trainee's view): the engine's count (as_starts_remaining_plant) from
 * the plant as b holds it (NULL: sc's full plant) on sc without its
 * faults, so no cause the trainee cannot know of moves it (a cold-start
 * fault's friction before the trainee acts).  *keep caches the faultless
 * copy while sc's parameters stay (free it with as_scenario_free); keep
 * NULL: made for this count alone.  0, or -1 with the reason in err. */
int share_trainee_starts(const as_scenario *sc, as_scenario **keep,
                         const as_bottle *b, as_starts_left *out,
                         char *err, size_t errlen);
/* The same into a panel's marks (starts left, the pressure they leave,
 * the least starting pressure; unknown on an error). */
void share_trainee_marks(const as_scenario *sc, as_scenario **keep,
                         const as_bottle *b, view_marks *mk);

/* The trainee's copy of a snapshot of sim (ctx's session): the events
 * share_event_shown refuses taken out, the newest VIEW_EVENTS of the rest
 * kept, and no misfire mask. */
void share_filter_snap(const cmd_ctx *ctx, const as_sim *sim, view_snap *sn);

#endif
