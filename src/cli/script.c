/*
 * script.c - turning lines of text into commands: the script syntax (`#'
 * comments, `;' separators, trailing-backslash continuation, double
 * quotes) and the rule that a script stops at its first failure.
 */
#include "cli/script.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "airstart/files.h"
#include "cli/cmd.h"

static int script_check_bytes(cmd_ctx *ctx, const char *line, size_t len);
static int script_tokenize(cmd_ctx *ctx, const char *line, size_t len,
                           char *buf, char **tok, int *ntok);
static int script_worse(int a, int b);
static int script_append(char **text, size_t *used, size_t *cap,
                         const char *s, size_t n);

static int
script_worse(int a, int b)
{
	return a > b ? a : b;
}

/* A script is text: a NUL or a control byte means a binary file was given
 * by mistake, and running its "words" could do anything. */
static int
script_check_bytes(cmd_ctx *ctx, const char *line, size_t len)
{
	size_t i;

	for (i = 0; i < len; i++) {
		unsigned char c = (unsigned char)line[i];

		if (c == '\t' || (c >= 0x20 && c != 0x7f))
			continue;
		return ctx_error(ctx, "binary data in line (byte 0x%02x at "
		                 "column %zu); is this a script?", c, i + 1);
	}
	return CMD_OK;
}

/*
 * Words go into buf, each NUL-terminated; tok receives a pointer per word
 * and a NULL after each command (at `;' and at the end).  buf needs
 * len + 2 bytes and tok len + 2 slots: every word and every NULL consumes
 * at least one input byte, plus the final pair.
 */
static int
script_tokenize(cmd_ctx *ctx, const char *line, size_t len, char *buf,
                char **tok, int *ntok)
{
	size_t i = 0;
	char *o = buf;
	int n = 0, inword = 0, quoted;

	while (i < len) {
		char c = line[i];

		if (c == ' ' || c == '\t' || c == ';' || (c == '#' && !inword)) {
			if (inword) {
				*o++ = '\0';
				inword = 0;
			}
			if (c == '#')
				break;
			if (c == ';' && n > 0 && tok[n - 1] != NULL)
				tok[n++] = NULL;
			i++;
			continue;
		}
		if (!inword) {
			tok[n++] = o;
			inword = 1;
		}
		if (c != '"') {
			*o++ = c;
			i++;
			continue;
		}
		/* A quoted run: \" and \\ are the only escapes. */
		for (i++, quoted = 0; i < len; i++) {
			if (line[i] == '"') {
				quoted = 1;
				i++;
				break;
			}
			if (line[i] == '\\' && i + 1 < len &&
			    (line[i + 1] == '"' || line[i + 1] == '\\'))
				i++;
			*o++ = line[i];
		}
		if (!quoted)
			return ctx_error(ctx, "unterminated quote");
	}
	if (inword)
		*o = '\0';
	if (n > 0 && tok[n - 1] != NULL)
		tok[n++] = NULL;
	*ntok = n;
	return CMD_OK;
}

static int
script_append(char **text, size_t *used, size_t *cap, const char *s, size_t n)
{
	if (*used + n + 1 > *cap) {
		size_t nc = (*used + n + 1) * 2;
		char *nt = realloc(*text, nc);

		if (nt == NULL)
			return -1;
		*text = nt;
		*cap = nc;
	}
	memcpy(*text + *used, s, n);
	*used += n;
	(*text)[*used] = '\0';
	return 0;
}

int
script_run_line(cmd_ctx *ctx, const char *line, size_t len)
{
	char *buf;
	char **tok;
	int ntok = 0, i, start, st, worst = CMD_OK;

	st = script_check_bytes(ctx, line, len);
	if (st != CMD_OK)
		return st;
	buf = malloc(len + 2);
	tok = malloc((len + 2) * sizeof *tok);
	if (buf == NULL || tok == NULL) {
		free(buf);
		free(tok);
		return ctx_error(ctx, "out of memory");
	}
	st = script_tokenize(ctx, line, len, buf, tok, &ntok);
	if (st != CMD_OK)
		worst = st;
	for (i = 0, start = 0; st == CMD_OK && i < ntok; i++) {
		if (tok[i] != NULL)
			continue;
		st = cmd_execute(ctx, i - start, tok + start);
		worst = script_worse(worst, st);
		start = i + 1;
		if (ctx->quit || ctx->unwind)
			break;
		if (st != CMD_OK && ctx->onerror == CTX_ONERROR_CONTINUE)
			st = CMD_OK;
	}
	free(buf);
	free(tok);
	return worst;
}

