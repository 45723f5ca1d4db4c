/*
 * ini_text.h - the line the INI readers (scenario, plant, class rules)
 * hand inih from a text in memory: inih reads an indented line as the
 * last value's continuation and keeps a ` # comment' in the value, so the
 * three readers cut both off in the same way, here once.
 */
#ifndef AS_SIM_INI_TEXT_H
#define AS_SIM_INI_TEXT_H

/* The next line of *pos into str (num bytes, inih's fgets contract): its
 * leading blanks and any ` # comment' dropped, a newline after it.
 * *pos moves past it.  Returns the line's length without the newline; -1
 * at the end of the text (*pos at its NUL), -2 when the cut line needs
 * more than num - 2 bytes (nothing written). */
int ini_text_line(const char **pos, char *str, int num);

/* Where a reader is in its text, and the first error it met there: the
 * part of every INI reader's state that the two functions below keep. */
typedef struct ini_place {
	const char *pos;     /* the reader's place in the text */
	int line;            /* the line last handed to inih */
	int err_line;        /* the first error's line; 0 while none */
	char msg[700];       /* and what was wrong */
} ini_place;

/* Keep the first error only, at the line being read (line 1 before any
 * line was); returns 0, what an inih handler returns to go on to the end
 * of the text (the reader then stops it). */
int ini_place_fail(ini_place *p, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* The body of an inih reader over p's text: the next cut line into str,
 * counted; NULL at the end or once an error is kept (a line too long is
 * one). */
char *ini_place_next(ini_place *p, char *str, int num);

#endif
