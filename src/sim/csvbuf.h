/*
 * csvbuf.h - building CSV text in a caller's buffer: an appending snprintf
 * that keeps counting past the end (so the caller learns the length it
 * needed), words quoted when they must be, and numbers as report --csv
 * writes them.
 */
#ifndef AS_SIM_CSVBUF_H
#define AS_SIM_CSVBUF_H

#include <stddef.h>

typedef struct csvbuf {
	char *buf;
	size_t len, used;
} csvbuf;

void csvbuf_add(csvbuf *o, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* A word, quoted (quotes doubled) when it holds a comma, quote or newline. */
void csvbuf_word(csvbuf *o, const char *s);
/* A number as %.6g; an empty field for NAN (a value not reached). */
void csvbuf_number(csvbuf *o, double v);
/* NUL-terminate within the buffer; returns the length needed. */
int csvbuf_finish(csvbuf *o);

#endif
