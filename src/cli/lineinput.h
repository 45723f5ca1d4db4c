/*
 * lineinput.h - the seam where command lines come in: a plain stream (getc,
 * for scripts and for stdin that is not a terminal) or libedit at a
 * terminal, with history and completion, behind the same calls.
 */
#ifndef AS_CLI_LINEINPUT_H
#define AS_CLI_LINEINPUT_H

#include <stddef.h>
#include <stdio.h>

/* Longest line accepted, newline excluded; longer ones are refused whole. */
#define LINEINPUT_MAX 65536

enum lineinput_result {
	LI_OK = 0,
	LI_EOF = -1,      /* end of input, nothing read */
	LI_TOOLONG = -2,  /* line longer than LINEINPUT_MAX, skipped */
	LI_ERROR = -3     /* read error or out of memory */
};

typedef struct lineinput lineinput;

/* Read from in (not closed by lineinput_free).  When prompt_out is not
 * NULL each read first writes the prompt there.  NULL: out of memory. */
lineinput *lineinput_new(FILE *in, FILE *prompt_out);

struct cmd_ctx;

/* libedit on the terminal in/out: emacs keys, ~/.editrc, Ctrl-R search,
 * Tab completion against ctx (read at each Tab), and the history in
 * histpath (NULL: none) loaded now and saved after every line.  Problems
 * with the history file are warnings on err, once.  A Ctrl-C at the
 * prompt (ctx->interrupt set) abandons the line and prompts again.  NULL:
 * libedit could not start (the caller falls back to lineinput_new). */
lineinput *lineinput_new_editline(FILE *in, FILE *out, FILE *err,
                                  const struct cmd_ctx *ctx,
                                  const char *histpath);
void lineinput_free(lineinput *li);

/* The history the prompt's Up arrow and Ctrl-R recall, for another
 * reader that shares it (the dashboard's `:' line).  Add: enter line
 * (not empty) as the newest entry and save the history file, as a line
 * typed at the prompt is; -1 when li has no history (a plain stream).
 * Get: the n-th newest entry (0: the newest) into buf without its
 * newline, cut to len - 1 bytes; -1 past the oldest or without a history. */
int lineinput_history_add(lineinput *li, const char *line);
int lineinput_history_get(lineinput *li, int n, char *buf, size_t len);

/* While the prompt (libedit) waits for a key, wait(ud, fd) is called
 * first: it returns 0 when fd (the terminal) is readable, doing
 * meanwhile whatever must go on (a shared session's socket), or -1 when
 * a signal cut the wait short.  fn NULL: the plain read.  No-op for a
 * plain stream or li NULL. */
typedef int (*lineinput_wait_fn)(void *ud, int fd);
void lineinput_set_wait(lineinput *li, lineinput_wait_fn fn, void *ud);
/* Draw the prompt (now prompt, when not NULL: the session may have
 * changed) and the line being typed again, after something else wrote on
 * the terminal while the prompt waited.  No-op without libedit. */
void lineinput_redraw(lineinput *li, const char *prompt);

/* One line without its newline (or "\r\n") in *line, length *len (the line
 * may hold NUL bytes: check *len); valid until the next call.  prompt may
 * be NULL.  Returns an enum lineinput_result. */
int lineinput_read(lineinput *li, const char *prompt, char **line,
                   size_t *len);

#endif
