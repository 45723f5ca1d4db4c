/*
 * complete_impl.h - the inside of a completion, shared by complete.c (the
 * walk over the command table and the sources of words) and
 * complete-args.c (what each command's arguments take).
 */
#ifndef AS_CLI_COMPLETE_IMPL_H
#define AS_CLI_COMPLETE_IMPL_H

#include "cli/complete.h"
#include "airstart/params.h"

struct cpl {
	complete_list *out;
	const char *word;     /* the part being completed */
	size_t wlen;
	const char *prefix;   /* kept before each candidate ("2," in "2,5") */
	char head[1024];      /* room for that prefix */
	char wbuf[1024];      /* the word, NUL-terminated at the cursor */
};

/* One candidate, when it starts with the word and is not there yet. */
void cpl_add(cpl *c, const char *cand);
/* Each word of a NULL-terminated list. */
void cpl_words(cpl *c, const char *const *w);
void cpl_commands(cpl *c);
/* Parameter names; with sections, their sections too ("tank"). */
void cpl_params(cpl *c, int sections);
/* The words a choice parameter takes ("control.mode"). */
void cpl_choices(cpl *c, const char *param);
void cpl_units(cpl *c, as_quantity q);
/* The events `run until' and `on' take (not the fault records). */
void cpl_events(cpl *c);
void cpl_metrics(cpl *c);
/* Cylinder numbers after the last comma of a list such as "2,5,". */
void cpl_cylinders(cpl *c, const cmd_ctx *ctx);
/* The names of the `--' options of the command named cmd (cmd-opt.h). */
void cpl_options(cpl *c, const char *cmd);
/* File names; call last: it moves the word to its last part. */
void cpl_files(cpl *c);

#endif