/*
 * Physical lines ending in a backslash are joined (the backslash and the
 * newline vanish, as in sh) before the logical line is parsed; messages
 * name the line where it began.
 */
int
script_run(cmd_ctx *ctx, lineinput *li, const char *name)
{
	const char *old_source = ctx->io.source;
	long old_line = ctx->io.line, phys = 0, first = 0;
	char *text = NULL, *line, prompt[160];
	size_t used = 0, cap = 0, len;
	int r, st, worst = CMD_OK, pending = 0, toolong = 0;

	ctx->io.source = name;
	for (;;) {
		if (name == NULL)
			ctx_prompt(ctx, prompt, sizeof prompt);
		r = lineinput_read(li, name != NULL ? NULL : pending ? "> " :
		                   prompt, &line, &len);
		if (r == LI_EOF && !pending)
			break;
		phys++;
		if (!pending) {
			first = phys;
			used = 0;
			toolong = 0;
		}
		ctx->io.line = first;
		st = CMD_OK;
		if (r == LI_ERROR) {
			ctx->io.line = phys;
			worst = script_worse(worst, ctx_error(ctx,
			    "cannot read input: %s", strerror(errno)));
			break;
		}
		if (r == LI_TOOLONG)
			toolong = 1;
		if (r != LI_OK) {
			line = "";
			len = 0;
		}
		if (phys == 1 && len >= 3 && memcmp(line, "\xef\xbb\xbf", 3) == 0) {
			line += 3;   /* a UTF-8 byte-order mark from an editor */
			len -= 3;
		}
		pending = r == LI_OK && len > 0 && line[len - 1] == '\\';
		if (!toolong && (used + len > LINEINPUT_MAX ||
		    script_append(&text, &used, &cap, line, len - pending) != 0))
			toolong = 1;
		if (pending)
			continue;
		if (toolong)
			st = ctx_error(ctx, "line longer than %d bytes",
			               LINEINPUT_MAX);
		else
			st = script_run_line(ctx, text, used);
		/* a front end driving us through a pipe sees each answer */
		fflush(ctx->io.out);
		worst = script_worse(worst, st);
		if (ctx->quit)   /* what ended the session (a journal that
		                    could not be written) is its status */
			worst = script_worse(worst, ctx->status);
		if (ctx->quit || ctx->unwind || r == LI_EOF)
			break;
		if (st != CMD_OK && name != NULL &&
		    ctx->onerror == CTX_ONERROR_STOP)
			break;
	}
	free(text);
	ctx->io.source = old_source;
	ctx->io.line = old_line;
	ctx->status = script_worse(ctx->status, worst);
	return worst;
}

/*
 * A relative path inside a script means the script's own folder, as a
 * scenario's `base =' does, so that a lesson can be run from anywhere;
 * at the prompt and in -c text it means the working directory.  out gets
 * path itself when nothing is to be joined.  -1: too long.
 */
static int
script_resolve(const cmd_ctx *ctx, const char *path, char *out, size_t len)
{
	const char *dir = ctx->script_dir;

	if (path[0] == '/' || strcmp(path, "-") == 0 || dir == NULL ||
	    dir[0] == '\0')
		return snprintf(out, len, "%s", path) < (int)len ? 0 : -1;
	return snprintf(out, len, "%s/%s", dir, path) < (int)len ? 0 : -1;
}

