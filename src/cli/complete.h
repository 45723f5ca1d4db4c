/*
 * complete.h - tab completion as a pure function of the line and the
 * cursor, so it can be tested without a terminal; lineinput.c hooks it
 * into libedit.
 */
#ifndef AS_CLI_COMPLETE_H
#define AS_CLI_COMPLETE_H

#include <stddef.h>
#include "cli/ctx.h"

#define COMPLETE_MAX 512   /* candidates kept; more are dropped */

typedef struct complete_list {
	int n;
	char *item[COMPLETE_MAX];   /* whole words, each malloc'ed */
	size_t word_start;          /* offset in line of the word completed */
} complete_list;

/* Candidates for the word that ends at cursor in line (the first cursor
 * bytes are looked at): command names, sub-commands, parameter, mode,
 * metric, event and fault names, units, cylinder numbers, fault ids and
 * file names, as the command and the position call for.  A directory ends
 * in '/'.  Returns the number of candidates (also out->n); free them with
 * complete_free. */
int complete_line(const cmd_ctx *ctx, const char *line, size_t cursor,
                  complete_list *out);
void complete_free(complete_list *cl);

/* Length of the longest prefix all candidates share. */
size_t complete_common(const complete_list *cl);

#endif
