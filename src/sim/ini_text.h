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

#endif
