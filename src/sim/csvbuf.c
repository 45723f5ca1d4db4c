/*
 * csvbuf.c - CSV text in a caller's buffer.
 */
#include "sim/csvbuf.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void
csvbuf_add(csvbuf *o, const char *fmt, ...)
{
	size_t room = o->used < o->len ? o->len - o->used : 0;
	va_list ap;
	int n;

	va_start(ap, fmt);
	n = vsnprintf(room ? o->buf + o->used : NULL, room, fmt, ap);
	va_end(ap);
	if (n > 0)
		o->used += (size_t)n;
}

void
csvbuf_word(csvbuf *o, const char *s)
{
	if (strpbrk(s, ",\"\n") == NULL) {
		csvbuf_add(o, "%s", s);
		return;
	}
	csvbuf_add(o, "\"");
	for (; *s != '\0'; s++) {
		if (*s == '"')
			csvbuf_add(o, "\"\"");
		else
			csvbuf_add(o, "%c", *s);
	}
	csvbuf_add(o, "\"");
}

void
csvbuf_number(csvbuf *o, double v)
{
	if (!isnan(v))
		csvbuf_add(o, "%.6g", v);
}

int
csvbuf_finish(csvbuf *o)
{
	if (o->len > 0)
		o->buf[o->used < o->len ? o->used : o->len - 1] = '\0';
	return (int)o->used;
}
