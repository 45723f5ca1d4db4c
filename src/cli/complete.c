/*
 * complete.c - what the Tab key offers: the words that fit where the
 * cursor is.  The command table says what each command's arguments take
 * (its entry's callback, or its usage template); the words come from the
 * parameter table, the metric, event and fault names of the library, and
 * the file system.
 */
#include "cli/complete_impl.h"

#include <ctype.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "airstart/params.h"
#include "cli/cmd.h"
#include "cli/cmd-opt.h"

#define CPL_MAX_WORDS 32

void
cpl_add(cpl *c, const char *cand)
{
	complete_list *o = c->out;
	size_t pl = strlen(c->prefix), cl = strlen(cand);
	char *s;
	int i;

	if (o->n >= COMPLETE_MAX || strncmp(cand, c->word, c->wlen) != 0)
		return;
	for (i = 0; i < o->n; i++)
		if (strncmp(o->item[i], c->prefix, pl) == 0 &&
		    strcmp(o->item[i] + pl, cand) == 0)
			return;
	s = malloc(pl + cl + 1);
	if (s == NULL)
		return;
	memcpy(s, c->prefix, pl);
	memcpy(s + pl, cand, cl + 1);
	o->item[o->n++] = s;
}

void
cpl_words(cpl *c, const char *const *w)
{
	for (; *w != NULL; w++)
		cpl_add(c, *w);
}

void
cpl_commands(cpl *c)
{
	int i;

	for (i = 0; i < cmd_count(); i++) {
		cpl_add(c, cmd_at(i)->name);
		if (cmd_at(i)->alias != NULL)
			cpl_add(c, cmd_at(i)->alias);
	}
}

void
cpl_params(cpl *c, int sections)
{
	char sec[64];
	int i;

	for (i = 0; i < as_param_count(); i++) {
		const char *n = as_param_at(i)->name;

		cpl_add(c, n);
		if (sections) {
			snprintf(sec, sizeof sec, "%.*s", (int)strcspn(n, "."), n);
			cpl_add(c, sec);
		}
	}
}

void
cpl_choices(cpl *c, const char *param)
{
	const as_param_info *pi = as_param_find(param);

	if (pi != NULL && pi->choices != NULL)
		cpl_words(c, pi->choices);
}

void
cpl_units(cpl *c, as_quantity q)
{
	const char *s = as_unit_list(q);
	char u[32];
	size_t n;

	while (s != NULL && *s != '\0') {
		n = strcspn(s, " ");
		if (n > 0 && n < sizeof u) {
			memcpy(u, s, n);
			u[n] = '\0';
			cpl_add(c, u);
		}
		s += n;
		s += *s == ' ';
	}
}

void
cpl_events(cpl *c)
{
	int k;

	for (k = 0; k < AS_EV_COUNT; k++)
		if (k != AS_EV_FAULT && k != AS_EV_FAULT_CLEARED)
			cpl_add(c, as_event_name((as_event_kind)k));
}

void
cpl_metrics(cpl *c)
{
	int i;

	for (i = 0; i < as_metric_count(); i++)
		cpl_add(c, as_metric_name(i));
}

void
cpl_cylinders(cpl *c, const cmd_ctx *ctx)
{
	const char *comma = strrchr(c->word, ',');
	char buf[32], num[12];
	long i, n = 0;

	if (as_scenario_format(ctx->ses.sc, "engine.cylinders", buf, sizeof buf) == 0)
		n = strtol(buf, NULL, 10);
	if (comma != NULL) {
		snprintf(c->head, sizeof c->head, "%.*s",
		         (int)(comma - c->word + 1), c->word);
		c->prefix = c->head;
		c->word = comma + 1;
		c->wlen = strlen(c->word);
	} else {
		cpl_add(c, "all");
	}
	for (i = 1; i <= n && i <= 32; i++) {
		snprintf(num, sizeof num, "%ld", i);
		cpl_add(c, num);
	}
}

