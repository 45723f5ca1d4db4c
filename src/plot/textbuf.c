/*
 * textbuf.c - the growing string a character picture is written into,
 * and its last pass: no blank at the end of a line (an empty canvas's
 * right side), so that a picture piped to a file or a golden compares
 * without invisible differences.
 */
#include "plot/text_impl.h"

#include <stdlib.h>
#include <string.h>

void
plot_sb_add(plot_sbuf *b, const char *s, size_t len)
{
	if (b->oom)
		return;
	if (b->n + len + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 1024;
		char *np;

		while (b->n + len + 1 > cap)
			cap *= 2;
		if ((np = realloc(b->p, cap)) == NULL) {
			b->oom = 1;
			return;
		}
		b->p = np;
		b->cap = cap;
	}
	memcpy(b->p + b->n, s, len);
	b->n += len;
	b->p[b->n] = '\0';
}

void
plot_sb_str(plot_sbuf *b, const char *s)
{
	plot_sb_add(b, s, strlen(s));
}

void
plot_sb_spaces(plot_sbuf *b, int n)
{
	while (n-- > 0)
		plot_sb_add(b, " ", 1);
}

char *
plot_sb_finish(plot_sbuf *b)
{
	char *r, *w, *blank = NULL;

	if (b->oom || b->p == NULL) {
		free(b->p);
		return NULL;
	}
	for (r = w = b->p; *r != '\0'; r++) {
		if (*r == '\n' && blank != NULL)
			w = blank;
		if (*r != ' ')
			blank = NULL;
		else if (blank == NULL)
			blank = w;
		*w++ = *r;
	}
	*w = '\0';
	return b->p;
}
