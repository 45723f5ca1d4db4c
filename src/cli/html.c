/*
 * html.c - escaping text for HTML and writing table rows, for the report
 * page (report-html.c).  Output errors are left to the caller's ferror.
 */
#include "cli/html.h"

#include <ctype.h>
#include <stdarg.h>

void
html_text(FILE *fp, const char *s)
{
	for (; *s != '\0'; s++) {
		switch (*s) {
		case '&': fputs("&amp;", fp); break;
		case '<': fputs("&lt;", fp); break;
		case '>': fputs("&gt;", fp); break;
		case '"': fputs("&quot;", fp); break;
		case '\'': fputs("&#39;", fp); break;
		default: fputc(*s, fp); break;
		}
	}
}

void
html_name(FILE *fp, const char *s)
{
	char one[2] = { 0, 0 };

	for (; *s != '\0'; s++) {
		one[0] = *s;
		html_text(fp, one);
		/* before a word only: never inside a number ("0.5") */
		if ((*s == '_' || *s == '.') && isalpha((unsigned char)s[1]))
			fputs("<wbr>", fp);
	}
}

void
html_textf(FILE *fp, const char *fmt, ...)
{
	char buf[4096];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	html_text(fp, buf);
}

void
html_elem(FILE *fp, const char *tag, const char *text)
{
	fprintf(fp, "<%s>", tag);
	html_text(fp, text);
	fprintf(fp, "</%s>", tag);
}

void
html_th(FILE *fp, const char *name)
{
	fputs("<th>", fp);
	html_name(fp, name);
	fputs("</th>", fp);
}

void
html_row(FILE *fp, int head, int n, const char *const cells[])
{
	const char *tag = head ? "th" : "td";

	fputs("<tr>", fp);
	for (int i = 0; i < n; i++) {
		fprintf(fp, "<%s>", tag);
		if (cells[i] != NULL && head)
			html_name(fp, cells[i]);
		else if (cells[i] != NULL)
			html_text(fp, cells[i]);
		fprintf(fp, "</%s>", tag);
	}
	fputs("</tr>\n", fp);
}
