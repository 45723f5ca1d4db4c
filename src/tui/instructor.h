/*
 * instructor.h - the instructor's panel: an exercise's prepared faults
 * and every other fault given in the session, with their state and
 * trigger, and the exercise's running score, as lines
 * of text for the dashboard's event pane.  Pure (no curses); the trainee's
 * view gets none of it.
 */
#ifndef AS_TUI_INSTRUCTOR_H
#define AS_TUI_INSTRUCTOR_H

#include <stddef.h>

#include "cli/ctx.h"

#define TUI_INSTR_LINE 256
#define TUI_INSTR_OTHERS 16     /* the session's faults listed besides the
                                   exercise's */

/* Nonzero when ctx has a panel to show: the instructor's view, and an
 * exercise loaded or a fault given in the session. */
int tui_instructor_shown(const cmd_ctx *ctx);
/* The panel's lines into lines[0..max-1], the title first, a fault a
 * line after it: the exercise's under their names ("MIS  armed
 * misfire 1,4,7 on ignition"), then the others the session has (given
 * by `inject' or the f menu) under their numbers ("#2  fired  leak
 * 0.05"); when the faults do not fit, the last line counts the rest.
 * Returns the number written (0 when not shown). */
int tui_instructor_lines(const cmd_ctx *ctx, char (*lines)[TUI_INSTR_LINE],
                         int max);
/* The state of exercise fault i in words: "disarmed", "armed" (in the
 * lesson, its trigger not yet met in this start), "due 4.35 s" (met, it
 * applies then), "fired" (it acts, or has acted). */
void tui_instructor_state(const cmd_ctx *ctx, int i, char *buf, size_t len);
/* Whether the fault in inject's words (after the command word) is one
 * the session has already, as the lesson's prepared fault or in this
 * start alone (the engine's own words of both compared): its id, else 0
 * (also when the words do not parse: inject says why).  The f menu
 * refuses it: the same key twice would give the same fault twice (a
 * second leak of the same rate), which no instructor means. */
int tui_fault_given(const cmd_ctx *ctx, const char *words);

#endif
