/*
 * ini_text.c - one line of an INI text for inih (ini_text.h).
 */
#include "sim/ini_text.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int
ini_text_line(const char **pos, char *str, int num)
{
	const char *s = *pos;

	if (s == NULL || *s == '\0')
		return -1;
	const char *nl = strchr(s, '\n');
	size_t n = nl ? (size_t)(nl - s) : strlen(s);
	*pos = nl ? nl + 1 : s + n;
	while (n > 0 && (*s == ' ' || *s == '\t')) {
		s++;
		n--;
	}
	/* a comment begins at a '#' after a blank: "30 bar # full" */
	for (size_t i = 1; i < n; i++)
		if (s[i] == '#' && (s[i - 1] == ' ' || s[i - 1] == '\t')) {
			n = i;
			break;
		}
	if (num < 2 || n + 2 > (size_t)num)
		return -2;
	memcpy(str, s, n);
	str[n] = '\n';
	str[n + 1] = '\0';
	return (int)n;
}

int
ini_place_fail(ini_place *p, const char *fmt, ...)
{
	va_list ap;

	if (p->err_line)
		return 0;
	va_start(ap, fmt);
	vsnprintf(p->msg, sizeof p->msg, fmt, ap);
	va_end(ap);
	p->err_line = p->line > 0 ? p->line : 1;
	return 0;
}

char *
ini_place_next(ini_place *p, char *str, int num)
{
	int n;

	if (p->err_line || (n = ini_text_line(&p->pos, str, num)) == -1)
		return NULL;
	p->line++;
	if (n == -2) {
		ini_place_fail(p, "line too long; at most %d characters",
		               num - 2);
		return NULL;
	}
	return str;
}
