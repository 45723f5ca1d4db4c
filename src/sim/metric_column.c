/*
 * metric_column.c - a metric's name as a table's column: the name with
 * its unit in it, so that a number read out of a CSV says what it is in.
 * Derived from the one metric table (metrics.c), never kept apart.
 */
#include "airstart/metrics.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

/* The unit as a name's suffix: "%" is "pct", any other sign "_". */
static void
column_unit(const char *unit, char *buf, size_t len)
{
	size_t o = 0;

	for (; *unit != '\0' && o + 4 < len; unit++) {
		if (*unit == '%') {
			memcpy(buf + o, "pct", 3);
			o += 3;
		} else {
			buf[o++] = isalnum((unsigned char)*unit) ? *unit : '_';
		}
	}
	buf[o] = '\0';
}

int
as_metric_column(int i, char *buf, size_t len)
{
	const char *name = as_metric_name(i), *unit = as_metric_unit(i);
	char tail[32];
	size_t n, t;

	if (name == NULL) {
		if (len > 0)
			buf[0] = '\0';
		return 0;
	}
	column_unit(unit, tail, sizeof tail);
	n = strlen(name);
	t = strlen(tail);
	/* a count or a word needs no unit; air_used_kg already says kg */
	if (t == 0 || (n > t && name[n - t - 1] == '_' &&
	               strcmp(name + n - t, tail) == 0))
		return snprintf(buf, len, "%s", name);
	return snprintf(buf, len, "%s_%s", name, tail);
}
