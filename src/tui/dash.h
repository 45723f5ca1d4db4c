/*
 * dash.h - the ncurses dashboard: the live panel of one start (the
 * context's current simulation) or of a compare of controller modes side
 * by side on one clock.
 */
#ifndef AS_TUI_DASH_H
#define AS_TUI_DASH_H

#include <stddef.h>

#include "cli/ctx.h"
#include "tui/tui.h"

/* Run the dashboard on ctx's simulation (nmodes 0) or on a compare of
 * nmodes (2..4) controller modes, each a fresh start of ctx's scenario
 * (with its prepared faults, or without them when no_faults).
 * Returns when the user presses q (or `:quit' sets ctx->quit, or SIGINT /
 * SIGTERM); ctx->ses.sim is left exactly where the simulation was.  Returns
 * 0, or -1 with a message in err when the terminal cannot be used (the
 * terminal is then as it was). */
int tui_dashboard(cmd_ctx *ctx, char *const *modes, int nmodes,
                  int no_faults, char *err, size_t errlen);

/* watch --replay: the journal FILE played back on the dashboard at speed
 * times real time (one of 0.1 0.2 0.5 1 2 5 10, or 0: as fast as it
 * goes), by the commands `replay FILE' runs, checked as it checks them.
 * Returns 0 with the outcome in err (as `replay' words it, or where it
 * was left), 2 with the first difference there; 1 when the journal could
 * not be opened (reported on ctx->io.err as `replay' reports it); -1 with a
 * message in err when the terminal cannot be used. */
int tui_replay(cmd_ctx *ctx, const char *file, double speed, char *err,
               size_t errlen);
/* One frame's snapshot of s (started: a start exists, not the preview):
 * its sample, metrics, alarms and TUI_EVENTS newest events.  The
 * dashboard's, and a shared session's frames (src/cli/share_frame.c). */
void tui_snap_of(const as_sim *s, int started, tui_snap *sn);

/* With AIRSTART_DASH_STATS=FILE in the environment, tui_dashboard writes
 * "frames N wall S busy S" to FILE when it returns, for `make bench'. */
#endif
