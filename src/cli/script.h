/*
 * script.h - running a stream of command lines: comments, `;', backslash
 * continuation, double quotes, and the stop-at-first-failure rule.
 */
#ifndef AS_CLI_SCRIPT_H
#define AS_CLI_SCRIPT_H

#include "cli/ctx.h"
#include "cli/lineinput.h"

/* Deepest nesting of `source' before it is refused as a loop. */
#define SCRIPT_MAX_DEPTH 16

/* Run every line of li.  name is the source for messages; NULL runs the
 * interactive prompt: ctx_prompt before each line, and errors never stop
 * it.  A named script stops at its first failure unless ctx->onerror says
 * continue.  Returns the worst enum cmd_status of its commands and folds it
 * into ctx->status. */
int script_run(cmd_ctx *ctx, lineinput *li, const char *name);

/* Open and run a script file ("-" is stdin).  A relative path is taken
 * from the folder of the script running (ctx->script_dir), else from the
 * working directory.  A file that cannot be opened, a directory, or one
 * nested too deep is an error reported at the caller's line; like every
 * failure it is folded into ctx->status. */
int script_run_file(cmd_ctx *ctx, const char *path);

/* Run text (one or more lines, as given to -c) under the name name. */
int script_run_string(cmd_ctx *ctx, const char *text, const char *name);

/* Split one logical line into commands and run them in order; nothing runs
 * when the line does not parse.  Returns the worst status. */
int script_run_line(cmd_ctx *ctx, const char *line, size_t len);
/* Run one line as typed at a panel (the dashboard's `:' line, a
 * trainee's terminal): errors read `error: msg', not interactive, its
 * output and errors captured into *text (malloc'd, "" when nothing was
 * written).  Returns its status; CMD_ERROR with *text NULL when the
 * capture cannot be opened. */
int script_run_captured(cmd_ctx *ctx, const char *line, char **text);

#endif
