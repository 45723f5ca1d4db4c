/*
 * term.h - the one owner of the terminal: curses set-up and tear-down,
 * colour or monochrome attributes by role, the glyph set (Unicode blocks
 * and braille in a UTF-8 locale, ASCII otherwise), and restoring the
 * terminal on every way out (return, exit, SIGINT/SIGTERM, a crash).
 */
#ifndef AS_TUI_TERM_H
#define AS_TUI_TERM_H

#include <stddef.h>

enum term_role {
	TR_NORMAL = 0, TR_FILL, TR_WARN, TR_ALARM, TR_TITLE, TR_DIM,
	TR_MARK, TR_SERIES0, TR_SERIES1, TR_SERIES2, TR_SERIES3, TR_ROLES
};

typedef struct term_caps {
	int utf8;        /* block and braille characters allowed */
	int colour;      /* colour pairs in use (not NO_COLOR, has_colors) */
} term_caps;

/* Open curses on stdin/stdout.  0, or -1 with a message in err (stdout or
 * stdin is not a terminal, unknown TERM); nothing to restore then. */
int term_open(term_caps *caps, char *err, size_t errlen);
/* Restore the terminal; safe to call twice or when never opened. */
void term_close(void);
/* The pending signal that asked the dashboard to leave: 0 none, else
 * SIGINT or SIGTERM.  term_close re-raises SIGTERM after restoring. */
int term_signal(void);
/* Curses attributes of a role (an int so callers need not see curses). */
int term_attr(const term_caps *caps, int role);
/* Block in getch for at most ms milliseconds (-1: forever). */
void term_timeout(int ms);

#endif
