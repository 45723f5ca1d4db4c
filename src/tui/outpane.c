/*
 * outpane.c - the rows an answer takes in the dashboard's output pane: a
 * line longer than the pane is wrapped (an error's words are read whole,
 * not cut at the pane's edge), by characters of UTF-8 text, not bytes.
 * Pure: tests/unit/test_gauge.c checks it.
 */
#include "tui/tui.h"

#include <string.h>

/* A byte that begins a character (not a UTF-8 continuation byte). */
static int
char_start(unsigned char c)
{
	return (c & 0xC0) != 0x80;
}

int
tui_wrap_rows(const char *s, int w)
{
	int chars = 0;

	if (w <= 0)
		return 1;
	for (; *s != '\0'; s++)
		chars += char_start((unsigned char)*s);
	return chars == 0 ? 1 : (chars + w - 1) / w;
}

const char *
tui_wrap_at(const char *s, int w, int k, int *nbytes)
{
	const char *p = s, *e;
	int n;

	if (w <= 0) {
		*nbytes = (int)strlen(s);
		return s;
	}
	/* skip k rows of w characters, then take one */
	for (n = 0; *p != '\0' && n < k * w; n++)
		for (p++; *p != '\0' && !char_start((unsigned char)*p); p++)
			;
	for (e = p, n = 0; *e != '\0' && n < w; n++)
		for (e++; *e != '\0' && !char_start((unsigned char)*e); e++)
			;
	*nbytes = (int)(e - p);
	return p;
}
