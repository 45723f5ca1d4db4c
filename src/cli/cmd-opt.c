/*
 * cmd-opt.c - the one parser of the commands' `--name value' options: it
 * reads a command's option table (cmd-opt.h), so every command words its
 * refusals alike (unknown with "did you mean", missing value, bad value
 * with what is allowed); and `help COMMAND's list of them.
 */
#include "cli/cmd-opt.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/ensemble.h"
#include "airstart/words.h"
#include "cli/cmd.h"

const cmd_opt cmd_opt_no_faults = {
	.name = "--no-faults", .kind = CMD_OPT_FLAG,
	.help = "without the prepared faults (inject ... at/after/on/when)",
};
const cmd_opt cmd_opt_ensemble = {
	.name = "--ensemble", .arg = "N", .kind = CMD_OPT_LONG,
	.lo = AS_ENS_MIN_MEMBERS, .hi = AS_ENS_MAX_MEMBERS,
	.what = "the members",
	.why = "one member has no spread: without --ensemble CMD gives the "
	       "nominal answer",
	.help = "the same over N drawn copies of the scenario (catalogue, "
	        "friction, inertia, pipe varied) and the spread of the answer",
};
const cmd_opt cmd_opt_ensemble_seed = {
	.name = "--ensemble-seed", .arg = "S", .kind = CMD_OPT_LONG,
	.lo = 0, .hi = 2147483647L,
	.help = "seed of the members' draws, with --ensemble (default 1)",
};

const cmd_opt *
cmd_opt_find(const cmd_opt *const *opts, const char *name)
{
	for (int k = 0; opts != NULL && opts[k] != NULL; k++)
		if (strcmp(opts[k]->name, name) == 0)
			return opts[k];
	return NULL;
}

void
cmd_opt_usage(const cmd_opt *o, char *buf, size_t len)
{
	snprintf(buf, len, "%s%s%s", o->name, o->arg != NULL ? " " : "",
	         o->arg != NULL ? o->arg : "");
}

/* "fixed or random", "a, b or c": the words a CMD_OPT_WORD takes. */
static void
opt_words(const cmd_opt *o, char *buf, size_t len)
{
	size_t used = 0;
	int n = 0;

	while (o->words[n] != NULL)
		n++;
	buf[0] = '\0';
	for (int k = 0; k < n && used < len; k++) {
		int w = snprintf(buf + used, len - used, "%s%s",
		                 k == 0 ? "" : k == n - 1 ? " or " : ", ",
		                 o->words[k]);

		if (w < 0)
			break;
		used += (size_t)w;
	}
}

/* The option's why with the command's name where CMD stands. */
static void
opt_why(const cmd_opt *o, const char *cmd, char *buf, size_t len)
{
	const char *at = strstr(o->why, "CMD");

	if (at == NULL)
		snprintf(buf, len, "%s", o->why);
	else
		snprintf(buf, len, "%.*s%s%s", (int)(at - o->why), o->why, cmd,
		         at + 3);
}

static int
opt_long_value(cmd_ctx *ctx, const char *cmd, const cmd_opt *o,
               const char *w, cmd_optval *v)
{
	char why[256];
	char *end;
	long n;

	errno = 0;
	n = strtol(w, &end, 10);
	if (end != w && *end == '\0' && errno == 0 && n >= o->lo && n <= o->hi) {
		v->n = n;
		return CMD_OK;
	}
	if (o->what == NULL)
		return ctx_error(ctx, "%s: %s '%s': give a whole number from %ld "
		                 "to %ld", cmd, o->name, w, o->lo, o->hi);
	opt_why(o, cmd, why, sizeof why);
	return ctx_error(ctx, "%s: %s '%s': give %s, %ld to %ld (%s)", cmd,
	                 o->name, w, o->what, o->lo, o->hi, why);
}

/* The nearest option's name, when near enough to be a typo of it (the
 * same rule as a command's name, on the part after the dashes). */
static const char *
opt_suggest(const cmd_opt *const *opts, const char *name)
{
	const char *best = NULL;
	size_t len = strspn(name, "-");
	int d, dist = 1 << 30;

	for (int k = 0; opts[k] != NULL; k++) {
		d = as_edit_distance(name, opts[k]->name);
		if (d < dist) {
			dist = d;
			best = opts[k]->name;
		}
	}
	len = strlen(name + len);
	return best != NULL && dist <= (len <= 4 ? 1 : 2) ? best : NULL;
}

static int
opt_unknown(cmd_ctx *ctx, const char *cmd, const cmd_opt *const *opts,
            const char *name)
{
	char list[512] = "", one[64];
	const char *sug = opt_suggest(opts, name);

	if (sug != NULL)
		return ctx_error(ctx, "%s: unknown option '%s'; did you mean "
		                 "'%s'?", cmd, name, sug);
	for (int k = 0; opts[k] != NULL; k++) {
		cmd_opt_usage(opts[k], one, sizeof one);
		if (strlen(list) + strlen(one) + 3 >= sizeof list)
			break;
		if (k > 0)
			strcat(list, ", ");
		strcat(list, one);
	}
	return ctx_error(ctx, "%s: unknown option '%s'; use %s", cmd, name,
	                 list);
}

