/*
 * complete.h - tab completion as a pure function of the line and the
 * cursor, so it can be tested without a terminal; lineinput.c hooks it
 * into libedit.
 *
 * What a command's arguments complete to is part of its table entry
 * (cmd_entry.complete, cmd.h): a callback from complete-args.c, or, with
 * none, the words its usage template names for its first argument.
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

/* One completion under way: the word at the cursor and the list its
 * candidates go to (complete_impl.h has the body). */
typedef struct cpl cpl;

/* Offer candidates for the word at the cursor of a command's arguments:
 * w[0] is the command as typed, w[1..nw-1] the words before the one being
 * completed (nw >= 1). */
typedef void (*complete_fn)(cpl *c, const cmd_ctx *ctx, int nw, char **w);

/* The callbacks of the commands whose arguments need more than their
 * usage template says (complete-args.c). */
void cpl_args_set(cpl *, const cmd_ctx *, int, char **);
void cpl_args_show(cpl *, const cmd_ctx *, int, char **);
void cpl_args_params(cpl *, const cmd_ctx *, int, char **);
void cpl_args_help(cpl *, const cmd_ctx *, int, char **);
void cpl_args_run(cpl *, const cmd_ctx *, int, char **);
void cpl_args_step(cpl *, const cmd_ctx *, int, char **);
void cpl_args_expect(cpl *, const cmd_ctx *, int, char **);
void cpl_args_answers(cpl *, const cmd_ctx *, int, char **);
void cpl_args_plot(cpl *, const cmd_ctx *, int, char **);
void cpl_args_sensitivity(cpl *, const cmd_ctx *, int, char **);
void cpl_args_options(cpl *, const cmd_ctx *, int, char **);
void cpl_args_compare(cpl *, const cmd_ctx *, int, char **);
void cpl_args_size(cpl *, const cmd_ctx *, int, char **);
void cpl_args_sweep(cpl *, const cmd_ctx *, int, char **);
void cpl_args_mode(cpl *, const cmd_ctx *, int, char **);
void cpl_args_fuel_logic(cpl *, const cmd_ctx *, int, char **);
void cpl_args_report(cpl *, const cmd_ctx *, int, char **);
void cpl_args_inject(cpl *, const cmd_ctx *, int, char **);
void cpl_args_clear(cpl *, const cmd_ctx *, int, char **);
void cpl_args_ack(cpl *, const cmd_ctx *, int, char **);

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

/* The candidates a usage template ("[on|off|auto]", "[--csv] FILE") gives
 * for a command's first argument: its literal words (lower case, options),
 * files for FILE and PATH, and the names of MODE, METRIC, EVENT, COMMAND.
 * cpl_template adds them to a completion under way; complete_template
 * fills out with those that start with word (free with complete_free). */
void cpl_template(cpl *c, const char *args);
int complete_template(const char *args, const char *word,
                      complete_list *out);

#endif