void
cpl_files(cpl *c)
{
	char *dir = c->head;
	const char *slash = strrchr(c->word, '/'), *base;
	char path[2048], name[1100];
	struct dirent *de;
	struct stat st;
	DIR *d;

	if (slash != NULL) {
		snprintf(dir, sizeof c->head, "%.*s",
		         (int)(slash - c->word + 1), c->word);
		base = slash + 1;
	} else {
		dir[0] = '\0';
		base = c->word;
	}
	d = opendir(dir[0] ? dir : ".");
	if (d == NULL)
		return;
	c->prefix = dir;
	c->word = base;
	c->wlen = strlen(base);
	while ((de = readdir(d)) != NULL) {
		if (strcmp(de->d_name, ".") == 0 || strcmp(de->d_name, "..") == 0 ||
		    (de->d_name[0] == '.' && base[0] != '.'))
			continue;
		if (strncmp(de->d_name, base, c->wlen) != 0)
			continue;
		snprintf(path, sizeof path, "%s%s", dir[0] ? dir : "./",
		         de->d_name);
		snprintf(name, sizeof name, "%s%s", de->d_name,
		         stat(path, &st) == 0 && S_ISDIR(st.st_mode) ? "/" : "");
		cpl_add(c, name);
	}
	closedir(d);
}

/*
 * The usage template read as a grammar, just far enough to know what can
 * come first:
 *   alternatives := sequence { '|' sequence }
 *   sequence     := { WORD | '[' alternatives ']' }
 * An optional group may be skipped, so what follows it can come first
 * too.  tpl_want collects the candidates, files last (cpl_files moves the
 * word to its last part, which would hide the words after it).
 */
typedef struct tpl_want {
	cpl *c;
	int files;
} tpl_want;

static const char *tpl_alternatives(tpl_want *t, const char *s, int offer,
                                    int *empty);

static void
tpl_word(tpl_want *t, const char *w, size_t n)
{
	char word[64];
	size_t i;
	int literal = 1;

	if (n >= 3 && strncmp(w + n - 3, "...", 3) == 0)
		n -= 3;     /* MODE... */
	if (n == 0 || n >= sizeof word)
		return;
	memcpy(word, w, n);
	word[n] = '\0';
	for (i = 0; i < n; i++)
		if (!(islower((unsigned char)word[i]) ||
		      isdigit((unsigned char)word[i]) || word[i] == '-'))
			literal = 0;
	if (literal)
		cpl_add(t->c, word);
	else if (strncmp(word, "FILE", 4) == 0 || strcmp(word, "PATH") == 0)
		t->files = 1;
	else if (strcmp(word, "MODE") == 0)
		cpl_choices(t->c, "control.mode");
	else if (strcmp(word, "METRIC") == 0)
		cpl_metrics(t->c);
	else if (strcmp(word, "EVENT") == 0)
		cpl_events(t->c);
	else if (strcmp(word, "COMMAND") == 0)
		cpl_commands(t->c);
	/* other upper-case words (N, NAME, ID, TEXT) are values: nothing */
}

/* One sequence up to '|', ']' or the end; *empty: it can match nothing,
 * so what follows it can come first. */
static const char *
tpl_sequence(tpl_want *t, const char *s, int offer, int *empty)
{
	for (;;) {
		size_t n;

		s += strspn(s, " ");
		if (*s == '\0' || *s == '|' || *s == ']')
			break;
		if (*s == '[') {
			int inner;

			s = tpl_alternatives(t, s + 1, offer, &inner);
			if (*s == ']')
				s++;
			continue;   /* optional: what follows may come first */
		}
		n = strcspn(s, " |[]");
		if (offer)
			tpl_word(t, s, n);
		offer = 0;
		s += n;
	}
	*empty = offer;
	return s;
}

static const char *
tpl_alternatives(tpl_want *t, const char *s, int offer, int *empty)
{
	int e;

	*empty = 0;
	for (;;) {
		s = tpl_sequence(t, s, offer, &e);
		*empty |= e;
		if (*s != '|')
			return s;
		s++;
	}
}

void
cpl_template(cpl *c, const char *args)
{
	tpl_want t = { c, 0 };
	int empty;

	tpl_alternatives(&t, args != NULL ? args : "", 1, &empty);
	if (t.files)
		cpl_files(c);
}

int
complete_template(const char *args, const char *word, complete_list *out)
{
	cpl c;
	size_t n = strlen(word);

	memset(out, 0, sizeof *out);
	if (n >= sizeof c.wbuf)
		return 0;
	memcpy(c.wbuf, word, n + 1);
	c.out = out;
	c.word = c.wbuf;
	c.wlen = n;
	c.prefix = "";
	cpl_template(&c, args);
	return out->n;
}

