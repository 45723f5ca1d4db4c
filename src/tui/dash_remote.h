/*
 * dash_remote.h - a trainee's terminal joined to a shared session: the
 * dashboard drawn from the frames the instructor's session sends, or
 * without a terminal, its command lines sent and their answers printed.
 */
#ifndef AS_TUI_DASH_REMOTE_H
#define AS_TUI_DASH_REMOTE_H

#include <stddef.h>
#include <stdio.h>

/* Join the session listening at path and show its panel until q, a
 * signal, or the instructor closing it.  Returns the exit status of how
 * it ended (share_join_status, as tui_join_batch): 0 (msg then holds
 * what to say on leaving, "" for q), or 2 with the reason in msg (no
 * such session, refused, another build, a bad frame, no terminal). */
int tui_join(const char *path, char *msg, size_t msglen);

/* Without a terminal: each line of in sent as a command, its answer
 * printed on out, until in ends.  Returns the exit status of how it
 * ended (share_join_status): 0, or 2 when the session could not be
 * joined, refused us, is another build or sent a bad frame (reason on
 * err). */
int tui_join_batch(const char *path, FILE *in, FILE *out, FILE *err);

#endif
