/*
 * cmd-opt.h - the `--name value' options of the commands that take them
 * (campaign, compare, size, sensitivity, sweep, plot, report, debrief,
 * watch, reset), declared once per command as a table of cmd_opt: its
 * parser (cmd_opt_read), `help COMMAND', Tab completion and the man
 * page's check (tests/repl/registry.sh) all read that table, so an option
 * cannot be known to one of them and not to the others.
 */
#ifndef AS_CLI_CMD_OPT_H
#define AS_CLI_CMD_OPT_H

#include "cli/ctx.h"
#include "airstart/params.h"

typedef enum cmd_opt_kind {
	CMD_OPT_FLAG,   /* no value */
	CMD_OPT_LONG,   /* a whole number from lo to hi */
	CMD_OPT_QTY,    /* a quantity of qty; a bare number is in unit */
	CMD_OPT_WORD,   /* one of words */
	CMD_OPT_FILE,   /* a file name */
	CMD_OPT_TEXT,   /* a word the command reads itself ("K/N") */
	CMD_OPT_FILES   /* no value: the command's other words are files */
} cmd_opt_kind;

typedef struct cmd_opt {
	const char *name;          /* "--max" */
	const char *arg;           /* what follows, as help shows it: "N",
	                              "fixed|random"; NULL for a flag */
	cmd_opt_kind kind;
	long lo, hi;               /* CMD_OPT_LONG */
	as_quantity qty;           /* CMD_OPT_QTY */
	const char *unit;          /* CMD_OPT_QTY: of a bare number */
	/* CMD_OPT_WORD: the words taken, NULL-terminated; CMD_OPT_TEXT: the
	 * usual ones, which Tab offers (the command checks the word) */
	const char *const *words;
	/* CMD_OPT_LONG: the value named in a refusal ("the members": "give
	 * the members, 2 to 10000") and why the range is what it is, with
	 * CMD where the command's name goes; NULL: "a whole number" */
	const char *what, *why;
	const char *help;          /* one line, lower case, no full stop */
} cmd_opt;

/* What cmd_opt_read found: the option and its value. */
typedef struct cmd_optval {
	const cmd_opt *opt;
	long n;             /* CMD_OPT_LONG */
	double si;          /* CMD_OPT_QTY, in SI */
	int word;           /* CMD_OPT_WORD: index in opt->words */
	const char *text;   /* CMD_OPT_FILE, CMD_OPT_TEXT: the word */
} cmd_optval;

/* The options several commands share (cmd-opt.c). */
extern const cmd_opt cmd_opt_no_faults, cmd_opt_ensemble,
	cmd_opt_ensemble_seed;

/* The option of opts (NULL-terminated) that argv[*i] names, exactly.
 * NULL when none does. */
const cmd_opt *cmd_opt_find(const cmd_opt *const *opts, const char *name);

/* argv[*i] is an option word of the command cmd (it starts with '-'):
 * find it in opts, read and check its value, and step *i past the words
 * it took.  CMD_OK with *v filled, or CMD_ERROR reported as
 * "CMD: ...": an unknown option with the nearest one ("did you mean") or
 * the list, a missing value, a bad value with what is allowed. */
int cmd_opt_read(cmd_ctx *ctx, const char *cmd, const cmd_opt *const *opts,
                 int argc, char **argv, int *i, cmd_optval *v);

/* "--max N", "--csv": the option as its usage shows it, into buf. */
void cmd_opt_usage(const cmd_opt *o, char *buf, size_t len);

/* `help CMD' after the usage: "options:" and a line per option. */
void cmd_opt_help(cmd_ctx *ctx, const cmd_opt *const *opts);

/* argv[*i] is an option that takes a value: read argv[*i + 1] as a whole
 * number in [lo, hi] and step *i past it.  CMD_OK, or CMD_ERROR reported
 * as "CMD: OPTION needs ...". */
int cmd_opt_long(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                 int *i, long lo, long hi, long *out);

/* The same for a quantity: argv[*i + 1] is a number with an optional unit
 * ("30bar", "30 bar" quoted), a bare number in default_unit; a following
 * word that is a unit of q ("30 bar" as two words) is taken too. */
int cmd_opt_quantity(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                     int *i, as_quantity q, const char *default_unit,
                     double *si);

#endif