int
cmd_opt_read(cmd_ctx *ctx, const char *cmd, const cmd_opt *const *opts,
             int argc, char **argv, int *i, cmd_optval *v)
{
	const cmd_opt *o = cmd_opt_find(opts, argv[*i]);
	const char *w = *i + 1 < argc ? argv[*i + 1] : NULL;
	char words[256];

	memset(v, 0, sizeof *v);
	if (o == NULL)
		return opt_unknown(ctx, cmd, opts, argv[*i]);
	v->opt = o;
	switch (o->kind) {
	case CMD_OPT_FLAG:
	case CMD_OPT_FILES:
		return CMD_OK;
	case CMD_OPT_QTY:
		return cmd_opt_quantity(ctx, cmd, argc, argv, i, o->qty, o->unit,
		                        &v->si);
	case CMD_OPT_LONG:
		if (w == NULL)
			return ctx_error(ctx, "%s: %s needs a whole number (%ld to "
			                 "%ld)", cmd, o->name, o->lo, o->hi);
		if (opt_long_value(ctx, cmd, o, w, v) != CMD_OK)
			return CMD_ERROR;
		break;
	case CMD_OPT_WORD:
		opt_words(o, words, sizeof words);
		if (w == NULL)
			return ctx_error(ctx, "%s: %s needs %s", cmd, o->name, words);
		for (v->word = 0; o->words[v->word] != NULL; v->word++)
			if (strcmp(o->words[v->word], w) == 0)
				break;
		if (o->words[v->word] == NULL)
			return ctx_error(ctx, "%s: %s '%s': give %s", cmd, o->name, w,
			                 words);
		break;
	case CMD_OPT_FILE:
		/* "--csv --max 3": the next option is no file name */
		if (w == NULL || strncmp(w, "--", 2) == 0)
			return ctx_error(ctx, "%s: %s needs a file name", cmd, o->name);
		v->text = w;
		break;
	case CMD_OPT_TEXT:
		if (w == NULL)
			return ctx_error(ctx, "%s: %s needs %s", cmd, o->name, o->arg);
		v->text = w;
		break;
	}
	*i += 1;
	return CMD_OK;
}

void
cmd_opt_help(cmd_ctx *ctx, const cmd_opt *const *opts)
{
	char use[64];
	int col = 0, n;

	if (opts == NULL || opts[0] == NULL)
		return;
	for (int k = 0; opts[k] != NULL; k++) {
		cmd_opt_usage(opts[k], use, sizeof use);
		n = (int)strlen(use);
		if (n > col)
			col = n;
	}
	col = col + 2 > 24 ? 24 : col + 2;
	ctx_printf(ctx, "options:\n");
	for (int k = 0; opts[k] != NULL; k++) {
		cmd_opt_usage(opts[k], use, sizeof use);
		cmd_help_item(ctx, col, use, opts[k]->help);
	}
}

int
cmd_opt_long(cmd_ctx *ctx, const char *cmd, int argc, char **argv, int *i,
             long lo, long hi, long *out)
{
	const char *opt = argv[*i];
	char *end;
	long v;

	if (*i + 1 >= argc)
		return ctx_error(ctx, "%s: %s needs a whole number (%ld to %ld)",
		                 cmd, opt, lo, hi);
	errno = 0;
	v = strtol(argv[*i + 1], &end, 10);
	if (end == argv[*i + 1] || *end != '\0' || errno != 0 || v < lo ||
	    v > hi)
		return ctx_error(ctx, "%s: %s '%s': give a whole number from %ld "
		                 "to %ld", cmd, opt, argv[*i + 1], lo, hi);
	*out = v;
	*i += 1;
	return CMD_OK;
}

int
cmd_opt_quantity(cmd_ctx *ctx, const char *cmd, int argc, char **argv,
                 int *i, as_quantity q, const char *default_unit,
                 double *si)
{
	const char *opt = argv[*i];
	char text[128], err[256];

	if (*i + 1 >= argc)
		return ctx_error(ctx, "%s: %s needs a value (units: %s)", cmd, opt,
		                 as_unit_list(q));
	/* "30 bar" as two words: take the second when it makes a value */
	if (*i + 2 < argc) {
		snprintf(text, sizeof text, "%s %s", argv[*i + 1], argv[*i + 2]);
		if (as_unit_parse(q, default_unit, text, si, err, sizeof err) ==
		    0) {
			*i += 2;
			return CMD_OK;
		}
	}
	if (as_unit_parse(q, default_unit, argv[*i + 1], si, err,
	                  sizeof err) != 0)
		return ctx_error(ctx, "%s: %s: %s", cmd, opt, err);
	*i += 1;
	return CMD_OK;
}
