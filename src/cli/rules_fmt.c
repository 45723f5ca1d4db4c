/*
 * rules_fmt.c - the class rules' table as text for the `rules' command.
 *
 * The columns take the width their widest cell needs and the
 * requirement's text the rest of RULES_FMT_WIDTH; a text longer than that
 * stands on a line of its own above its numbers.  The sources, long and
 * repeated, are notes below the table, each given once, so the table
 * stays inside 80 columns.
 */
#include "cli/rules_fmt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CELL 40
#define NOTE_INDENT 5

typedef struct fmt_row {
	char req[CELL], fig[CELL], mar[CELL], ver[8], note[16];
} fmt_row;

typedef struct fmt_widths {
	int what, req, fig, mar, ver, note;
} fmt_widths;

void rules_fmt_number(const as_rule_line *l, double v, int sign, char *buf,
                      size_t len)
{
	if (isnan(v))
		snprintf(buf, len, "-");
	else if (isinf(v))
		snprintf(buf, len, "%s", sign ? "-" : "never");
	else
		snprintf(buf, len, sign ? "%+.*f %s" : "%.*f %s", l->decimals,
		         v + 0.0, l->unit);
}

/* The note number of source s: its place among the sources so far, a
 * new one added. */
static int note_of(const char **notes, int *n, const char *s)
{
	for (int i = 0; i < *n; i++)
		if (strcmp(notes[i], s) == 0)
			return i + 1;
	notes[(*n)++] = s;
	return *n;
}

static int widen(int w, const char *s)
{
	int n = (int)strlen(s);
	return n > w ? n : w;
}

static void make_rows(const as_rules_table *t, fmt_row *rows,
                      const char **notes, int *nnotes, fmt_widths *w)
{
	char num[CELL - 4];

	*w = (fmt_widths){ 0, 8, 9, 6, 4, 0 };  /* the heads' widths */
	for (int i = 0; i < t->n; i++) {
		const as_rule_line *l = &t->line[i];
		fmt_row *r = &rows[i];
		rules_fmt_number(l, l->required, 0, num, sizeof num);
		snprintf(r->req, sizeof r->req, "%s %s",
		         l->cmp == AS_RULE_AT_LEAST ? ">=" : "<=", num);
		rules_fmt_number(l, l->figure, 0, r->fig, sizeof r->fig);
		rules_fmt_number(l, l->margin, 1, r->mar, sizeof r->mar);
		snprintf(r->ver, sizeof r->ver, "%s", as_rule_verdict_name(l->verdict));
		snprintf(r->note, sizeof r->note, "[%d]",
		         note_of(notes, nnotes, l->source));
		w->req = widen(w->req, r->req);
		w->fig = widen(w->fig, r->fig);
		w->mar = widen(w->mar, r->mar);
		w->note = widen(w->note, r->note);
	}
	w->what = RULES_FMT_WIDTH - (w->req + w->fig + w->mar + w->ver +
	                             w->note + 5);
	if (w->what < 0)  /* every text then on its own line */
		w->what = 0;
}

/* A note, "[k] text", wrapped at blanks to the width, its lines after
 * the first indented under the text. */
static void put_note(FILE *m, const char *tag, const char *s)
{
	int room = RULES_FMT_WIDTH - NOTE_INDENT;

	fprintf(m, "%-*s", NOTE_INDENT, tag);
	for (;;) {
		int n = (int)strlen(s);
		if (n > room) {
			n = room;
			while (n > 0 && s[n] != ' ')
				n--;
			if (n == 0)
				n = room;
		}
		fprintf(m, "%.*s\n", n, s);
		s += n;
		while (*s == ' ')
			s++;
		if (*s == '\0')
			return;
		fprintf(m, "%-*s", NOTE_INDENT, "");
	}
}

static void put_row(FILE *m, const fmt_widths *w, const char *what,
                    const fmt_row *r)
{
	if ((int)strlen(what) > w->what) {
		fprintf(m, "%s\n", what);
		what = "";
	}
	char line[4 * CELL + 2 * RULES_FMT_WIDTH];
	int n = snprintf(line, sizeof line, "%-*s %*s %*s %*s %-*s %s", w->what,
	                 what, w->req, r->req, w->fig, r->fig, w->mar, r->mar,
	                 w->ver, r->ver, r->note);
	if (n > (int)sizeof line - 1)
		n = (int)sizeof line - 1;
	while (n > 0 && line[n - 1] == ' ')  /* no trailing blanks */
		n--;
	fprintf(m, "%.*s\n", n, line);
}

char *rules_fmt_table(const as_rules_table *t)
{
	fmt_row *rows = calloc((size_t)(t->n > 0 ? t->n : 1), sizeof *rows);
	const char *notes[AS_RULES_LINES_MAX];
	int nnotes = 0;
	fmt_widths w;
	char *text = NULL;
	size_t len = 0;
	FILE *m;

	if (!rows)
		return NULL;
	make_rows(t, rows, notes, &nnotes, &w);
	m = open_memstream(&text, &len);
	if (!m) {
		free(rows);
		return NULL;
	}
	fprintf(m, "class rules %s: %d pass, %d fail, %d not simulated\n",
	        t->rules_name, t->passed, t->failed, t->unknown);
	fmt_row head = { "required", "simulated", "margin", "", "" };
	put_row(m, &w, "requirement", &head);
	for (int i = 0; i < t->n; i++)
		put_row(m, &w, t->line[i].what, &rows[i]);
	fprintf(m, "sources:\n");
	for (int k = 0; k < nnotes; k++) {
		char tag[16];
		snprintf(tag, sizeof tag, "[%d]", k + 1);
		put_note(m, tag, notes[k]);
	}
	fclose(m);
	free(rows);
	return text;
}
