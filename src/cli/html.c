/*
 * html.c - escaping text for HTML and writing table rows, for the report
 * page (report-html.c).  Output errors are left to the caller's ferror.
 */
#include "cli/html.h"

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
html_row(FILE *fp, int head, int n, const char *const cells[])
{
	const char *tag = head ? "th" : "td";

	fputs("<tr>", fp);
	for (int i = 0; i < n; i++) {
		fprintf(fp, "<%s>", tag);
		if (cells[i] != NULL)
			html_text(fp, cells[i]);
		fprintf(fp, "</%s>", tag);
	}
	fputs("</tr>\n", fp);
}