void
cpl_options(cpl *c, const char *cmd)
{
	const cmd_entry *ce = cmd_lookup(cmd);

	for (int k = 0; ce != NULL && ce->opts != NULL && ce->opts[k]; k++)
		cpl_add(c, ce->opts[k]->name);
}

/* Where the command's option table (cmd-opt.h) says what comes: the value
 * of the option before the cursor (a text's usual words, as watch
 * --speed's, when it has them), an option's name for a word begun
 * with '-', the files after --merge FILE....  1: done; 0: the command's
 * own callback goes on (after a quantity's number its units are offered
 * first, the unit being optional). */
static int
cpl_by_options(cpl *c, const cmd_entry *ce, int nw, char **w)
{
	const cmd_opt *o;

	if (ce->opts == NULL)
		return 0;
	if (nw >= 2 && (o = cmd_opt_find(ce->opts, w[nw - 1])) != NULL) {
		if ((o->kind == CMD_OPT_WORD || o->kind == CMD_OPT_TEXT) &&
		    o->words != NULL)
			cpl_words(c, o->words);
		else if (o->kind == CMD_OPT_FILE)
			cpl_files(c);
		if (o->kind != CMD_OPT_FLAG && o->kind != CMD_OPT_FILES)
			return 1;   /* a value: nothing else goes here */
	}
	if (c->word[0] == '-') {
		cpl_options(c, w[0]);
		return 1;
	}
	for (int k = 1; k < nw; k++) {
		o = cmd_opt_find(ce->opts, w[k]);
		if (o != NULL && o->kind == CMD_OPT_FILES) {
			cpl_files(c);
			return 1;
		}
	}
	if (nw >= 3 && (o = cmd_opt_find(ce->opts, w[nw - 2])) != NULL &&
	    o->kind == CMD_OPT_QTY)
		cpl_units(c, o->qty);
	return 0;
}

/* A command's arguments: its options' table, then its own callback, else
 * its usage template for the first one. */
static void
cpl_args(cpl *c, const cmd_ctx *ctx, int nw, char **w)
{
	const cmd_entry *ce = cmd_lookup(w[0]);

	if (ce == NULL || cpl_by_options(c, ce, nw, w))
		return;
	if (ce->complete != NULL)
		ce->complete(c, ctx, nw, w);
	else if (nw == 1)
		cpl_template(c, ce->args);
}

int
complete_line(const cmd_ctx *ctx, const char *line, size_t cursor,
              complete_list *out)
{
	char buf[1024], *w[CPL_MAX_WORDS], *p;
	size_t start = 0, i, len = strnlen(line, cursor);
	int nw = 0;
	cpl c;

	memset(out, 0, sizeof *out);
	/* only the command the cursor is in: after the last ';' */
	for (i = 0; i < len; i++)
		if (line[i] == ';')
			start = i + 1;
	if (len - start >= sizeof buf)
		return 0;
	memcpy(buf, line + start, len - start);
	buf[len - start] = '\0';
	for (i = len; i > start && line[i - 1] != ' ' && line[i - 1] != '\t';)
		i--;
	out->word_start = i;
	buf[i - start] = '\0';
	for (p = strtok(buf, " \t"); p != NULL && nw < CPL_MAX_WORDS;
	     p = strtok(NULL, " \t"))
		w[nw++] = p;
	/* libedit's buffer is not NUL-terminated at the cursor: what follows
	 * it may be the rest of an older, longer line with its newline, which
	 * strrchr and strlen in cpl_files and cpl_cylinders would read as part
	 * of the word.  They get a copy that ends at the cursor. */
	c.out = out;
	memcpy(c.wbuf, line + i, len - i);
	c.wbuf[len - i] = '\0';
	c.word = c.wbuf;
	c.wlen = len - i;
	c.prefix = "";
	if (nw == 0)
		cpl_commands(&c);
	else if (nw < CPL_MAX_WORDS)
		cpl_args(&c, ctx, nw, w);
	return out->n;
}

void
complete_free(complete_list *cl)
{
	int i;

	for (i = 0; i < cl->n; i++)
		free(cl->item[i]);
	cl->n = 0;
}

size_t
complete_common(const complete_list *cl)
{
	size_t n;
	int i;

	if (cl->n == 0)
		return 0;
	n = strlen(cl->item[0]);
	for (i = 1; i < cl->n; i++) {
		size_t j = 0;

		while (j < n && cl->item[i][j] == cl->item[0][j])
			j++;
		n = j;
	}
	return n;
}
