/*
 * csv_put.c - CSV fields to a stream (csv_put.h).
 */
#include "cli/csv_put.h"

#include <math.h>
#include <string.h>

void
csv_put_quoted(FILE *fp, const char *s)
{
	fputc('"', fp);
	for (; *s; s++) {
		if (*s == '"')
			fputc('"', fp);
		fputc(*s, fp);
	}
	fputc('"', fp);
}

void
csv_put_field(FILE *fp, const char *s)
{
	if (strpbrk(s, ",\"\n\r") == NULL)
		fputs(s, fp);
	else
		csv_put_quoted(fp, s);
}

void
csv_put_number(FILE *fp, double v)
{
	if (isnan(v))
		return;
	if (isinf(v))
		fputs(v > 0 ? "inf" : "-inf", fp);
	else
		fprintf(fp, "%.6g", v);
}