/* The folder part of path ("" for a bare name) into dir. */
static void
script_dirname(const char *path, char *dir, size_t len)
{
	const char *slash = strrchr(path, '/');

	if (slash == NULL)
		snprintf(dir, len, "%s", "");
	else if (slash == path)
		snprintf(dir, len, "%s", "/");
	else
		snprintf(dir, len, "%.*s", (int)(slash - path), path);
}

int
script_run_file(cmd_ctx *ctx, const char *path)
{
	char full[4096], dir[4096], why[4200];
	const char *old_dir = ctx->script_dir;
	struct stat sb;
	FILE *fp;
	lineinput *li;
	int st;

	if (ctx->depth >= SCRIPT_MAX_DEPTH) {
		/* a script that sources itself N times would otherwise run
		 * N^depth times under -k: the whole chain stops here */
		ctx->unwind = 1;
		st = ctx_error(ctx, "%s: scripts nested more than %d deep; the "
		               "scripts that sourced it stop too", path,
		               SCRIPT_MAX_DEPTH);
	}
	else if (script_resolve(ctx, path, full, sizeof full) != 0)
		st = ctx_error(ctx, "%s: path too long", path);
	else if ((fp = strcmp(full, "-") == 0 ? stdin :
	               as_file_read(full, AS_READ_MAX, why, sizeof why)) == NULL)
		st = errno == EISDIR ?
		     ctx_error(ctx, "cannot run %s: it is a directory, not a "
		               "script", full) :
		     ctx_error(ctx, "cannot open %s", why);
	else if (fstat(fileno(fp), &sb) == 0 && S_ISDIR(sb.st_mode)) {
		if (fp != stdin)
			fclose(fp);
		st = ctx_error(ctx, "cannot run %s: it is a directory, not a "
		               "script", full);
	} else if ((li = lineinput_new(fp, NULL)) == NULL) {
		if (fp != stdin)
			fclose(fp);
		st = ctx_error(ctx, "out of memory");
	} else {
		script_dirname(full, dir, sizeof dir);
		ctx->script_dir = fp == stdin ? NULL : dir;
		ctx->depth++;
		st = script_run(ctx, li, fp == stdin ? "stdin" : full);
		ctx->depth--;
		if (ctx->depth == 0)
			ctx->unwind = 0;   /* the session itself goes on */
		ctx->script_dir = old_dir;
		lineinput_free(li);
		if (fp != stdin)
			fclose(fp);
	}
	/* a script that could not be opened at all fails the run too */
	ctx->status = script_worse(ctx->status, st);
	return st;
}

int
script_run_string(cmd_ctx *ctx, const char *text, const char *name)
{
	FILE *fp;
	lineinput *li;
	char *copy;
	int st;

	if (*text == '\0')
		return CMD_OK;
	/* fmemopen wants a writable buffer even to read from it. */
	copy = strdup(text);
	if (copy == NULL)
		return ctx_error(ctx, "out of memory");
	fp = fmemopen(copy, strlen(copy), "r");
	if (fp == NULL) {
		free(copy);
		return ctx_error(ctx, "cannot read %s: %s", name,
		                 strerror(errno));
	}
	li = lineinput_new(fp, NULL);
	if (li == NULL) {
		fclose(fp);
		free(copy);
		return ctx_error(ctx, "out of memory");
	}
	st = script_run(ctx, li, name);
	lineinput_free(li);
	fclose(fp);
	free(copy);
	return st;
}

int
script_run_captured(cmd_ctx *ctx, const char *line, char **text)
{
	FILE *oo = ctx->io.out, *oe = ctx->io.err, *mf;
	const char *osrc = ctx->io.source;
	int oi = ctx->io.interactive, st;
	size_t len = 0;

	*text = NULL;
	if ((mf = open_memstream(text, &len)) == NULL)
		return CMD_ERROR;
	ctx->io.out = ctx->io.err = mf;
	ctx->io.interactive = 0;
	ctx->io.source = NULL;
	st = script_run_line(ctx, line, strlen(line));
	fclose(mf);
	ctx->io.out = oo;
	ctx->io.err = oe;
	ctx->io.interactive = oi;
	ctx->io.source = osrc;
	return st;
}
