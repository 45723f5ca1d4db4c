/*
 * lineinput.c - reading command lines from a stream with a bounded buffer,
 * so that a runaway or binary input cannot make airstart swallow memory.
 */
#include "cli/lineinput.h"

#include <stdlib.h>

struct lineinput {
	FILE *in;
	FILE *prompt_out;
	char *buf;
	size_t cap;
};

lineinput *
lineinput_new(FILE *in, FILE *prompt_out)
{
	lineinput *li = calloc(1, sizeof *li);

	if (li == NULL)
		return NULL;
	li->in = in;
	li->prompt_out = prompt_out;
	return li;
}

void
lineinput_free(lineinput *li)
{
	if (li == NULL)
		return;
	free(li->buf);
	free(li);
}

/*
 * The buffer grows as a line needs it up to LINEINPUT_MAX; the rest of a
 * longer line is read and dropped so that the next call starts on the next
 * line, and the caller can say which line was refused.
 */
int
lineinput_read(lineinput *li, const char *prompt, char **line, size_t *len)
{
	size_t n = 0;
	int c, toolong = 0;

	if (li->prompt_out != NULL && prompt != NULL) {
		fputs(prompt, li->prompt_out);
		fflush(li->prompt_out);
	}
	while ((c = getc(li->in)) != EOF && c != '\n') {
		if (toolong)
			continue;
		if (n >= LINEINPUT_MAX) {
			toolong = 1;
			continue;
		}
		if (n + 1 >= li->cap) {
			size_t cap = li->cap ? li->cap * 2 : 256;
			char *nb = realloc(li->buf, cap);

			if (nb == NULL)
				return LI_ERROR;
			li->buf = nb;
			li->cap = cap;
		}
		li->buf[n++] = (char)c;
	}
	if (c == EOF && ferror(li->in))
		return LI_ERROR;
	if (c == EOF && n == 0 && !toolong)
		return LI_EOF;
	if (toolong)
		return LI_TOOLONG;
	if (n > 0 && li->buf[n - 1] == '\r')
		n--;
	if (li->buf == NULL) {
		li->buf = malloc(1);
		if (li->buf == NULL)
			return LI_ERROR;
		li->cap = 1;
	}
	li->buf[n] = '\0';
	*line = li->buf;
	*len = n;
	return LI_OK;
}
